set(classes
  vtkRefractiveScatteringFilter
  vtkAssignMaterialFilter
  vtkOpticalMaterialFilter
  vtkVoxelizeMaterialsFilter)

# Internal to the module (not wrapped): the filter's scene building and output writing.
set(private_classes
  vtkRSFilterOutputs
  vtkRSFilterScene)

vtk_module_add_module(RefractiveScattering::Filters
  FORCE_STATIC
  CLASSES ${classes}
  PRIVATE_CLASSES ${private_classes})
vtk_module_link(RefractiveScattering::Filters PRIVATE RefractiveScatteringDevice)
vtk_module_compile_options(RefractiveScattering::Filters PRIVATE ${rs_warning_flags})
