# The adapter layer between VTK data and the core (no OpenCL): the material
# arrays and the scene record that the filter writes to port 0 and the
# render-view representation reads back.
set(classes
  vtkRSMaterialArrays
  vtkRSSceneRecord)

vtk_module_add_module(RefractiveScattering::Adapters
  FORCE_STATIC
  CLASSES ${classes})
# Public: the adapters' headers hand out the core's scene types.
vtk_module_link(RefractiveScattering::Adapters PUBLIC RefractiveScatteringCore)
vtk_module_compile_options(RefractiveScattering::Adapters PRIVATE ${rs_warning_flags})
