// Heterogeneous interface: two half-spaces whose sigma_t
// differ 100x (0.3 and 30 per voxel), a plane source in the thin one, walls
// reflecting (a 1D problem). Energy balance within 1%, and the fluence profile
// matches the analytic two-layer diffusion solution (continuous phi and
// D phi', D = 1 / (3 sigma_t), zero flux at the walls) within 5% away from
// the source, the walls and the interface's boundary layer (on the dense side
// up to 4.5 of its diffusion lengths from the interface).
#include "rsDeviceTesting.h"
#include "rsLatticeTestUtilities.h"

#include <array>

namespace
{
/** Solves the 4x4 system M x = b by Gaussian elimination with pivoting. */
std::array<double, 4> Solve(std::array<std::array<double, 5>, 4> M)
{
  for (int c = 0; c < 4; ++c)
  {
    int p = c;
    for (int r = c + 1; r < 4; ++r)
    {
      if (std::abs(M[r][c]) > std::abs(M[p][c]))
      {
        p = r;
      }
    }
    std::swap(M[c], M[p]);
    for (int r = 0; r < 4; ++r)
    {
      if (r != c)
      {
        const double f = M[r][c] / M[c][c];
        for (int k = c; k < 5; ++k)
        {
          M[r][k] -= f * M[c][k];
        }
      }
    }
  }
  return { M[0][4] / M[0][0], M[1][4] / M[1][1], M[2][4] / M[2][2], M[3][4] / M[3][3] };
}
}

int TestLatticeTwoLayer(int, char*[])
{
  const int NX = 120, NX1 = 80, NY = 4, NZ = 4, xs = 40;
  const double st1 = 0.3, sa1 = 0.003, st2 = 30.0, sa2 = 0.0003;
  auto m = rslt::MakeMedium(NX, NY, NZ,
    [&](int x, int, int, float& s, float& a, float&)
    {
      const bool one = x < NX1;
      s = static_cast<float>(one ? st1 - sa1 : st2 - sa2);
      a = static_cast<float>(one ? sa1 : sa2);
    });
  const double q = 1.0; // source power per site of the plane (per unit area)
  std::vector<float> src(m.ss.size(), 0.0f);
  for (int z = 0; z < NZ; ++z)
    for (int y = 0; y < NY; ++y)
      for (int c = 0; c < 3; ++c)
        src[3 * m.index(xs, y, z) + c] = static_cast<float>(q);
  rs::TransportSettings s;
  rs::testing::LatticeControls sControls;
  sControls.reflectingBoundary = true;
  s.convergenceThreshold = 1e-8;
  s.maxIterations = 2000000;
  rs::LightTransport t;
  rs::TransportResult r;
  if (!rs::testing::RunLattice(t, m.volume(), src, s, sControls, r))
  {
    std::printf("FAIL: %s\n", t.LastError().c_str());
    return 1;
  }
  bool ok = true;
  const rs::EnergyBudget& b = r.budget;
  ok &= rslt::Bookkeeping("injected = absorbed + escaped + remaining",
    b.latticeAbsorbed.x + b.latticeEscaped.x + b.latticeRemaining.x, b.latticeInjected.x);
  std::printf("      %llu steps, converged %d\n",
    static_cast<unsigned long long>(r.lattice.iterations), r.lattice.converged ? 1 : 0);

  // Analytic solution. Reflecting walls bounce density back at the end
  // sites, so the walls sit half a voxel outside: x in [-0.5, NX - 0.5]; the
  // interface lies between sites NX/2 - 1 and NX/2.
  const double D1 = 1.0 / (3.0 * st1), D2 = 1.0 / (3.0 * st2);
  const double m1 = std::sqrt(sa1 / D1), m2 = std::sqrt(sa2 / D2);
  const double xa = -0.5, xb = NX - 0.5, xi = NX1 - 0.5, x0 = xs;
  // Unknowns A, B, C, E: phi = A cosh(m1 (x - xa)) left of the source,
  // B cosh(m1 (x - xi)) + C sinh(m1 (x - xi)) up to the interface,
  // E cosh(m2 (xb - x)) beyond it.
  std::array<std::array<double, 5>, 4> M = { {
    { std::cosh(m1 * (x0 - xa)), -std::cosh(m1 * (x0 - xi)), -std::sinh(m1 * (x0 - xi)), 0.0, 0.0 },
    { -D1 * m1 * std::sinh(m1 * (x0 - xa)), D1 * m1 * std::sinh(m1 * (x0 - xi)),
      D1 * m1 * std::cosh(m1 * (x0 - xi)), 0.0, -q },
    { 0.0, 1.0, 0.0, -std::cosh(m2 * (xb - xi)), 0.0 },
    { 0.0, 0.0, D1 * m1, D2 * m2 * std::sinh(m2 * (xb - xi)), 0.0 },
  } };
  const auto k = Solve(M);
  auto phi = [&](double x)
  {
    if (x <= x0)
      return k[0] * std::cosh(m1 * (x - xa));
    if (x <= xi)
      return k[1] * std::cosh(m1 * (x - xi)) + k[2] * std::sinh(m1 * (x - xi));
    return k[3] * std::cosh(m2 * (xb - x));
  };
  double worst1 = 0.0, worst2 = 0.0;
  for (int x = 0; x < NX; ++x)
  {
    // Away from the source, the walls and the interface's boundary layer; on
    // the dense side within 4.5 diffusion lengths (27 voxels) of the
    // interface, where the fluence is above 1e-3 of its peak and converged
    // (its far tail relaxes over ~1 / sigma_a = 3300 lattice steps more).
    const bool boundaryLayer =
      std::abs(x - xi) < 12.0 || std::abs(x - x0) < 12.0 || x < 12 || x > NX1 + 27;
    if (boundaryLayer)
    {
      continue;
    }
    // Interior lateral sites have full dual cells.
    const double measured = r.scatteredIrradiance[3 * m.index(x, 1, 2)];
    const double rel = std::abs(measured / phi(x) - 1.0);
    (x < xi ? worst1 : worst2) = std::max(x < xi ? worst1 : worst2, rel);
  }
  ok &= rslt::Check("two-layer profile, thin side (sigma_t 0.3), worst", 1.0 + worst1, 1.0, 0.05);
  ok &= rslt::Check("two-layer profile, dense side (sigma_t 30), worst", 1.0 + worst2, 1.0, 0.05);
  std::printf("      analytic phi at source %.4g, at interface %.4g, at far wall %.4g\n", phi(x0),
    phi(xi), phi(xb));
  return ok ? 0 : 1;
}
