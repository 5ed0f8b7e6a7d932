set(classes
  vtkRefractiveScatteringFilter
  vtkAssignMaterialFilter
  vtkOpticalMaterialFilter
  vtkVoxelizeMaterialsFilter)

vtk_module_add_module(RefractiveScattering::Filters
  FORCE_STATIC
  CLASSES ${classes})
vtk_module_link(RefractiveScattering::Filters PRIVATE RefractiveScatteringDevice)
vtk_module_compile_options(RefractiveScattering::Filters PRIVATE ${rs_warning_flags})
