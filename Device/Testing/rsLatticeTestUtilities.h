/**
 * @file rsLatticeTestUtilities.h
 * @brief Homogeneous or layered material grids and sources for the lattice tests.
 */
#ifndef rsLatticeTestUtilities_h
#define rsLatticeTestUtilities_h

#include "rsLightTransport.h"

#include <cmath>
#include <cstdio>
#include <functional>
#include <vector>

namespace rslt
{

/** A grid of spacing 1 with sigma (per voxel) set per point by f(x, y, z, ss, sa, n). */
struct Medium
{
  rs::Grid grid;
  std::vector<float> ss, sa, n;
  rs::MaterialVolume volume() const
  {
    rs::MaterialVolume m;
    m.grid = this->grid;
    m.sigma_s = this->ss.data();
    m.sigma_a = this->sa.data();
    m.n = this->n.data();
    return m;
  }
  std::size_t index(int x, int y, int z) const
  {
    return static_cast<std::size_t>(x) +
      static_cast<std::size_t>(this->grid.dims[0]) *
      (static_cast<std::size_t>(y) + static_cast<std::size_t>(this->grid.dims[1]) * z);
  }
};

inline Medium MakeMedium(
  int nx, int ny, int nz, const std::function<void(int, int, int, float&, float&, float&)>& f)
{
  Medium m;
  m.grid.dims = { nx, ny, nz };
  m.grid.spacing = glm::dvec3(1.0);
  const std::size_t np = m.grid.numberOfPoints();
  m.ss.assign(3 * np, 0.0f);
  m.sa.assign(3 * np, 0.0f);
  m.n.assign(np, 1.0f);
  for (int z = 0; z < nz; ++z)
  {
    for (int y = 0; y < ny; ++y)
    {
      for (int x = 0; x < nx; ++x)
      {
        float s = 0, a = 0, n = 1;
        f(x, y, z, s, a, n);
        const std::size_t i = m.index(x, y, z);
        for (int c = 0; c < 3; ++c)
        {
          m.ss[3 * i + c] = s;
          m.sa[3 * i + c] = a;
        }
        m.n[i] = n;
      }
    }
  }
  return m;
}

/** Homogeneous cube of n^3 voxels, sigma_t = 1 per voxel at the given albedo. */
inline Medium HomogeneousCube(int n, double albedo)
{
  return MakeMedium(n, n, n,
    [&](int, int, int, float& s, float& a, float&)
    {
      s = static_cast<float>(albedo);
      a = static_cast<float>(1.0 - albedo);
    });
}

/** A source of 1 W per channel at one site. */
inline std::vector<float> PointSource(const Medium& m, int x, int y, int z)
{
  std::vector<float> src(m.ss.size(), 0.0f);
  for (int c = 0; c < 3; ++c)
  {
    src[3 * m.index(x, y, z) + c] = 1.0f;
  }
  return src;
}

/** Volume of the voxel (dual cell) of site (x, y, z), clipped to the bounds (spacing 1). */
inline double VoxelVolume(const Medium& m, int x, int y, int z)
{
  const int p[3] = { x, y, z };
  double v = 1.0;
  for (int a = 0; a < 3; ++a)
  {
    v *= (p[a] == 0 || p[a] == m.grid.dims[a] - 1) ? 0.5 : 1.0;
  }
  return v;
}

inline bool Check(const char* what, double measured, double expected, double tol)
{
  const double rel = std::abs(measured / expected - 1.0);
  const bool ok = rel <= tol;
  std::printf("%s %-58s measured %.7g expected %.7g rel. error %.2e (tol %.1e)\n",
    ok ? "  ok " : "FAIL:", what, measured, expected, rel, tol);
  return ok;
}

/**
 * A bookkeeping guard, not a physics check: two sums of the same tallies
 * that agree by construction (injected = absorbed + escaped + remaining,
 * absorbed = sum sigma_a phi V) must agree within 1e-5 relative.
 */
inline bool Bookkeeping(const char* what, double measured, double expected)
{
  char label[192];
  std::snprintf(label, sizeof(label), "bookkeeping: %s", what);
  return Check(label, measured, expected, 1e-5);
}

inline double Sum(const glm::dvec3& v, int c)
{
  return v[c];
}

}

#endif
