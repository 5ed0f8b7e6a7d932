// CheckerSize 0 (the default) selects 1/8 of the largest extent of the
// volume's bounds (rs::AutoCheckerSize): on two volumes of different size
// and shape, the automatic checkerboard's image is the same, pixel for
// pixel, as the one with that size given explicitly, and differs from the
// images with twice that size and without checkers. Changing only the
// checkers reuses the irradiance.
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkRefractiveScatteringFilter.h"
#include "vtkUnsignedCharArray.h"

#include "rsTestUtilities.h"

#include <algorithm>
#include <cstdio>
#include <vector>

namespace
{
int failures = 0;

void Check(bool ok, const char* what)
{
  std::printf("%s %s\n", ok ? "ok  " : "FAIL", what);
  failures += ok ? 0 : 1;
}

/** The Color image of port 1 with the given checkerboard settings. */
std::vector<unsigned char> Render(vtkRefractiveScatteringFilter* f, bool checkers, double size)
{
  f->SetCheckerboard(checkers);
  f->SetCheckerSize(size);
  f->Update();
  vtkImageData* image = f->GetOutput(1);
  auto* color = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetArray("Color"));
  if (!color)
  {
    return {};
  }
  return std::vector<unsigned char>(
    color->GetPointer(0), color->GetPointer(0) + color->GetNumberOfValues());
}

/** The fraction of pixels whose color differs. */
double DifferentPixels(const std::vector<unsigned char>& a, const std::vector<unsigned char>& b)
{
  if (a.size() != b.size() || a.empty())
  {
    return 1.0;
  }
  std::size_t different = 0;
  for (std::size_t p = 0; p + 2 < a.size(); p += 3)
  {
    different += std::equal(&a[p], &a[p] + 3, &b[p]) ? 0 : 1;
  }
  return static_cast<double>(different) / static_cast<double>(a.size() / 3);
}

/** One volume of nx x ny x nz points of spacing h, origin 0. */
void TestVolume(int nx, int ny, int nz, double h)
{
  const double origin[3] = { 0.0, 0.0, 0.0 };
  vtkSmartPointer<vtkImageData> volume = rstest::MakeVolume(nx, ny, nz, h, origin,
    [](int, int, int, float* s, float* a, float& n)
    {
      s[0] = s[1] = s[2] = 0.5f;
      a[0] = a[1] = a[2] = 0.1f;
      n = 1.0f;
    });
  const double largest = std::max({ nx - 1, ny - 1, nz - 1 }) * h;
  std::printf("%d x %d x %d points of spacing %g: largest extent %g\n", nx, ny, nz, h, largest);

  vtkNew<vtkRefractiveScatteringFilter> f;
  vtkNew<rstest::ErrorObserver> errors;
  f->AddObserver(vtkCommand::ErrorEvent, errors);
  f->AddObserver(vtkCommand::WarningEvent, errors);
  f->SetInputData(volume);
  f->MultipleScatteringOff();
  f->SetRaysPerVoxel(1.0);
  f->SetImageSize(64, 64);
  f->SetCameraPosition(0.0, -1.0, 1.5);
  // A fixed exposure: the images differ only where the checkers do.
  f->AutoExposureOff();
  f->SetExposure(4.0);
  f->GroundPlaneOn();
  Check(f->GetCheckerSize() == 0.0, "CheckerSize defaults to 0 (automatic)");

  const std::vector<unsigned char> automatic = Render(f, true, 0.0);
  Check(errors->ErrorCount == 0 && !automatic.empty(), "the automatic checkerboard renders");
  const std::vector<unsigned char> explicitSize = Render(f, true, largest / 8.0);
  Check(f->GetOutput()->GetFieldData()->GetArray("IrradianceReused") &&
      rstest::Field(f->GetOutput(), "IrradianceReused") == 1.0,
    "changing only the checker size reuses the irradiance");
  const std::vector<unsigned char> twice = Render(f, true, largest / 4.0);
  const std::vector<unsigned char> plain = Render(f, false, 0.0);

  const double same = DifferentPixels(automatic, explicitSize);
  const double vsTwice = DifferentPixels(automatic, twice);
  const double vsPlain = DifferentPixels(automatic, plain);
  std::printf("pixels differing from the automatic image: explicit 1/8 %g, 1/4 %g, none %g\n", same,
    vsTwice, vsPlain);
  Check(same == 0.0, "CheckerSize 0 renders as CheckerSize = largest extent / 8");
  Check(vsTwice > 0.02, "a checker twice as large renders differently");
  Check(vsPlain > 0.02, "the checkers are visible");
  if (errors->ErrorCount)
  {
    std::printf("%s", errors->Errors.c_str());
  }
}
}

int TestRefractiveScatteringCheckerSize(int, char*[])
{
  TestVolume(12, 12, 12, 0.1); // largest extent 1.1
  TestVolume(16, 12, 6, 0.2);  // largest extent 3, along x
  return failures == 0 ? 0 : 1;
}
