# The device layer: the OpenCL host code and the kernels. The only code that
# includes CL/opencl.hpp (checked by the test RefractiveScatteringCore-NoVTK);
# its public header rsLightTransport.h has no OpenCL types.

# The OpenCL kernels (Kernels/), embedded as strings into a small static
# library: the types shared with the host (rsDeviceTypes.h), the prelude of
# every program (rsCommon.cl) and one file per pass. The host also includes
# rsDeviceTypes.h.
include("${PROJECT_SOURCE_DIR}/cmake/rsEncodeKernel.cmake")
set(rs_kernel_sources)
foreach (file IN ITEMS rsDeviceTypes.h rsCommon.cl rsInit.cl rsMarch.cl rsView.cl rsLattice.cl rsProbe.cl)
  get_filename_component(kernel "${file}" NAME_WE)
  rs_encode_kernel(
    INPUT         "Kernels/${file}"
    NAME          "${kernel}Kernel"
    SOURCE_OUTPUT source
    HEADER_OUTPUT header)
  list(APPEND rs_kernel_sources "${source}" "${header}")
endforeach ()
add_library(RefractiveScatteringKernels STATIC ${rs_kernel_sources})
target_include_directories(RefractiveScatteringKernels
  PUBLIC "${CMAKE_CURRENT_BINARY_DIR}" "${CMAKE_CURRENT_SOURCE_DIR}/Kernels")

add_library(RefractiveScatteringDevice STATIC
  rsBandwidthProbe.cxx
  rsBandwidthProbe.h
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
