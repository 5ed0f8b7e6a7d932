// The lattice's extrapolation length at a flat vacuum face: the Milne
// problem. A conservative (albedo 1) slab, laterally infinite (the grid's
// walls across x and y reflect; test-only LatticeControls::reflectingSides),
// 80 sites thick, with a plane source 60 sites in. Between the lit face and
// the source, away from both, the steady fluence of diffusion is linear,
// phi(z) = A (z - z0), and vanishes at the extrapolated boundary z0; the
// surface lies half a spacing before the first site (z = -h/2), and the
// extrapolation length is lambda = -h/2 - z0. Fitted by least squares over
// the sites z in [max(4, 5 / tau_t), 50] (at least 5 mean free paths from the
// face, 10 from the source), at tau_t = sigma_t h = 0.5, 1, 2 and 4 with n = 1,
// and at tau_t = 1 (n = 1.3) and 1, 2 (n = 1.5) inside a refracting slab whose
// face reflects totally inside the critical cone.
//  - Asserted: transport theory's length within the physics target of 8%:
//    Milne's 0.7104 / sigma_t for a conservative half-space at n = 1; 1.3405
//    and 2.0044 / sigma_t at n = 1.3 and 1.5, from the discrete-ordinates
//    solution of Reference/Testing/Validation/milne_tir.py (which shares
//    nothing with the lattice). The vacuum rule (rs_vacuum_transmit) reflects
//    the share R = 1 - T of each outgoing hop at a flat face (negative and owed
//    where T > 1: 1.169 at n = 1) so that the lattice's closed form
//    (1 + R) / ((1 - R) sigma_t) is that length; the fit measures it through
//    the whole lattice (discretisation and float rounding; Marshak's rule plus
//    Milne's correction, 9% long at n = 1.3, fails it). The
//    blocked lattice (the default) runs it; the fit's residuals stay below 1e-3
//    of the fluence (the profile is linear there).
//  - A conservative sphere (radius 20 sites) around a point source, tau_t =
//    0.5 and 1: phi = a / r + b fitted over 6 <= r <= R - 4 in all directions.
//    Asserted: a within 5% of S / (4 pi D) (measured 1.014, 1.003). Printed:
//    the extrapolation length beyond the sites' volume-equivalent radius,
//    where the staircase factor g of rs_vacuum_transmit is estimated per site
//    (measured 0.609 and 0.665 / sigma_t, 14% and 6% under Milne's).
#include "rsDeviceTesting.h"
#include "rsLatticeTestUtilities.h"

#include <cmath>
#include <cstdio>

namespace
{
// A conservative sphere (radius 20 sites) with a point source at its centre:
// the steady fluence of diffusion is phi(r) = S / (4 pi D) (1 / r - 1 / (R +
// lambda)). The amplitude is asserted; lambda on the staircase surface is
// printed against Milne's flat-face length.
bool Sphere(rs::LightTransport& t, double tau, bool& ok)
{
  const int N = 48, c = 24;
  const double radius = 20.0;
  int inside = 0;
  const rslt::Medium m = rslt::MakeMedium(N, N, N,
    [&](int x, int y, int z, float& s, float& a, float&)
    {
      const double r2 = double(x - c) * (x - c) + double(y - c) * (y - c) + double(z - c) * (z - c);
      s = r2 <= radius * radius ? static_cast<float>(tau) : 0.0f;
      a = 0.0f;
      inside += r2 <= radius * radius;
    });
  const double rEff = std::cbrt(3.0 * inside / (4.0 * M_PI));
  rs::TransportSettings s;
  s.convergenceThreshold = 1e-7;
  s.maxIterations = 10000000;
  rs::TransportResult r;
  if (!rs::testing::RunLattice(
        t, m.volume(), rslt::PointSource(m, c, c, c), s, rs::testing::LatticeControls(), r))
  {
    std::printf("FAIL: %s\n", t.LastError().c_str());
    return false;
  }
  // phi = a / r + b over the sites with 6 <= r <= R - 4, all directions.
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (int z = 0; z < N; ++z)
    for (int y = 0; y < N; ++y)
      for (int x = 0; x < N; ++x)
      {
        const double rr =
          std::sqrt(double(x - c) * (x - c) + double(y - c) * (y - c) + double(z - c) * (z - c));
        if (rr >= 6.0 && rr <= radius - 4.0)
        {
          const double u = 1.0 / rr, v = r.scatteredIrradiance[3 * m.index(x, y, z)];
          n += 1;
          sx += u;
          sy += v;
          sxx += u * u;
          sxy += u * v;
        }
      }
  const double a = (n * sxy - sx * sy) / (n * sxx - sx * sx), b = (sy - a * sx) / n;
  const double amp = a / (3.0 * tau / (4.0 * M_PI)); // S / (4 pi D), S = 1, D = 1 / (3 sigma_t)
  const double lambda = -a / b - rEff;
  std::printf("sphere, tau_t %.1f: %llu steps, R %.3f (the sites' volume); phi = a / r + b over "
              "6 <= r <= R - 4: sigma_t lambda = %.4f (%+.1f%% of Milne's)\n",
    tau, static_cast<unsigned long long>(r.lattice.iterations), rEff, tau * lambda,
    100.0 * (tau * lambda / 0.7104 - 1.0));
  ok &= rslt::Check("sphere: amplitude a vs S / (4 pi D)", amp, 1.0, 0.05);
  return true;
}
}

