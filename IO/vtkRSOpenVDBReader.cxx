#include "vtkRSOpenVDBReader.h"

#include "vtkDataArraySelection.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include "rsOpenVDBFile.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkRSOpenVDBReader);

namespace
{
/** What one update reads: the grids and where each output array comes from. */
struct Plan
{
  std::vector<int> Load;                // file grid indices, the enabled ones first
  std::vector<int> Output;              // positions in Load written as arrays of their name
  int Density = -1;                     // position in Load of the density grid (mapping), or -1
  int SigmaS = -1, SigmaA = -1, N = -1; // positions in Load of material grids, or -1
};

int PositionOf(std::vector<int>& load, int grid)
{
  for (std::size_t i = 0; i < load.size(); ++i)
  {
    if (load[i] == grid)
    {
      return static_cast<int>(i);
    }
  }
  load.push_back(grid);
  return static_cast<int>(load.size()) - 1;
}
} // namespace

struct vtkRSOpenVDBReader::Internals
{
  rs::vdb::File File;
  std::string ScannedFileName; // the file the grid selection was filled from
  Plan Chosen;
  rs::vdb::Lattice Lattice;
  rs::vdb::LatticeInfo Info;
  std::string Error; // the failure of the last RequestInformation, if any
};

//------------------------------------------------------------------------------
vtkRSOpenVDBReader::vtkRSOpenVDBReader()
  : GridSelection(vtkDataArraySelection::New())
  , Impl(new Internals)
{
  this->SetNumberOfInputPorts(0);
  this->SetDensityGrid("density");
}

//------------------------------------------------------------------------------
vtkRSOpenVDBReader::~vtkRSOpenVDBReader()
{
  this->SetFileName(nullptr);
  this->SetDensityGrid(nullptr);
  this->GridSelection->Delete();
}

//------------------------------------------------------------------------------
vtkMTimeType vtkRSOpenVDBReader::GetMTime()
{
  return std::max(this->Superclass::GetMTime(), this->GridSelection->GetMTime());
}

//------------------------------------------------------------------------------
int vtkRSOpenVDBReader::CanReadFile(const char* fileName)
{
  if (!fileName)
  {
    return 0;
  }
  rs::vdb::ScanResult scan;
  std::string error;
  return rs::vdb::ScanFile(fileName, scan, error) ? 1 : 0;
}

//------------------------------------------------------------------------------
int vtkRSOpenVDBReader::GetNumberOfGridArrays()
{
  return this->GridSelection->GetNumberOfArrays();
}

//------------------------------------------------------------------------------
const char* vtkRSOpenVDBReader::GetGridArrayName(int index)
{
  return this->GridSelection->GetArrayName(index);
}

//------------------------------------------------------------------------------
int vtkRSOpenVDBReader::GetGridArrayStatus(const char* name)
{
  return this->GridSelection->ArrayIsEnabled(name);
}

//------------------------------------------------------------------------------
void vtkRSOpenVDBReader::SetGridArrayStatus(const char* name, int status)
{
  if (status)
  {
    this->GridSelection->EnableArray(name);
  }
  else
  {
    this->GridSelection->DisableArray(name);
  }
}

