// The filter's image output (port 1), end to end:
//  - Absorption only: through a homogeneous absorbing slab, with a uniform
//    environment map on input port 1, the camera sees L_env exp(-sigma_a d)
//    per channel (1%); the image is ImageSize x 1 with Radiance, Color and
//    Transmittance, and pixel (0, 0) is the lower left (an off-centre slab
//    shows where the camera's right and up say).
//  - Caching: a camera-only change reuses the irradiance volume (field data
//    IrradianceReused = 1, the same Irradiance, no marching); a light change
//    recomputes it.
//  - Refractive sphere (basic radiance): a sphere of n = 1.5 inside a
//    scattering cube of n = 1 with the same sigma_s (albedo 0.998): in the
//    diffusing light the lattice's n^2 rule makes the irradiance jump by n^2
//    = 2.25 across the sphere's surface (local equilibrium, radiance ~ n^2),
//    while the basic radiance L / n^2 does not jump, so the image looks the
//    same where the sphere is as with n = 1, not 2.25 times brighter.
//    Measured 2.2508 and 1.0028; tolerance 3%.
//  - Gradient-index slab over a checkerboard: the image of the checkerboard
//    seen through a slab with n = n0 + g y shifts by what the ray geometry
//    says (catenary inside, straight after): the checker edges appear where
//    predicted within 0.5 world units (2 pixels), against a shift of about 20
//    for a renderer that does not bend.
#include "rsDeviceTesting.h"
#include "rsTestUtilities.h"

#include "vtkCamera.h"
#include "vtkExecutive.h"
#include "vtkPNGWriter.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <vector>

