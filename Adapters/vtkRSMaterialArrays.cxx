#include "vtkRSMaterialArrays.h"

#include "vtkAbstractArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"

#include <algorithm>
#include <sstream>

vtkStandardNewMacro(vtkRSMaterialArrays);

//------------------------------------------------------------------------------
vtkRSMaterialArrays::vtkRSMaterialArrays() = default;

//------------------------------------------------------------------------------
vtkRSMaterialArrays::~vtkRSMaterialArrays() = default;

//------------------------------------------------------------------------------
std::string vtkRSMaterialArrays::ArrayNames(vtkImageData* image)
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

//------------------------------------------------------------------------------
rs::Grid vtkRSMaterialArrays::GridOf(vtkImageData* image)
{
  rs::Grid grid;
  int dims[3], extent[6];
  double origin[3], spacing[3];
  image->GetDimensions(dims);
  image->GetExtent(extent);
  image->GetOrigin(origin);
  image->GetSpacing(spacing);
  for (int a = 0; a < 3; ++a)
  {
    grid.dims[a] = dims[a];
    // The first point of the extent, in world coordinates.
    grid.origin[a] = origin[a] + extent[2 * a] * spacing[a];
    grid.spacing[a] = spacing[a];
  }
  return grid;
}

//------------------------------------------------------------------------------
bool vtkRSMaterialArrays::ReadPointArray(vtkImageData* image, const char* name, const char* role,
  int comps, std::vector<float>& out, std::string& error, bool* missing)
{
  if (missing)
  {
    *missing = false;
  }
  vtkAbstractArray* abstract = image->GetPointData()->GetAbstractArray(name);
  bool cells = false;
  if (!abstract)
  {
    abstract = image->GetCellData()->GetAbstractArray(name);
    cells = abstract != nullptr;
  }
  if (!abstract)
  {
    if (missing)
    {
      *missing = true;
    }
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
  const vtkIdType nCells = static_cast<vtkIdType>(std::max(dims[0] - 1, 0)) *
    std::max(dims[1] - 1, 0) * std::max(dims[2] - 1, 0);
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
  rs::CellsToPoints(
    { { dims[0], dims[1], dims[2] } }, comps,
    [&](std::size_t id, int c)
    { return array->GetComponent(static_cast<vtkIdType>(id), nc == 1 ? 0 : c); },
    out);
  return true;
}

//------------------------------------------------------------------------------
void vtkRSMaterialArrays::Clear()
{
  this->Grid = rs::Grid();
  for (std::vector<float>& v : this->Values)
  {
    v.clear();
  }
  for (std::string& name : this->Found)
  {
    name.clear();
  }
}

//------------------------------------------------------------------------------
bool vtkRSMaterialArrays::Read(vtkImageData* image, const rs::MaterialArrayNames& names)
{
  this->LastError.clear();
  this->Clear();
  if (!image)
  {
    this->LastError = "the input must be a vtkImageData";
    return false;
  }
  int dims[3];
  image->GetDimensions(dims);
  if (dims[0] < 2 || dims[1] < 2 || dims[2] < 2)
  {
    this->LastError = "the input must be a 3D image with at least 2 points along each axis";
    return false;
  }
  for (const rs::MaterialFieldInfo& f : rs::MaterialFields)
  {
    const int k = Slot(f.field);
    const std::string& name = names[k];
    bool missing = name.empty();
    if (missing && f.required)
    {
      this->LastError = std::string("the ") + f.role + " array must be named";
    }
    else if (!missing &&
      ReadPointArray(
        image, name.c_str(), f.role, f.components, this->Values[k], this->LastError, &missing))
    {
      this->Found[k] = name;
      continue;
    }
    else if (missing && !f.required)
    {
      // An optional field without its array: its neutral value applies.
      this->LastError.clear();
      this->Values[k].clear();
      continue;
    }
    this->Clear();
    return false;
  }
  this->Grid = GridOf(image);
  return true;
}

//------------------------------------------------------------------------------
rs::MaterialVolume vtkRSMaterialArrays::GetMaterial() const
{
  rs::MaterialVolume material;
  material.grid = this->Grid;
  for (const rs::MaterialFieldInfo& f : rs::MaterialFields)
  {
    const std::vector<float>& v = this->Values[Slot(f.field)];
    material.*f.values = v.empty() ? nullptr : v.data();
  }
  return material;
}

//------------------------------------------------------------------------------
void vtkRSMaterialArrays::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Dimensions: " << this->Grid.dims[0] << " x " << this->Grid.dims[1] << " x "
     << this->Grid.dims[2] << "\n";
  for (const rs::MaterialFieldInfo& f : rs::MaterialFields)
  {
    const std::string& name = this->Found[Slot(f.field)];
    os << indent << f.role << ": " << (name.empty() ? "(none)" : "'" + name + "'") << "\n";
  }
  os << indent << "LastError: " << (this->LastError.empty() ? "(none)" : this->LastError) << "\n";
}
