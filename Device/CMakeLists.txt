# The device layer: the OpenCL host code and the kernels. The only code that
# includes CL/opencl.hpp (checked by the test RefractiveScatteringCore-NoVTK);
# its public header rsLightTransport.h has no OpenCL types.
add_subdirectory(Kernels)

add_library(RefractiveScatteringDevice STATIC
  rsCLBuffer.h
  rsCLContext.cxx
  rsCLContext.h
  rsDeviceCommon.h
  rsDeviceTesting.cxx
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

if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
