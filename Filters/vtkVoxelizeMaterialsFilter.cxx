#include "vtkVoxelizeMaterialsFilter.h"

#include "vtkCellArray.h"
#include "vtkCleanPolyData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMatrix3x3.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTriangleFilter.h"

#include "rsVoxelize.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkVoxelizeMaterialsFilter);

namespace
{
/**
 * Reads the one-tuple field array `name` into `values` (`comps` of them; a
 * 1-component array fills all). Returns false with `error` set when the
 * array exists but is unsuitable; leaves `values` alone when it is absent.
 */
bool ReadField(vtkFieldData* fd, const char* name, int comps, double* values, std::string& error)
{
  vtkAbstractArray* abstract = fd ? fd->GetAbstractArray(name) : nullptr;
  if (!abstract)
  {
    return true;
  }
  vtkDataArray* array = vtkDataArray::SafeDownCast(abstract);
  const int nc = array ? array->GetNumberOfComponents() : 0;
  if (!array || array->GetNumberOfTuples() < 1 || !(nc == comps || nc == 1))
  {
    error = std::string("its field-data array '") + name + "' must be numeric with " +
      std::to_string(comps) + (comps > 1 ? " (or 1)" : "") + " components and a tuple";
    return false;
  }
  for (int c = 0; c < comps; ++c)
  {
    values[c] = array->GetComponent(0, nc == 1 ? 0 : c);
  }
  return true;
}

/** The material of a mesh from its field data (vtkAssignMaterialFilter's arrays). */
bool ReadMaterial(vtkFieldData* fd, rs::VoxelMaterial& m, std::string& error)
{
  double noise[4] = { m.NoiseAmplitude, m.NoiseScale, static_cast<double>(m.NoiseOctaves),
    static_cast<double>(m.NoiseSeed) };
  double texture = m.UseTexture ? 1.0 : 0.0;
  if (!ReadField(fd, "sigma_s", 3, m.Scattering, error) ||
    !ReadField(fd, "sigma_a", 3, m.Absorption, error) || !ReadField(fd, "n", 1, &m.Index, error) ||
    !ReadField(fd, "density_noise", 4, noise, error) ||
    !ReadField(fd, "density_texture", 1, &texture, error))
  {
    return false;
  }
  if (!std::isfinite(noise[2]) || !std::isfinite(noise[3]) || noise[3] < 0.0 ||
    noise[3] > 4294967295.0)
  {
    error = "its density_noise octaves or seed are invalid";
    return false;
  }
  m.NoiseAmplitude = noise[0];
  m.NoiseScale = noise[1];
  m.NoiseOctaves = static_cast<int>(std::clamp(noise[2], -1.0, 1000.0));
  m.NoiseSeed = static_cast<std::uint32_t>(noise[3]);
  m.UseTexture = texture != 0.0;
  return true;
}
}

//------------------------------------------------------------------------------
vtkVoxelizeMaterialsFilter::vtkVoxelizeMaterialsFilter()
  : Margin(0.05)
  , SamplesPerAxis(4)
  , TextureArrayName(nullptr)
{
  this->SetNumberOfInputPorts(2);
  for (int a = 0; a < 3; ++a)
  {
    this->Dimensions[a] = 64;
    this->Bounds[2 * a] = 0.0;
    this->Bounds[2 * a + 1] = -1.0;
  }
}

//------------------------------------------------------------------------------
vtkVoxelizeMaterialsFilter::~vtkVoxelizeMaterialsFilter()
{
  this->SetTextureArrayName(nullptr);
}

