# The device layer: the OpenCL host code and the kernels. The only code that
# includes CL/opencl.hpp (checked by the test RefractiveScatteringCore-NoVTK);
# its public header rsLightTransport.h has no OpenCL types.
add_subdirectory(Kernels)

add_library(RefractiveScatteringDevice STATIC
  rsCLBuffer.h
  rsCLContext.cxx
  rsCLContext.h
  rsDeviceCommon.h
  rsDeviceTesting.h
  rsInitPass.cxx
  rsInitPass.h
  rsLatticePass.cxx
  rsLatticePass.h
  rsLightTransport.cxx
  rsLightTransport.h
  rsLightTransportInternals.h
  rsMarchPass.cxx
  rsMarchPass.h
  rsViewPass.cxx
  rsViewPass.h)
target_include_directories(RefractiveScatteringDevice PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(RefractiveScatteringDevice
  PUBLIC RefractiveScatteringCore
  PRIVATE OpenCL::OpenCL RefractiveScatteringKernels)
target_compile_options(RefractiveScatteringDevice PRIVATE ${rs_warning_flags})
# CL/opencl.hpp: silence the ignored-attributes warnings of its templates.
target_compile_options(RefractiveScatteringDevice PRIVATE -Wno-ignored-attributes)

# The test interface (rsDeviceTesting.h: TracePaths, RunLattice, lattice
# controls, fault injection), linked by the tests only, not by the plugin.
add_library(RefractiveScatteringDeviceTesting STATIC rsDeviceTesting.cxx rsDeviceTesting.h)
target_link_libraries(RefractiveScatteringDeviceTesting
  PUBLIC RefractiveScatteringDevice
  PRIVATE OpenCL::OpenCL RefractiveScatteringKernels)
target_compile_options(RefractiveScatteringDeviceTesting PRIVATE ${rs_warning_flags}
  -Wno-ignored-attributes)

if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
