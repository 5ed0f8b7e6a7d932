// Gradient-index optics: in n = n0 + g y a ray launched along +x follows the
// catenary n(y) = alpha cosh(g x / alpha) (Snell's invariant n cos(theta) is
// conserved in a layered medium). The marching kernel's path must match it
// within 0.5 voxel over 50 voxels with a deflection of at least 10 voxels, and
// its error must fall as the step squared (the second-order leapfrog step).
// Steps that start in cells where no gradient sample can reach (no
// RS_CELL_BENDS) go straight without sampling it: rays through a graded ball
// in a faint absorber follow the same paths, to the last bit, as when every
// step samples the gradient, for steps up to the largest allowed (the test
// fails with the bending points dilated one point less at delta 4).
#include "rsAnalytic.h"
#include "rsDeviceTesting.h"
#include "rsLatticeTestUtilities.h"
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

namespace
{
/**
 * Paths of rays through a graded ball (n = 1.4 at its centre, 1 at radius 8
 * voxels, smoothed by the prepared volume) in a faint absorber (sigma_a =
 * 1e-4 per voxel, so that every cell holds medium and is stepped through,
 * with or without a gradient within reach) filling a grid of 40^3, from
 * the grid's face at offsets from the axis of 0 to 9 voxels; `alwaysBend`:
 * every step samples the gradient (RS_ALWAYS_BEND).
 */
bool BallPaths(double stepSize, bool alwaysBend, std::vector<std::vector<glm::dvec3>>& paths)
{
  const int N = 40;
  const double c = 0.5 * (N - 1), R = 8.0;
  const rslt::Medium m = rslt::MakeMedium(N, N, N,
    [&](int x, int y, int z, float&, float& a, float& n)
    {
      const double r2 = ((x - c) * (x - c) + (y - c) * (y - c) + (z - c) * (z - c)) / (R * R);
      a = 1e-4f;
      n = r2 < 1.0 ? static_cast<float>(1.0 + 0.4 * (1.0 - r2)) : 1.0f;
    });
  rs::TransportSettings settings;
  settings.stepSize = stepSize;
  std::vector<glm::dvec3> origins, directions;
  for (int k = 0; k < 10; ++k)
  {
    origins.push_back(glm::dvec3(0.41 * k, c + k, c + 0.37 * k));
    directions.push_back(glm::dvec3(1.0, 0.05, 0.0));
  }
  rs::testing::SetExtraBuildOptions(alwaysBend ? "-DRS_ALWAYS_BEND=1" : "");
  rs::LightTransport transport;
  const bool ok = rs::testing::TracePaths(transport, m.volume(), origins, directions, settings,
    static_cast<int>(3.0 * N / stepSize), paths);
  rs::testing::SetExtraBuildOptions("");
  if (!ok)
  {
    std::printf("TracePaths failed: %s\n", transport.LastError().c_str());
  }
  return ok;
}

/** Whether the straight steps leave every path of BallPaths unchanged. */
bool StraightStepsExact()
{
  bool ok = true;
  for (double stepSize : { 0.5, 1.5, 4.0 })
  {
    std::vector<std::vector<glm::dvec3>> straight, bent;
    if (!BallPaths(stepSize, false, straight) || !BallPaths(stepSize, true, bent) ||
      straight.size() != bent.size())
    {
      return false;
    }
    std::size_t points = 0, differing = 0;
    double deflection = 0.0;
    for (std::size_t r = 0; r < bent.size(); ++r)
    {
      points += bent[r].size();
      differing += straight[r].size() != bent[r].size() ? 1 : 0;
      for (std::size_t i = 0; i < std::min(straight[r].size(), bent[r].size()); ++i)
      {
        differing += straight[r][i] != bent[r][i] ? 1 : 0;
      }
      if (!bent[r].empty())
      {
        const glm::dvec3& e = bent[r].back();
        const glm::dvec3 o(0.41 * r, 19.5 + r, 19.5 + 0.37 * r);
        const glm::dvec3 straightEnd = o + (e.x - o.x) * glm::dvec3(1.0, 0.05, 0.0);
        deflection = std::max(deflection, glm::length(e - straightEnd));
      }
    }
    std::printf("graded ball, delta %.1f: %zu points, %zu differ from every step sampling the "
                "gradient; largest deflection %.2f voxels\n",
      stepSize, points, differing, deflection);
    if (differing != 0 || points < 10 * 35 / stepSize)
    {
      std::printf("ERROR: the straight steps change the paths (or the paths were cut short)\n");
      ok = false;
    }
    if (!(deflection > 1.0))
    {
      std::printf("ERROR: the ball does not bend the rays: the comparison shows nothing\n");
      ok = false;
    }
  }
  return ok;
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
  ok = StraightStepsExact() && ok;
  return ok ? 0 : 1;
}
