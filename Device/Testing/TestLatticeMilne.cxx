// The lattice's extrapolation length at a flat vacuum face: the Milne
// problem. A conservative (albedo 1) slab, laterally infinite (the grid's
// walls across x and y reflect; test-only LatticeControls::reflectingSides),
// 80 sites thick, with a plane source 60 sites in. Between the lit face and
// the source, away from both, the steady fluence of diffusion is linear,
// phi(z) = A (z - z0), and vanishes at the extrapolated boundary z0; the
// surface lies half a spacing before the first site (z = -h/2), and the
// extrapolation length is lambda = -h/2 - z0. Fitted by least squares over
// the sites z in [max(4, 5 / tau_t), 50] (at least 5 mean free paths from the
// face, 10 from the source), at tau_t = sigma_t h = 0.5, 1, 2 and 4.
//  - Asserted: the lattice's own closed form. Its vacuum rule lets the
//    outgoing hop escape and reflects nothing (R = 0), and its steady state
//    next to the face extrapolates to (1 + R) / ((1 - R) sigma_t) = 1 / sigma_t
//    beyond the surface, for every tau_t (Documentation/lattice-boltzmann.md):
//    sigma_t lambda within 2% of 1 (the fit's discretisation; measured
//    1.0003 to 1.0112). The fit's residuals stay below 1e-3 of the fluence
//    (the profile is linear there).
//  - Printed, not asserted (MISSED): transport theory's length, Milne's
//    0.7104 / sigma_t for a conservative half-space; the physics issue's
//    target is 8%, today's rule is 41% above it.
#include "rsDeviceTesting.h"
#include "rsLatticeTestUtilities.h"

#include <cmath>
#include <cstdio>

int TestLatticeMilne(int, char*[])
{
  bool ok = true;
  rs::LightTransport t;
  const int side = 4, depth = 80, sourceZ = 60;
  for (double tau : { 0.5, 1.0, 2.0, 4.0 })
  {
    const rslt::Medium m = rslt::MakeMedium(side, side, depth,
      [&](int, int, int, float& s, float& a, float&)
      {
        s = static_cast<float>(tau);
        a = 0.0f;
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
    std::printf("tau_t %.1f: %llu steps; fitted z in [%d, %d]: residuals %.1e of phi; "
                "sigma_t lambda = %.4f (Milne 0.7104)\n",
      tau, static_cast<unsigned long long>(r.lattice.iterations), z0, z1, worst, tau * lambda);
    ok &= rslt::Check(
      "extrapolation length sigma_t lambda vs the lattice's 1", tau * lambda, 1.0, 0.02);
    const double milne = tau * lambda / 0.7104 - 1.0;
    std::printf("%s sigma_t lambda against Milne's 0.7104: %+.1f%% (target 8%%)\n",
      std::abs(milne) <= 0.08 ? "  ok " : "MISSED", 100.0 * milne);
    if (!(worst < 1e-3))
    {
      std::printf("FAIL: the fluence is not linear in the fitted region (%.2e)\n", worst);
      ok = false;
    }
  }
  return ok ? 0 : 1;
}
