add_subdirectory(Cxx)

# The examples run as tests too (and write their volumes into the build tree).
if (BUILD_TESTING)
  add_test(NAME RefractiveScattering-Example-Cxx
    COMMAND RefractiveScatteringExample "${CMAKE_CURRENT_BINARY_DIR}/example_cxx.vti" 32)
  set_tests_properties(RefractiveScattering-Example-Cxx PROPERTIES
    PASS_REGULAR_EXPRESSION "wrote the irradiance volume")
  find_program(RS_PVPYTHON pvpython REQUIRED)
  add_test(NAME RefractiveScattering-Example-pvpython
    COMMAND "${RS_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/pvpython/sphere_and_lens.py"
            "$<TARGET_FILE:RefractiveScattering>" "${CMAKE_CURRENT_BINARY_DIR}/example_pv.vti" 32)
  set_tests_properties(RefractiveScattering-Example-pvpython PROPERTIES
    PASS_REGULAR_EXPRESSION "wrote the irradiance volume"
    FAIL_REGULAR_EXPRESSION "Traceback|ERROR")
endif ()
