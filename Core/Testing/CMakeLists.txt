# Tests of the core (no VTK): one driver, as VTK's create_test_sourcelist style.
set(core_tests
  TestGradientIndexPath.cxx
  TestLatticeConservation.cxx
  TestLatticeDiffusion.cxx
  TestLatticeRefractiveIndex.cxx
  TestLatticeConvergence.cxx
  TestLatticeTwoLayer.cxx
  TestLightRays.cxx
  TestViewPass.cxx
  TestRegressionBaseline.cxx)
create_test_sourcelist(core_test_sources RefractiveScatteringCoreTests.cxx ${core_tests})
add_executable(RefractiveScatteringCoreTests ${core_test_sources} rsLatticeTestUtilities.h)
# RefractiveScatteringReference: the closed forms of rsAnalytic.h.
target_link_libraries(RefractiveScatteringCoreTests PRIVATE RefractiveScatteringCore
  RefractiveScatteringReference)
target_compile_options(RefractiveScatteringCoreTests PRIVATE ${rs_warning_flags})
target_compile_definitions(RefractiveScatteringCoreTests PRIVATE
  RS_REGRESSION_BASELINE_DIR="${PROJECT_SOURCE_DIR}/Testing/Data/RegressionBaseline")
foreach (test IN LISTS core_tests)
  get_filename_component(name "${test}" NAME_WE)
  add_test(NAME RefractiveScatteringCore-${name}
    COMMAND RefractiveScatteringCoreTests ${name})
endforeach ()

# The core must stay free of VTK.
add_test(NAME RefractiveScatteringCore-NoVTK
  COMMAND "${CMAKE_COMMAND}" -DDIR=${PROJECT_SOURCE_DIR}/Core
          -P "${PROJECT_SOURCE_DIR}/cmake/rsCheckNoVTK.cmake")
