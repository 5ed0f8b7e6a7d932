# Added by vtk_module_build for RefractiveScattering::Filters.
if (BUILD_TESTING)
  add_subdirectory(Cxx)
endif ()
