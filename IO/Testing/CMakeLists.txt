# Added by vtk_module_build for RefractiveScattering::IOOpenVDB.
if (BUILD_TESTING)
  add_subdirectory(Cxx)
endif ()
