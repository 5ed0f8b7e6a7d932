# The render-view representation (ParaView) and the mapper that runs the view
# pass with the renderer's live camera (plain VTK rendering).
set(classes
  vtkRefractiveScatteringRepresentation
  vtkRefractiveScatteringViewMapper)

vtk_module_add_module(RefractiveScattering::Representations
  FORCE_STATIC
  CLASSES ${classes})
vtk_module_link(RefractiveScattering::Representations PRIVATE RefractiveScatteringDevice)
vtk_module_compile_options(RefractiveScattering::Representations PRIVATE ${rs_warning_flags})
