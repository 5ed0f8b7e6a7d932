# C++ tests of the filters (RefractiveScattering::Filters): one driver
# (create_test_sourcelist), VTK's TestX.cxx convention with int TestX(int, char*[]).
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
# Aborting a long execution mid-way (Documentation/hardening.md): in the same
# driver, with their own pass expressions and time limits (below).
set(abort_tests
  TestRefractiveScatteringAbort.cxx
  TestRefractiveScatteringViewAbort.cxx)
create_test_sourcelist(filter_test_sources RefractiveScatteringFilterTests.cxx
  ${filter_tests} ${abort_tests})
add_executable(RefractiveScatteringFilterTests ${filter_test_sources} rsTestUtilities.h
  rsSceneTestUtilities.h)
target_link_libraries(RefractiveScatteringFilterTests PRIVATE
  RefractiveScattering::Filters RefractiveScatteringDeviceTesting RefractiveScatteringReference
  VTK::CommonMath VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::RenderingCore
  VTK::CommonTransforms VTK::CommonComputationalGeometry VTK::FiltersGeneral VTK::FiltersSources
  VTK::FiltersCore VTK::IOImage VTK::ImagingCore)
target_compile_options(RefractiveScatteringFilterTests PRIVATE ${rs_warning_flags})
# In bin/ with the project's other test drivers (scripts/run-valgrind.sh runs them
# there): inside the plugin build, executables would go to the plugin's folder.
set_target_properties(RefractiveScatteringFilterTests PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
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

# An abort during the light transport: prompt return, empty output, the next run correct.
add_test(NAME RefractiveScattering-TestRefractiveScatteringAbort
  COMMAND RefractiveScatteringFilterTests TestRefractiveScatteringAbort)
set_tests_properties(RefractiveScattering-TestRefractiveScatteringAbort PROPERTIES
  PASS_REGULAR_EXPRESSION "ABORT-OK"
  FAIL_REGULAR_EXPRESSION "ERROR: ;Segmentation|AddressSanitizer|runtime error"
  TIMEOUT 600)

# An abort during the view pass: both outputs empty, the next run complete.
add_test(NAME RefractiveScattering-TestRefractiveScatteringViewAbort
  COMMAND RefractiveScatteringFilterTests TestRefractiveScatteringViewAbort)
set_tests_properties(RefractiveScattering-TestRefractiveScatteringViewAbort PROPERTIES
  PASS_REGULAR_EXPRESSION "VIEW-ABORT-OK"
  FAIL_REGULAR_EXPRESSION "ERROR: ;Segmentation|AddressSanitizer|runtime error"
  TIMEOUT 300)
