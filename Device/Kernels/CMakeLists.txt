# The OpenCL kernels, embedded as strings into a small static library.
include("${PROJECT_SOURCE_DIR}/cmake/rsEncodeKernel.cmake")

set(rs_kernel_sources)
foreach (kernel IN ITEMS rsInit rsMarch rsLattice)
  rs_encode_kernel(
    INPUT         "${kernel}.cl"
    NAME          "${kernel}Kernel"
    SOURCE_OUTPUT source
    HEADER_OUTPUT header)
  list(APPEND rs_kernel_sources "${source}" "${header}")
endforeach ()

add_library(RefractiveScatteringKernels STATIC ${rs_kernel_sources})
target_include_directories(RefractiveScatteringKernels PUBLIC "${CMAKE_CURRENT_BINARY_DIR}")