int TestLatticeMilne(int, char*[])
{
  bool ok = true;
  rs::LightTransport t;
  for (double tau : { 0.5, 1.0 })
  {
    if (!Sphere(t, tau, ok))
    {
      return 1;
    }
  }
  const int side = 4, depth = 80, sourceZ = 60;
  // (tau_t, n, transport's sigma_t lambda for that n; milne_tir.py)
  const struct
  {
    double tau, eta, lambda;
  } slabs[] = { { 0.5, 1.0, 0.7104 }, { 1.0, 1.0, 0.7104 }, { 2.0, 1.0, 0.7104 },
    { 4.0, 1.0, 0.7104 }, { 1.0, 1.3, 1.34049 }, { 1.0, 1.5, 2.00436 }, { 2.0, 1.5, 2.00436 } };
  for (const auto& slab : slabs)
  {
    const double tau = slab.tau;
    const rslt::Medium m = rslt::MakeMedium(side, side, depth,
      [&](int, int, int, float& s, float& a, float& eta)
      {
        s = static_cast<float>(tau);
        a = 0.0f;
        eta = static_cast<float>(slab.eta);
      });
    std::vector<float> src(m.ss.size(), 0.0f);
    for (int y = 0; y < side; ++y)
    {
      for (int x = 0; x < side; ++x)
      {
        for (int c = 0; c < 3; ++c)
        {
          src[3 * m.index(x, y, sourceZ) + c] = 1.0f;
        }
      }
    }
    rs::TransportSettings s;
    s.convergenceThreshold = 1e-7;
    s.maxIterations = 10000000;
    rs::testing::LatticeControls controls;
    controls.reflectingSides = true;
    rs::TransportResult r;
    if (!rs::testing::RunLattice(t, m.volume(), src, s, controls, r))
    {
      std::printf("FAIL: %s\n", t.LastError().c_str());
      return 1;
    }
    // Column means of phi, fitted linearly over the diffusive region.
    const int z0 = std::max(4, static_cast<int>(std::ceil(5.0 / tau))), z1 = 50;
    std::vector<double> phi(depth, 0.0);
    for (int z = 0; z < depth; ++z)
    {
      for (int y = 0; y < side; ++y)
      {
        for (int x = 0; x < side; ++x)
        {
          phi[z] += r.scatteredIrradiance[3 * m.index(x, y, z)] / (side * side);
        }
      }
    }
    double sz = 0, sp = 0, szz = 0, szp = 0;
    const int k = z1 - z0 + 1;
    for (int z = z0; z <= z1; ++z)
    {
      sz += z;
      sp += phi[z];
      szz += double(z) * z;
      szp += z * phi[z];
    }
    const double slope = (k * szp - sz * sp) / (k * szz - sz * sz);
    const double icpt = (sp - slope * sz) / k;
    double worst = 0.0;
    for (int z = z0; z <= z1; ++z)
    {
      worst = std::max(worst, std::abs(phi[z] - (icpt + slope * z)) / phi[z]);
    }
    const double lambda = -0.5 + icpt / slope; // -h/2 - z0 with z0 = -icpt / slope
    std::printf("tau_t %.1f, n %.1f: %llu steps; fitted z in [%d, %d]: residuals %.1e of phi; "
                "sigma_t lambda = %.4f (transport %.4f)\n",
      tau, slab.eta, static_cast<unsigned long long>(r.lattice.iterations), z0, z1, worst,
      tau * lambda, slab.lambda);
    ok &= rslt::Check(
      "extrapolation length sigma_t lambda vs transport's", tau * lambda, slab.lambda, 0.08);
    if (!(worst < 1e-3))
    {
      std::printf("FAIL: the fluence is not linear in the fitted region (%.2e)\n", worst);
      ok = false;
    }
  }
  return ok ? 0 : 1;
}
