# C++ tests of the OpenVDB reader and writer (RefractiveScattering::IOOpenVDB):
# one driver (create_test_sourcelist), VTK's TestX.cxx convention. The tests
# write their own .vdb files with libopenvdb into the build tree (-T).
set(vdb_tests
  TestOpenVDBReaderFog.cxx
  TestOpenVDBReaderTransforms.cxx
  TestOpenVDBReaderBudget.cxx
  TestOpenVDBReaderCorrupt.cxx
  TestOpenVDBWriterRoundTrip.cxx)
create_test_sourcelist(vdb_test_sources RefractiveScatteringOpenVDBTests.cxx ${vdb_tests})
add_executable(RefractiveScatteringOpenVDBTests ${vdb_test_sources} rsOpenVDBTestUtilities.h)
target_link_libraries(RefractiveScatteringOpenVDBTests PRIVATE
  RefractiveScattering::IOOpenVDB RefractiveScatteringOpenVDB
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel)
target_compile_options(RefractiveScatteringOpenVDBTests PRIVATE ${rs_warning_flags})
# In bin/ with the project's other test drivers (scripts/run-valgrind.sh runs them
# there): inside the plugin build, executables would go to the plugin's folder.
set_target_properties(RefractiveScatteringOpenVDBTests PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
# One translation unit: each test file instantiates OpenVDB's templates, which
# dominates the build (about 3 min per file under ASan on 2 cores).
set_target_properties(RefractiveScatteringOpenVDBTests PROPERTIES
  UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
# The tests' .vdb files; the pvpython OpenVDB tests (Testing/Python) read the
# fog sphere from here, so the folder is handed on as a global property.
set(vdb_temp "${CMAKE_CURRENT_BINARY_DIR}/Temporary")
file(MAKE_DIRECTORY "${vdb_temp}")
set_property(GLOBAL PROPERTY RS_VDB_TEST_TEMPORARY "${vdb_temp}")
foreach (test IN LISTS vdb_tests)
  get_filename_component(name "${test}" NAME_WE)
  add_test(NAME RefractiveScattering-${name}
    COMMAND RefractiveScatteringOpenVDBTests ${name} -T "${vdb_temp}")
  set_tests_properties(RefractiveScattering-${name} PROPERTIES
    FAIL_REGULAR_EXPRESSION "ERROR: ;Segmentation|AddressSanitizer"
    TIMEOUT 300)
endforeach ()
# The fog sphere written by this test is the input of the pvpython test.
set_tests_properties(RefractiveScattering-TestOpenVDBReaderFog PROPERTIES
  FIXTURES_SETUP rs_vdb_files)
