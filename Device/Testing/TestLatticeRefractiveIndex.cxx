// Refractive index in the lattice: diffuse light in
// equilibrium has a density proportional to n^2.
// a) Global lattice: a closed albedo-1 box whose halves have n = 1 and
//    n = 1.5, all light injected in the n = 1 half, reaches a density ratio
//    of 2.25 within 1%.
// b) The same box with a small absorption (sigma_a h = 2e-4), run to
//    convergence (1e-6): the blocked lattice's fluence equals the global one's
//    within 1e-4 at every site, so its index interfaces (here on a block face)
//    behave the same. (A snapshot of the blocked lattice's density is not
//    comparable: density in transit waits in the interface buffers for up to
//    a launch; the converged, time-integrated fluence is.)
#include "rsDeviceTesting.h"
#include "rsLatticeTestUtilities.h"

namespace
{
double Ratio(const rslt::Medium& m, const std::vector<float>& field)
{
  double low = 0.0, high = 0.0;
  int nl = 0, nh = 0;
  for (int z = 0; z < 8; ++z)
    for (int y = 0; y < 8; ++y)
      for (int x = 0; x < 16; ++x)
      {
        const double d = field[3 * m.index(x, y, z)];
        (x < 8 ? low : high) += d;
        (x < 8 ? nl : nh)++;
      }
  return (high / nh) / (low / nl);
}
}

int TestLatticeRefractiveIndex(int, char*[])
{
  bool ok = true;
  rs::LightTransport transport;
  std::vector<float> reference;
  for (int absorbing = 0; absorbing < 2; ++absorbing)
  {
    auto m = rslt::MakeMedium(16, 8, 8,
      [&](int x, int, int, float& s, float& a, float& n)
      {
        s = 1.0f;
        a = absorbing ? 2e-4f : 0.0f;
        n = x < 8 ? 1.0f : 1.5f;
      });
    std::vector<float> src(m.ss.size(), 0.0f);
    for (int z = 0; z < 8; ++z)
      for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x)
          for (int c = 0; c < 3; ++c)
            src[3 * m.index(x, y, z) + c] = 1.0f;
    for (auto mode :
      { rs::TransportSettings::LatticeMode::Global, rs::TransportSettings::LatticeMode::Blocked })
    {
      if (!absorbing && mode == rs::TransportSettings::LatticeMode::Blocked)
      {
        continue;
      }
      rs::TransportSettings s;
      rs::testing::LatticeControls sControls;
      s.lattice = mode;
      sControls.reflectingBoundary = true;
      if (absorbing)
      {
        s.convergenceThreshold = 1e-6;
        s.maxIterations = 10000000;
      }
      else
      {
        sControls.fixedSteps = 4000;
      }
      rs::TransportResult r;
      if (!rs::testing::RunLattice(transport, m.volume(), src, s, sControls, r))
      {
        std::printf("FAIL: %s\n", transport.LastError().c_str());
        return 1;
      }
      const bool blocked = mode == rs::TransportSettings::LatticeMode::Blocked;
      char what[128];
      if (!absorbing)
      {
        ok &= rslt::Check("global: density ratio n=1.5 / n=1 half (n^2 = 2.25)",
          Ratio(m, r.latticeDensity), 2.25, 0.01);
      }
      else if (!blocked)
      {
        reference = r.scatteredIrradiance;
        std::printf(
          "      converged fluence ratio with absorption: %.4f\n", Ratio(m, r.scatteredIrradiance));
      }
      else
      {
        double worst = 0.0;
        for (std::size_t i = 0; i < reference.size(); ++i)
        {
          worst = std::max(worst, std::abs(r.scatteredIrradiance[i] / reference[i] - 1.0));
        }
        ok &=
          rslt::Check("blocked vs global converged fluence, worst site", 1.0 + worst, 1.0, 1e-4);
      }
      std::snprintf(what, sizeof(what), "  energy conserved (%llu steps)",
        static_cast<unsigned long long>(r.lattice.iterations));
      // float32 tallies over up to 1e5 steps: 1e-3 (1e-4 over the 4000 steps).
      ok &= rslt::Check(what, r.budget.latticeRemaining.x + r.budget.latticeAbsorbed.x, 512.0,
        absorbing ? 1e-3 : 1e-4);
    }
  }
  return ok ? 0 : 1;
}