//------------------------------------------------------------------------------
int vtkRSOpenVDBReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  Internals& impl = *this->Impl;
  impl.Error.clear();
  impl.Chosen = Plan();
  this->Stride = 1;
  this->Resampled = false;
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const int emptyExtent[6] = { 0, -1, 0, -1, 0, -1 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), emptyExtent, 6);

  auto fail = [&](const std::string& message)
  {
    impl.Error = message;
    impl.Chosen = Plan();
    return 1;
  };
  if (!this->FileName || !*this->FileName)
  {
    return fail("no FileName");
  }
  std::string error;
  if (!impl.File.Open(this->FileName, error))
  {
    return fail("cannot read '" + std::string(this->FileName) + "': " + error);
  }
  const std::vector<rs::vdb::GridSummary>& grids = impl.File.GetGrids();
  if (impl.ScannedFileName != this->FileName)
  {
    // A new file: list its grids, all enabled (the selection's MTime changes,
    // which is fine: this is the update that consumes it).
    this->GridSelection->RemoveAllArrays();
    for (const auto& g : grids)
    {
      if (g.Components > 0)
      {
        this->GridSelection->AddArray(g.Name.c_str(), true);
      }
    }
    impl.ScannedFileName = this->FileName;
  }
  for (int a = 0; a < 3; ++a)
  {
    if (!(this->Albedo[a] >= 0.0 && this->Albedo[a] <= 1.0))
    {
      return fail("Albedo must lie in [0, 1] on every channel");
    }
  }

  // The plan: enabled grids in file order, then the material's sources.
  Plan plan;
  for (std::size_t g = 0; g < grids.size(); ++g)
  {
    if (grids[g].Components > 0 && this->GridSelection->ArrayIsEnabled(grids[g].Name.c_str()))
    {
      plan.Output.push_back(static_cast<int>(plan.Load.size()));
      plan.Load.push_back(static_cast<int>(g));
    }
  }
  if (this->GenerateMaterial)
  {
    auto usable = [&](const char* name)
    {
      const int g = impl.File.FindGrid(name);
      return (g >= 0 && grids[g].Components > 0) ? g : -1;
    };
    const int ss = usable("sigma_s"), sa = usable("sigma_a"), n = usable("n");
    const int d = this->DensityGrid ? usable(this->DensityGrid) : -1;
    if (this->UseMaterialGrids && ss >= 0 && sa >= 0)
    {
      plan.SigmaS = PositionOf(plan.Load, ss);
      plan.SigmaA = PositionOf(plan.Load, sa);
    }
    else if (d >= 0)
    {
      if (grids[d].Components != 1)
      {
        return fail("the density grid '" + grids[d].Name + "' is not a scalar grid");
      }
      plan.Density = PositionOf(plan.Load, d);
    }
    else
    {
      vtkWarningMacro("no grid named '" << (this->DensityGrid ? this->DensityGrid : "")
                                        << "' (nor sigma_s and sigma_a): no material arrays");
    }
    if (this->UseMaterialGrids && n >= 0 && grids[n].Components == 1 &&
      (plan.SigmaS >= 0 || plan.Density >= 0))
    {
      plan.N = PositionOf(plan.Load, n);
    }
  }
  if (plan.Load.empty())
  {
    return fail("no supported grid enabled in '" + std::string(this->FileName) + "'");
  }
  if (!impl.File.Load(plan.Load, error))
  {
    return fail("cannot read '" + std::string(this->FileName) + "': " + error);
  }
  rs::vdb::LatticeRequest request;
  request.MaxVoxels = this->MaxVoxels;
  request.CoarsenToBudget = this->CoarsenToBudget;
  request.UseBounds = this->UseBounds;
  for (int a = 0; a < 3; ++a)
  {
    request.Dimensions[a] = this->Dimensions[a];
    request.Bounds[2 * a] = this->Bounds[2 * a];
    request.Bounds[2 * a + 1] = this->Bounds[2 * a + 1];
  }
  if (!impl.File.ComputeLattice(request, impl.Lattice, impl.Info, error))
  {
    return fail(error);
  }
  const rs::vdb::Lattice& l = impl.Lattice;
  if (l.NumberOfPoints() > this->MaxVoxels || l.Dimensions[0] > VTK_INT_MAX ||
    l.Dimensions[1] > VTK_INT_MAX || l.Dimensions[2] > VTK_INT_MAX)
  {
    return fail("internal error: the lattice exceeds MaxVoxels");
  }
  impl.Chosen = plan;
  this->Stride = impl.Info.Stride;
  this->Resampled = impl.Info.Resampled;
  const int extent[6] = { 0, static_cast<int>(l.Dimensions[0] - 1), 0,
    static_cast<int>(l.Dimensions[1] - 1), 0, static_cast<int>(l.Dimensions[2] - 1) };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  outInfo->Set(vtkDataObject::ORIGIN(), l.Origin, 3);
  outInfo->Set(vtkDataObject::SPACING(), l.Spacing, 3);
  return 1;
}

