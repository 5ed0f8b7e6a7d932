#include "vtkRSFilterScene.h"

#include "vtkCamera.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkRefractiveScatteringFilter.h"
#include "vtkSmartPointer.h"

#include <cmath>
#include <sstream>

namespace
{
glm::dvec3 Vec(const double v[3])
{
  return glm::dvec3(v[0], v[1], v[2]);
}

// The filter's LightType values are rs::Light's type codes.
static_assert(
  vtkRefractiveScatteringFilter::DIRECTIONAL == rs::Light::Code(rs::Light::Type::Directional) &&
    vtkRefractiveScatteringFilter::POINT == rs::Light::Code(rs::Light::Type::Point) &&
    vtkRefractiveScatteringFilter::SPOT == rs::Light::Code(rs::Light::Type::Spot),
  "vtkRefractiveScatteringFilter::LightTypes and rs::Light::Type disagree");

rs::Light FromParameters(int type, const double pos[3], const double focal[3],
  const double color[3], double intensity, double cone)
{
  rs::Light l;
  l.type = rs::Light::FromCode(type);
  l.position = Vec(pos);
  l.focalPoint = Vec(focal);
  l.color = Vec(color);
  l.intensity = intensity;
  l.coneAngle = cone;
  return l;
}

/** A scene vtkLight with vtkRefractiveScatteringFilter's meaning of its settings. */
rs::Light FromVTKLight(vtkLight* light)
{
  rs::Light r;
  r.type = !light->GetPositional()
    ? rs::Light::Type::Directional
    : (light->GetConeAngle() >= 90.0 ? rs::Light::Type::Point : rs::Light::Type::Spot);
  double p[3], f[3], c[3];
  light->GetPosition(p);
  light->GetFocalPoint(f);
  light->GetDiffuseColor(c);
  r.position = Vec(p);
  r.focalPoint = Vec(f);
  r.color = Vec(c);
  r.intensity = light->GetIntensity();
  r.coneAngle = light->GetConeAngle();
  return r;
}
}

//------------------------------------------------------------------------------
std::array<double, 12> vtkRSFilterScene::LightRow(const rs::Light& l)
{
  return { static_cast<double>(rs::Light::Code(l.type)), l.position.x, l.position.y, l.position.z,
    l.focalPoint.x, l.focalPoint.y, l.focalPoint.z, l.color.x, l.color.y, l.color.z, l.intensity,
    l.coneAngle };
}

//------------------------------------------------------------------------------
bool vtkRSFilterScene::Build(vtkRefractiveScatteringFilter* filter,
  const std::vector<std::array<double, 12>>& additionalLights, const rs::MaterialVolume& material,
  const rs::MaterialArrayNames& materialArrays, vtkImageData* environmentInput)
{
  this->Scene = vtkRSSceneRecord::Scene();
  this->Environment = rs::EnvironmentMap();
  this->Error.clear();
  this->Warnings.clear();
  this->Bounds = rs::Bounds::Of(material.grid);
  if (!this->BuildLights(filter, additionalLights) || !this->BuildPlane(filter, material) ||
    !this->BuildEnvironment(filter, environmentInput))
  {
    return false;
  }
  if (this->Scene.Lights.empty())
  {
    this->Error = "There are no lights: turn KeyLight on, add lights or an environment map.";
    return false;
  }
  this->BuildSettings(filter);
  this->BuildView(filter);
  vtkRSSceneRecord::Scene& s = this->Scene;
  s.MaterialArrays = materialArrays;
  s.StepSize = filter->GetStepSize();
  s.GradientSmoothing = filter->GetGradientSmoothing();
  s.EnvironmentUp = this->Environment.up;
  s.EnvironmentRight = this->Environment.right;
  return true;
}