namespace
{
using rstest::Array;
using rstest::Field;
using rstest::Near;

bool Fail(const char* what)
{
  std::printf("ERROR: %s\n", what);
  return false;
}

vtkSmartPointer<vtkImageData> UniformEnvironment(double r, double g, double b)
{
  auto env = vtkSmartPointer<vtkImageData>::New();
  env->SetDimensions(32, 16, 1);
  vtkNew<vtkFloatArray> L;
  L->SetName("radiance");
  L->SetNumberOfComponents(3);
  L->SetNumberOfTuples(32 * 16);
  for (vtkIdType i = 0; i < 32 * 16; ++i)
  {
    L->SetTuple3(i, r, g, b);
  }
  env->GetPointData()->SetScalars(L);
  return env;
}

vtkImageData* Image(vtkRefractiveScatteringFilter* f)
{
  return vtkImageData::SafeDownCast(f->GetOutputDataObject(1));
}

bool TestSlab()
{
  bool ok = true;
  const double sa[3] = { 0.02, 0.05, 0.1 };
  const double origin[3] = { 0, 0, 0 };
  // Points 0..20 along z (spacing 1): thickness 20; 16 x 16 across.
  vtkSmartPointer<vtkImageData> slab = rstest::MakeVolume(16, 16, 21, 1.0, origin,
    [&](int, int, int, float*, float* a, float&)
    {
      for (int c = 0; c < 3; ++c)
      {
        a[c] = static_cast<float>(sa[c]);
      }
    });
  vtkNew<vtkRefractiveScatteringFilter> f;
  f->SetInputData(slab);
  f->SetEnvironmentData(UniformEnvironment(1.0, 2.0, 4.0));
  f->SetEnvironmentLightSamples(8); // the environment also lights the slab
  f->KeyLightOff();
  f->MultipleScatteringOff();
  f->AutoCameraOff();
  f->CameraParallelProjectionOn();
  f->SetCameraPosition(7.5, 7.5, 100.0);
  f->SetCameraFocalPoint(7.5, 7.5, 0.0);
  f->SetCameraViewUp(0, 1, 0);
  f->SetCameraParallelScale(4.0); // every pixel looks through the slab
  f->SetImageSize(24, 16);
  f->Update();
  vtkImageData* img = Image(f);
  int dims[3];
  img->GetDimensions(dims);
  if (dims[0] != 24 || dims[1] != 16 || dims[2] != 1 || !Array(img, "Radiance") ||
    !Array(img, "Transmittance") || !vtkUnsignedCharArray::SafeDownCast(Array(img, "Color")))
  {
    return Fail("the image is not 24 x 16 x 1 with Radiance, Transmittance and Color");
  }
  double worst = 0.0;
  vtkDataArray* L = Array(img, "Radiance");
  for (vtkIdType p = 0; p < L->GetNumberOfTuples(); ++p)
  {
    for (int c = 0; c < 3; ++c)
    {
      const double expected = (1 << c) * std::exp(-sa[c] * 20.0);
      worst = std::max(worst, std::abs(L->GetComponent(p, c) / expected - 1.0));
    }
  }
  std::printf("  ok?  slab: worst radiance error %.2e over %lld pixels\n", worst,
    static_cast<long long>(L->GetNumberOfTuples()));
  ok &= worst < 0.01 || Fail("radiance through the absorbing slab off by more than 1%");

  // Orientation: move the camera so the slab covers only the image's upper
  // right quarter; the lower-left pixel then sees the bare environment.
  f->SetCameraPosition(7.5 - 8.0, 7.5 - 8.0, 100.0);
  f->SetCameraFocalPoint(7.5 - 8.0, 7.5 - 8.0, 0.0);
  f->SetCameraParallelScale(8.0);
  f->SetImageSize(16, 16);
  f->Update();
  img = Image(f);
  L = Array(img, "Radiance");
  const double lowerLeft = L->GetComponent(0, 0), upperRight = L->GetComponent(16 * 16 - 1, 0);
  std::printf("  lower-left pixel %.4f (environment 1), upper-right %.4f (through the slab %.4f)\n",
    lowerLeft, upperRight, std::exp(-sa[0] * 20.0));
  ok &= (std::abs(lowerLeft - 1.0) < 1e-4 &&
          std::abs(upperRight / std::exp(-sa[0] * 20.0) - 1.0) < 0.01) ||
    Fail("pixel (0, 0) is not the lower left of the image");
  ok &= Field(img, "IrradianceReused") == 1.0 ||
    Fail("a camera-only change recomputed the irradiance volume");
  return ok;
}

/**
 * Environment maps from files: a Radiance .hdr (written here by hand, RGBE
 * pixels 32, 64, 128 with exponent 131 decode to exactly 1, 2, 4) and an
 * 8-bit PNG (128 decodes from sRGB to 0.2158605); bad environments, a bad
 * camera and a view pass beyond the device memory give errors and empty
 * outputs.
 */
bool TestEnvironmentFilesAndErrors()
{
  bool ok = true;
  const double origin[3] = { 0, 0, 0 };
  const double sa = 0.05;
  vtkSmartPointer<vtkImageData> slab = rstest::MakeVolume(8, 8, 11, 1.0, origin,
    [&](int, int, int, float*, float* a, float&)
    {
      for (int c = 0; c < 3; ++c)
      {
        a[c] = static_cast<float>(sa);
      }
    });
  // Written to the temporary directory (never into the source tree) and removed afterwards.
  const std::string tmp = std::filesystem::temp_directory_path().string();
  const std::string hdr = tmp + "/rs_test_environment.hdr", png = tmp + "/rs_test_environment.png";
  {
    std::ofstream out(hdr, std::ios::binary);
    out << "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 8 +X 16\n";
    for (int p = 0; p < 16 * 8; ++p)
    {
      const unsigned char rgbe[4] = { 32, 64, 128, 131 };
      out.write(reinterpret_cast<const char*>(rgbe), 4);
    }
  }
  {
    vtkNew<vtkImageData> image;
    image->SetDimensions(16, 8, 1);
    image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
    std::fill_n(static_cast<unsigned char*>(image->GetScalarPointer()), 16 * 8 * 3, 128);
    vtkNew<vtkPNGWriter> w;
    w->SetInputData(image);
    w->SetFileName(png.c_str());
    w->Write();
  }
  vtkNew<rstest::ErrorObserver> errors;
  vtkNew<vtkRefractiveScatteringFilter> f;
  f->AddObserver(vtkCommand::ErrorEvent, errors);
  f->AddObserver(vtkCommand::WarningEvent, errors);
  f->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
  f->SetInputData(slab);
  f->SetEnvironmentLightSamples(0); // background only: no lights but the key light
  f->MultipleScatteringOff();
  f->AutoCameraOff();
  f->CameraParallelProjectionOn();
  f->SetCameraPosition(3.5, 3.5, 50.0);
  f->SetCameraFocalPoint(3.5, 3.5, 0.0);
  f->SetCameraViewUp(0, 1, 0);
  f->SetCameraParallelScale(2.0);
  f->SetImageSize(4, 4);
  const double T = std::exp(-sa * 10.0);
  const double expected[2][3] = { { T, 2 * T, 4 * T },
    { 0.2158605 * T, 0.2158605 * T, 0.2158605 * T } };
  for (int k = 0; k < 2; ++k)
  {
    f->SetEnvironmentFileName(k == 0 ? hdr.c_str() : png.c_str());
    f->Update();
    vtkDataArray* L = Array(Image(f), "Radiance");
    if (!L || errors->ErrorCount)
    {
      std::printf("%s", errors->Errors.c_str());
      return Fail("the environment file was not read");
    }
    for (int c = 0; c < 3; ++c)
    {
      ok &= Near(k == 0 ? "HDR environment through the slab" : "PNG environment through the slab",
        L->GetComponent(5, c), expected[k][c], 1e-4);
    }
  }
  std::remove(hdr.c_str());
  std::remove(png.c_str());

  auto expectError = [&](const char* what, const char* needle)
  {
    errors->Clear();
    f->Update();
    const bool empty =
      f->GetOutput()->GetNumberOfPoints() == 0 && Image(f)->GetNumberOfPoints() == 0;
    const bool named = errors->Errors.find(needle) != std::string::npos;
    // The message without VTK's "ERROR: In file, line" prefix.
    const std::size_t colon = errors->Errors.find("): ");
    const std::string message =
      colon == std::string::npos ? "(no error)" : errors->Errors.substr(colon + 3, 120);
    std::printf("  %s %s: %s\n", empty && named ? "ok " : "ERROR:", what,
      message.substr(0, message.find('\n')).c_str());
    return empty && named;
  };
  f->SetEnvironmentFileName("no/such/environment.hdr");
  ok &= expectError("missing environment file", "environment map");
  f->SetEnvironmentFileName(nullptr);
  vtkSmartPointer<vtkImageData> negative = UniformEnvironment(1.0, -1.0, 1.0);
  f->SetEnvironmentData(negative);
  ok &= expectError("negative environment radiance", "negative");
  f->SetEnvironmentData(nullptr);
  f->SetCameraViewUp(0, 0, 1); // parallel to the view direction
  ok &= expectError("view-up along the view direction", "view-up");
  f->SetCameraViewUp(0, 1, 0);
  f->SetImageSize(4096, 4096);
  rs::testing::SetDeviceMemoryCap(60000000);
  ok &= expectError("view pass beyond the device memory", "out of device memory");
  rs::testing::SetDeviceMemoryCap(0);
  f->SetImageSize(4, 4);
  errors->Clear();
  f->Update();
  ok &= (errors->ErrorCount == 0 && Image(f)->GetNumberOfPoints() == 16) ||
    Fail("the filter did not recover after the errors");
  return ok;
}

bool TestCaching()
{
  bool ok = true;
  const double origin[3] = { 0, 0, 0 };
  vtkSmartPointer<vtkImageData> cube = rstest::MakeVolume(24, 24, 24, 1.0, origin,
    [](int i, int j, int k, float* s, float* a, float&)
    {
      const double r2 = (i - 11.5) * (i - 11.5) + (j - 11.5) * (j - 11.5) + (k - 11.5) * (k - 11.5);
      for (int c = 0; c < 3; ++c)
      {
        s[c] = r2 < 100.0 ? 0.3f : 0.0f;
        a[c] = r2 < 100.0 ? 0.03f : 0.0f;
      }
    });
  vtkNew<vtkRefractiveScatteringFilter> f;
  f->SetInputData(cube);
  f->SetImageSize(32, 32);
  f->Update();
  vtkNew<vtkImageData> first;
  first->DeepCopy(f->GetOutput());
  const double steps = Field(first, "MarchingSteps");
  ok &= (Field(first, "IrradianceReused") == 0.0 && steps > 0) ||
    Fail("the first execution did not compute the irradiance volume");

  // Camera, image size, exposure, plane shading: view pass only.
  vtkNew<vtkCamera> camera;
  camera->SetPosition(40, 30, 20);
  camera->SetFocalPoint(11.5, 11.5, 11.5);
  camera->SetViewUp(0, 0, 1);
  f->SetCamera(camera);
  f->SetImageSize(40, 24);
  f->AutoExposureOff();
  f->SetExposure(3.0);
  f->Update();
  vtkImageData* out = f->GetOutput();
  vtkDataArray* a = Array(first, "Irradiance");
  vtkDataArray* b = Array(out, "Irradiance");
  bool same = a->GetNumberOfTuples() == b->GetNumberOfTuples();
  for (vtkIdType i = 0; same && i < a->GetNumberOfTuples(); ++i)
  {
    same = a->GetTuple3(i)[0] == b->GetTuple3(i)[0];
  }
  std::printf("  camera change: IrradianceReused %g, ViewSeconds %.4f, image %d x %d\n",
    Field(out, "IrradianceReused"), Field(Image(f), "ViewSeconds"), Image(f)->GetDimensions()[0],
    Image(f)->GetDimensions()[1]);
  ok &= (Field(out, "IrradianceReused") == 1.0 && Field(Image(f), "IrradianceReused") == 1.0) ||
    Fail("a camera-only change did not reuse the irradiance volume");
  ok &= same || Fail("the reused irradiance volume differs");
  ok &= (Image(f)->GetDimensions()[0] == 40 && Image(f)->GetDimensions()[1] == 24) ||
    Fail("the image does not follow ImageSize");
  camera->Azimuth(30.0); // the vtkCamera's own modification
  f->Update();
  ok &= Field(f->GetOutput(), "IrradianceReused") == 1.0 ||
    Fail("moving the vtkCamera recomputed the irradiance volume");

  // A light change recomputes it.
  f->SetLightIntensity(2.0);
  f->Update();
  out = f->GetOutput();
  const double ratio = Array(out, "Irradiance")->GetComponent(12 + 24 * (12 + 24 * 12), 0) /
    a->GetComponent(12 + 24 * (12 + 24 * 12), 0);
  std::printf("  light change: IrradianceReused %g, centre irradiance ratio %.6f\n",
    Field(out, "IrradianceReused"), ratio);
  ok &= (Field(out, "IrradianceReused") == 0.0 && std::abs(ratio - 2.0) < 1e-4) ||
    Fail("a light change did not recompute the irradiance volume");
  return ok;
}

bool TestRefractiveSphere()
{
  bool ok = true;
  const double origin[3] = { 0, 0, 0 };
  const int N = 33;
  const double R = 8.0, c0 = 16.0;
  double across[2] = { 0, 0 }, disk[2] = { 0, 0 };
  for (int k = 0; k < 2; ++k)
  {
    const float eta = k == 0 ? 1.0f : 1.5f;
    vtkSmartPointer<vtkImageData> cube = rstest::MakeVolume(N, N, N, 1.0, origin,
      [&](int i, int j, int l, float* s, float* a, float& n)
      {
        const double r = std::sqrt((i - c0) * (i - c0) + (j - c0) * (j - c0) + (l - c0) * (l - c0));
        for (int c = 0; c < 3; ++c)
        {
          s[c] = 0.5f;
          a[c] = 0.001f;
        }
        n = r <= R ? eta : 1.0f;
      });
    vtkNew<vtkRefractiveScatteringFilter> f;
    f->SetInputData(cube);
    f->SetConvergenceThreshold(1e-4);
    f->SetMaxIterations(40000);
    f->AutoCameraOff();
    f->SetCameraPosition(c0, c0 - 120.0, c0);
    f->SetCameraFocalPoint(c0, c0, c0);
    f->SetCameraViewUp(0, 0, 1);
    f->SetCameraViewAngle(20.0);
    f->SetImageSize(64, 64);
    f->Update();
    vtkDataArray* phi = Array(f->GetOutput(), "Irradiance");
    // Just inside and just outside the sphere, left and right of its centre
    // (the same depth below the lit top face).
    auto at = [&](int i) { return phi->GetComponent(i + N * (16 + N * 16), 0); };
    across[k] = (at(16 - 6) + at(16 + 6)) / (at(16 - 10) + at(16 + 10));
    vtkDataArray* L = Array(Image(f), "Radiance");
    int count = 0;
    for (int j = 0; j < 64; ++j)
      for (int i = 0; i < 64; ++i)
      {
        // The sphere's disk: 8 / 120 rad of a 20 degree view, about 12 pixels in radius.
        if ((i - 31.5) * (i - 31.5) + (j - 31.5) * (j - 31.5) < 100.0)
        {
          disk[k] += L->GetComponent(i + 64 * j, 0);
          ++count;
        }
      }
    disk[k] /= count;
  }
  std::printf("  irradiance 2 inside / 2 outside the interface: %.4f (n = 1), %.4f (n = 1.5)\n",
    across[0], across[1]);
  ok &=
    Near("irradiance step at the interface, n = 1.5 over n = 1", across[1] / across[0], 2.25, 0.03);
  ok &= Near("radiance of the sphere's disk, n = 1.5 over n = 1", disk[1] / disk[0], 1.0, 0.03);
  return ok;
}

bool TestCheckerShift()
{
  bool ok = true;
  const double n0 = 1.1, g = 0.01, D = 41.0; // effective thickness, see TestViewPass.cxx
  const double origin[3] = { 0, 0, 0 };
  vtkSmartPointer<vtkImageData> slab = rstest::MakeVolume(24, 64, 41, 1.0, origin,
    [&](int, int j, int, float*, float*, float& n) { n = static_cast<float>(n0 + g * j); });
  const double zPlane = -30.0, size = 8.0;
  vtkNew<vtkRefractiveScatteringFilter> f;
  f->SetInputData(slab);
  f->KeyLightOff();
  // A point light between the slab and the plane lights the plane directly.
  const double pos[3] = { 11.5, 32.0, -15.0 }, focal[3] = { 11.5, 32.0, -30.0 };
  f->AddLight(rstest::Positional(pos, focal, 100.0, 180.0));
  f->MultipleScatteringOff();
  f->SetStepSize(0.25);
  f->GroundPlaneOn();
  f->AutoGroundPlaneOff();
  f->SetGroundPlaneOrigin(0, 0, zPlane);
  f->CheckerboardOn();
  f->SetCheckerSize(size);
  f->AutoCameraOff();
  f->CameraParallelProjectionOn();
  f->SetCameraPosition(11.5, 24.0, 200.0);
  f->SetCameraFocalPoint(11.5, 24.0, 0.0);
  f->SetCameraViewUp(0, 1, 0);
  f->SetCameraParallelScale(16.0); // y from 8 to 40, 0.25 per pixel
  f->SetImageSize(1, 128);
  f->Update();
  vtkDataArray* L = Array(Image(f), "Radiance");
  if (!L)
  {
    return Fail("no image");
  }
  // Landing height on the plane of the camera ray entering at y0.
  auto landing = [&](double y0)
  {
    const double alpha = n0 + g * y0;
    const double y1 = (alpha * std::cosh(g * D / alpha) - n0) / g;
    const double s = alpha * std::sinh(g * D / alpha);
    return y1 + (-0.5 - zPlane) * s / std::sqrt(1.0 - s * s);
  };
  int edges = 0;
  double worst = 0.0;
  for (int j = 0; j + 1 < 128; ++j)
  {
    const double a = L->GetComponent(j, 0), b = L->GetComponent(j + 1, 0);
    if (!(a > 0.0 && b > 0.0) || (a / b < 2.0 && b / a < 2.0))
    {
      continue;
    }
    // An albedo edge between pixels j and j + 1: where is it predicted?
    const double y = 8.0 + 0.25 * (j + 1);
    const double land = landing(y);
    const double edge = size * std::round(land / size);
    // Invert the landing height near y (Newton).
    double y0 = y;
    for (int it = 0; it < 20; ++it)
    {
      const double d = (landing(y0 + 1e-4) - landing(y0 - 1e-4)) / 2e-4;
      y0 -= (landing(y0) - edge) / d;
    }
    std::printf("  edge seen at y = %.2f, predicted %.2f (checker edge y = %g, straight-line "
                "prediction %.2f)\n",
      y, y0, edge, std::round(y / size) * size);
    worst = std::max(worst, std::abs(y - y0));
    ++edges;
  }
  ok &= edges >= 3 || Fail("fewer than 3 checker edges seen through the slab");
  ok &=
    worst < 0.5 || Fail("the checkerboard seen through the slab is not where refraction puts it");
  return ok;
}
}

int TestRefractiveScatteringView(int, char*[])
{
  bool ok = true;
  std::printf("Absorbing slab and image orientation:\n");
  ok &= TestSlab();
  std::printf("Environment files and view errors:\n");
  ok &= TestEnvironmentFilesAndErrors();
  std::printf("Caching of the irradiance volume:\n");
  ok &= TestCaching();
  std::printf("Refractive sphere:\n");
  ok &= TestRefractiveSphere();
  std::printf("Checkerboard through a gradient-index slab:\n");
  ok &= TestCheckerShift();
  return !ok;
}
