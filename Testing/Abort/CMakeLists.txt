# Aborting a long execution of the filter (Testing/Abort/TestRefractiveScatteringAbort.cxx).
# Its own driver (VTK's create_test_sourcelist convention), so that the test can
# join the Testing/Cxx driver later by adding the file to its list.
set(abort_tests TestRefractiveScatteringAbort.cxx TestRefractiveScatteringViewAbort.cxx)
create_test_sourcelist(abort_test_sources RefractiveScatteringAbortTests.cxx ${abort_tests})
add_executable(RefractiveScatteringAbortTests ${abort_test_sources})
target_include_directories(RefractiveScatteringAbortTests PRIVATE
  "${CMAKE_CURRENT_SOURCE_DIR}/../Cxx")
target_link_libraries(RefractiveScatteringAbortTests PRIVATE
  RefractiveScattering::Filters VTK::CommonCore VTK::CommonDataModel
  VTK::CommonExecutionModel VTK::RenderingCore)
target_compile_options(RefractiveScatteringAbortTests PRIVATE ${rs_warning_flags})
add_test(NAME RefractiveScattering-TestRefractiveScatteringAbort
  COMMAND RefractiveScatteringAbortTests TestRefractiveScatteringAbort)
set_tests_properties(RefractiveScattering-TestRefractiveScatteringAbort PROPERTIES
  PASS_REGULAR_EXPRESSION "ABORT-OK"
  FAIL_REGULAR_EXPRESSION "ERROR: ;Segmentation|AddressSanitizer|runtime error"
  TIMEOUT 600)

# Aborting during the view pass (both outputs empty, the next run complete).
add_test(NAME RefractiveScattering-TestRefractiveScatteringViewAbort
  COMMAND RefractiveScatteringAbortTests TestRefractiveScatteringViewAbort)
set_tests_properties(RefractiveScattering-TestRefractiveScatteringViewAbort PROPERTIES
  PASS_REGULAR_EXPRESSION "VIEW-ABORT-OK"
  FAIL_REGULAR_EXPRESSION "ERROR: ;Segmentation|AddressSanitizer|runtime error"
  TIMEOUT 300)
