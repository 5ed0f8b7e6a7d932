add_subdirectory(Cxx)

# The examples run as tests too (and write their volumes into the build tree).
if (BUILD_TESTING)
  add_test(NAME RefractiveScattering-Example-Cxx
    COMMAND RefractiveScatteringExample "${CMAKE_CURRENT_BINARY_DIR}/example_cxx.vti" 32)
  set_tests_properties(RefractiveScattering-Example-Cxx PROPERTIES
    PASS_REGULAR_EXPRESSION "wrote the irradiance volume")
  find_program(RS_PVPYTHON pvpython)
  if (NOT RS_PVPYTHON)
    message(STATUS "pvpython not found: the pvpython examples are not added as tests.")
  endif ()
endif ()
if (BUILD_TESTING AND RS_PVPYTHON)
  add_test(NAME RefractiveScattering-Example-pvpython
    COMMAND "${RS_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/pvpython/sphere_and_lens.py"
            "$<TARGET_FILE:RefractiveScattering>" "${CMAKE_CURRENT_BINARY_DIR}/example_pv.vti" 32)
  set_tests_properties(RefractiveScattering-Example-pvpython PROPERTIES
    PASS_REGULAR_EXPRESSION "wrote the irradiance volume"
    FAIL_REGULAR_EXPRESSION "Traceback|ERROR")
  # The scenes of the paper's Figures 8 and 9, small (the README shows them large).
  foreach (scene IN ITEMS translucent_sphere sphere_with_lens object_in_sphere
                          two_spheres_in_cube caustics)
    add_test(NAME RefractiveScattering-Example-pvpython-${scene}
      COMMAND "${RS_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/pvpython/render_scene.py"
              "$<TARGET_FILE:RefractiveScattering>" ${scene}
              "${CMAKE_CURRENT_BINARY_DIR}/scenes" 32 128)
    set_tests_properties(RefractiveScattering-Example-pvpython-${scene} PROPERTIES
      PASS_REGULAR_EXPRESSION "wrote the irradiance volume"
      FAIL_REGULAR_EXPRESSION "Traceback|ERROR")
  endforeach ()
endif ()

# Scene-input examples: meshes and a scalar field turned into material
# volumes, lit, and written under the build tree.
if (BUILD_TESTING AND RS_PVPYTHON)
  foreach (example IN ITEMS torus_in_sphere spheres_in_cube noise_cloud wavelet_material)
    add_test(NAME RefractiveScattering-Example-pvpython-${example}
      COMMAND "${RS_PVPYTHON}" --force-offscreen-rendering
              "${CMAKE_CURRENT_SOURCE_DIR}/pvpython/${example}.py"
              "$<TARGET_FILE:RefractiveScattering>" "${CMAKE_CURRENT_BINARY_DIR}/${example}.vti" 32)
    set_tests_properties(RefractiveScattering-Example-pvpython-${example} PROPERTIES
      TIMEOUT 300
      PASS_REGULAR_EXPRESSION "wrote the irradiance volume"
      FAIL_REGULAR_EXPRESSION "Traceback|ERROR|ERR\\|")
  endforeach ()
endif ()
