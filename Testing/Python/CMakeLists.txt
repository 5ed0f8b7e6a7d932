# pvpython tests of the ParaView plugin (server-manager XML and filter together).
find_program(RS_PVPYTHON_EXECUTABLE NAMES pvpython HINTS /usr/bin
  DOC "pvpython used by the Python plugin tests")
if (NOT RS_PVPYTHON_EXECUTABLE)
  message(STATUS "pvpython not found: the Python plugin tests are not added.")
  return ()
endif ()

# The script loads the plugin file itself (no PV_PLUGIN_PATH needed), works
# without a display (the filter does not render) and exits non-zero on failure.
add_test(NAME RefractiveScattering-Python-Plugin
  COMMAND "${RS_PVPYTHON_EXECUTABLE}" --force-offscreen-rendering
    "${CMAKE_CURRENT_SOURCE_DIR}/TestRefractiveScatteringPlugin.py"
    "$<TARGET_FILE:RefractiveScattering>")
set_tests_properties(RefractiveScattering-Python-Plugin PROPERTIES
  TIMEOUT 300
  FAIL_REGULAR_EXPRESSION "Segmentation|AddressSanitizer|Traceback")

# Scene inputs (Optical Material, Assign Material, Voxelize Materials) from
# pvpython, feeding Refractive Scattering.
add_test(NAME RefractiveScattering-Python-SceneInputs
  COMMAND "${RS_PVPYTHON_EXECUTABLE}" --force-offscreen-rendering
    "${CMAKE_CURRENT_SOURCE_DIR}/TestSceneInputs.py"
    "$<TARGET_FILE:RefractiveScattering>")
set_tests_properties(RefractiveScattering-Python-SceneInputs PROPERTIES
  TIMEOUT 300
  FAIL_REGULAR_EXPRESSION "Segmentation|AddressSanitizer|Traceback|FAIL: ")
