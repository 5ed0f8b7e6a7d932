# The pure C++ core: host orchestration of the OpenCL passes, light-ray
# launching and scene math (GLM). It includes no VTK header (checked by the
# test RefractiveScatteringCore-NoVTK) and keeps OpenCL types out of its headers.
add_library(RefractiveScatteringCore STATIC
  rsLightRays.cxx
  rsLightRays.h
  rsLightTransport.cxx
  rsLightTransport.h
  rsScene.h
  rsView.cxx
  rsView.h
  rsNoise.h
  rsVoxelize.cxx
  rsVoxelize.h)
target_include_directories(RefractiveScatteringCore PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(RefractiveScatteringCore
  PUBLIC glm::glm
  PRIVATE OpenCL::OpenCL RefractiveScatteringKernels)
target_compile_options(RefractiveScatteringCore PRIVATE ${rs_warning_flags})
# CL/opencl.hpp: silence the ignored-attributes warnings of its templates.
target_compile_options(RefractiveScatteringCore PRIVATE -Wno-ignored-attributes)

if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