//------------------------------------------------------------------------------
bool vtkRSFilterScene::BuildLights(
  vtkRefractiveScatteringFilter* filter, const std::vector<std::array<double, 12>>& additional)
{
  // The key light, the vtkLights, the additional lights.
  std::vector<rs::Light>& lights = this->Scene.Lights;
  if (filter->GetKeyLight())
  {
    rs::Light key = FromParameters(filter->GetLightType(), filter->GetLightPosition(),
      filter->GetLightFocalPoint(), filter->GetLightColor(), filter->GetLightIntensity(),
      filter->GetLightConeAngle());
    if (filter->GetAutoLight())
    {
      rs::AutoKeyLight(key, this->Bounds);
    }
    lights.push_back(key);
  }
  for (int i = 0; i < filter->GetNumberOfLights(); ++i)
  {
    vtkLight* l = filter->GetLight(i);
    if (l->GetLightType() != VTK_LIGHT_TYPE_SCENE_LIGHT)
    {
      this->Error = "Headlights and camera lights are not supported: they have no fixed place in "
                    "the scene. Use scene lights (vtkLight::SetLightTypeToSceneLight).";
      return false;
    }
    lights.push_back(FromVTKLight(l));
  }
  for (const auto& a : additional)
  {
    const int type = static_cast<int>(std::lround(a[0]));
    if (type < vtkRefractiveScatteringFilter::DIRECTIONAL ||
      type > vtkRefractiveScatteringFilter::SPOT)
    {
      std::ostringstream os;
      os << "Additional light type " << a[0] << " is not 0 (directional), 1 (point) or 2 (spot).";
      this->Error = os.str();
      return false;
    }
    lights.push_back(FromParameters(type, &a[1], &a[4], &a[7], a[10], a[11]));
  }
  for (std::size_t i = 0; i < lights.size(); ++i)
  {
    const std::string e = rs::ValidateLight(lights[i]);
    if (!e.empty())
    {
      std::ostringstream os;
      os << "Bad light " << i << ": " << e << ".";
      this->Error = os.str();
      return false;
    }
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkRSFilterScene::BuildPlane(
  vtkRefractiveScatteringFilter* filter, const rs::MaterialVolume& material)
{
  rs::GroundPlane& plane = this->Scene.Plane;
  plane.enabled = filter->GetGroundPlane();
  plane.normal = Vec(filter->GetGroundPlaneNormal());
  plane.origin = Vec(filter->GetGroundPlaneOrigin());
  plane.albedo = Vec(filter->GetGroundPlaneAlbedo());
  plane.checkerboard = filter->GetCheckerboard();
  plane.checkerSize = rs::ResolveCheckerSize(filter->GetCheckerSize(), this->Bounds);
  this->Scene.HavePlane = plane.enabled;
  if (!plane.enabled)
  {
    return true;
  }
  if (!(glm::length(plane.normal) > 0.0) || !std::isfinite(glm::length(plane.normal)))
  {
    this->Error = "The ground plane's normal must be a finite, non-zero vector.";
    return false;
  }
  // The plane stays clear of the index smoothing's margin and one voxel more.
  const int pad = rs::SmoothingPadding(filter->GetGradientSmoothing());
  const glm::dvec3 margin = static_cast<double>(pad + 1) * material.grid.spacing;
  if (filter->GetAutoGroundPlane())
  {
    rs::AutoGroundPlane(plane, this->Bounds, margin);
  }
  // A plane that cuts the volume needs nothing more: light and camera rays
  // stop on it and the lattice treats the medium behind it as vacuum.
  return true;
}

//------------------------------------------------------------------------------
bool vtkRSFilterScene::BuildEnvironment(
  vtkRefractiveScatteringFilter* filter, vtkImageData* environmentInput)
{
  // The environment map, and the directional lights it becomes.
  const char* fileName = filter->GetEnvironmentFileName();
  if (!environmentInput && !(fileName && *fileName))
  {
    return true;
  }
  vtkSmartPointer<vtkImageData> envImage = environmentInput;
  std::string error;
  if (!envImage)
  {
    envImage = vtkRSSceneRecord::ReadImageFile(fileName, error);
    if (!envImage)
    {
      this->Error = "Environment: " + error + ".";
      return false;
    }
  }
  rs::EnvironmentMap& env = this->Environment;
  if (!vtkRSSceneRecord::EnvironmentFromImage(envImage, filter->GetEnvironmentScale(), env, error))
  {
    this->Error = "Bad environment map: " + error + ".";
    return false;
  }
  vtkRSSceneRecord::Scene& s = this->Scene;
  s.Environment = vtkRSSceneRecord::ENVIRONMENT_PIPELINE;
  if (!environmentInput)
  {
    s.Environment = vtkRSSceneRecord::ENVIRONMENT_FILE;
    s.EnvironmentFileName = fileName;
    vtkRSSceneRecord::HashFile(s.EnvironmentFileName, s.EnvironmentHash);
  }
  s.EnvironmentScale = filter->GetEnvironmentScale();
  env.up = Vec(filter->GetEnvironmentUp());
  env.right = Vec(filter->GetEnvironmentRight());
  if (!(glm::length(glm::cross(env.up, env.right)) > 0.0))
  {
    this->Error = "EnvironmentUp and EnvironmentRight must be non-zero and not parallel.";
    return false;
  }
  const std::vector<rs::Light> envLights =
    rs::EnvironmentLights(env, filter->GetEnvironmentLightSamples(), this->Bounds.center(),
      this->Bounds.radius(), s.Plane.enabled ? &s.Plane : nullptr);
  s.Lights.insert(s.Lights.end(), envLights.begin(), envLights.end());
  return true;
}

//------------------------------------------------------------------------------
void vtkRSFilterScene::BuildSettings(vtkRefractiveScatteringFilter* filter)
{
  rs::TransportSettings& settings = this->Settings;
  settings = rs::TransportSettings();
  settings.rayHistoryLength = filter->GetRayHistoryLength();
  settings.stepSize = filter->GetStepSize();
  settings.gradientSmoothing = filter->GetGradientSmoothing();
  settings.raysPerVoxel = filter->GetRaysPerVoxel();
  settings.device = filter->GetDevice() ? filter->GetDevice() : "auto";
  settings.seed = static_cast<std::uint64_t>(static_cast<std::uint32_t>(filter->GetRandomSeed()));
  settings.multipleScattering = filter->GetMultipleScattering();
  switch (filter->GetLattice())
  {
    case vtkRefractiveScatteringFilter::BLOCKED:
      settings.lattice = rs::TransportSettings::LatticeMode::Blocked;
      break;
    case vtkRefractiveScatteringFilter::GLOBAL:
      settings.lattice = rs::TransportSettings::LatticeMode::Global;
      break;
    default:
      settings.lattice = rs::TransportSettings::LatticeMode::Automatic;
  }
  switch (filter->GetSchedule())
  {
    case vtkRefractiveScatteringFilter::CONCURRENT:
      settings.schedule = rs::TransportSettings::Schedule::Concurrent;
      break;
    case vtkRefractiveScatteringFilter::SEQUENTIAL:
      settings.schedule = rs::TransportSettings::Schedule::Sequential;
      break;
    default:
      settings.schedule = rs::TransportSettings::Schedule::Automatic;
  }
  settings.blockSize = filter->GetBlockSize();
  settings.stepsPerLaunch = filter->GetStepsPerLaunch();
  settings.convergenceThreshold = filter->GetConvergenceThreshold();
  settings.maxIterations = filter->GetMaxIterations();
  settings.latticeExtrapolation = filter->GetLatticeExtrapolation();
  settings.diffuseBounces = filter->GetDiffuseBounces();
  settings.plane = this->Scene.Plane;
}

//------------------------------------------------------------------------------
void vtkRSFilterScene::BuildView(vtkRefractiveScatteringFilter* filter)
{
  rs::ViewSettings& vs = this->View;
  vs = rs::ViewSettings();
  rs::Camera& cam = vs.camera;
  if (vtkCamera* camera = filter->GetCamera())
  {
    // A vtkCamera is used as given.
    cam.position = Vec(camera->GetPosition());
    cam.focalPoint = Vec(camera->GetFocalPoint());
    cam.viewUp = Vec(camera->GetViewUp());
    cam.viewAngle = camera->GetViewAngle();
    cam.parallelProjection = camera->GetParallelProjection() != 0;
    cam.parallelScale = camera->GetParallelScale();
  }
  else
  {
    cam.position = Vec(filter->GetCameraPosition());
    cam.focalPoint = Vec(filter->GetCameraFocalPoint());
    cam.viewUp = Vec(filter->GetCameraViewUp());
    cam.viewAngle = filter->GetCameraViewAngle();
    cam.parallelProjection = filter->GetCameraParallelProjection();
    cam.parallelScale = filter->GetCameraParallelScale();
    if (filter->GetAutoCamera())
    {
      rs::AutoCamera(cam, this->Bounds);
    }
  }
  cam.width = filter->GetImageSize()[0];
  cam.height = filter->GetImageSize()[1];
  cam.samplesPerPixel = filter->GetSamplesPerPixel();
  vs.plane = this->Scene.Plane;
  vs.environment = this->Environment.empty() ? nullptr : &this->Environment;
}
