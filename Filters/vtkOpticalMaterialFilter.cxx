#include "vtkOpticalMaterialFilter.h"

#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <string>

vtkStandardNewMacro(vtkOpticalMaterialFilter);
vtkCxxSetObjectMacro(vtkOpticalMaterialFilter, ExtinctionFunction, vtkPiecewiseFunction);

namespace
{
/**
 * A piecewise-linear function of `width` values per control point, sorted by
 * s (stable: equal s keep their insertion order, making a step whose later
 * point holds at and after it), constant beyond its first and last points.
 */
class PiecewiseLinear
{
public:
  PiecewiseLinear(const std::vector<double>& flat, int width)
    : Width(width)
  {
    const std::size_t stride = static_cast<std::size_t>(width) + 1;
    const std::size_t n = flat.size() / stride;
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
      [&](std::size_t a, std::size_t b) { return flat[a * stride] < flat[b * stride]; });
    for (std::size_t i : order)
    {
      this->S.push_back(flat[i * stride]);
      for (int c = 0; c < width; ++c)
      {
        this->V.push_back(flat[i * stride + 1 + c]);
      }
    }
  }

  void Evaluate(double x, double* out) const
  {
    const std::size_t n = this->S.size();
    const std::size_t hi = static_cast<std::size_t>(
      std::upper_bound(this->S.begin(), this->S.end(), x) - this->S.begin());
    if (hi == 0 || hi == n)
    {
      const std::size_t i = hi == 0 ? 0 : n - 1;
      std::copy_n(&this->V[i * this->Width], this->Width, out);
      return;
    }
    const std::size_t lo = hi - 1;
    const double t = (x - this->S[lo]) / (this->S[hi] - this->S[lo]);
    for (int c = 0; c < this->Width; ++c)
    {
      const double a = this->V[lo * this->Width + c], b = this->V[hi * this->Width + c];
      out[c] = a + t * (b - a);
    }
  }

private:
  int Width;
  std::vector<double> S, V;
};

/** Empty when every point of `flat` is finite and its values lie in [lo, hi]. */
std::string CheckPoints(const std::vector<double>& flat, int width, double lo, double hi,
  const char* name, const char* rule)
{
  if (flat.empty())
  {
    return std::string("the ") + name + " transfer function has no control point";
  }
  const std::size_t stride = static_cast<std::size_t>(width) + 1;
  for (std::size_t i = 0; i < flat.size(); ++i)
  {
    if (!std::isfinite(flat[i]))
    {
      return std::string("the ") + name + " transfer function has a non-finite value";
    }
    if (i % stride != 0 && (flat[i] < lo || flat[i] > hi))
    {
      std::ostringstream os;
      os << "the " << name << " transfer function has the value " << flat[i]
         << " at s = " << flat[i - i % stride] << "; " << rule;
      return os.str();
    }
  }
  return {};
}
}

//------------------------------------------------------------------------------
vtkOpticalMaterialFilter::vtkOpticalMaterialFilter()
  : Density(1.0)
  , UseScalarRange(true)
  , ExtinctionFunction(nullptr)
  , UseExtinctionFunction(false)
  , ExtinctionPoints{ 0.0, 0.0, 1.0, 1.0 }
  , AlbedoPoints{ 0.0, 0.9, 0.9, 0.9, 1.0, 0.9, 0.9, 0.9 }
  , IndexPoints{ 0.0, 1.0, 1.0, 1.0 }
{
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

//------------------------------------------------------------------------------
vtkOpticalMaterialFilter::~vtkOpticalMaterialFilter()
{
  this->SetExtinctionFunction(nullptr);
}

//------------------------------------------------------------------------------
vtkMTimeType vtkOpticalMaterialFilter::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  if (this->ExtinctionFunction)
  {
    t = std::max(t, this->ExtinctionFunction->GetMTime());
  }
  return t;
}

//------------------------------------------------------------------------------
void vtkOpticalMaterialFilter::AddExtinctionPoint(double s, double e)
{
  this->ExtinctionPoints.insert(this->ExtinctionPoints.end(), { s, e });
  this->Modified();
}

void vtkOpticalMaterialFilter::RemoveAllExtinctionPoints()
{
  if (!this->ExtinctionPoints.empty())
  {
    this->ExtinctionPoints.clear();
    this->Modified();
  }
}

int vtkOpticalMaterialFilter::GetNumberOfExtinctionPoints() const
{
  return static_cast<int>(this->ExtinctionPoints.size() / 2);
}

