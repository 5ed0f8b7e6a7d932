#include "vtkRefractiveScatteringFilter.h"

#include "vtkAlgorithmOutput.h"
#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkLight.h"
#include "vtkMatrix3x3.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkRSMaterialArrays.h"
#include "vtkRSSceneRecord.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"
#include "vtksys/SystemInformation.hxx"

#include "rsLightTransport.h"
#include "rsSceneDefaults.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkRefractiveScatteringFilter);

//------------------------------------------------------------------------------
struct vtkRefractiveScatteringFilter::vtkInternals
{
  std::vector<vtkSmartPointer<vtkLight>> Lights;
  std::vector<std::array<double, 12>> AdditionalLights;
  vtkSmartPointer<vtkCamera> Camera;
  rs::LightTransport Transport; // keeps the OpenCL context and programs

  // The material of the last execution (kept so that the core can reuse the
  // volume it prepared on the device) and what it was read from.
  std::string MaterialKey;
  std::uint64_t MaterialVersion = 0;
  vtkNew<vtkRSMaterialArrays> Material;

  // The light pass of the last execution and everything it depends on.
  std::string LightKey;
  rs::TransportResult Light;
  std::vector<float> Irradiance; // direct + scattered
};

namespace
{
rs::Light FromParameters(int type, const double pos[3], const double focal[3],
  const double color[3], double intensity, double cone)
{
  rs::Light l;
  l.type = type == vtkRefractiveScatteringFilter::POINT ? rs::Light::Type::Point
    : type == vtkRefractiveScatteringFilter::SPOT       ? rs::Light::Type::Spot
                                                        : rs::Light::Type::Directional;
  l.position = glm::dvec3(pos[0], pos[1], pos[2]);
  l.focalPoint = glm::dvec3(focal[0], focal[1], focal[2]);
  l.color = glm::dvec3(color[0], color[1], color[2]);
  l.intensity = intensity;
  l.coneAngle = cone;
  return l;
}

vtkSmartPointer<vtkDoubleArray> FieldArray(const char* name, const glm::dvec3& v)
{
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name);
  a->SetNumberOfComponents(3);
  a->InsertNextTuple3(v.x, v.y, v.z);
  return a;
}

vtkSmartPointer<vtkDoubleArray> FieldScalar(const char* name, double v)
{
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name);
  a->InsertNextValue(v);
  return a;
}

vtkSmartPointer<vtkFloatArray> PointArray(const char* name, const std::vector<float>& v)
{
  auto a = vtkSmartPointer<vtkFloatArray>::New();
  a->SetName(name);
  a->SetNumberOfComponents(3);
  a->SetNumberOfTuples(static_cast<vtkIdType>(v.size() / 3));
  std::copy(v.begin(), v.end(), a->GetPointer(0));
  return a;
}
}

//------------------------------------------------------------------------------
vtkRefractiveScatteringFilter::vtkRefractiveScatteringFilter()
  : Internals(new vtkInternals)
{
  this->SetScatteringArrayName("sigma_s");
  this->SetAbsorptionArrayName("sigma_a");
  this->SetRefractiveIndexArrayName("n");
  this->SetDevice("auto");
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(2);
}

//------------------------------------------------------------------------------
vtkRefractiveScatteringFilter::~vtkRefractiveScatteringFilter()
{
  this->SetScatteringArrayName(nullptr);
  this->SetAbsorptionArrayName(nullptr);
  this->SetRefractiveIndexArrayName(nullptr);
  this->SetDevice(nullptr);
  this->SetEnvironmentFileName(nullptr);
}

