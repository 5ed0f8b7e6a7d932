#include "vtkRefractiveScatteringFilter.h"

#include "vtkAlgorithmOutput.h"
#include "vtkCamera.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkLight.h"
#include "vtkMatrix3x3.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkRSFilterOutputs.h"
#include "vtkRSFilterScene.h"
#include "vtkRSMaterialArrays.h"
#include "vtkRSSceneRecord.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtksys/SystemInformation.hxx"

#include "rsLightTransport.h"
#include "rsSceneDefaults.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <optional>
#include <tuple>
#include <vector>

vtkStandardNewMacro(vtkRefractiveScatteringFilter);

namespace
{
/**
 * What the material volume was read from: the input data set (its address
 * and its MTime, which covers its arrays) and the three array names. A
 * different key reads the arrays again and, once they validate, gives the
 * material a new version.
 */
struct MaterialKey
{
  const vtkImageData* Input = nullptr;
  vtkMTimeType InputMTime = 0;
  rs::MaterialArrayNames Arrays;

  bool operator==(const MaterialKey& o) const
  {
    return std::tie(this->Input, this->InputMTime, this->Arrays) ==
      std::tie(o.Input, o.InputMTime, o.Arrays);
  }
};

static_assert(vtkRefractiveScatteringFilter::MATERIAL_FIELD_COUNT == rs::MaterialFieldCount,
  "the filter's MaterialFields name every field of rs::MaterialFields");

/**
 * Everything the light pass's result depends on: the material's version,
 * the transport settings, the lights (an environment map enters through
 * the directional lights it becomes) and, with a ground plane, its origin
 * and normal. A different key runs the light pass again; the same key reuses
 * its irradiance (IrradianceReused = 1), whatever the camera, the image
 * settings, the exposure, the plane's shading or the background: those only
 * feed the view pass, which runs on every execution that renders.
 */
struct LightKey
{
  std::uint64_t MaterialVersion = 0;
  rs::TransportSettings Settings;
  std::vector<std::array<double, 12>> Lights;
  bool HavePlane = false;
  glm::dvec3 PlaneOrigin{ 0.0 }, PlaneNormal{ 0.0 }, PlaneAlbedo{ 0.0 };

  LightKey(const rs::TransportSettings& settings, const std::vector<rs::Light>& lights)
    : MaterialVersion(settings.materialVersion)
    , Settings(settings)
    , HavePlane(settings.plane.enabled)
  {
    for (const rs::Light& l : lights)
    {
      this->Lights.push_back(vtkRSFilterScene::LightRow(l));
    }
    if (this->HavePlane)
    {
      this->PlaneOrigin = settings.plane.origin;
      this->PlaneNormal = settings.plane.normal;
      // The plane reflects light back into the medium when the diffuse light is carried on.
      this->PlaneAlbedo = settings.diffuseBounces > 0 ? settings.plane.albedo : glm::dvec3(0.0);
    }
  }

  bool operator==(const LightKey& o) const
  {
    auto values = [](const LightKey& k)
    {
      const rs::TransportSettings& s = k.Settings;
      return std::tie(k.MaterialVersion, s.rayHistoryLength, s.stepSize, s.gradientSmoothing,
        s.raysPerVoxel, s.device, s.seed, s.multipleScattering, s.lattice, s.schedule, s.blockSize,
        s.stepsPerLaunch, s.convergenceThreshold, s.maxIterations, s.latticeExtrapolation,
        s.diffuseBounces, k.Lights, k.HavePlane, k.PlaneOrigin, k.PlaneNormal, k.PlaneAlbedo);
    };
    return values(*this) == values(o);
  }
};
}

//------------------------------------------------------------------------------
struct vtkRefractiveScatteringFilter::vtkInternals
{
  std::vector<vtkSmartPointer<vtkLight>> Lights;
  std::vector<std::array<double, 12>> AdditionalLights;
  vtkSmartPointer<vtkCamera> Camera;
  rs::LightTransport Transport; // keeps the OpenCL context and programs

  // The material of the last execution (kept so that the core can reuse the
  // volume it prepared on the device), what it was read from and its
  // version (TransportSettings::materialVersion). Empty key: none valid.
  rs::MaterialArrayNames ArrayNames = rs::DefaultMaterialArrayNames();
  std::optional<MaterialKey> MaterialRead;
  std::uint64_t MaterialVersion = 0;
  vtkNew<vtkRSMaterialArrays> Material;

  // The light pass of the last execution and its key. Empty key: none valid.
  std::optional<LightKey> LightRun;
  rs::TransportResult Light;
  std::vector<float> Irradiance; // direct + scattered
  // Counts the values Irradiance has held (rs::ViewSettings::irradianceVersion).
  std::uint64_t IrradianceVersion = 0;

