// vtkRSMaterialArrays: arrays of any numeric type, point or cell data,
// 1-component arrays spread over RGB, the optional index, and clear errors
// for missing or unsuitable arrays, with the input left as it was.
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkRSMaterialArrays.h"
#include "vtkShortArray.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>
#include <cstdio>
#include <string>

namespace
{
int failures = 0;

void Check(bool ok, const char* what)
{
  std::printf("%s %s\n", ok ? "ok  " : "FAIL", what);
  failures += ok ? 0 : 1;
}

bool Contains(const std::string& s, const char* part)
{
  return s.find(part) != std::string::npos;
}

template<typename Array>
void AddArray(vtkDataSetAttributes* dsa, const char* name, int comps, vtkIdType n, double scale)
{
  vtkNew<Array> a;
  a->SetName(name);
  a->SetNumberOfComponents(comps);
  a->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    for (int c = 0; c < comps; ++c)
    {
      a->SetComponent(i, c, scale * static_cast<double>((i + c) % 5));
    }
  }
  dsa->AddArray(a);
}

vtkNew<vtkImageData> MakeImage()
{
  vtkNew<vtkImageData> image;
  image->SetExtent(2, 5, 0, 3, 1, 4); // 4 x 4 x 4 points, not starting at 0
  image->SetOrigin(1.0, -2.0, 0.5);
  image->SetSpacing(0.5, 0.25, 2.0);
  return image;
}
}

int TestRSMaterialArrays(int, char*[])
{
  // Integer and double point arrays; a grey (1-component) array fills RGB.
  {
    vtkNew<vtkImageData> image = MakeImage();
    const vtkIdType np = image->GetNumberOfPoints();
    AddArray<vtkUnsignedCharArray>(image->GetPointData(), "s", 1, np, 1.0);
    AddArray<vtkShortArray>(image->GetPointData(), "a", 3, np, 2.0);
    AddArray<vtkDoubleArray>(image->GetPointData(), "n", 1, np, 0.0);
    const vtkMTimeType before = image->GetMTime();
    vtkNew<vtkRSMaterialArrays> reader;
    const bool ok = reader->Read(image, { "s", "a", "n" });
    Check(ok && reader->GetLastError().empty(), "any-type point arrays are read");
    Check(image->GetMTime() == before, "the image is not modified");
    const rs::MaterialVolume m = reader->GetMaterial();
    Check(m.grid.dims[0] == 4 && m.grid.dims[1] == 4 && m.grid.dims[2] == 4, "grid dimensions");
    Check(m.grid.origin.x == 1.0 + 2 * 0.5 && m.grid.origin.y == -2.0 &&
        m.grid.origin.z == 0.5 + 1 * 2.0,
      "grid origin is the extent's first point");
    Check(m.grid.spacing.z == 2.0, "grid spacing");
    bool grey = true, rgb = true;
    for (vtkIdType i = 0; i < np; ++i)
    {
      for (int c = 0; c < 3; ++c)
      {
        grey = grey && m.sigma_s[3 * i + c] == static_cast<float>(i % 5);
        rgb = rgb && m.sigma_a[3 * i + c] == static_cast<float>(2 * ((i + c) % 5));
      }
    }
    Check(grey, "a 1-component unsigned char array fills the three channels");
    Check(rgb, "a 3-component short array keeps its channels");
    Check(reader->GetHasField(rs::MaterialField::N) && m.n != nullptr && m.n[3] == 0.0f,
      "the index array is read");
  }

  // Cell data is averaged to the points.
  {
    vtkNew<vtkImageData> image;
    image->SetDimensions(3, 2, 2); // 2 cells along x
    vtkNew<vtkIntArray> s;
    s->SetName("sigma_s");
    s->InsertNextValue(2);
    s->InsertNextValue(4);
    image->GetCellData()->AddArray(s);
    AddArray<vtkDoubleArray>(image->GetPointData(), "sigma_a", 3, image->GetNumberOfPoints(), 1.0);
    vtkNew<vtkRSMaterialArrays> reader;
    const bool ok = reader->Read(image, { "sigma_s", "sigma_a", "n" });
    const rs::MaterialVolume m = reader->GetMaterial();
    Check(ok && !reader->GetHasField(rs::MaterialField::N) && m.n == nullptr,
      "an absent index array means n = 1");
    Check(ok && m.sigma_s[0] == 2.0f && m.sigma_s[3 * 1] == 3.0f && m.sigma_s[3 * 2] == 4.0f,
      "cell data averaged to the points (2, mean 3, 4)");
  }

  // Errors: missing, non-numeric, wrong components or tuples, not 3D.
  {
    vtkNew<vtkImageData> image = MakeImage();
    const vtkIdType np = image->GetNumberOfPoints();
    AddArray<vtkDoubleArray>(image->GetPointData(), "s", 3, np, 1.0);
    AddArray<vtkDoubleArray>(image->GetPointData(), "two", 2, np, 1.0);
    AddArray<vtkDoubleArray>(image->GetPointData(), "short", 3, np - 1, 1.0);
    AddArray<vtkDoubleArray>(image->GetPointData(), "rgb", 3, np, 1.0);
    vtkNew<vtkStringArray> str;
    str->SetName("text");
    str->SetNumberOfValues(np);
    image->GetPointData()->AddArray(str);
    vtkNew<vtkRSMaterialArrays> reader;
    Check(!reader->Read(image, { "s", "absent", "" }) &&
        Contains(reader->GetLastError(), "'absent' is not in the input") &&
        Contains(reader->GetLastError(), "'s'") && reader->GetMaterial().sigma_s == nullptr,
      "a missing array is refused, naming the arrays present");
    Check(
      !reader->Read(image, { "s", "text", "" }) && Contains(reader->GetLastError(), "not numeric"),
      "a string array is refused");
    Check(
      !reader->Read(image, { "two", "s", "" }) && Contains(reader->GetLastError(), "2 components"),
      "a 2-component array is refused");
    Check(!reader->Read(image, { "short", "s", "" }) && Contains(reader->GetLastError(), "tuples"),
      "a wrong number of tuples is refused");
    Check(!reader->Read(image, { "s", "s", "rgb" }) &&
        Contains(reader->GetLastError(), "RefractiveIndex (n)"),
      "a 3-component index is refused");
    Check(!reader->Read(image, { "s", "", "" }) && Contains(reader->GetLastError(), "named"),
      "an unnamed absorption array is refused");
    vtkNew<vtkImageData> flat;
    flat->SetDimensions(4, 4, 1);
    Check(!reader->Read(flat, { "s", "s", "" }) && Contains(reader->GetLastError(), "3D"),
      "a 2D image is refused");
    Check(!reader->Read(nullptr, { "s", "s", "" }), "no image is refused");
    std::string error;
    bool missing = false;
    std::vector<float> out;
    Check(
      !vtkRSMaterialArrays::ReadPointArray(image, "none", "Irradiance", 3, out, error, &missing) &&
        missing,
      "ReadPointArray tells a missing array apart");
  }
  return failures == 0 ? 0 : 1;
}
