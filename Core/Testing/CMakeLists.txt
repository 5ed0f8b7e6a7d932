# Tests of the core (no VTK, no OpenCL): one driver, as VTK's
# create_test_sourcelist style.
set(core_tests
  TestEscapeRays.cxx
  TestLightRays.cxx
  TestPlaneFilter.cxx)
create_test_sourcelist(core_test_sources RefractiveScatteringCoreTests.cxx ${core_tests})
add_executable(RefractiveScatteringCoreTests ${core_test_sources})
# RefractiveScatteringReference: the closed forms of rsAnalytic.h.
target_link_libraries(RefractiveScatteringCoreTests PRIVATE RefractiveScatteringCore
  RefractiveScatteringReference)
target_compile_options(RefractiveScatteringCoreTests PRIVATE ${rs_warning_flags})
foreach (test IN LISTS core_tests)
  get_filename_component(name "${test}" NAME_WE)
  add_test(NAME RefractiveScatteringCore-${name}
    COMMAND RefractiveScatteringCoreTests ${name})
endforeach ()

# The include rules of the layers: Core and Reference include no VTK, OpenCL
# or MPI header, Device no VTK header, and only Device/ includes the OpenCL
# headers.
add_test(NAME RefractiveScatteringCore-NoVTK
  COMMAND "${CMAKE_COMMAND}" -DROOT=${PROJECT_SOURCE_DIR}
          -P "${PROJECT_SOURCE_DIR}/cmake/rsCheckNoVTK.cmake")
