// Beer-Lambert: a directional light into a homogeneous slab. DirectIrradiance
// at interior points must match the voxel average of the analytic fluence
// E cos(theta) (exp(-sigma_t (z - h/2) / cos) - exp(-sigma_t (z + h/2) / cos)) / (sigma_t h)
// within 1%, at normal incidence and at 30 degrees, for sigma_t h = 0.1, 0.3
// and 1 (one per RGB channel). At normal incidence the ray lattice is aligned
// with the voxel faces and the estimate is exact up to float rounding; at 30
// degrees the stratified jitter leaves a noise of rms 0.7 / RaysPerVoxel^(1/2)
// per voxel (measured), so that case uses 1024 rays per voxel face.
#include "rsAnalytic.h"
#include "rsTestUtilities.h"
#include "vtkRefractiveScatteringFilter.h"

#include <algorithm>

namespace
{
bool RunSlab(double thetaDeg, double raysPerVoxel)
{
  const int nx = 28, ny = 12, nz = 40;
  const double h = 0.5; // world units per voxel
  const double origin[3] = { -2.0, 1.0, 0.5 };
  const float tauPerVoxel[3] = { 0.1f, 0.3f, 1.0f };
  auto volume = rstest::MakeVolume(nx, ny, nz, h, origin,
    [&](int, int, int, float* s, float* a, float&)
    {
      for (int c = 0; c < 3; ++c)
      {
        // albedo 0.6; sigma per world unit
        s[c] = 0.6f * tauPerVoxel[c] / static_cast<float>(h);
        a[c] = 0.4f * tauPerVoxel[c] / static_cast<float>(h);
      }
    });
  const double theta = thetaDeg * 3.14159265358979323846 / 180.0;
  const double dir[3] = { std::sin(theta), 0.0, -std::cos(theta) };
  const double E = 2.0;
  vtkNew<vtkRefractiveScatteringFilter> filter;
  filter->RenderImageOff(); // the irradiance volume only
  filter->SetInputData(volume);
  filter->KeyLightOff();
  filter->AddLight(rstest::Directional(dir, E));
  filter->SetRaysPerVoxel(raysPerVoxel);
  filter->MultipleScatteringOff(); // the direct part only
  filter->Update();
  vtkImageData* out = filter->GetOutput();
  vtkDataArray* phi = rstest::Array(out, "DirectIrradiance");
  if (!phi)
  {
    std::printf("ERROR: no DirectIrradiance\n");
    return false;
  }
  bool ok = true;
  const double zTop = origin[2] + (nz - 1) * h;
  for (int c = 0; c < 3; ++c)
  {
    const double sigmaT = tauPerVoxel[c] / h;
    double worst = 0.0, sumRel = 0.0, sumSq = 0.0;
    int count = 0;
    for (int k = nz - 2; k >= 1; --k)
    {
      const double depth = zTop - (origin[2] + k * h);
      // Stay above the Russian-roulette level (1e-4 of the ray's power).
      if (sigmaT * depth / std::cos(theta) > 7.0)
      {
        break;
      }
      const double expected = rs::analytic::SlabVoxelFluence(E, sigmaT, depth, h, theta);
      for (int j = 2; j < ny - 2; ++j)
      {
        for (int i = 2; i < nx - 2; ++i)
        {
          // Interior: the light reached this voxel through the top face.
          const double xBack = i * h - (depth + h) * std::tan(theta);
          if (xBack < 2 * h)
          {
            continue;
          }
          const vtkIdType id =
            i + static_cast<vtkIdType>(nx) * (j + static_cast<vtkIdType>(ny) * k);
          const double rel = phi->GetComponent(id, c) / expected - 1.0;
          worst = std::max(worst, std::abs(rel));
          sumRel += rel;
          sumSq += rel * rel;
          ++count;
        }
      }
    }
    char what[128];
    std::snprintf(what, sizeof(what), "theta %2.0f deg, sigma_t h %.1f: worst of %d voxels",
      thetaDeg, tauPerVoxel[c], count);
    std::printf("%s: mean rel. error %.2e, rms %.2e\n", what, sumRel / std::max(count, 1),
      std::sqrt(sumSq / std::max(count, 1)));
    ok &= count > 100;
    ok &= rstest::Near(what, 1.0 + worst, 1.0, 0.01);
  }
  return ok;
}
}

int TestRefractiveScatteringBeerLambert(int, char*[])
{
  bool ok = RunSlab(0.0, 4.0);
  ok &= RunSlab(30.0, 1024.0);
  return ok ? 0 : 1;
}
