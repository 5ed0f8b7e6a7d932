# C++ tests of the VTK filter: one driver (create_test_sourcelist), VTK's
# TestX.cxx convention with int TestX(int, char*[]).
set(filter_tests
  TestRefractiveScatteringBeerLambert.cxx
  TestRefractiveScatteringEnergy.cxx
  TestRefractiveScatteringPointSpot.cxx
  TestRefractiveScatteringBadInput.cxx
  TestRefractiveScatteringNoDevice.cxx
  TestRefractiveScatteringLattice.cxx
  TestRefractiveScatteringView.cxx
  TestRefractiveScatteringMemoryBudget.cxx
  TestRefractiveScatteringCheckerSize.cxx
  TestVoxelizeMaterialsOccupancy.cxx
  TestVoxelizeMaterialsNesting.cxx
  TestVoxelizeMaterialsBadInput.cxx
  TestVoxelizeMaterialsHeterogeneous.cxx
  TestOpticalMaterial.cxx
  TestVoxelizeMaterialsExactHits.cxx)
create_test_sourcelist(filter_test_sources RefractiveScatteringFilterTests.cxx ${filter_tests})
add_executable(RefractiveScatteringFilterTests ${filter_test_sources} rsTestUtilities.h
  rsSceneTestUtilities.h)
target_link_libraries(RefractiveScatteringFilterTests PRIVATE
  RefractiveScattering::Filters RefractiveScatteringDeviceTesting RefractiveScatteringReference
  VTK::CommonMath VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::RenderingCore
  VTK::CommonTransforms VTK::CommonComputationalGeometry VTK::FiltersGeneral VTK::FiltersSources
  VTK::FiltersCore VTK::IOImage VTK::ImagingCore)
target_compile_options(RefractiveScatteringFilterTests PRIVATE ${rs_warning_flags})
foreach (test IN LISTS filter_tests)
  get_filename_component(name "${test}" NAME_WE)
  add_test(NAME RefractiveScattering-${name} COMMAND RefractiveScatteringFilterTests ${name})
  set_tests_properties(RefractiveScattering-${name} PROPERTIES
    FAIL_REGULAR_EXPRESSION "ERROR: ;Segmentation|AddressSanitizer")
endforeach ()

# No OpenCL driver at all: point the ICD loader at an empty folder.
file(MAKE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/no-icd")
set_tests_properties(RefractiveScattering-TestRefractiveScatteringNoDevice PROPERTIES
  ENVIRONMENT "OCL_ICD_VENDORS=${CMAKE_CURRENT_BINARY_DIR}/no-icd")
