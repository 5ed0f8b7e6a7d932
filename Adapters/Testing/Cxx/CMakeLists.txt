# C++ tests of the adapter layer and of the scene defaults it hands on: one
# driver (create_test_sourcelist), int TestX(int, char*[]) per file.
set(adapter_tests
  TestRSMaterialArrays.cxx
  TestRSSceneDefaults.cxx
  TestRSSceneRecord.cxx)
create_test_sourcelist(adapter_test_sources RefractiveScatteringAdaptersTests.cxx ${adapter_tests})
add_executable(RefractiveScatteringAdaptersTests ${adapter_test_sources})
target_link_libraries(RefractiveScatteringAdaptersTests PRIVATE
  RefractiveScattering::Adapters RefractiveScatteringCore
  VTK::CommonCore VTK::CommonDataModel)
target_compile_options(RefractiveScatteringAdaptersTests PRIVATE ${rs_warning_flags})
foreach (test IN LISTS adapter_tests)
  get_filename_component(name "${test}" NAME_WE)
  add_test(NAME RefractiveScatteringAdapters-${name}
    COMMAND RefractiveScatteringAdaptersTests ${name})
  set_tests_properties(RefractiveScatteringAdapters-${name} PROPERTIES
    FAIL_REGULAR_EXPRESSION "Segmentation|AddressSanitizer")
endforeach ()
