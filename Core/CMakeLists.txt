# The pure C++ core: the scene model (materials, lights, view), the settings
# and results of a run, light-ray launching and scene math (GLM). It includes
# no VTK, no OpenCL and no MPI header (checked by the test
# RefractiveScatteringCore-NoVTK); the device layer is Device/.
add_library(RefractiveScatteringCore STATIC
  rsEscapeRays.cxx
  rsEscapeRays.h
  rsGroundPlaneMap.cxx
  rsGroundPlaneMap.h
  rsPlaneFilter.cxx
  rsPlaneFilter.h
  rsLightRays.cxx
  rsLightRays.h
  rsResults.h
  rsScene.h
  rsSceneDefaults.cxx
  rsSceneDefaults.h
  rsSettings.cxx
  rsSettings.h
  rsView.cxx
  rsView.h
  rsNoise.h
  rsRandom.h
  rsVoxelize.cxx
  rsVoxelize.h)
target_include_directories(RefractiveScatteringCore PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(RefractiveScatteringCore PUBLIC glm::glm)
target_compile_options(RefractiveScatteringCore PRIVATE ${rs_warning_flags})

if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
