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

# The OpenVDB reader and writer through the server-manager XML: OpenDataFile
# and SaveData pick them by extension. The input is the fog sphere that the
# C++ test TestOpenVDBReaderFog writes (hence the fixture).
if (TARGET RefractiveScatteringOpenVDBTests)
  set(rs_vdb_temp "${PROJECT_BINARY_DIR}/Testing/IO/Temporary")
  add_test(NAME RefractiveScattering-Python-OpenVDB
    COMMAND "${RS_PVPYTHON_EXECUTABLE}" --force-offscreen-rendering
      "${CMAKE_CURRENT_SOURCE_DIR}/TestOpenVDBPlugin.py"
      "$<TARGET_FILE:RefractiveScattering>" "${rs_vdb_temp}/fog-sphere.vdb" "${rs_vdb_temp}")
  set_tests_properties(RefractiveScattering-Python-OpenVDB PROPERTIES
    TIMEOUT 300
    DEPENDS RefractiveScattering-TestOpenVDBReaderFog
    FIXTURES_REQUIRED rs_vdb_files
    PASS_REGULAR_EXPRESSION "OPENVDB-PLUGIN-OK"
    FAIL_REGULAR_EXPRESSION "Segmentation|AddressSanitizer|Traceback|FAILED")
endif ()