//------------------------------------------------------------------------------
int vtkVoxelizeMaterialsFilter::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
    info->Set(vtkAlgorithm::INPUT_IS_REPEATABLE(), 1);
  }
  else
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkVoxelizeMaterialsFilter::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  int extent[6];
  for (int a = 0; a < 3; ++a)
  {
    extent[2 * a] = 0;
    extent[2 * a + 1] = std::clamp(this->Dimensions[a], 2, 2048) - 1;
  }
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  // The origin and spacing depend on the inputs' bounds unless Bounds are set;
  // RequestData sets them on the output itself.
  double origin[3] = { 0.0, 0.0, 0.0 }, spacing[3] = { 1.0, 1.0, 1.0 };
  const double* b = this->Bounds;
  if (b[0] < b[1] && b[2] < b[3] && b[4] < b[5])
  {
    for (int a = 0; a < 3; ++a)
    {
      origin[a] = b[2 * a];
      spacing[a] = (b[2 * a + 1] - b[2 * a]) / extent[2 * a + 1];
    }
  }
  outInfo->Set(vtkDataObject::ORIGIN(), origin, 3);
  outInfo->Set(vtkDataObject::SPACING(), spacing, 3);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_FLOAT, 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkVoxelizeMaterialsFilter::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // The whole texture, whatever extent is asked of the output.
  if (vtkInformation* texInfo = inputVector[1]->GetInformationObject(0))
  {
    if (texInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
    {
      texInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
        texInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
    }
  }
  return 1;
}

