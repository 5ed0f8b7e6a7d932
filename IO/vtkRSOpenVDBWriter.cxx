#include "vtkRSOpenVDBWriter.h"

#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkMatrix3x3.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"

#include "rsOpenVDBFile.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkRSOpenVDBWriter);

//------------------------------------------------------------------------------
vtkRSOpenVDBWriter::vtkRSOpenVDBWriter() = default;

//------------------------------------------------------------------------------
vtkRSOpenVDBWriter::~vtkRSOpenVDBWriter()
{
  this->SetFileName(nullptr);
}

//------------------------------------------------------------------------------
void vtkRSOpenVDBWriter::AddArrayName(const char* name)
{
  if (name)
  {
    this->ArrayNames.emplace_back(name);
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkRSOpenVDBWriter::ClearArrayNames()
{
  if (!this->ArrayNames.empty())
  {
    this->ArrayNames.clear();
    this->Modified();
  }
}

//------------------------------------------------------------------------------
vtkImageData* vtkRSOpenVDBWriter::GetInput()
{
  return vtkImageData::SafeDownCast(this->Superclass::GetInput());
}

//------------------------------------------------------------------------------
int vtkRSOpenVDBWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

//------------------------------------------------------------------------------
void vtkRSOpenVDBWriter::WriteData()
{
  this->Succeeded = false;
  vtkImageData* input = this->GetInput();
  if (!input)
  {
    vtkErrorMacro("no input image");
    return;
  }
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro("no FileName");
    return;
  }
  int extent[6];
  input->GetExtent(extent);
  if (extent[1] < extent[0] || extent[3] < extent[2] || extent[5] < extent[4])
  {
    vtkErrorMacro("the input image is empty");
    return;
  }
  if (!input->GetDirectionMatrix()->IsIdentity())
  {
    vtkErrorMacro("a non-identity direction matrix is not supported");
    return;
  }
  double spacing[3];
  input->GetSpacing(spacing);
  for (double h : spacing)
  {
    if (!(h > 0.0) || !std::isfinite(h))
    {
      vtkErrorMacro("the spacing must be positive and finite");
      return;
    }
  }
  rs::vdb::Lattice lattice;
  input->GetOrigin(lattice.Origin);
  for (int a = 0; a < 3; ++a)
  {
    lattice.Spacing[a] = spacing[a];
    lattice.Dimensions[a] = extent[2 * a + 1] - extent[2 * a] + 1;
  }
  // Point (extent index e) lies at origin + e * spacing: the VDB index is e.
  const int offset[3] = { extent[0], extent[2], extent[4] };
  const vtkIdType n = input->GetNumberOfPoints();

  vtkPointData* pd = input->GetPointData();
  std::vector<vtkSmartPointer<vtkFloatArray>> keep;
  std::vector<rs::vdb::OutputGrid> grids;
  for (int i = 0; i < pd->GetNumberOfArrays(); ++i)
  {
    vtkDataArray* a = pd->GetArray(i);
    if (!a || !a->GetName())
    {
      continue;
    }
    if (!this->ArrayNames.empty() &&
      std::find(this->ArrayNames.begin(), this->ArrayNames.end(), a->GetName()) ==
        this->ArrayNames.end())
    {
      continue;
    }
    const int nc = a->GetNumberOfComponents();
    if ((nc != 1 && nc != 3) || a->GetNumberOfTuples() != n)
    {
      vtkWarningMacro("skipping array '" << a->GetName() << "' (" << nc
                                         << " components; only 1 or 3 are written)");
      continue;
    }
    vtkSmartPointer<vtkFloatArray> f = vtkFloatArray::SafeDownCast(a);
    if (!f)
    {
      f = vtkSmartPointer<vtkFloatArray>::New();
      f->DeepCopy(a);
    }
    keep.push_back(f);
    rs::vdb::OutputGrid g;
    g.Name = a->GetName();
    g.Components = nc;
    g.Values = f->GetPointer(0);
    grids.push_back(g);
  }
  if (grids.empty())
  {
    vtkErrorMacro("no point array with 1 or 3 components to write");
    return;
  }
  std::string error;
  if (!rs::vdb::WriteFile(this->FileName, lattice, offset, grids, this->Tolerance, error))
  {
    vtkErrorMacro("cannot write '" << this->FileName << "': " << error);
    return;
  }
  this->Succeeded = true;
}

//------------------------------------------------------------------------------
void vtkRSOpenVDBWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "Tolerance: " << this->Tolerance << "\n";
  os << indent << "ArrayNames:";
  for (const auto& name : this->ArrayNames)
  {
    os << " " << name;
  }
  os << (this->ArrayNames.empty() ? " (all)\n" : "\n");
  os << indent << "Succeeded: " << this->Succeeded << "\n";
}