//------------------------------------------------------------------------------
void vtkRefractiveScatteringFilter::AddLight(vtkLight* light)
{
  if (light)
  {
    this->Internals->Lights.emplace_back(light);
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkRefractiveScatteringFilter::RemoveAllLights()
{
  if (!this->Internals->Lights.empty())
  {
    this->Internals->Lights.clear();
    this->Modified();
  }
}

//------------------------------------------------------------------------------
int vtkRefractiveScatteringFilter::GetNumberOfLights() const
{
  return static_cast<int>(this->Internals->Lights.size());
}

//------------------------------------------------------------------------------
vtkLight* vtkRefractiveScatteringFilter::GetLight(int i) const
{
  return (i >= 0 && i < this->GetNumberOfLights()) ? this->Internals->Lights[i].Get() : nullptr;
}

//------------------------------------------------------------------------------
void vtkRefractiveScatteringFilter::AddAdditionalLight(double type, double px, double py, double pz,
  double fx, double fy, double fz, double r, double g, double b, double intensity, double coneAngle)
{
  this->Internals->AdditionalLights.push_back(
    { type, px, py, pz, fx, fy, fz, r, g, b, intensity, coneAngle });
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkRefractiveScatteringFilter::RemoveAllAdditionalLights()
{
  if (!this->Internals->AdditionalLights.empty())
  {
    this->Internals->AdditionalLights.clear();
    this->Modified();
  }
}

//------------------------------------------------------------------------------
int vtkRefractiveScatteringFilter::GetNumberOfAdditionalLights() const
{
  return static_cast<int>(this->Internals->AdditionalLights.size());
}

//------------------------------------------------------------------------------
const char* vtkRefractiveScatteringFilter::GetLightTypeAsString() const
{
  switch (this->LightType)
  {
    case POINT:
      return "Point";
    case SPOT:
      return "Spot";
    default:
      return "Directional";
  }
}

//------------------------------------------------------------------------------
void vtkRefractiveScatteringFilter::SetPanelLightType(int type)
{
  this->SetLightType(type == 1 ? SPOT : type == 2 ? POINT : DIRECTIONAL);
}

//------------------------------------------------------------------------------
int vtkRefractiveScatteringFilter::GetPanelLightType() const
{
  return this->LightType == SPOT ? 1 : this->LightType == POINT ? 2 : 0;
}

//------------------------------------------------------------------------------
std::string vtkRefractiveScatteringFilter::GetAvailableDevices()
{
  return rs::ListDevices();
}

//------------------------------------------------------------------------------
vtkMTimeType vtkRefractiveScatteringFilter::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  for (const auto& l : this->Internals->Lights)
  {
    t = std::max(t, l->GetMTime());
  }
  if (this->Internals->Camera)
  {
    t = std::max(t, this->Internals->Camera->GetMTime());
  }
  return t;
}

//------------------------------------------------------------------------------
void vtkRefractiveScatteringFilter::SetCamera(vtkCamera* camera)
{
  if (this->Internals->Camera != camera)
  {
    this->Internals->Camera = camera;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
vtkCamera* vtkRefractiveScatteringFilter::GetCamera() const
{
  return this->Internals->Camera;
}

//------------------------------------------------------------------------------
void vtkRefractiveScatteringFilter::SetEnvironmentData(vtkDataObject* image)
{
  this->SetInputData(1, image);
}

//------------------------------------------------------------------------------
void vtkRefractiveScatteringFilter::SetEnvironmentConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(1, output);
}

//------------------------------------------------------------------------------
int vtkRefractiveScatteringFilter::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkRefractiveScatteringFilter::RequestInformation(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (!this->Superclass::RequestInformation(request, inputVector, outputVector))
  {
    return 0;
  }
  // Port 1, the image, has its own extent: ImageSize x 1 pixels of spacing 1.
  vtkInformation* imageInfo = outputVector->GetInformationObject(1);
  const int extent[6] = { 0, std::max(this->ImageSize[0], 1) - 1, 0,
    std::max(this->ImageSize[1], 1) - 1, 0, 0 };
  const double origin[3] = { 0.0, 0.0, 0.0 }, spacing[3] = { 1.0, 1.0, 1.0 };
  imageInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  imageInfo->Set(vtkDataObject::ORIGIN(), origin, 3);
  imageInfo->Set(vtkDataObject::SPACING(), spacing, 3);
  imageInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  return 1;
}

//------------------------------------------------------------------------------
double vtkRefractiveScatteringFilter::GetBytesPerPoint() const
{
  return 128.0 + 110.0 + (this->MultipleScattering ? 416.0 : 0.0);
}

//------------------------------------------------------------------------------
int vtkRefractiveScatteringFilter::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // Light transport needs the whole volume (and environment), whatever
  // piece or image is asked for. A volume beyond the memory budget is
  // refused here, before the input allocates it.
  vtkInformation* volumeInfo = inputVector[0]->GetInformationObject(0);
  if (volumeInfo && volumeInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    const int* e = volumeInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT());
    double points = 1.0;
    for (int a = 0; a < 3; ++a)
    {
      points *= std::max(e[2 * a + 1] - e[2 * a] + 1, 0);
    }
    const double budget = this->MemoryBudget > 0.0
      ? this->MemoryBudget
      : 1024.0 * static_cast<double>(vtksys::SystemInformation().GetHostMemoryTotal());
    const double bytes = points * this->GetBytesPerPoint();
    if (budget > 0.0 && bytes > budget)
    {
      vtkErrorMacro("The volume asked of the input, extent ["
        << e[0] << ", " << e[1] << ", " << e[2] << ", " << e[3] << ", " << e[4] << ", " << e[5]
        << "] (" << points << " points), needs about " << bytes / 1e9
        << " GB, beyond the memory budget of " << budget / 1e9
        << " GB: subsample or crop the volume first.");
      const int empty[6] = { 0, -1, 0, -1, 0, -1 };
      volumeInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), empty, 6);
      return 0;
    }
  }
  for (int port = 0; port < 2; ++port)
  {
    for (int i = 0; i < inputVector[port]->GetNumberOfInformationObjects(); ++i)
    {
      vtkInformation* inInfo = inputVector[port]->GetInformationObject(i);
      if (inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
      {
        inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
          inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
      }
    }
  }
  return 1;
}

