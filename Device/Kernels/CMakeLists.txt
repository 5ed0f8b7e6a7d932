# The OpenCL kernels, embedded as strings into a small static library: the
# types shared with the host (rsDeviceTypes.h), the prelude of every program
# (rsCommon.cl) and one file per pass. The host also includes rsDeviceTypes.h.
include("${PROJECT_SOURCE_DIR}/cmake/rsEncodeKernel.cmake")

set(rs_kernel_sources)
foreach (file IN ITEMS rsDeviceTypes.h rsCommon.cl rsInit.cl rsMarch.cl rsView.cl rsLattice.cl)
  get_filename_component(kernel "${file}" NAME_WE)
  rs_encode_kernel(
    INPUT         "${file}"
    NAME          "${kernel}Kernel"
    SOURCE_OUTPUT source
    HEADER_OUTPUT header)
  list(APPEND rs_kernel_sources "${source}" "${header}")
endforeach ()

add_library(RefractiveScatteringKernels STATIC ${rs_kernel_sources})
target_include_directories(RefractiveScatteringKernels
  PUBLIC "${CMAKE_CURRENT_BINARY_DIR}" "${CMAKE_CURRENT_SOURCE_DIR}")
