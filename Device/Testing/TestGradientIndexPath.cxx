// Gradient-index optics: in n = n0 + g y a ray launched along +x follows the
// catenary n(y) = alpha cosh(g x / alpha) (Snell's invariant n cos(theta) is
// conserved in a layered medium). The marching kernel's path must match it
// within 0.5 voxel over 50 voxels with a deflection of at least 10 voxels, and
// its error must fall as the step squared (the second-order leapfrog step).
#include "rsAnalytic.h"
#include "rsDeviceTesting.h"
#include "rsLightTransport.h"

#include <cmath>
#include <cstdio>
#include <vector>

namespace
{
struct PathError
{
  double maxError = 1e30;
  double deflection = 0.0;
  int points = 0;
};

PathError Trace(rs::LightTransport& transport, double stepSize)
{
  const int nx = 80, ny = 64, nz = 16;
  const double n0 = 1.2, g = 0.012; // per voxel (spacing 1)
  rs::Grid grid;
  grid.dims = { nx, ny, nz };
  grid.origin = glm::dvec3(-3.0, 5.0, 2.0); // any origin
  grid.spacing = glm::dvec3(1.0);
  const std::size_t n = grid.numberOfPoints();
  std::vector<float> zero(3 * n, 0.0f), index(n);
  for (int z = 0; z < nz; ++z)
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x)
        index[x + nx * (y + ny * z)] = static_cast<float>(n0 + g * y);
  rs::MaterialVolume m;
  m.grid = grid;
  m.sigma_s = zero.data();
  m.sigma_a = zero.data();
  m.n = index.data();

  rs::TransportSettings settings;
  settings.stepSize = stepSize;
  const double x0 = 8.0, y0 = 16.0, z0 = 8.0, length = 50.0;
  const glm::dvec3 start = grid.origin + glm::dvec3(x0, y0, z0);
  std::vector<std::vector<glm::dvec3>> paths;
  PathError out;
  const int maxSteps = static_cast<int>(length / stepSize) + 2;
  if (!rs::testing::TracePaths(
        transport, m, { start }, { glm::dvec3(1, 0, 0) }, settings, maxSteps, paths))
  {
    std::printf("TracePaths failed: %s\n", transport.LastError().c_str());
    return out;
  }
  out.maxError = 0.0;
  for (const auto& p : paths[0])
  {
    const glm::dvec3 q = p - grid.origin;
    const double dx = q.x - x0;
    if (dx > length)
    {
      break;
    }
    const double expected = rs::analytic::CatenaryHeight(n0, g, y0, dx);
    out.maxError = std::max(out.maxError, std::abs(q.y - expected));
    out.maxError = std::max(out.maxError, std::abs(q.z - z0));
    out.deflection = q.y - y0;
    ++out.points;
  }
  return out;
}
}

int TestGradientIndexPath(int, char*[])
{
  rs::LightTransport transport;
  bool ok = true;
  const double steps[4] = { 4.0, 2.0, 1.0, 0.5 };
  PathError e[4];
  for (int k = 0; k < 4; ++k)
  {
    e[k] = Trace(transport, steps[k]);
    std::printf("delta %.2f: %d points, deflection %.3f voxels, max error %.3e voxels\n", steps[k],
      e[k].points, e[k].deflection, e[k].maxError);
  }
  if (e[3].points < 90 || e[2].points < 45)
  {
    std::printf("ERROR: the path was cut short\n");
    ok = false;
  }
  if (!(e[3].deflection >= 10.0))
  {
    std::printf("ERROR: deflection below 10 voxels: the ray does not bend enough\n");
    ok = false;
  }
  // Measured with the leapfrog step: 8.2e-4, 2.1e-4, 4.2e-5, 2.2e-5 voxel at
  // delta 4, 2, 1, 0.5; the explicit Euler step before it: 0.81, 0.42, 0.21, 0.107.
  if (!(e[3].maxError < 1e-4))
  {
    std::printf("ERROR: path error %.3e >= 1e-4 voxel at the default step\n", e[3].maxError);
    ok = false;
  }
  // Second order: halving the step divides the error by about 4 (at steps
  // where it is above float rounding, about 2e-5 voxel here).
  for (int k = 0; k < 2; ++k)
  {
    const double ratio = e[k].maxError / e[k + 1].maxError;
    std::printf(
      "error ratio delta %.2f / %.2f: %.2f (second order: 4)\n", steps[k], steps[k + 1], ratio);
    if (!(ratio > 3.0 && ratio < 6.0))
    {
      std::printf("ERROR: the path error does not fall as delta^2\n");
      ok = false;
    }
  }
  return ok ? 0 : 1;
}
