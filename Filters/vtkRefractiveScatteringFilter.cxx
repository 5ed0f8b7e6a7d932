#include "vtkRefractiveScatteringFilter.h"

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
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"

#include "rsLightTransport.h"

#include <array>
#include <cmath>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkRefractiveScatteringFilter);

//------------------------------------------------------------------------------
struct vtkRefractiveScatteringFilter::vtkInternals
{
  std::vector<vtkSmartPointer<vtkLight>> Lights;
  std::vector<std::array<double, 12>> AdditionalLights;
  rs::LightTransport Transport; // keeps the OpenCL context and programs
};

namespace
{
/** Names of the arrays a data set holds, for error messages. */
std::string ArrayNames(vtkImageData* image)
{
  std::ostringstream os;
  int count = 0;
  for (vtkDataSetAttributes* dsa : { static_cast<vtkDataSetAttributes*>(image->GetPointData()),
         static_cast<vtkDataSetAttributes*>(image->GetCellData()) })
  {
    for (int i = 0; i < dsa->GetNumberOfArrays(); ++i)
    {
      const char* n = dsa->GetArrayName(i);
      os << (count++ ? ", " : "") << "'" << (n ? n : "(unnamed)") << "'";
    }
  }
  return count ? os.str() : std::string("none");
}

/**
 * Reads the array `name` (point data, else cell data averaged to the points)
 * as `comps` floats per point: a 1-component array fills all channels when
 * comps is 3. Returns false with `error` set when missing or unsuitable; sets
 * `missing` when it does not exist at all.
 */
bool FetchArray(vtkImageData* image, const char* name, const char* role, int comps,
  std::vector<float>& out, std::string& error, bool& missing)
{
  missing = false;
  vtkAbstractArray* abstract = image->GetPointData()->GetAbstractArray(name);
  bool cells = false;
  if (!abstract)
  {
    abstract = image->GetCellData()->GetAbstractArray(name);
    cells = abstract != nullptr;
  }
  if (!abstract)
  {
    missing = true;
    error = std::string("the ") + role + " array '" + name +
      "' is not in the input's point or cell data (arrays present: " + ArrayNames(image) + ")";
    return false;
  }
  vtkDataArray* array = vtkDataArray::SafeDownCast(abstract);
  if (!array)
  {
    error = std::string("the ") + role + " array '" + name + "' is not numeric (it is a " +
      abstract->GetClassName() + ")";
    return false;
  }
  const int nc = array->GetNumberOfComponents();
  if (!(nc == comps || nc == 1))
  {
    error = std::string("the ") + role + " array '" + name + "' has " + std::to_string(nc) +
      " components; it needs " + (comps == 3 ? "3 (RGB) or 1 (grey)" : "1");
    return false;
  }
  int dims[3];
  image->GetDimensions(dims);
  const vtkIdType np = image->GetNumberOfPoints();
  const vtkIdType nCells = static_cast<vtkIdType>(dims[0] - 1) * (dims[1] - 1) * (dims[2] - 1);
  if (array->GetNumberOfTuples() != (cells ? nCells : np))
  {
    error = std::string("the ") + role + " array '" + name + "' has " +
      std::to_string(array->GetNumberOfTuples()) + " tuples for " +
      std::to_string(cells ? nCells : np) + (cells ? " cells" : " points");
    return false;
  }
  out.assign(static_cast<std::size_t>(np) * comps, 0.0f);
  if (!cells)
  {
    for (vtkIdType i = 0; i < np; ++i)
    {
      for (int c = 0; c < comps; ++c)
      {
        out[i * comps + c] = static_cast<float>(array->GetComponent(i, nc == 1 ? 0 : c));
      }
    }
    return true;
  }
  // Cell data: each point takes the average of the cells that share it.
  std::vector<double> sum(out.size(), 0.0);
  std::vector<int> count(np, 0);
  for (int k = 0; k < dims[2] - 1; ++k)
  {
    for (int j = 0; j < dims[1] - 1; ++j)
    {
      for (int i = 0; i < dims[0] - 1; ++i)
      {
        const vtkIdType cell = i + static_cast<vtkIdType>(dims[0] - 1) * (j + (dims[1] - 1) * k);
        for (int corner = 0; corner < 8; ++corner)
        {
          const vtkIdType p = (i + (corner & 1)) +
            static_cast<vtkIdType>(dims[0]) *
              ((j + ((corner >> 1) & 1)) + dims[1] * (k + (corner >> 2)));
          for (int c = 0; c < comps; ++c)
          {
            sum[p * comps + c] += array->GetComponent(cell, nc == 1 ? 0 : c);
          }
          ++count[p];
        }
      }
    }
  }
  for (vtkIdType p = 0; p < np; ++p)
  {
    for (int c = 0; c < comps; ++c)
    {
      out[p * comps + c] = static_cast<float>(sum[p * comps + c] / std::max(count[p], 1));
    }
  }
  return true;
}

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
}