namespace
{
/**
 * Mesh `i` of the inputs as triangles with its material: cleaned (coincident
 * points merged), triangulated, checked closed; grows `ub` by its bounds.
 * Returns the error, empty on success.
 */
std::string MeshOf(vtkPolyData* input, int i, rs::VoxelMesh& mesh, double ub[6])
{
  const std::string which = "Input mesh " + std::to_string(i);
  if (!input || input->GetNumberOfPolys() + input->GetNumberOfStrips() == 0)
  {
    return which + " has no polygons: each input must be a closed surface.";
  }
  std::string error;
  if (!ReadMaterial(input->GetFieldData(), mesh.Material, error))
  {
    return which + ": " + error + ".";
  }
  vtkNew<vtkPolyData> copy;
  copy->ShallowCopy(input);
  vtkNew<vtkCleanPolyData> clean;
  clean->SetInputData(copy);
  clean->ToleranceIsAbsoluteOn();
  clean->SetAbsoluteTolerance(1e-6 * input->GetLength());
  clean->ConvertPolysToLinesOn();
  clean->ConvertStripsToPolysOn();
  clean->PointMergingOn();
  vtkNew<vtkTriangleFilter> triangulate;
  triangulate->SetInputConnection(clean->GetOutputPort());
  triangulate->PassVertsOff();
  triangulate->PassLinesOff();
  triangulate->Update();
  vtkPolyData* tri = triangulate->GetOutput();
  const vtkIdType np = tri->GetNumberOfPoints();
  mesh.Points.resize(3 * static_cast<std::size_t>(np));
  for (vtkIdType p = 0; p < np; ++p)
  {
    tri->GetPoint(p, &mesh.Points[3 * p]);
  }
  vtkCellArray* polys = tri->GetPolys();
  mesh.Triangles.reserve(3 * static_cast<std::size_t>(polys->GetNumberOfCells()));
  vtkIdType npts;
  const vtkIdType* ids;
  for (polys->InitTraversal(); polys->GetNextCell(npts, ids);)
  {
    if (npts != 3)
    {
      continue; // the triangle filter leaves none
    }
    for (int c = 0; c < 3; ++c)
    {
      mesh.Triangles.push_back(ids[c]);
    }
  }
  const std::string defect = rs::CheckClosedMesh(mesh);
  if (!defect.empty())
  {
    return which + " is not a closed surface: " + defect +
      ". Voxelize Materials needs closed, consistently oriented 2-manifold meshes (every edge "
      "shared by two triangles).";
  }
  double b[6];
  tri->GetBounds(b);
  for (int a = 0; a < 3; ++a)
  {
    ub[2 * a] = std::min(ub[2 * a], b[2 * a]);
    ub[2 * a + 1] = std::max(ub[2 * a + 1], b[2 * a + 1]);
  }
  return std::string();
}

/**
 * The output grid: `dims` points over the bounds `b`, or, when `b` is empty
 * (min > max on an axis), over the meshes' bounds `ub` grown by `margin`
 * times their largest extent. Returns the error, empty on success.
 */
std::string GridOf(
  const double b[6], double margin, const int dims[3], const double ub[6], rs::VoxelGrid& grid)
{
  double bounds[6];
  const bool automatic = !(b[0] <= b[1] && b[2] <= b[3] && b[4] <= b[5]);
  if (automatic)
  {
    const double extent = std::max({ ub[1] - ub[0], ub[3] - ub[2], ub[5] - ub[4] });
    if (!(extent > 0.0) || !std::isfinite(extent))
    {
      return "The input meshes have empty or non-finite bounds.";
    }
    for (int a = 0; a < 3; ++a)
    {
      bounds[2 * a] = ub[2 * a] - margin * extent;
      bounds[2 * a + 1] = ub[2 * a + 1] + margin * extent;
    }
  }
  else
  {
    for (int a = 0; a < 3; ++a)
    {
      if (!(b[2 * a] < b[2 * a + 1]) || !std::isfinite(b[2 * a]) || !std::isfinite(b[2 * a + 1]))
      {
        std::ostringstream os;
        os << "Bounds must be finite with min < max on every axis (got (" << b[0] << ", " << b[1]
           << ", " << b[2] << ", " << b[3] << ", " << b[4] << ", " << b[5]
           << ")); set min > max on an axis for automatic bounds.";
        return os.str();
      }
      bounds[2 * a] = b[2 * a];
      bounds[2 * a + 1] = b[2 * a + 1];
    }
  }
  for (int a = 0; a < 3; ++a)
  {
    grid.Dimensions[a] = dims[a];
    grid.Origin[a] = bounds[2 * a];
    grid.Spacing[a] = (bounds[2 * a + 1] - bounds[2 * a]) / (dims[a] - 1);
  }
  return std::string();
}

/**
 * The volumetric texture from `image`'s array `name` (null or empty: the
 * active scalars, else the first array). Returns the error, empty on success.
 */
std::string TextureOf(vtkImageData* image, const char* name, rs::VoxelTexture& texture)
{
  if (!image || image->GetNumberOfPoints() < 1)
  {
    return "The texture input is not a non-empty vtkImageData.";
  }
  if (!image->GetDirectionMatrix()->IsIdentity())
  {
    return "The texture has a non-identity direction matrix, which is not supported.";
  }
  const bool named = name && *name;
  vtkDataArray* array = named ? image->GetPointData()->GetArray(name) : nullptr;
  if (!named)
  {
    array = image->GetPointData()->GetScalars();
    if (!array && image->GetPointData()->GetNumberOfArrays() > 0)
    {
      array = image->GetPointData()->GetArray(0);
    }
  }
  if (!array || array->GetNumberOfTuples() != image->GetNumberOfPoints())
  {
    return std::string("The texture has no numeric point array '") +
      (named ? name : "(active scalars)") + "'.";
  }
  int ext[6];
  image->GetExtent(ext);
  double origin[3], spacing[3];
  image->GetOrigin(origin);
  image->GetSpacing(spacing);
  for (int a = 0; a < 3; ++a)
  {
    texture.Dimensions[a] = ext[2 * a + 1] - ext[2 * a] + 1;
    texture.Spacing[a] = std::abs(spacing[a]) > 0.0 ? spacing[a] : 1.0;
    texture.Origin[a] = origin[a] + ext[2 * a] * spacing[a];
  }
  const vtkIdType n = array->GetNumberOfTuples();
  texture.Values.resize(static_cast<std::size_t>(n));
  for (vtkIdType p = 0; p < n; ++p)
  {
    texture.Values[p] = static_cast<float>(array->GetComponent(p, 0));
  }
  return std::string();
}

/** The voxelized volume on `grid` as `output`'s point arrays. */
void WriteVolume(const rs::VoxelGrid& grid, const rs::VoxelVolume& volume, vtkImageData* output)
{
  output->SetExtent(
    0, grid.Dimensions[0] - 1, 0, grid.Dimensions[1] - 1, 0, grid.Dimensions[2] - 1);
  output->SetOrigin(grid.Origin);
  output->SetSpacing(grid.Spacing);
  const vtkIdType np = output->GetNumberOfPoints();
  auto addArray = [&](const char* name, int comps, const std::vector<float>& values)
  {
    vtkNew<vtkFloatArray> array;
    array->SetName(name);
    array->SetNumberOfComponents(comps);
    array->SetNumberOfTuples(np);
    std::copy(values.begin(), values.end(), array->GetPointer(0));
    output->GetPointData()->AddArray(array);
  };
  addArray("occupancy", 1, volume.Occupancy);
  addArray("sigma_s", 3, volume.Scattering);
  addArray("sigma_a", 3, volume.Absorption);
  addArray("n", 1, volume.Index);
  output->GetPointData()->SetActiveScalars("occupancy");
}
}