  // The view pass of this execution.
  rs::ViewResult View;
  double Exposure = 1.0;
};

//------------------------------------------------------------------------------
vtkRefractiveScatteringFilter::vtkRefractiveScatteringFilter()
  : Internals(new vtkInternals)
{
  this->SetDevice("auto");
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(2);
}

//------------------------------------------------------------------------------
vtkRefractiveScatteringFilter::~vtkRefractiveScatteringFilter()
{
  this->SetDevice(nullptr);
  this->SetEnvironmentFileName(nullptr);
}

//------------------------------------------------------------------------------
void vtkRefractiveScatteringFilter::SetMaterialArrayName(int field, const char* name)
{
  if (field < 0 || field >= rs::MaterialFieldCount)
  {
    return;
  }
  std::string& slot = this->Internals->ArrayNames[field];
  const std::string value = name ? name : "";
  if (slot != value)
  {
    slot = value;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
const char* vtkRefractiveScatteringFilter::GetMaterialArrayName(int field) const
{
  return field >= 0 && field < rs::MaterialFieldCount ? this->Internals->ArrayNames[field].c_str()
                                                      : nullptr;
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
      // An empty extent, forwarded upstream (hence the 1 returned: after a
      // 0 the executive does not forward the request, and the source would
      // still execute at the extent it had), so that nothing upstream
      // allocates; RequestData then leaves the outputs empty.
      // One piece of an empty extent: a structured source asked for piece p
      // of N would otherwise split its whole extent into N pieces itself.
      const int empty[6] = { 0, -1, 0, -1, 0, -1 };
      volumeInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), empty, 6);
      volumeInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(), 0);
      volumeInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(), 1);
      volumeInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), 0);
      this->ExtentRefused = true;
      return 1;
    }
  }
  this->ExtentRefused = false;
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
  // execution, through the progress callback of the passes.)
  this->SetAbortExecute(0);
  vtkInternals& I = *this->Internals;
  if (this->ExtentRefused)
  {
    return 1; // RequestUpdateExtent reported it
  }

  // Validate, and adapt the material arrays.
  if (!this->ValidateInput(input) || !this->UpdateMaterial(input))
  {
    return 1;
  }
  const rs::MaterialVolume material = I.Material->GetMaterial();

  // The scene of the properties, placed around the material.
  vtkRSFilterScene scene;
  const bool built =
    scene.Build(this, I.AdditionalLights, material, I.Material->GetFoundNames(), envInput);
  for (const std::string& warning : scene.Warnings)
  {
    vtkWarningMacro(<< warning);
  }
  if (!built)
  {
    vtkErrorMacro(<< scene.Error);
    return 1;
  }
  scene.Settings.materialVersion = I.MaterialVersion;

  // The light pass, unless its cached result still holds; then the view pass.
  const LightKey lightKey(scene.Settings, scene.Scene.Lights);
  const bool reuse = I.LightRun && *I.LightRun == lightKey;
  const double share = reuse ? 0.0 : (this->RenderImage ? 0.8 : 1.0);
  if (!reuse && !this->RunLightPass(scene, share))
  {
    return 1;
  }
  if (!reuse)
  {
    I.LightRun = lightKey;
  }
  I.View = rs::ViewResult();
  if (this->RenderImage && !this->RunViewPass(scene, share))
  {
    return 1;
  }

  // Port 0: the irradiance volume and the scene record; port 1: the image.
  vtkNew<vtkRSSceneRecord> record;
  record->GetScene() = scene.Scene;
  record->GetScene().PlaneMap = I.Light.plane;
  vtkRSFilterOutputs::WriteVolume(input, I.Light, I.Irradiance, reuse, I.View, record, output);
  if (this->RenderImage)
  {
    vtkRSFilterOutputs::WriteImage(I.View, scene.View.camera, I.Exposure, reuse, image);
  }
  return 1;
}

