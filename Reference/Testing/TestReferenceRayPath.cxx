// The reference renderer's curved flights: RK4 on the ray equation in the
// layered medium n = 1.25 + y / 64 (trilinear n of a linear field is exact, its
// gradient constant). A ray launched along +x must follow the catenary
// n(y) = alpha cosh(g x / alpha) (Snell's invariant n cos(theta) = alpha),
// within 1e-7 voxel over 50 voxels with a deflection of more than 10 voxels (13.2) at
// a step of 1 voxel, and its error must fall at least 8x when the step halves
// (fourth order: 16x).
// A Luneburg lens (n = sqrt(2 - (r / R)^2) inside radius R, 1 outside; R = 24
// voxels on a 64^3 grid, trilinear n) focuses parallel rays on the far side
// of its surface: rays entering at heights 0.1 R to 0.8 R must cross the
// sphere again within 0.25 voxel of the focus (R, 0, 0), the ray at 0.9 R
// (grazing the surface, where the trilinear n has its kink) within 1 voxel.
// (Measured: at most 0.17 and 0.87 voxel, the same with a step of 0.1 voxel:
// what remains is the trilinear representation of the lens, first order in h.)
#include "rsAnalytic.h"
#include "rsReferenceRenderer.h"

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

PathError Trace(double step)
{
  const int nx = 80, ny = 64, nz = 16;
  // n = 1.25 + y / 64 is exact in float, so the grid's field is exactly linear.
  const double n0 = 1.25, g = 1.0 / 64.0; // per voxel (spacing 1)
  rs::Grid grid;
  grid.dims = { nx, ny, nz };
  grid.origin = glm::dvec3(-3.0, 5.0, 2.0);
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
  const double x0 = 8.0, y0 = 16.0, z0 = 8.0, length = 50.0;
  const std::vector<glm::dvec3> path = rs::ReferenceRayPath(m, grid.origin + glm::dvec3(x0, y0, z0),
    glm::dvec3(1, 0, 0), step, static_cast<int>(length / step) + 2);
  PathError out;
  out.maxError = 0.0;
  for (const glm::dvec3& p : path)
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

/** Largest distance (voxels) from the focus where the rays leave the Luneburg lens. */
double LuneburgFocusError(double& worstGrazing)
{
  const int n = 64;
  const double R = 24.0, c = 31.5;
  rs::Grid grid;
  grid.dims = { n, n, n };
  grid.spacing = glm::dvec3(1.0);
  const std::size_t np = grid.numberOfPoints();
  std::vector<float> zero(3 * np, 0.0f), index(np);
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x)
      {
        const double r = glm::length(glm::dvec3(x, y, z) - glm::dvec3(c)) / R;
        index[x + n * (y + n * z)] = static_cast<float>(r < 1.0 ? std::sqrt(2.0 - r * r) : 1.0);
      }
  rs::MaterialVolume m;
  m.grid = grid;
  m.sigma_s = zero.data();
  m.sigma_a = zero.data();
  m.n = index.data();
  double worst = 0.0;
  for (int k = 1; k <= 9; ++k)
  {
    const double b = 0.1 * k * R;
    const glm::dvec3 start(1.0, c + b, c);
    const std::vector<glm::dvec3> path =
      rs::ReferenceRayPath(m, start, glm::dvec3(1, 0, 0), 0.25, 4000);
    // The exit: the first point past the lens' entry that is outside radius R again.
    bool inside = false;
    for (std::size_t i = 1; i < path.size(); ++i)
    {
      const double r0 = glm::length(path[i - 1] - glm::dvec3(c)),
                   r1 = glm::length(path[i] - glm::dvec3(c));
      if (r1 < R)
      {
        inside = true;
      }
      if (inside && r0 < R && r1 >= R)
      {
        const glm::dvec3 p = path[i - 1] + (R - r0) / (r1 - r0) * (path[i] - path[i - 1]);
        const double e = glm::length(p - glm::dvec3(c + R, c, c));
        if (k == 9)
        {
          worstGrazing = e;
        }
        else
        {
          worst = std::max(worst, e);
        }
        break;
      }
      if (i + 1 == path.size())
      {
        return 1e30; // never left the lens
      }
    }
  }
  return worst;
}

int TestReferenceRayPath(int, char*[])
{
  bool ok = true;
  double grazing = 1e30;
  const double focus = LuneburgFocusError(grazing);
  std::printf("Luneburg lens (R = 24 voxels): rays at 0.1-0.8 R leave within %.3f voxel of the "
              "focus, the ray at 0.9 R within %.3f voxel\n",
    focus, grazing);
  if (!(focus < 0.25) || !(grazing < 1.0))
  {
    std::printf("ERROR: Luneburg focus errors %.3f, %.3f voxel (limits 0.25, 1)\n", focus, grazing);
    ok = false;
  }
  const PathError coarse = Trace(2.0);
  const PathError fine = Trace(1.0);
  std::printf("step 2 voxels: %d points, deflection %.3f voxels, max error %.3g voxels\n",
    coarse.points, coarse.deflection, coarse.maxError);
  std::printf("step 1 voxel : %d points, deflection %.3f voxels, max error %.3g voxels\n",
    fine.points, fine.deflection, fine.maxError);
  if (coarse.points < 25 || fine.points < 50)
  {
    std::printf("ERROR: the path was cut short\n");
    ok = false;
  }
  if (!(fine.deflection >= 10.0))
  {
    std::printf("ERROR: deflection below 10 voxels: the ray does not bend enough\n");
    ok = false;
  }
  if (!(fine.maxError < 1e-7))
  {
    std::printf("ERROR: path error %.3g >= 1e-7 voxel at a step of 1 voxel\n", fine.maxError);
    ok = false;
  }
  if (!(fine.maxError < coarse.maxError / 8.0))
  {
    std::printf("ERROR: error does not fall as a fourth-order scheme's (%.3g -> %.3g)\n",
      coarse.maxError, fine.maxError);
    ok = false;
  }
  return ok ? 0 : 1;
}