//------------------------------------------------------------------------------
void vtkOpticalMaterialFilter::AddAlbedoPoint(double s, double r, double g, double b)
{
  this->AlbedoPoints.insert(this->AlbedoPoints.end(), { s, r, g, b });
  this->Modified();
}

void vtkOpticalMaterialFilter::RemoveAllAlbedoPoints()
{
  if (!this->AlbedoPoints.empty())
  {
    this->AlbedoPoints.clear();
    this->Modified();
  }
}

int vtkOpticalMaterialFilter::GetNumberOfAlbedoPoints() const
{
  return static_cast<int>(this->AlbedoPoints.size() / 4);
}

//------------------------------------------------------------------------------
void vtkOpticalMaterialFilter::AddIndexPoint(double s, double n)
{
  this->IndexPoints.insert(this->IndexPoints.end(), { s, n });
  this->Modified();
}

void vtkOpticalMaterialFilter::RemoveAllIndexPoints()
{
  if (!this->IndexPoints.empty())
  {
    this->IndexPoints.clear();
    this->Modified();
  }
}

int vtkOpticalMaterialFilter::GetNumberOfIndexPoints() const
{
  return static_cast<int>(this->IndexPoints.size() / 2);
}

//------------------------------------------------------------------------------
vtkDataArray* vtkOpticalMaterialFilter::SelectScalars(vtkImageData* input)
{
  // The selected array; with no name selected (ParaView's empty choice), the
  // active point scalars, else the first 1-component numeric point array.
  int association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
  vtkDataArray* scalars = nullptr;
  vtkInformation* arrayInfo = this->GetInputArrayInformation(0);
  const char* name = arrayInfo && arrayInfo->Has(vtkDataObject::FIELD_NAME())
    ? arrayInfo->Get(vtkDataObject::FIELD_NAME())
    : nullptr;
  if (name && *name)
  {
    scalars = this->GetInputArrayToProcess(0, input, association);
    if (!scalars)
    {
      vtkErrorMacro("The input has no numeric array named '"
        << name << "' (it has " << input->GetPointData()->GetNumberOfArrays() << " point arrays).");
      return nullptr;
    }
  }
  else
  {
    scalars = input->GetPointData()->GetScalars();
    for (int i = 0; !scalars && i < input->GetPointData()->GetNumberOfArrays(); ++i)
    {
      vtkDataArray* candidate = input->GetPointData()->GetArray(i);
      if (candidate && candidate->GetNumberOfComponents() == 1)
      {
        scalars = candidate;
      }
    }
    if (!scalars)
    {
      vtkErrorMacro("The input has no scalar point array to map (it has "
        << input->GetPointData()->GetNumberOfArrays() << " point arrays).");
      return nullptr;
    }
  }
  if (association != vtkDataObject::FIELD_ASSOCIATION_POINTS)
  {
    vtkErrorMacro("The array '" << (scalars->GetName() ? scalars->GetName() : "(unnamed)")
                                << "' is not a point array; Optical Material maps point data.");
    return nullptr;
  }
  if (scalars->GetNumberOfComponents() != 1 ||
    scalars->GetNumberOfTuples() != input->GetNumberOfPoints())
  {
    vtkErrorMacro("The array '" << (scalars->GetName() ? scalars->GetName() : "(unnamed)")
                                << "' has " << scalars->GetNumberOfComponents()
                                << " components; Optical Material needs 1 value per point.");
    return nullptr;
  }
  return scalars;
}

