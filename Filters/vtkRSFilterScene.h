/**
 * @class   vtkRSFilterScene
 * @brief   The rs:: scene that vtkRefractiveScatteringFilter's properties describe.
 *
 * Resolves the filter's lights (the key light, its vtkLights, its additional
 * lights and the environment's lights), ground plane, environment map,
 * transport settings and view-pass camera against the material's bounds,
 * with the automatic placement of rsSceneDefaults. Build() also fills the
 * scene record that port 0 hands to the render-view representation (all but
 * the plane's deposit map, which the light pass computes). It reads the
 * filter's properties only and never touches the pipeline. Internal to the
 * Filters module (not wrapped).
 *
 * @sa vtkRefractiveScatteringFilter, vtkRSSceneRecord
 */
#ifndef vtkRSFilterScene_h
#define vtkRSFilterScene_h

#include "vtkRSSceneRecord.h" // for vtkRSSceneRecord::Scene

#include "rsLightTransport.h" // for rs::TransportSettings
#include "rsSceneDefaults.h"  // for rs::Bounds

#include <array>  // for std::array
#include <string> // for std::string
#include <vector> // for std::vector

class vtkImageData;
class vtkRefractiveScatteringFilter;

class vtkRSFilterScene
{
public:
  vtkRSFilterScene() = default;
  // View points into this object: no copies.
  vtkRSFilterScene(const vtkRSFilterScene&) = delete;
  void operator=(const vtkRSFilterScene&) = delete;

  /**
   * Builds the scene of `filter` around `material`: `additionalLights` are
   * the filter's AddAdditionalLight() rows, `materialArrays` the arrays read
   * per material field (empty: none), `environmentInput` the image on input port 1 (or
   * null). Returns false with Error set when a light, the plane, the
   * environment or the lights as a whole are invalid. Warnings collects
   * what is valid but probably unintended.
   */
  bool Build(vtkRefractiveScatteringFilter* filter,
    const std::vector<std::array<double, 12>>& additionalLights, const rs::MaterialVolume& material,
    const rs::MaterialArrayNames& materialArrays, vtkImageData* environmentInput);

  /** A light as the 12 numbers of AddAdditionalLight(). */
  static std::array<double, 12> LightRow(const rs::Light& light);

  vtkRSSceneRecord::Scene Scene;  // lights, plane, array names, environment source
  rs::EnvironmentMap Environment; // empty: none
  rs::TransportSettings Settings; // all but materialVersion
  rs::ViewSettings View;          // camera, plane; its environment points to Environment
  rs::Bounds Bounds;              // of the material's points
  std::string Error;
  std::vector<std::string> Warnings;

private:
  bool BuildLights(
    vtkRefractiveScatteringFilter* filter, const std::vector<std::array<double, 12>>& additional);
  bool BuildPlane(vtkRefractiveScatteringFilter* filter, const rs::MaterialVolume& material);
  bool BuildEnvironment(vtkRefractiveScatteringFilter* filter, vtkImageData* environmentInput);
  void BuildSettings(vtkRefractiveScatteringFilter* filter);
  void BuildView(vtkRefractiveScatteringFilter* filter);
};

#endif
