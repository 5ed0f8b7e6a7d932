# Tests of the core (no VTK): one driver, as VTK's create_test_sourcelist style.
set(core_tests
  TestGradientIndexPath.cxx
  TestLatticeConservation.cxx
  TestLatticeDiffusion.cxx
  TestLatticeRefractiveIndex.cxx
  TestLatticeConvergence.cxx
  TestLatticeTwoLayer.cxx
  TestLightRays.cxx
  TestReferenceBeerLambert.cxx
  TestReferenceRayPath.cxx)
create_test_sourcelist(core_test_sources RefractiveScatteringCoreTests.cxx ${core_tests})
add_executable(RefractiveScatteringCoreTests ${core_test_sources} rsLatticeTestUtilities.h
  rsValidationScenes.h)
target_link_libraries(RefractiveScatteringCoreTests PRIVATE RefractiveScatteringCore)
target_compile_options(RefractiveScatteringCoreTests PRIVATE ${rs_warning_flags})
foreach (test IN LISTS core_tests)
  get_filename_component(name "${test}" NAME_WE)
  add_test(NAME RefractiveScatteringCore-${name}
    COMMAND RefractiveScatteringCoreTests ${name})
endforeach ()

# The core must stay free of VTK.
add_test(NAME RefractiveScatteringCore-NoVTK
  COMMAND "${CMAKE_COMMAND}" -DDIR=${PROJECT_SOURCE_DIR}/Core
          -P "${PROJECT_SOURCE_DIR}/cmake/rsCheckNoVTK.cmake")
