// The reference renderer's curved flights: RK4 on the ray equation in the
// layered medium n = 1.25 + y / 64 (trilinear n of a linear field is exact, its
// gradient constant). A ray launched along +x must follow the catenary
// n(y) = alpha cosh(g x / alpha) (Snell's invariant n cos(theta) = alpha),
// within 1e-7 voxel over 50 voxels with a deflection of more than 10 voxels (13.2) at
// a step of 1 voxel, and its error must fall at least 8x when the step halves
// (fourth order: 16x).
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

int TestReferenceRayPath(int, char*[])
{
  bool ok = true;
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
