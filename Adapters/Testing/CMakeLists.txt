# Added by vtk_module_build for RefractiveScattering::Adapters.
if (BUILD_TESTING)
  add_subdirectory(Cxx)
endif ()
