// Point and spot lights.
// 1. The power entering the volume's bounds from a point light outside them
//    equals I times the solid angle of the box face it sees, within 1%.
// 2. Around a point light inside a homogeneous medium, DirectIrradiance is the
//    voxel average of I exp(-sigma_t r) / r^2, within 2% for r >= 4 voxels.
// 3. A spot's deposits stop at its cone: zero outside the cone (beyond one
//    voxel's angular size), non-zero inside it.
// 4. Directional beams into grids with anisotropic spacing bring E times the
//    projected area of the bounds.
#include "rsAnalytic.h"
#include "rsTestUtilities.h"
#include "vtkRefractiveScatteringFilter.h"

#include <algorithm>
#include <array>

namespace
{
vtkSmartPointer<vtkImageData> Homogeneous(int n, double h, const double origin[3], float sigmaT)
{
  return rstest::MakeVolume(n, n, n, h, origin,
    [&](int, int, int, float* s, float* a, float&)
    {
      for (int c = 0; c < 3; ++c)
      {
        s[c] = 0.5f * sigmaT;
        a[c] = 0.5f * sigmaT;
      }
    });
}

}

int TestRefractiveScatteringPointSpot(int, char*[])
{
  bool ok = true;
  const double I = 5.0;

  // 1. Point light on the axis of the z = 0 face, 12 units in front of it.
  {
    const int n = 25;
    const double h = 0.5, origin[3] = { -6.0, -6.0, 0.0 }; // box [-6, 6]^2 x [0, 12]
    auto volume = Homogeneous(n, h, origin, 0.2f);
    const double pos[3] = { 0.0, 0.0, -12.0 }, focal[3] = { 0, 0, 0 };
    auto out = rstest::RunWithLight(volume, rstest::Positional(pos, focal, I, 180.0), 4.0);
    const double omega = rs::analytic::RectangleSolidAngle(6.0, 6.0, 12.0);
    ok &= rstest::Near("power entering the box from a point light",
      rstest::Field(out, "PowerEntered"), I * omega, 0.01);
  }

  // 2. Point light inside a homogeneous medium (sigma_t = 0.3 per voxel).
  {
    const int n = 33;
    const double h = 1.0, origin[3] = { 0.0, 0.0, 0.0 };
    const float sigmaT = 0.3f;
    auto volume = Homogeneous(n, h, origin, sigmaT);
    const double pos[3] = { 16.3, 15.8, 16.1 }, focal[3] = { 0, 0, 0 };
    auto out = rstest::RunWithLight(volume, rstest::Positional(pos, focal, I, 180.0), 48.0);
    vtkDataArray* phi = rstest::Array(out, "DirectIrradiance");
    double worst = 0.0;
    int count = 0;
    for (int k = 2; k < n - 2 && phi; ++k)
    {
      for (int j = 2; j < n - 2; ++j)
      {
        for (int i = 2; i < n - 2; ++i)
        {
          const double dx = i - pos[0], dy = j - pos[1], dz = k - pos[2];
          const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
          if (r < 4.0 || r > 12.0)
          {
            continue;
          }
          // Voxel average of I exp(-sigma_t r) / r^2 by 6^3 midpoint samples.
          double expected = 0.0;
          for (int m = 0; m < 216; ++m)
          {
            const double x = dx + ((m % 6) + 0.5) / 6.0 - 0.5;
            const double y = dy + (((m / 6) % 6) + 0.5) / 6.0 - 0.5;
            const double z = dz + ((m / 36) + 0.5) / 6.0 - 0.5;
            const double rr = std::sqrt(x * x + y * y + z * z);
            expected += I * std::exp(-sigmaT * rr) / (rr * rr) / 216.0;
          }
          const vtkIdType id = i + static_cast<vtkIdType>(n) * (j + static_cast<vtkIdType>(n) * k);
          worst = std::max(worst, std::abs(phi->GetComponent(id, 1) / expected - 1.0));
          ++count;
        }
      }
    }
    char what[96];
    std::snprintf(what, sizeof(what), "point light in a medium, worst of %d voxels", count);
    ok &= count > 1000;
    ok &= rstest::Near(what, 1.0 + worst, 1.0, 0.02);
  }

  // 3. Spot light outside, cone half-angle 15 degrees, pointing along +z.
  {
    const int n = 33;
    const double h = 1.0, origin[3] = { -16.0, -16.0, 0.0 };
    auto volume = Homogeneous(n, h, origin, 0.05f);
    const double pos[3] = { 0.0, 0.0, -10.0 }, focal[3] = { 0.0, 0.0, 10.0 };
    const double cone = 15.0;
    auto out = rstest::RunWithLight(volume, rstest::Positional(pos, focal, I, cone), 4.0);
    vtkDataArray* phi = rstest::Array(out, "DirectIrradiance");
    int outsideLit = 0, insideDark = 0, outside = 0, inside = 0;
    for (int k = 1; k < n - 1 && phi; ++k)
    {
      for (int j = 0; j < n; ++j)
      {
        for (int i = 0; i < n; ++i)
        {
          const double x = origin[0] + i * h, y = origin[1] + j * h, z = origin[2] + k * h;
          const double dz = z - pos[2];
          const double dist = std::sqrt(x * x + y * y + dz * dz);
          const double angle = std::atan2(std::sqrt(x * x + y * y), dz) * 180.0 / 3.14159265358979;
          // A voxel spans about sqrt(3) h / dist radians around its centre.
          const double margin = std::sqrt(3.0) * h / dist * 180.0 / 3.14159265358979;
          const vtkIdType id = i + static_cast<vtkIdType>(n) * (j + static_cast<vtkIdType>(n) * k);
          const double v = phi->GetComponent(id, 0);
          if (angle > cone + margin)
          {
            ++outside;
            outsideLit += v > 0.0 ? 1 : 0;
          }
          else if (angle < cone - margin)
          {
            ++inside;
            insideDark += v > 0.0 ? 0 : 1;
          }
        }
      }
    }
    std::printf("%s spot: %d of %d voxels outside the cone lit, %d of %d inside dark\n",
      (outsideLit == 0 && insideDark == 0 && inside > 1000 && outside > 1000) ? "  ok " : "ERROR: ",
      outsideLit, outside, insideDark, inside);
    ok &= outsideLit == 0 && insideDark == 0 && inside > 1000 && outside > 1000;
  }
  // 4. Anisotropic spacing: a directional beam straight down and an oblique
  //    one bring E times the box's projected area into the bounds (rays start
  //    on the far faces of the padded box too, where float rounding matters).
  for (const double sz : { 1.3, 0.7 })
  {
    auto volume = rstest::MakeVolume(20, 20, 20, 1.0, std::array<double, 3>{ 0, 0, 0 }.data(),
      [](int, int, int, float* s, float* a, float&)
      {
        s[0] = s[1] = s[2] = 0.1f;
        a[0] = a[1] = a[2] = 0.1f;
      });
    volume->SetSpacing(1.0, 1.0, sz);
    const double ex = 19.0, ey = 19.0, ez = 19.0 * sz;
    for (const double tilt : { 0.0, 0.6 })
    {
      const double dir[3] = { tilt, 0.3 * tilt, -1.0 };
      const double len = std::sqrt(dir[0] * dir[0] + dir[1] * dir[1] + 1.0);
      const double area = (std::abs(dir[0]) * ey * ez + std::abs(dir[1]) * ex * ez + ex * ey) / len;
      auto out = rstest::RunWithLight(volume, rstest::Directional(dir, 2.0), 4.0);
      char what[96];
      std::snprintf(what, sizeof(what), "entered power, spacing z %.1f, tilt %.1f", sz, tilt);
      ok &= rstest::Near(what, rstest::Field(out, "PowerEntered"), 2.0 * area, 0.01);
    }
  }
  return ok ? 0 : 1;
}