//------------------------------------------------------------------------------
bool vtkOpticalMaterialFilter::CheckMaps()
{
  for (const std::string& error : { CheckPoints(this->ExtinctionPoints, 1, 0.0, 1.0e30,
                                      "extinction", "extinction must be non-negative"),
         CheckPoints(this->AlbedoPoints, 3, 0.0, 1.0, "albedo", "albedo must be in [0, 1]"),
         CheckPoints(
           this->IndexPoints, 1, 1.0, 10.0, "refractive index", "the index must be in [1, 10]") })
  {
    if (!error.empty())
    {
      vtkErrorMacro("Optical Material: " << error << ".");
      return false;
    }
  }
  vtkPiecewiseFunction* function = this->ExtinctionFunction;
  if (this->UseExtinctionFunction)
  {
    if (!function || function->GetSize() < 1)
    {
      vtkErrorMacro("UseExtinctionFunction is on but the extinction function has no point.");
      return false;
    }
    for (int i = 0; i < function->GetSize(); ++i)
    {
      double node[4];
      function->GetNodeValue(i, node);
      if (!std::isfinite(node[0]) || !std::isfinite(node[1]) || node[1] < 0.0)
      {
        vtkErrorMacro("The extinction function has the value "
          << node[1] << " at s = " << node[0] << "; it must be finite and non-negative.");
        return false;
      }
    }
  }
  if (!std::isfinite(this->Density))
  {
    vtkErrorMacro("Density must be finite.");
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
int vtkOpticalMaterialFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0], 0);
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  if (!output)
  {
    return 1;
  }
  output->Initialize();
  // VTK 9.2's pipeline leaves AbortExecute set after an abort; without this
  // every later execution would abort too.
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
    vtkErrorMacro("The input must be a 3D image with at least 2 points along each axis (got "
      << dims[0] << " x " << dims[1] << " x " << dims[2] << ").");
    return 1;
  }
  vtkDataArray* scalars = this->SelectScalars(input);
  if (!scalars || !this->CheckMaps())
  {
    return 1;
  }
  vtkPiecewiseFunction* function = this->UseExtinctionFunction ? this->ExtinctionFunction : nullptr;

  const PiecewiseLinear extinction(this->ExtinctionPoints, 1);
  const PiecewiseLinear albedo(this->AlbedoPoints, 3);
  const PiecewiseLinear index(this->IndexPoints, 1);
  const vtkIdType np = scalars->GetNumberOfTuples();
  double lo = 0.0, scale = 0.0;
  if (this->UseScalarRange)
  {
    double range[2];
    scalars->GetRange(range, 0); // ignores NaN
    lo = range[0];
    scale = range[1] > range[0] ? 1.0 / (range[1] - range[0]) : 0.0;
  }

  vtkNew<vtkFloatArray> ss, sa, n;
  ss->SetName("sigma_s");
  sa->SetName("sigma_a");
  n->SetName("n");
  ss->SetNumberOfComponents(3);
  sa->SetNumberOfComponents(3);
  ss->SetNumberOfTuples(np);
  sa->SetNumberOfTuples(np);
  n->SetNumberOfTuples(np);
  float* pss = ss->GetPointer(0);
  float* psa = sa->GetPointer(0);
  float* pn = n->GetPointer(0);
  const vtkIdType chunk = std::max<vtkIdType>(1, np / 20);
  for (vtkIdType p = 0; p < np; ++p)
  {
    if (p % chunk == 0)
    {
      this->UpdateProgress(static_cast<double>(p) / np);
      if (this->CheckAbort())
      {
        output->Initialize();
        return 1;
      }
    }
    const double value = scalars->GetComponent(p, 0);
    if (std::isnan(value))
    {
      std::fill_n(pss + 3 * p, 3, 0.0f);
      std::fill_n(psa + 3 * p, 3, 0.0f);
      pn[p] = 1.0f;
      continue;
    }
    const double s = this->UseScalarRange ? (value - lo) * scale : value;
    double e = 0.0, a[3], ni = 1.0;
    if (function)
    {
      e = function->GetValue(s);
    }
    else
    {
      extinction.Evaluate(s, &e);
    }
    albedo.Evaluate(s, a);
    index.Evaluate(s, &ni);
    const double sigmaT = this->Density * e;
    for (int c = 0; c < 3; ++c)
    {
      pss[3 * p + c] = static_cast<float>(a[c] * sigmaT);
      psa[3 * p + c] = static_cast<float>((1.0 - a[c]) * sigmaT);
    }
    pn[p] = static_cast<float>(ni);
  }

  output->ShallowCopy(input);
  // The output's own point data (ShallowCopy shares the arrays, not the
  // container), so adding arrays never touches the input.
  output->GetPointData()->RemoveArray("sigma_s");
  output->GetPointData()->RemoveArray("sigma_a");
  output->GetPointData()->RemoveArray("n");
  output->GetPointData()->AddArray(ss);
  output->GetPointData()->AddArray(sa);
  output->GetPointData()->AddArray(n);
  return 1;
}

//------------------------------------------------------------------------------
void vtkOpticalMaterialFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Density: " << this->Density << "\n";
  os << indent << "UseScalarRange: " << (this->UseScalarRange ? "On" : "Off") << "\n";
  auto printList = [&](const char* name, const std::vector<double>& v)
  {
    os << indent << name << ":";
    for (double x : v)
    {
      os << " " << x;
    }
    os << "\n";
  };
  printList("ExtinctionPoints (s, e)", this->ExtinctionPoints);
  os << indent << "UseExtinctionFunction: " << (this->UseExtinctionFunction ? "On" : "Off") << "\n";
  os << indent << "ExtinctionFunction: " << this->ExtinctionFunction << "\n";
  printList("AlbedoPoints (s, r, g, b)", this->AlbedoPoints);
  printList("IndexPoints (s, n)", this->IndexPoints);
}
