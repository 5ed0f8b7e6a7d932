paraview_add_plugin(RefractiveScattering
  REQUIRED_ON_CLIENT
  REQUIRED_ON_SERVER
  VERSION "${PROJECT_VERSION}"
  MODULES RefractiveScattering::Adapters RefractiveScattering::Filters
          RefractiveScattering::IOOpenVDB RefractiveScattering::Representations
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/../Adapters/vtk.module"
               "${CMAKE_CURRENT_SOURCE_DIR}/../Filters/vtk.module"
               "${CMAKE_CURRENT_SOURCE_DIR}/../IO/vtk.module"
               "${CMAKE_CURRENT_SOURCE_DIR}/../Representations/vtk.module"
  SERVER_MANAGER_XML RefractiveScattering.xml SceneInputs.xml OpenVDB.xml
                     RefractiveScatteringRepresentation.xml)