namespace
{
/** Appends a light's values to a cache key. */
void AppendLightKey(std::ostringstream& os, const rs::Light& l)
{
  os << static_cast<int>(l.type) << ',' << l.position.x << ',' << l.position.y << ','
     << l.position.z << ',' << l.focalPoint.x << ',' << l.focalPoint.y << ',' << l.focalPoint.z
     << ',' << l.color.x << ',' << l.color.y << ',' << l.color.z << ',' << l.intensity << ','
     << l.coneAngle << ';';
}
}

//------------------------------------------------------------------------------
int vtkRefractiveScatteringFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0], 0);
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  vtkImageData* image = vtkImageData::GetData(outputVector, 1);
  vtkImageData* envInput = inputVector[1]->GetNumberOfInformationObjects() > 0
    ? vtkImageData::GetData(inputVector[1], 0)
    : nullptr;
  if (!output || !image)
  {
    vtkErrorMacro("No image output.");
    return 1;
  }
  // Every failure below reports an error and leaves the outputs empty; it
  // returns 1 so that the error shown is ours, not the executive's.
  output->Initialize();
  image->Initialize();
  // VTK 9.2's pipeline leaves AbortExecute set after an abort; without this
  // every later execution would abort too. (An abort arrives during
  // execution, through the progress callback below.)
  this->SetAbortExecute(0);
  vtkInternals& I = *this->Internals;
  if (!input)
  {
    vtkErrorMacro("The input must be a vtkImageData.");
    return 1;
  }

  int dims[3];
  input->GetDimensions(dims);
  if (dims[0] < 2 || dims[1] < 2 || dims[2] < 2)
  {
    vtkErrorMacro("The input must be a 3D image with at least 2 points along each axis; it has "
      << dims[0] << " x " << dims[1] << " x " << dims[2] << " points.");
    return 1;
  }
  if (!input->GetDirectionMatrix()->IsIdentity())
  {
    vtkErrorMacro("Images with a non-identity direction matrix are not supported; resample the "
                  "volume onto an axis-aligned grid first.");
    return 1;
  }
  if (!this->ScatteringArrayName || !*this->ScatteringArrayName || !this->AbsorptionArrayName ||
    !*this->AbsorptionArrayName)
  {
    vtkErrorMacro("Both the Scattering and the Absorption arrays must be named.");
    return 1;
  }

  // Material arrays: read again only when the input or the array names changed.
  std::string materialKey;
  {
    std::ostringstream os;
    os << static_cast<const void*>(input) << '|' << input->GetMTime() << '|'
       << this->ScatteringArrayName << '|' << this->AbsorptionArrayName << '|'
       << (this->RefractiveIndexArrayName ? this->RefractiveIndexArrayName : "");
    materialKey = os.str();
  }
  if (materialKey != I.MaterialKey)
  {
    I.MaterialKey.clear();
    I.LightKey.clear();
    if (!I.Material->Read(input, this->ScatteringArrayName, this->AbsorptionArrayName,
          this->RefractiveIndexArrayName))
    {
      vtkErrorMacro("Bad input: " << I.Material->GetLastError() << ".");
      return 1;
    }
  }

  const rs::MaterialVolume material = I.Material->GetMaterial();
  if (materialKey != I.MaterialKey)
  {
    const std::string materialError = rs::ValidateMaterial(material);
    if (!materialError.empty())
    {
      vtkErrorMacro("Bad input: " << materialError << ".");
      return 1;
    }
    I.MaterialKey = materialKey;
    ++I.MaterialVersion;
  }
  const rs::Bounds bounds = rs::Bounds::Of(material.grid);
  const glm::dvec3 center = bounds.center();

  // Lights: the key light, the vtkLights, the additional lights.
  std::vector<rs::Light> lights;
  if (this->KeyLight)
  {
    rs::Light key = FromParameters(this->LightType, this->LightPosition, this->LightFocalPoint,
      this->LightColor, this->LightIntensity, this->LightConeAngle);
    if (this->AutoLight)
    {
      rs::AutoKeyLight(key, bounds);
    }
    lights.push_back(key);
  }
  for (const auto& l : I.Lights)
  {
    if (l->GetLightType() != VTK_LIGHT_TYPE_SCENE_LIGHT)
    {
      vtkErrorMacro("Headlights and camera lights are not supported: they have no fixed place in "
                    "the scene. Use scene lights (vtkLight::SetLightTypeToSceneLight).");
      return 1;
    }
    rs::Light r;
    r.type = !l->GetPositional()
      ? rs::Light::Type::Directional
      : (l->GetConeAngle() >= 90.0 ? rs::Light::Type::Point : rs::Light::Type::Spot);
    double p[3], f[3], c[3];
    l->GetPosition(p);
    l->GetFocalPoint(f);
    l->GetDiffuseColor(c);
    r.position = glm::dvec3(p[0], p[1], p[2]);
    r.focalPoint = glm::dvec3(f[0], f[1], f[2]);
    r.color = glm::dvec3(c[0], c[1], c[2]);
    r.intensity = l->GetIntensity();
    r.coneAngle = l->GetConeAngle();
    lights.push_back(r);
  }
  for (const auto& a : I.AdditionalLights)
  {
    const int type = static_cast<int>(std::lround(a[0]));
    if (type < DIRECTIONAL || type > SPOT)
    {
      vtkErrorMacro("Additional light type " << a[0] << " is not 0 (directional), 1 (point) or "
                                             << "2 (spot).");
      return 1;
    }
    lights.push_back(FromParameters(type, &a[1], &a[4], &a[7], a[10], a[11]));
  }
  for (std::size_t i = 0; i < lights.size(); ++i)
  {
    const std::string e = rs::ValidateLight(lights[i]);
    if (!e.empty())
    {
      vtkErrorMacro("Bad light " << i << ": " << e << ".");
      return 1;
    }
  }

  // The ground plane.
  const int pad = rs::SmoothingPadding(this->GradientSmoothing);
  rs::GroundPlane plane;
  plane.enabled = this->GroundPlane;
  plane.normal =
    glm::dvec3(this->GroundPlaneNormal[0], this->GroundPlaneNormal[1], this->GroundPlaneNormal[2]);
  plane.origin =
    glm::dvec3(this->GroundPlaneOrigin[0], this->GroundPlaneOrigin[1], this->GroundPlaneOrigin[2]);
  plane.albedo =
    glm::dvec3(this->GroundPlaneAlbedo[0], this->GroundPlaneAlbedo[1], this->GroundPlaneAlbedo[2]);
  plane.checkerboard = this->Checkerboard;
  plane.checkerSize = rs::ResolveCheckerSize(this->CheckerSize, bounds);
  if (plane.enabled)
  {
    if (!(glm::length(plane.normal) > 0.0) || !std::isfinite(glm::length(plane.normal)))
    {
      vtkErrorMacro("The ground plane's normal must be a finite, non-zero vector.");
      return 1;
    }
    const glm::dvec3 margin = static_cast<double>(pad + 1) * material.grid.spacing;
    if (this->AutoGroundPlane)
    {
      rs::AutoGroundPlane(plane, bounds, margin);
    }
    else if (rs::GroundPlaneClearance(plane, bounds, margin) < 0.0)
    {
      vtkWarningMacro("The ground plane cuts the volume's bounds (grown by the index-smoothing "
                      "margin): inside them it is neither seen nor lit.");
    }
  }

  // The environment map, and the directional lights it becomes.
  rs::EnvironmentMap env;
  vtkNew<vtkRSSceneRecord> record;
  vtkRSSceneRecord::Scene& scene = record->GetScene();
  if (envInput || (this->EnvironmentFileName && *this->EnvironmentFileName))
  {
    vtkSmartPointer<vtkImageData> envImage = envInput;
    std::string error;
    if (!envImage)
    {
      envImage = vtkRSSceneRecord::ReadImageFile(this->EnvironmentFileName, error);
      if (!envImage)
      {
        vtkErrorMacro("Environment: " << error << ".");
        return 1;
      }
    }
    if (!vtkRSSceneRecord::EnvironmentFromImage(envImage, this->EnvironmentScale, env, error))
    {
      vtkErrorMacro("Bad environment map: " << error << ".");
      return 1;
    }
    scene.Environment = vtkRSSceneRecord::ENVIRONMENT_PIPELINE;
    if (!envInput)
    {
      scene.Environment = vtkRSSceneRecord::ENVIRONMENT_FILE;
      scene.EnvironmentFileName = this->EnvironmentFileName;
      vtkRSSceneRecord::HashFile(scene.EnvironmentFileName, scene.EnvironmentHash);
    }
    scene.EnvironmentScale = this->EnvironmentScale;
    env.up = glm::dvec3(this->EnvironmentUp[0], this->EnvironmentUp[1], this->EnvironmentUp[2]);
    env.right =
      glm::dvec3(this->EnvironmentRight[0], this->EnvironmentRight[1], this->EnvironmentRight[2]);
    if (!(glm::length(glm::cross(env.up, env.right)) > 0.0))
    {
      vtkErrorMacro("EnvironmentUp and EnvironmentRight must be non-zero and not parallel.");
      return 1;
    }
    const std::vector<rs::Light> envLights = rs::EnvironmentLights(env,
      this->EnvironmentLightSamples, center, bounds.radius(), plane.enabled ? &plane : nullptr);
    lights.insert(lights.end(), envLights.begin(), envLights.end());
  }
  if (lights.empty())
  {
    vtkErrorMacro("There are no lights: turn KeyLight on, add lights or an environment map.");
    return 1;
  }

  rs::TransportSettings settings;
  settings.rayHistoryLength = this->RayHistoryLength;
  settings.stepSize = this->StepSize;
  settings.gradientSmoothing = this->GradientSmoothing;
  settings.raysPerVoxel = this->RaysPerVoxel;
  settings.device = this->Device ? this->Device : "auto";
  settings.seed = static_cast<std::uint64_t>(static_cast<std::uint32_t>(this->RandomSeed));
  settings.multipleScattering = this->MultipleScattering;
  settings.lattice = this->Lattice == GLOBAL ? rs::TransportSettings::LatticeMode::Global
                                             : rs::TransportSettings::LatticeMode::Blocked;
  settings.schedule = this->Schedule == SEQUENTIAL ? rs::TransportSettings::Schedule::Sequential
                                                   : rs::TransportSettings::Schedule::Concurrent;
  settings.blockSize = this->BlockSize;
  settings.stepsPerLaunch = this->StepsPerLaunch;
  settings.convergenceThreshold = this->ConvergenceThreshold;
  settings.maxIterations = this->MaxIterations;
  settings.plane = plane;
  settings.materialVersion = I.MaterialVersion;

  // Everything the irradiance volume depends on; the same key reuses it.
  std::string lightKey;
  {
    std::ostringstream os;
    os.precision(17);
    os << materialKey << '|' << settings.rayHistoryLength << ',' << settings.stepSize << ','
       << settings.gradientSmoothing << ',' << settings.raysPerVoxel << ',' << settings.device
       << ',' << settings.seed << ',' << settings.multipleScattering << ','
       << static_cast<int>(settings.lattice) << ',' << static_cast<int>(settings.schedule) << ','
       << settings.blockSize << ',' << settings.stepsPerLaunch << ','
       << settings.convergenceThreshold << ',' << settings.maxIterations << '|';
    for (const auto& l : lights)
    {
      AppendLightKey(os, l);
    }
    if (plane.enabled)
    {
      os << "plane " << plane.origin.x << ',' << plane.origin.y << ',' << plane.origin.z << ','
         << plane.normal.x << ',' << plane.normal.y << ',' << plane.normal.z;
    }
    lightKey = os.str();
  }

  const bool reuse = lightKey == I.LightKey;
  const double share = reuse ? 0.0 : (this->RenderImage ? 0.8 : 1.0);
  if (!reuse)
  {
    I.LightKey.clear();
    auto progress = [this, share](double p)
    {
      this->UpdateProgress(share * p);
      return !this->CheckAbort();
    };
    if (!I.Transport.Run(material, lights, settings, I.Light, progress))
    {
      output->Initialize();
      if (this->GetAbortExecute())
      {
        vtkWarningMacro("Light transport aborted; the output is empty.");
        return 1;
      }
      vtkErrorMacro("Light transport failed: " << I.Transport.LastError());
      return 1;
    }
    I.Irradiance = I.Light.directIrradiance;
    for (std::size_t i = 0; i < I.Irradiance.size(); ++i)
    {
      I.Irradiance[i] += I.Light.scatteredIrradiance[i];
    }
    I.LightKey = lightKey;
    if (this->MultipleScattering && !I.Light.lattice.converged)
    {
      vtkWarningMacro("The diffusion stopped at MaxIterations ("
        << this->MaxIterations << " steps) before converging: an estimated "
        << I.Light.lattice.remainingFraction
        << " of the scattered fluence is missing. Raise MaxIterations or ConvergenceThreshold.");
    }
  }
  const rs::TransportResult& result = I.Light;

  // The view pass.
  rs::ViewResult view;
  double exposure = this->Exposure;
  rs::ViewSettings vs;
  if (this->RenderImage)
  {
    rs::Camera& cam = vs.camera;
    if (I.Camera)
    {
      const double* p = I.Camera->GetPosition();
      const double* f = I.Camera->GetFocalPoint();
      const double* u = I.Camera->GetViewUp();
      cam.position = glm::dvec3(p[0], p[1], p[2]);
      cam.focalPoint = glm::dvec3(f[0], f[1], f[2]);
      cam.viewUp = glm::dvec3(u[0], u[1], u[2]);
      cam.viewAngle = I.Camera->GetViewAngle();
      cam.parallelProjection = I.Camera->GetParallelProjection() != 0;
      cam.parallelScale = I.Camera->GetParallelScale();
    }
    else
    {
      cam.position =
        glm::dvec3(this->CameraPosition[0], this->CameraPosition[1], this->CameraPosition[2]);
      cam.focalPoint =
        glm::dvec3(this->CameraFocalPoint[0], this->CameraFocalPoint[1], this->CameraFocalPoint[2]);
      cam.viewUp = glm::dvec3(this->CameraViewUp[0], this->CameraViewUp[1], this->CameraViewUp[2]);
      cam.viewAngle = this->CameraViewAngle;
      cam.parallelProjection = this->CameraParallelProjection;
      cam.parallelScale = this->CameraParallelScale;
      if (this->AutoCamera)
      {
        rs::AutoCamera(cam, bounds);
      }
    }
    cam.width = this->ImageSize[0];
    cam.height = this->ImageSize[1];
    cam.samplesPerPixel = this->SamplesPerPixel;
    vs.plane = plane;
    vs.environment = env.empty() ? nullptr : &env;
    auto progress = [this, share](double p)
    {
      this->UpdateProgress(share + (1.0 - share) * p);
      return !this->CheckAbort();
    };
    if (!I.Transport.Render(
          material, I.Irradiance, lights, result.plane, settings, vs, view, progress))
    {
      output->Initialize();
      if (this->GetAbortExecute())
      {
        vtkWarningMacro("The view pass was aborted; the output is empty.");
        return 1;
      }
      vtkErrorMacro("View pass failed: " << I.Transport.LastError());
      return 1;
    }
    if (this->AutoExposure)
    {
      exposure = rs::AutoExposure(view.radiance);
    }
  }

  // Output 0: the input's geometry and arrays, plus the irradiance.
  output->CopyStructure(input);
  output->GetPointData()->PassData(input->GetPointData());
  output->GetCellData()->PassData(input->GetCellData());
  output->GetPointData()->AddArray(PointArray("Irradiance", I.Irradiance));
  output->GetPointData()->AddArray(PointArray("DirectIrradiance", result.directIrradiance));
  output->GetPointData()->AddArray(PointArray("ScatteredIrradiance", result.scatteredIrradiance));

  vtkNew<vtkFieldData> fd;
  if (input->GetFieldData())
  {
    fd->ShallowCopy(input->GetFieldData());
  }
  fd->AddArray(FieldScalar("IrradianceReused", reuse ? 1.0 : 0.0));
  fd->AddArray(FieldScalar("RaysTraced", static_cast<double>(result.raysTraced)));
  fd->AddArray(FieldScalar("MarchingSteps", static_cast<double>(result.steps)));
  fd->AddArray(FieldScalar("MarchingChunks", static_cast<double>(result.chunks)));
  fd->AddArray(FieldScalar("RaySetupSeconds", result.raySetupSeconds));
  fd->AddArray(FieldScalar("InitSeconds", result.initSeconds));
  fd->AddArray(FieldScalar("MarchingSeconds", result.marchSeconds));
  fd->AddArray(FieldScalar("TransferSeconds", result.transferSeconds));
  fd->AddArray(FieldScalar("TotalSeconds", result.totalSeconds));
  fd->AddArray(FieldArray("PowerEntered", result.budget.entered));
  fd->AddArray(FieldArray("PowerScattered", result.budget.scattered));
  fd->AddArray(FieldArray("PowerAbsorbed", result.budget.absorbed));
  fd->AddArray(FieldArray("PowerEscaped", result.budget.escaped));
  fd->AddArray(FieldArray("PowerInFlight", result.budget.inFlight));
  fd->AddArray(FieldArray("PowerRouletteNet", result.budget.rouletteNet));
  fd->AddArray(FieldArray("PowerLatticeInjected", result.budget.latticeInjected));
  fd->AddArray(FieldArray("PowerLatticeAbsorbed", result.budget.latticeAbsorbed));
  fd->AddArray(FieldArray("PowerLatticeEscaped", result.budget.latticeEscaped));
  fd->AddArray(FieldArray("PowerInLattice", result.budget.latticeRemaining));
  fd->AddArray(FieldArray("PowerOnGroundPlane", result.plane.deposited));
  fd->AddArray(FieldScalar("LatticeIterations", static_cast<double>(result.lattice.iterations)));
  fd->AddArray(FieldScalar("LatticeRemainingFraction", result.lattice.remainingFraction));
  fd->AddArray(FieldScalar("LatticeConverged", result.lattice.converged ? 1.0 : 0.0));
  fd->AddArray(FieldScalar("LatticeSeconds", result.lattice.seconds));
  fd->AddArray(FieldScalar("ViewSeconds", view.seconds));
  // What a renderer needs to redo the view pass from this output alone (the
  // render-view representation): the lights (12 numbers each, as
  // AddAdditionalLight) and the ground plane's deposit map.
  vtkNew<vtkDoubleArray> lightTable;
  lightTable->SetName("Lights");
  lightTable->SetNumberOfComponents(12);
  for (const auto& l : lights)
  {
    const double type = l.type == rs::Light::Type::Directional ? 0.0
      : l.type == rs::Light::Type::Point                       ? 1.0
                                                               : 2.0;
    const double row[12] = { type, l.position.x, l.position.y, l.position.z, l.focalPoint.x,
      l.focalPoint.y, l.focalPoint.z, l.color.x, l.color.y, l.color.z, l.intensity, l.coneAngle };
    lightTable->InsertNextTuple(row);
  }
  fd->AddArray(lightTable);
  if (plane.enabled)
  {
    const rs::PlaneIrradiance& pm = result.plane;
    vtkNew<vtkDoubleArray> geometry;
    geometry->SetName("GroundPlaneMap");
    geometry->SetNumberOfComponents(12);
    const double row[12] = { plane.origin.x, plane.origin.y, plane.origin.z, plane.normal.x,
      plane.normal.y, plane.normal.z, pm.origin.x, pm.origin.y, pm.origin.z, pm.texel,
      static_cast<double>(pm.nu), static_cast<double>(pm.nv) };
    geometry->InsertNextTuple(row);
    fd->AddArray(geometry);
    fd->AddArray(PointArray("GroundPlaneIrradiance", pm.irradiance));
  }
  // The material arrays and ray-equation settings the view pass needs.
  vtkNew<vtkStringArray> materialArrays;
  materialArrays->SetName("MaterialArrays");
  materialArrays->InsertNextValue(this->ScatteringArrayName);
  materialArrays->InsertNextValue(this->AbsorptionArrayName);
  materialArrays->InsertNextValue(I.Material->GetHasIndex() ? this->RefractiveIndexArrayName : "");
  fd->AddArray(materialArrays);
  fd->AddArray(FieldScalar("StepSize", this->StepSize));
  fd->AddArray(FieldScalar("GradientSmoothing", this->GradientSmoothing));
  vtkNew<vtkStringArray> device;
  device->SetName("Device");
  device->InsertNextValue(result.deviceName);
  fd->AddArray(device);
  // The same scene as one typed record: what the representation reads.
  scene.Lights = lights;
  scene.HavePlane = plane.enabled;
  scene.Plane = plane;
  scene.PlaneMap = result.plane;
  scene.ScatteringArrayName = this->ScatteringArrayName;
  scene.AbsorptionArrayName = this->AbsorptionArrayName;
  scene.IndexArrayName = I.Material->GetHasIndex() ? this->RefractiveIndexArrayName : "";
  scene.StepSize = this->StepSize;
  scene.GradientSmoothing = this->GradientSmoothing;
  scene.EnvironmentUp = env.up;
  scene.EnvironmentRight = env.right;
  record->Write(fd);
  output->SetFieldData(fd);
  // Time-dependent inputs: the output carries the input's time.
  if (input->GetInformation()->Has(vtkDataObject::DATA_TIME_STEP()))
  {
    output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(),
      input->GetInformation()->Get(vtkDataObject::DATA_TIME_STEP()));
  }

  // Output 1: the image.
  if (this->RenderImage)
  {
    const int W = vs.camera.width, H = vs.camera.height;
    image->SetExtent(0, W - 1, 0, H - 1, 0, 0);
    image->SetOrigin(0.0, 0.0, 0.0);
    image->SetSpacing(1.0, 1.0, 1.0);
    vtkSmartPointer<vtkFloatArray> radiance = PointArray("Radiance", view.radiance);
    vtkNew<vtkUnsignedCharArray> color;
    color->SetName("Color");
    color->SetNumberOfComponents(3);
    color->SetNumberOfTuples(static_cast<vtkIdType>(W) * H);
    rs::ToneMap(view.radiance, exposure, color->GetPointer(0));
    image->GetPointData()->AddArray(radiance);
    image->GetPointData()->AddArray(PointArray("Transmittance", view.transmittance));
    image->GetPointData()->SetScalars(color);
    vtkNew<vtkFieldData> ifd;
    ifd->AddArray(FieldScalar("IrradianceReused", reuse ? 1.0 : 0.0));
    ifd->AddArray(FieldScalar("Exposure", exposure));
    ifd->AddArray(FieldScalar("ViewSeconds", view.seconds));
    ifd->AddArray(FieldScalar("ViewTotalSeconds", view.totalSeconds));
    ifd->AddArray(FieldScalar("ViewSteps", static_cast<double>(view.steps)));
    ifd->AddArray(FieldScalar(
      "PixelsPerSecond", view.seconds > 0.0 ? static_cast<double>(W) * H / view.seconds : 0.0));
    const glm::dvec3& cp = vs.camera.position;
    const glm::dvec3& cf = vs.camera.focalPoint;
    ifd->AddArray(FieldArray("CameraPosition", cp));
    ifd->AddArray(FieldArray("CameraFocalPoint", cf));
    image->SetFieldData(ifd);
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkRefractiveScatteringFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  auto str = [](const char* s) { return s ? s : "(none)"; };
  os << indent << "ScatteringArrayName: " << str(this->ScatteringArrayName) << "\n";
  os << indent << "AbsorptionArrayName: " << str(this->AbsorptionArrayName) << "\n";
  os << indent << "RefractiveIndexArrayName: " << str(this->RefractiveIndexArrayName) << "\n";
  os << indent << "Lights: " << this->GetNumberOfLights() << "\n";
  os << indent << "AdditionalLights: " << this->GetNumberOfAdditionalLights() << "\n";
  os << indent << "KeyLight: " << (this->KeyLight ? "On" : "Off") << "\n";
  os << indent << "AutoLight: " << (this->AutoLight ? "On" : "Off") << "\n";
  os << indent << "LightType: " << this->GetLightTypeAsString() << "\n";
  os << indent << "LightPosition: (" << this->LightPosition[0] << ", " << this->LightPosition[1]
     << ", " << this->LightPosition[2] << ")\n";
  os << indent << "LightFocalPoint: (" << this->LightFocalPoint[0] << ", "
     << this->LightFocalPoint[1] << ", " << this->LightFocalPoint[2] << ")\n";
  os << indent << "LightColor: (" << this->LightColor[0] << ", " << this->LightColor[1] << ", "
     << this->LightColor[2] << ")\n";
  os << indent << "LightIntensity: " << this->LightIntensity << "\n";
  os << indent << "LightConeAngle: " << this->LightConeAngle << "\n";
  os << indent << "RayHistoryLength: " << this->RayHistoryLength << "\n";
  os << indent << "MultipleScattering: " << (this->MultipleScattering ? "On" : "Off") << "\n";
  os << indent << "Lattice: " << (this->Lattice == GLOBAL ? "Global" : "Blocked") << "\n";
  os << indent << "Schedule: " << (this->Schedule == SEQUENTIAL ? "Sequential" : "Concurrent")
     << "\n";
  os << indent << "StepsPerLaunch: " << this->StepsPerLaunch << "\n";
  os << indent << "BlockSize: " << this->BlockSize << "\n";
  os << indent << "ConvergenceThreshold: " << this->ConvergenceThreshold << "\n";
  os << indent << "MaxIterations: " << this->MaxIterations << "\n";
  os << indent << "StepSize: " << this->StepSize << "\n";
  os << indent << "GradientSmoothing: " << this->GradientSmoothing << "\n";
  os << indent << "RaysPerVoxel: " << this->RaysPerVoxel << "\n";
  os << indent << "Device: " << str(this->Device) << "\n";
  os << indent << "RandomSeed: " << this->RandomSeed << "\n";
  auto vec = [&os](const double* v) -> std::ostream&
  { return os << "(" << v[0] << ", " << v[1] << ", " << v[2] << ")\n"; };
  os << indent << "RenderImage: " << (this->RenderImage ? "On" : "Off") << "\n";
  os << indent << "Camera: " << (this->Internals->Camera ? "set" : "(none)") << "\n";
  os << indent << "CameraPosition: ";
  vec(this->CameraPosition);
  os << indent << "CameraFocalPoint: ";
  vec(this->CameraFocalPoint);
  os << indent << "CameraViewUp: ";
  vec(this->CameraViewUp);
  os << indent << "CameraViewAngle: " << this->CameraViewAngle << "\n";
  os << indent << "CameraParallelProjection: " << (this->CameraParallelProjection ? "On" : "Off")
     << "\n";
  os << indent << "CameraParallelScale: " << this->CameraParallelScale << "\n";
  os << indent << "AutoCamera: " << (this->AutoCamera ? "On" : "Off") << "\n";
  os << indent << "ImageSize: " << this->ImageSize[0] << " x " << this->ImageSize[1] << "\n";
  os << indent << "SamplesPerPixel: " << this->SamplesPerPixel << "\n";
  os << indent << "AutoExposure: " << (this->AutoExposure ? "On" : "Off") << "\n";
  os << indent << "Exposure: " << this->Exposure << "\n";
  os << indent << "GroundPlane: " << (this->GroundPlane ? "On" : "Off") << "\n";
  os << indent << "AutoGroundPlane: " << (this->AutoGroundPlane ? "On" : "Off") << "\n";
  os << indent << "GroundPlaneOrigin: ";
  vec(this->GroundPlaneOrigin);
  os << indent << "GroundPlaneNormal: ";
  vec(this->GroundPlaneNormal);
  os << indent << "GroundPlaneAlbedo: ";
  vec(this->GroundPlaneAlbedo);
  os << indent << "Checkerboard: " << (this->Checkerboard ? "On" : "Off") << "\n";
  os << indent << "CheckerSize: " << this->CheckerSize << "\n";
  os << indent << "EnvironmentFileName: " << str(this->EnvironmentFileName) << "\n";
  os << indent << "MemoryBudget: " << this->MemoryBudget << "\n";
  os << indent << "EnvironmentScale: " << this->EnvironmentScale << "\n";
  os << indent << "EnvironmentLightSamples: " << this->EnvironmentLightSamples << "\n";
  os << indent << "EnvironmentUp: ";
  vec(this->EnvironmentUp);
  os << indent << "EnvironmentRight: ";
  vec(this->EnvironmentRight);
}