//------------------------------------------------------------------------------
int vtkRSOpenVDBReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkImageData* output = vtkImageData::GetData(outputVector);
  output->Initialize();
  Internals& impl = *this->Impl;
  if (!impl.Error.empty())
  {
    vtkErrorMacro(<< impl.Error);
    return 1;
  }
  const rs::vdb::Lattice& l = impl.Lattice;
  const vtkIdType n = static_cast<vtkIdType>(l.NumberOfPoints());
  const std::vector<rs::vdb::GridSummary>& grids = impl.File.GetGrids();
  const Plan& plan = impl.Chosen;

  // Sample every loaded grid once.
  std::vector<vtkSmartPointer<vtkFloatArray>> arrays(plan.Load.size());
  for (std::size_t i = 0; i < plan.Load.size(); ++i)
  {
    const rs::vdb::GridSummary& g = grids[plan.Load[i]];
    vtkNew<vtkFloatArray> a;
    a->SetName(g.Name.c_str());
    a->SetNumberOfComponents(g.Components);
    a->SetNumberOfTuples(n);
    std::string error;
    if (!impl.File.Sample(static_cast<int>(i), l, impl.Info, a->GetPointer(0), g.Components, error))
    {
      vtkErrorMacro("cannot sample grid '" << g.Name << "': " << error);
      return 1;
    }
    arrays[i] = a;
    this->UpdateProgress(0.8 * static_cast<double>(i + 1) / static_cast<double>(plan.Load.size()));
    if (this->CheckAbort())
    {
      return 1;
    }
  }

  vtkNew<vtkImageData> image;
  image->SetExtent(0, static_cast<int>(l.Dimensions[0] - 1), 0,
    static_cast<int>(l.Dimensions[1] - 1), 0, static_cast<int>(l.Dimensions[2] - 1));
  image->SetOrigin(l.Origin[0], l.Origin[1], l.Origin[2]);
  image->SetSpacing(l.Spacing[0], l.Spacing[1], l.Spacing[2]);
  vtkPointData* pd = image->GetPointData();
  for (int i : plan.Output)
  {
    pd->AddArray(arrays[i]);
  }

  // Material arrays, 3 components for sigma_s and sigma_a.
  auto rgb = [&](const char* name, vtkFloatArray* source)
  {
    if (source->GetNumberOfComponents() == 3)
    {
      vtkNew<vtkFloatArray> copy;
      copy->DeepCopy(source);
      copy->SetName(name);
      pd->AddArray(copy);
      return;
    }
    vtkNew<vtkFloatArray> a;
    a->SetName(name);
    a->SetNumberOfComponents(3);
    a->SetNumberOfTuples(n);
    const float* s = source->GetPointer(0);
    float* d = a->GetPointer(0);
    for (vtkIdType p = 0; p < n; ++p)
    {
      d[3 * p] = d[3 * p + 1] = d[3 * p + 2] = s[p];
    }
    pd->AddArray(a);
  };
  if (plan.SigmaS >= 0 && plan.SigmaA >= 0)
  {
    rgb("sigma_s", arrays[plan.SigmaS]);
    rgb("sigma_a", arrays[plan.SigmaA]);
  }
  else if (plan.Density >= 0)
  {
    vtkNew<vtkFloatArray> ss, sa;
    ss->SetName("sigma_s");
    sa->SetName("sigma_a");
    for (vtkFloatArray* a : { ss.GetPointer(), sa.GetPointer() })
    {
      a->SetNumberOfComponents(3);
      a->SetNumberOfTuples(n);
    }
    const float* density = arrays[plan.Density]->GetPointer(0);
    float* pss = ss->GetPointer(0);
    float* psa = sa->GetPointer(0);
    const vtkIdType chunk = 1 << 20;
    for (vtkIdType p0 = 0; p0 < n; p0 += chunk)
    {
      const vtkIdType p1 = std::min(n, p0 + chunk);
      for (vtkIdType p = p0; p < p1; ++p)
      {
        const double d = density[p] > 0.0f ? static_cast<double>(density[p]) : 0.0;
        const double sigmaT = this->ExtinctionScale * d;
        for (int c = 0; c < 3; ++c)
        {
          pss[3 * p + c] = static_cast<float>(this->Albedo[c] * sigmaT);
          psa[3 * p + c] = static_cast<float>((1.0 - this->Albedo[c]) * sigmaT);
        }
      }
      this->UpdateProgress(0.8 + 0.2 * static_cast<double>(p1) / static_cast<double>(n));
      if (this->CheckAbort())
      {
        return 1;
      }
    }
    pd->AddArray(ss);
    pd->AddArray(sa);
  }
  if (plan.SigmaS >= 0 || plan.Density >= 0)
  {
    vtkNew<vtkFloatArray> index;
    index->SetName("n");
    index->SetNumberOfTuples(n);
    float* pn = index->GetPointer(0);
    if (plan.N >= 0)
    {
      const float* s = arrays[plan.N]->GetPointer(0);
      std::copy(s, s + n, pn);
    }
    else if (plan.Density >= 0)
    {
      const float* density = arrays[plan.Density]->GetPointer(0);
      for (vtkIdType p = 0; p < n; ++p)
      {
        const double d = density[p] > 0.0f ? std::min(1.0, static_cast<double>(density[p])) : 0.0;
        pn[p] = static_cast<float>(1.0 + (this->RefractiveIndex - 1.0) * d);
      }
    }
    else
    {
      std::fill(pn, pn + n, 1.0f);
    }
    pd->AddArray(index);
  }
  if (pd->GetNumberOfArrays() > 0)
  {
    pd->SetActiveScalars(pd->GetArrayName(0));
  }
  output->ShallowCopy(image);
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkRSOpenVDBReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "GridSelection:\n";
  this->GridSelection->PrintSelf(os, indent.GetNextIndent());
  os << indent << "MaxVoxels: " << this->MaxVoxels << "\n";
  os << indent << "CoarsenToBudget: " << this->CoarsenToBudget << "\n";
  os << indent << "Dimensions: " << this->Dimensions[0] << " " << this->Dimensions[1] << " "
     << this->Dimensions[2] << "\n";
  os << indent << "UseBounds: " << this->UseBounds << "\n";
  os << indent << "Bounds:";
  for (double b : this->Bounds)
  {
    os << " " << b;
  }
  os << "\n";
  os << indent << "GenerateMaterial: " << this->GenerateMaterial << "\n";
  os << indent << "UseMaterialGrids: " << this->UseMaterialGrids << "\n";
  os << indent << "DensityGrid: " << (this->DensityGrid ? this->DensityGrid : "(none)") << "\n";
  os << indent << "ExtinctionScale: " << this->ExtinctionScale << "\n";
  os << indent << "Albedo: " << this->Albedo[0] << " " << this->Albedo[1] << " " << this->Albedo[2]
     << "\n";
  os << indent << "RefractiveIndex: " << this->RefractiveIndex << "\n";
  os << indent << "Stride: " << this->Stride << "\n";
  os << indent << "Resampled: " << this->Resampled << "\n";
}
