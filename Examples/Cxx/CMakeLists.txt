add_executable(RefractiveScatteringExample RefractiveScatteringExample.cxx)
target_link_libraries(RefractiveScatteringExample PRIVATE
  RefractiveScattering::Filters VTK::IOXML VTK::IOImage VTK::CommonDataModel VTK::RenderingCore)
target_compile_options(RefractiveScatteringExample PRIVATE ${rs_warning_flags})
