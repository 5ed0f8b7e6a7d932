# pvpython tests of the ParaView plugin (server-manager XML and filter together).
# RS_PVPYTHON_EXECUTABLE, RS_XVFB_RUN, RS_XVFB_RUN_TEST and
# RS_TEST_PYTHON_ENVIRONMENT come from cmake/rsTestPrograms.cmake.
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

# The view pass's single scattering against an independent NumPy integral.
add_test(NAME RefractiveScattering-Python-ViewSingleScattering
  COMMAND "${RS_PVPYTHON_EXECUTABLE}" --force-offscreen-rendering
    "${CMAKE_CURRENT_SOURCE_DIR}/TestViewSingleScattering.py"
    "$<TARGET_FILE:RefractiveScattering>")
set_tests_properties(RefractiveScattering-Python-ViewSingleScattering PROPERTIES
  TIMEOUT 300
  PASS_REGULAR_EXPRESSION "view single scattering: OK"
  FAIL_REGULAR_EXPRESSION "Segmentation|AddressSanitizer|Traceback|FAILED")

# The benchmark's script (Testing/Benchmarks/run_benchmarks.py) at its
# --quick size: every case runs and measures what it names (a light change
# recomputes the irradiance, a camera-only frame reuses it). Its times are
# not asserted: speed is measured by scripts/run-benchmarks.sh.
add_test(NAME RefractiveScattering-Python-BenchmarkSmoke
  COMMAND "${RS_PVPYTHON_EXECUTABLE}" --force-offscreen-rendering
    "${PROJECT_SOURCE_DIR}/Testing/Benchmarks/run_benchmarks.py"
    --plugin "$<TARGET_FILE:RefractiveScattering>" --out "${CMAKE_CURRENT_BINARY_DIR}/benchmark"
    --quick --check --no-reference --sections lattice,light,camera)
set_tests_properties(RefractiveScattering-Python-BenchmarkSmoke PROPERTIES
  TIMEOUT 300
  PASS_REGULAR_EXPRESSION "benchmark: OK"
  FAIL_REGULAR_EXPRESSION "Segmentation|AddressSanitizer|Traceback|benchmark: FAILED")

# The lattice's extrapolated tail on a noise cloud, against the plain
# iteration converged to 1e-6.
add_test(NAME RefractiveScattering-Python-LatticeExtrapolation
  COMMAND "${RS_PVPYTHON_EXECUTABLE}" --force-offscreen-rendering
    "${CMAKE_CURRENT_SOURCE_DIR}/TestLatticeExtrapolation.py"
    "$<TARGET_FILE:RefractiveScattering>")
set_tests_properties(RefractiveScattering-Python-LatticeExtrapolation PROPERTIES
  TIMEOUT 300
  PASS_REGULAR_EXPRESSION "lattice extrapolation: OK"
  FAIL_REGULAR_EXPRESSION "Segmentation|AddressSanitizer|Traceback|FAILED")

# Image regression of the view pass against the committed baselines.
add_test(NAME RefractiveScattering-Python-ImageBaselines
  COMMAND "${RS_PVPYTHON_EXECUTABLE}" --force-offscreen-rendering
    "${CMAKE_CURRENT_SOURCE_DIR}/TestImageBaselines.py"
    "$<TARGET_FILE:RefractiveScattering>" "${PROJECT_SOURCE_DIR}/Testing/Baselines"
    "${CMAKE_CURRENT_BINARY_DIR}/images")
set_tests_properties(RefractiveScattering-Python-ImageBaselines PROPERTIES
  ENVIRONMENT "${RS_TEST_PYTHON_ENVIRONMENT}"
  TIMEOUT 300
  PASS_REGULAR_EXPRESSION "image baselines: OK"
  FAIL_REGULAR_EXPRESSION "Segmentation|AddressSanitizer|Traceback|FAILED")

# A volume beyond the memory budget (a 4001^3 Wavelet) is refused before the
# Wavelet allocates it, in ParaView's pipeline.
add_test(NAME RefractiveScattering-Python-MemoryBudget
  COMMAND "${RS_PVPYTHON_EXECUTABLE}" --force-offscreen-rendering
    "${CMAKE_CURRENT_SOURCE_DIR}/TestMemoryBudget.py"
    "$<TARGET_FILE:RefractiveScattering>")
set_tests_properties(RefractiveScattering-Python-MemoryBudget PROPERTIES
  TIMEOUT 300
  PASS_REGULAR_EXPRESSION "memory budget: OK"
  FAIL_REGULAR_EXPRESSION "Segmentation|AddressSanitizer|Traceback|FAILED|SIGABRT")