//------------------------------------------------------------------------------
bool vtkRefractiveScatteringFilter::ValidateInput(vtkImageData* input)
{
  if (!input)
  {
    vtkErrorMacro("The input must be a vtkImageData.");
    return false;
  }
  int dims[3];
  input->GetDimensions(dims);
  if (dims[0] < 2 || dims[1] < 2 || dims[2] < 2)
  {
    vtkErrorMacro("The input must be a 3D image with at least 2 points along each axis; it has "
      << dims[0] << " x " << dims[1] << " x " << dims[2] << " points.");
    return false;
  }
  if (!input->GetDirectionMatrix()->IsIdentity())
  {
    vtkErrorMacro("Images with a non-identity direction matrix are not supported; resample the "
                  "volume onto an axis-aligned grid first.");
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkRefractiveScatteringFilter::UpdateMaterial(vtkImageData* input)
{
  // The material arrays are read again only when the input or the array
  // names changed (MaterialKey); a new material invalidates the light pass.
  vtkInternals& I = *this->Internals;
  const MaterialKey key{ input, input->GetMTime(), I.ArrayNames };
  if (I.MaterialRead && *I.MaterialRead == key)
  {
    return true;
  }
  I.MaterialRead.reset();
  I.LightRun.reset();
  if (!I.Material->Read(input, I.ArrayNames))
  {
    vtkErrorMacro("Bad input: " << I.Material->GetLastError() << ".");
    return false;
  }
  const std::string materialError = rs::ValidateMaterial(I.Material->GetMaterial());
  if (!materialError.empty())
  {
    vtkErrorMacro("Bad input: " << materialError << ".");
    return false;
  }
  I.MaterialRead = key;
  ++I.MaterialVersion;
  return true;
}

//------------------------------------------------------------------------------
bool vtkRefractiveScatteringFilter::RunLightPass(const vtkRSFilterScene& scene, double share)
{
  vtkInternals& I = *this->Internals;
  const rs::MaterialVolume material = I.Material->GetMaterial();
  I.LightRun.reset();
  auto progress = [this, share](double p)
  {
    this->UpdateProgress(share * p);
    return !this->CheckAbort();
  };
  if (!I.Transport.Run(material, scene.Scene.Lights, scene.Settings, I.Light, progress))
  {
    if (this->GetAbortExecute())
    {
      vtkWarningMacro("Light transport aborted; the output is empty.");
      return false;
    }
    vtkErrorMacro("Light transport failed: " << I.Transport.LastError());
    return false;
  }
  I.Irradiance = I.Light.directIrradiance;
  for (std::size_t i = 0; i < I.Irradiance.size(); ++i)
  {
    I.Irradiance[i] += I.Light.scatteredIrradiance[i];
  }
  ++I.IrradianceVersion;
  if (this->MultipleScattering && !I.Light.lattice.converged)
  {
    vtkWarningMacro("The diffusion stopped at MaxIterations ("
      << this->MaxIterations << " steps) before converging: an estimated "
      << I.Light.lattice.remainingFraction
      << " of the scattered fluence is missing. Raise MaxIterations or ConvergenceThreshold.");
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkRefractiveScatteringFilter::RunViewPass(const vtkRSFilterScene& scene, double share)
{
  vtkInternals& I = *this->Internals;
  const rs::MaterialVolume material = I.Material->GetMaterial();
  auto progress = [this, share](double p)
  {
    this->UpdateProgress(share + (1.0 - share) * p);
    return !this->CheckAbort();
  };
  rs::ViewSettings view = scene.View;
  view.irradianceVersion = I.IrradianceVersion;
  if (!I.Transport.Render(material, I.Irradiance, scene.Scene.Lights, I.Light.plane, scene.Settings,
        view, I.View, progress))
  {
    if (this->GetAbortExecute())
    {
      vtkWarningMacro("The view pass was aborted; the output is empty.");
      return false;
    }
    vtkErrorMacro("View pass failed: " << I.Transport.LastError());
    return false;
  }
  I.Exposure = this->AutoExposure ? rs::AutoExposure(I.View.radiance) : this->Exposure;
  return true;
}

//------------------------------------------------------------------------------
void vtkRefractiveScatteringFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  auto str = [](const char* s) { return s ? s : "(none)"; };
  for (const rs::MaterialFieldInfo& f : rs::MaterialFields)
  {
    const std::string& name = this->Internals->ArrayNames[static_cast<int>(f.field)];
    os << indent << f.role << " array: " << (name.empty() ? "(none)" : name) << "\n";
  }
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
  os << indent << "Lattice: "
     << (this->Lattice == GLOBAL ? "Global" : (this->Lattice == BLOCKED ? "Blocked" : "Automatic"))
     << "\n";
  os << indent << "Schedule: "
     << (this->Schedule == SEQUENTIAL ? "Sequential"
                                      : (this->Schedule == CONCURRENT ? "Concurrent" : "Automatic"))
     << "\n";
  os << indent << "StepsPerLaunch: " << this->StepsPerLaunch << "\n";
  os << indent << "BlockSize: " << this->BlockSize << "\n";
  os << indent << "ConvergenceThreshold: " << this->ConvergenceThreshold << "\n";
  os << indent << "MaxIterations: " << this->MaxIterations << "\n";
  os << indent << "LatticeExtrapolation: " << this->LatticeExtrapolation << "\n";
  os << indent << "DiffuseBounces: " << this->DiffuseBounces << "\n";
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
