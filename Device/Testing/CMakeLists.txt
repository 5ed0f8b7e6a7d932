# Tests of the device layer (the OpenCL passes, no VTK): one driver, as VTK's
# create_test_sourcelist style. They reach the passes through the testing
# interface rsDeviceTesting.h.
set(device_tests
  TestGradientIndexPath.cxx
  TestLatticeConservation.cxx
  TestLatticeDiffusion.cxx
  TestLatticePositivity.cxx
  TestLatticeRefractiveIndex.cxx
  TestLatticeConvergence.cxx
  TestLatticeTwoLayer.cxx
  TestLatticeMilne.cxx
  TestViewPass.cxx
  TestRegressionBaseline.cxx
  TestDeviceTypesLayout.cxx
  TestBandwidthProbe.cxx)
create_test_sourcelist(device_test_sources RefractiveScatteringDeviceTests.cxx ${device_tests})
add_executable(RefractiveScatteringDeviceTests ${device_test_sources} rsLatticeTestUtilities.h)
# The layout test builds its own kernel against rsDeviceTypes.h with CLContext.
# RefractiveScatteringReference: the closed forms of rsAnalytic.h.
target_link_libraries(RefractiveScatteringDeviceTests PRIVATE RefractiveScatteringDeviceTesting
  RefractiveScatteringReference RefractiveScatteringKernels OpenCL::OpenCL)
target_compile_options(RefractiveScatteringDeviceTests PRIVATE -Wno-ignored-attributes)
target_compile_options(RefractiveScatteringDeviceTests PRIVATE ${rs_warning_flags})
# The stored reference outputs of the passes (TestRegressionBaseline).
target_compile_definitions(RefractiveScatteringDeviceTests PRIVATE
  RS_REGRESSION_BASELINE_DIR="${PROJECT_SOURCE_DIR}/Testing/Data/RegressionBaseline")
foreach (test IN LISTS device_tests)
  get_filename_component(name "${test}" NAME_WE)
  add_test(NAME RefractiveScatteringDevice-${name}
    COMMAND RefractiveScatteringDeviceTests ${name})
endforeach ()