# Scene inputs (Optical Material, Assign Material, Voxelize Materials) from
# pvpython, feeding Refractive Scattering.
add_test(NAME RefractiveScattering-Python-SceneInputs
  COMMAND "${RS_PVPYTHON_EXECUTABLE}" --force-offscreen-rendering
    "${CMAKE_CURRENT_SOURCE_DIR}/TestSceneInputs.py"
    "$<TARGET_FILE:RefractiveScattering>")
set_tests_properties(RefractiveScattering-Python-SceneInputs PROPERTIES
  TIMEOUT 300
  FAIL_REGULAR_EXPRESSION "Segmentation|AddressSanitizer|Traceback|FAIL: ")

# The OpenVDB reader and writer through the server-manager XML: OpenDataFile
# and SaveData pick them by extension. The input is the fog sphere that the
# C++ test TestOpenVDBReaderFog writes (hence the fixture) into the folder that
# IO/Testing/Cxx hands on.
if (TARGET RefractiveScatteringOpenVDBTests)
  get_property(rs_vdb_temp GLOBAL PROPERTY RS_VDB_TEST_TEMPORARY)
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
  # sys.exit with live readers: the exit status must be 0 (no pass expression,
  # so ctest checks it) and the abort's message must not appear.
  add_test(NAME RefractiveScattering-Python-OpenVDBExit
    COMMAND "${RS_PVPYTHON_EXECUTABLE}" --force-offscreen-rendering
      "${CMAKE_CURRENT_SOURCE_DIR}/TestOpenVDBExit.py"
      "$<TARGET_FILE:RefractiveScattering>" "${rs_vdb_temp}/fog-sphere.vdb")
  set_tests_properties(RefractiveScattering-Python-OpenVDBExit PROPERTIES
    TIMEOUT 300
    DEPENDS RefractiveScattering-TestOpenVDBReaderFog
    FIXTURES_REQUIRED rs_vdb_files
    FAIL_REGULAR_EXPRESSION "pure virtual|terminate called|Segmentation|AddressSanitizer|Traceback|FAILED")
endif ()

# A Python trace recorded in the GUI (Testing/Trace/RecordTrace.py) replayed in pvpython,
# and the example state file loaded in pvpython (both render: under xvfb-run).
if (RS_XVFB_RUN)
  add_test(NAME RefractiveScattering-Python-TraceReplay
    COMMAND "${RS_XVFB_RUN_TEST}" "${RS_PVPYTHON_EXECUTABLE}" --force-offscreen-rendering
      "${PROJECT_SOURCE_DIR}/Testing/Trace/TestTraceReplay.py"
      "$<TARGET_FILE:RefractiveScattering>"
      "${PROJECT_SOURCE_DIR}/Testing/Trace/TraceRefractiveScattering.py"
      "${PROJECT_SOURCE_DIR}/Testing/Baselines"
      "${CMAKE_CURRENT_BINARY_DIR}/trace")
  set_tests_properties(RefractiveScattering-Python-TraceReplay PROPERTIES
    ENVIRONMENT "${RS_TEST_PYTHON_ENVIRONMENT}"
    TIMEOUT 300
    PASS_REGULAR_EXPRESSION "trace replay: OK"
    FAIL_REGULAR_EXPRESSION "Segmentation|AddressSanitizer|Traceback|FAILED")
  add_test(NAME RefractiveScattering-Python-StateReplay
    COMMAND "${RS_XVFB_RUN_TEST}" "${RS_PVPYTHON_EXECUTABLE}" --force-offscreen-rendering
      "${CMAKE_CURRENT_SOURCE_DIR}/TestStateReplay.py"
      "$<TARGET_FILE:RefractiveScattering>"
      "${PROJECT_SOURCE_DIR}/Examples/pvsm/wavelet_scattering.pvsm"
      "${PROJECT_SOURCE_DIR}/Testing/Baselines"
      "${CMAKE_CURRENT_BINARY_DIR}/state")
  set_tests_properties(RefractiveScattering-Python-StateReplay PROPERTIES
    TIMEOUT 300
    PASS_REGULAR_EXPRESSION "state replay: OK"
    FAIL_REGULAR_EXPRESSION "Segmentation|AddressSanitizer|Traceback|FAILED")
endif ()

# Review of the server-manager XML: documentation, defaults, groups, advanced
# settings, array domains, the light widget and the default representation.
add_test(NAME RefractiveScattering-Python-ServerManagerXML
  COMMAND "${RS_PVPYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestServerManagerXML.py"
    "${PROJECT_SOURCE_DIR}/Plugin")
set_tests_properties(RefractiveScattering-Python-ServerManagerXML PROPERTIES
  TIMEOUT 60
  PASS_REGULAR_EXPRESSION "server-manager XML: OK"
  FAIL_REGULAR_EXPRESSION "Traceback|FAILED")