//------------------------------------------------------------------------------
int vtkVoxelizeMaterialsFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  if (!output)
  {
    return 1;
  }
  output->Initialize();
  // VTK 9.2's pipeline leaves AbortExecute set after an abort; without this
  // every later execution would abort too.
  this->SetAbortExecute(0);

  const int nInputs = inputVector[0]->GetNumberOfInformationObjects();
  if (nInputs < 1)
  {
    vtkErrorMacro("No input mesh: connect one or more closed vtkPolyData meshes.");
    return 1;
  }
  for (int a = 0; a < 3; ++a)
  {
    if (this->Dimensions[a] < 2 || this->Dimensions[a] > 2048)
    {
      vtkErrorMacro("Dimensions must be in [2, 2048] along each axis (got "
        << this->Dimensions[0] << ", " << this->Dimensions[1] << ", " << this->Dimensions[2]
        << ").");
      return 1;
    }
  }

  // Meshes (triangulated, with their materials), the grid, the texture.
  std::vector<rs::VoxelMesh> meshes(nInputs);
  double ub[6] = { VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, VTK_DOUBLE_MAX,
    -VTK_DOUBLE_MAX };
  std::string error;
  for (int i = 0; i < nInputs && error.empty(); ++i)
  {
    error = MeshOf(vtkPolyData::GetData(inputVector[0], i), i, meshes[i], ub);
  }
  rs::VoxelGrid grid;
  if (error.empty())
  {
    error = GridOf(this->Bounds, this->Margin, this->Dimensions, ub, grid);
  }
  rs::VoxelTexture texture;
  const bool haveTexture = inputVector[1]->GetNumberOfInformationObjects() > 0;
  if (error.empty() && haveTexture)
  {
    error = TextureOf(vtkImageData::GetData(inputVector[1], 0), this->TextureArrayName, texture);
  }
  if (!error.empty())
  {
    vtkErrorMacro(<< error);
    return 1;
  }

  rs::VoxelVolume volume;
  const bool ok = rs::VoxelizeMeshes(meshes, grid, haveTexture ? &texture : nullptr,
    this->SamplesPerAxis, volume, error,
    [this](double fraction)
    {
      this->UpdateProgress(fraction);
      return this->CheckAbort();
    });
  if (!ok)
  {
    if (error != "aborted")
    {
      vtkErrorMacro("Voxelize Materials: " << error << ".");
    }
    return 1;
  }
  WriteVolume(grid, volume, output);
  return 1;
}

//------------------------------------------------------------------------------
void vtkVoxelizeMaterialsFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Dimensions: (" << this->Dimensions[0] << ", " << this->Dimensions[1] << ", "
     << this->Dimensions[2] << ")\n";
  os << indent << "Bounds: (" << this->Bounds[0] << ", " << this->Bounds[1] << ", "
     << this->Bounds[2] << ", " << this->Bounds[3] << ", " << this->Bounds[4] << ", "
     << this->Bounds[5] << ")\n";
  os << indent << "Margin: " << this->Margin << "\n";
  os << indent << "SamplesPerAxis: " << this->SamplesPerAxis << "\n";
  os << indent
     << "TextureArrayName: " << (this->TextureArrayName ? this->TextureArrayName : "(none)")
     << "\n";
}
