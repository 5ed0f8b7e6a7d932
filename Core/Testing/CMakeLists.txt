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
  TestReferenceMitsuba.cxx
  TestReferenceEnergy.cxx
  TestReferenceModes.cxx
  TestReferenceRayPath.cxx
  TestReferenceSingleScattering.cxx)
create_test_sourcelist(core_test_sources RefractiveScatteringCoreTests.cxx ${core_tests})
add_executable(RefractiveScatteringCoreTests ${core_test_sources} rsLatticeTestUtilities.h
  rsReferenceTestUtilities.h rsValidationScenes.h)
target_link_libraries(RefractiveScatteringCoreTests PRIVATE RefractiveScatteringCore)
target_compile_options(RefractiveScatteringCoreTests PRIVATE ${rs_warning_flags})
# The Mitsuba truth (Testing/Validation) the reference renderer is compared with.
target_compile_definitions(RefractiveScatteringCoreTests PRIVATE
  RS_VALIDATION_DIR="${PROJECT_SOURCE_DIR}/Testing/Validation")
list(REMOVE_ITEM core_tests TestReferenceMitsuba.cxx)
foreach (test IN LISTS core_tests)
  get_filename_component(name "${test}" NAME_WE)
  add_test(NAME RefractiveScatteringCore-${name}
    COMMAND RefractiveScatteringCoreTests ${name})
endforeach ()

# One test per validation scene: scene, samples per pixel (64 x 64 images).
foreach (scene_spp IN ITEMS slab:64 sphere_a0500:64 sphere_a0950:64 sphere_a0999:32
                            two_spheres:64 cloud_spot:64 thin_point:64)
  string(REPLACE ":" ";" pair "${scene_spp}")
  list(GET pair 0 scene)
  list(GET pair 1 spp)
  add_test(NAME RefractiveScatteringCore-TestReferenceMitsuba-${scene}
    COMMAND RefractiveScatteringCoreTests TestReferenceMitsuba ${scene} ${spp})
  set_tests_properties(RefractiveScatteringCore-TestReferenceMitsuba-${scene} PROPERTIES
    FAIL_REGULAR_EXPRESSION "ERROR: ")
endforeach ()

# The core must stay free of VTK.
add_test(NAME RefractiveScatteringCore-NoVTK
  COMMAND "${CMAKE_COMMAND}" -DDIR=${PROJECT_SOURCE_DIR}/Core
          -P "${PROJECT_SOURCE_DIR}/cmake/rsCheckNoVTK.cmake")
