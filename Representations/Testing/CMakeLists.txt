# Added by vtk_module_build for RefractiveScattering::Representations.
if (BUILD_TESTING)
  add_subdirectory(Python)
endif ()