//------------------------------------------------------------------------------
vtkRefractiveScatteringFilter::~vtkRefractiveScatteringFilter()
{
  this->SetScatteringArrayName(nullptr);
  this->SetAbsorptionArrayName(nullptr);
  this->SetRefractiveIndexArrayName(nullptr);
  this->SetDevice(nullptr);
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
  return t;
}

//------------------------------------------------------------------------------
int vtkRefractiveScatteringFilter::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // Light transport needs the whole volume, whatever piece is asked for.
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  if (inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
      inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkRefractiveScatteringFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0], 0);
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  if (!output)
  {
    vtkErrorMacro("No image output.");
    return 1;
  }
  // Every failure below reports an error and leaves the output empty; it
  // returns 1 so that the error shown is ours, not the executive's.
  output->Initialize();
  // VTK 9.2's pipeline leaves AbortExecute set after an abort; without this
  // every later execution would abort too. (An abort arrives during
  // execution, through the progress callback below.)
  this->SetAbortExecute(0);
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

  // Material arrays.
  std::vector<float> sigmaS, sigmaA, index;
  std::string error;
  bool missing = false;
  if (!this->ScatteringArrayName || !*this->ScatteringArrayName || !this->AbsorptionArrayName ||
    !*this->AbsorptionArrayName)
  {
    vtkErrorMacro("Both the Scattering and the Absorption arrays must be named.");
    return 1;
  }
  if (!FetchArray(
        input, this->ScatteringArrayName, "Scattering (sigma_s)", 3, sigmaS, error, missing) ||
    !FetchArray(
      input, this->AbsorptionArrayName, "Absorption (sigma_a)", 3, sigmaA, error, missing))
  {
    vtkErrorMacro("Bad input: " << error << ".");
    return 1;
  }
  bool haveIndex = false;
  if (this->RefractiveIndexArrayName && *this->RefractiveIndexArrayName)
  {
    haveIndex = FetchArray(
      input, this->RefractiveIndexArrayName, "RefractiveIndex (n)", 1, index, error, missing);
    if (!haveIndex && !missing)
    {
      vtkErrorMacro("Bad input: " << error << ".");
      return 1;
    }
  }

  rs::MaterialVolume material;
  double origin[3], spacing[3];
  input->GetOrigin(origin);
  input->GetSpacing(spacing);
  int extent[6];
  input->GetExtent(extent);
  for (int a = 0; a < 3; ++a)
  {
    material.grid.dims[a] = dims[a];
    // The first point of the extent, in world coordinates.
    material.grid.origin[a] = origin[a] + extent[2 * a] * spacing[a];
    material.grid.spacing[a] = spacing[a];
  }
  material.sigma_s = sigmaS.data();
  material.sigma_a = sigmaA.data();
  material.n = haveIndex ? index.data() : nullptr;
  const std::string materialError = rs::ValidateMaterial(material);
  if (!materialError.empty())
  {
    vtkErrorMacro("Bad input: " << materialError << ".");
    return 1;
  }

  // Lights: the key light, the vtkLights, the additional lights.
  std::vector<rs::Light> lights;
  if (this->KeyLight)
  {
    rs::Light key = FromParameters(this->LightType, this->LightPosition, this->LightFocalPoint,
      this->LightColor, this->LightIntensity, this->LightConeAngle);
    if (this->AutoLight)
    {
      const glm::dvec3 lo = material.grid.lower(), hi = material.grid.upper();
      const glm::dvec3 center = 0.5 * (lo + hi);
      const double diagonal = glm::length(hi - lo);
      const glm::dvec3 u = glm::normalize(glm::dvec3(0.3, 0.4, 1.0));
      key.focalPoint = center;
      if (key.type == rs::Light::Type::Directional)
      {
        key.position = center + 2.0 * diagonal * u;
      }
      else
      {
        key.position = center + 1.5 * diagonal * u;
        // Cover the bounding sphere (radius D/2) seen from distance 1.5 D.
        key.coneAngle = glm::degrees(std::asin(0.5 / 1.5)) + 1.0;
      }
    }
    lights.push_back(key);
  }
  for (const auto& l : this->Internals->Lights)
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
  for (const auto& a : this->Internals->AdditionalLights)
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
  if (lights.empty())
  {
    vtkErrorMacro("There are no lights: turn KeyLight on or add lights.");
    return 1;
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

  rs::TransportResult result;
  auto progress = [this](double p)
  {
    this->UpdateProgress(p);
    return !this->CheckAbort();
  };
  if (!this->Internals->Transport.Run(material, lights, settings, result, progress))
  {
    output->Initialize();
    if (this->GetAbortExecute())
    {
      vtkWarningMacro("Light transport aborted; the output is empty.");
      return 1;
    }
    vtkErrorMacro("Light transport failed: " << this->Internals->Transport.LastError());
    return 1;
  }

  // Output: the input's geometry and arrays, plus the irradiance.
  output->CopyStructure(input);
  output->GetPointData()->PassData(input->GetPointData());
  output->GetCellData()->PassData(input->GetCellData());
  const std::size_t n = static_cast<std::size_t>(input->GetNumberOfPoints());
  std::vector<float> total(result.directIrradiance);
  for (std::size_t i = 0; i < 3 * n; ++i)
  {
    total[i] += result.scatteredIrradiance[i];
  }
  output->GetPointData()->AddArray(PointArray("Irradiance", total));
  output->GetPointData()->AddArray(PointArray("DirectIrradiance", result.directIrradiance));
  output->GetPointData()->AddArray(PointArray("ScatteredIrradiance", result.scatteredIrradiance));
  if (this->MultipleScattering && !result.lattice.converged)
  {
    vtkWarningMacro("The diffusion stopped at MaxIterations ("
      << this->MaxIterations << " steps) before converging: an estimated "
      << result.lattice.remainingFraction
      << " of the scattered fluence is missing. Raise MaxIterations or ConvergenceThreshold.");
  }

  vtkNew<vtkFieldData> fd;
  if (input->GetFieldData())
  {
    fd->ShallowCopy(input->GetFieldData());
  }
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
  fd->AddArray(FieldScalar("LatticeIterations", static_cast<double>(result.lattice.iterations)));
  fd->AddArray(FieldScalar("LatticeRemainingFraction", result.lattice.remainingFraction));
  fd->AddArray(FieldScalar("LatticeConverged", result.lattice.converged ? 1.0 : 0.0));
  fd->AddArray(FieldScalar("LatticeSeconds", result.lattice.seconds));
  vtkNew<vtkStringArray> device;
  device->SetName("Device");
  device->InsertNextValue(result.deviceName);
  fd->AddArray(device);
  output->SetFieldData(fd);
  // Time-dependent inputs: the output carries the input's time.
  if (input->GetInformation()->Has(vtkDataObject::DATA_TIME_STEP()))
  {
    output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(),
      input->GetInformation()->Get(vtkDataObject::DATA_TIME_STEP()));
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
}
