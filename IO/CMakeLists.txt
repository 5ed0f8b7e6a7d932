# OpenVDB file conversion without VTK (the reader's and writer's core, also
# compiled into the fuzzer, Testing/Fuzz).
add_library(RefractiveScatteringOpenVDB STATIC
  rsOpenVDBFile.cxx
  rsOpenVDBFile.h
  rsOpenVDBSampling.cxx
  rsOpenVDBSampling.h
  rsOpenVDBScan.cxx)
target_include_directories(RefractiveScatteringOpenVDB PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(RefractiveScatteringOpenVDB PUBLIC OpenVDB::openvdb)
target_compile_options(RefractiveScatteringOpenVDB PRIVATE ${rs_warning_flags})
set_target_properties(RefractiveScatteringOpenVDB PROPERTIES POSITION_INDEPENDENT_CODE ON)

set(classes
  vtkRSOpenVDBReader
  vtkRSOpenVDBWriter)

vtk_module_add_module(RefractiveScattering::IOOpenVDB
  FORCE_STATIC
  CLASSES ${classes})
vtk_module_link(RefractiveScattering::IOOpenVDB PRIVATE RefractiveScatteringOpenVDB)
vtk_module_compile_options(RefractiveScattering::IOOpenVDB PRIVATE ${rs_warning_flags})
