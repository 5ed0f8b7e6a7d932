// The lattice's densities stay non-negative where the linear rules would make
// them negative, and conserve density while doing so.
//  - Over-relaxation: for tau = sigma_t h > 2 the matched scattering fraction
//    s exceeds 1, and the collision (1 - s) f_i + s F / 6 of a density that
//    arrives in one direction only (the first hops from a point source) is
//    negative; tau = 4 gives s = 4/3 and -f_i / 9 without the limit.
//  - Index step: a hop up from n = 1 to n = 2 transmits T_up = 1.053 of the
//    density and reflects the share -0.053 back; with tau = 0.25 the density
//    streams nearly ballistically, so the flow up the step dominates.
//  - Vacuum face: a hop out through a flat face transmits T = 1.169 of the
//    density (Milne's extrapolation length) and owes the share -0.169; a
//    source on the face (z = 0) sends it strongly directional density.
// A 24 x 8 x 8 box with the step at x = 12 (a block face of the blocked
// lattice, b = 4), a point source at (10, 4, 4) or on the face at (10, 4, 0),
// vacuum around. After 1 to 64
// fixed steps, for both lattices: the smallest directional density is >= 0,
// every scattered fluence is >= 0, and injected = absorbed + escaped +
// remaining within 1e-5 (bookkeeping guard).
#include "rsDeviceTesting.h"
#include "rsLatticeTestUtilities.h"

#include <algorithm>

int TestLatticePositivity(int, char*[])
{
  bool ok = true;
  for (const double tau : { 4.0, 0.25 })
  {
    auto m = rslt::MakeMedium(24, 8, 8,
      [&](int x, int, int, float& s, float& a, float& n)
      {
        s = static_cast<float>(0.9 * tau);
        a = static_cast<float>(0.1 * tau);
        n = x < 12 ? 1.0f : 2.0f;
      });
    for (const int sz : { 4, 0 })
    {
      const auto src = rslt::PointSource(m, 10, 4, sz);
      for (const auto mode :
        { rs::TransportSettings::LatticeMode::Blocked, rs::TransportSettings::LatticeMode::Global })
      {
        const char* name =
          mode == rs::TransportSettings::LatticeMode::Blocked ? "blocked" : "global";
        for (const int steps : { 1, 2, 3, 8, 16, 64 })
        {
          rs::TransportSettings s;
          s.lattice = mode;
          s.stepsPerLaunch = 1;
          rs::testing::LatticeControls controls;
          controls.fixedSteps = steps;
          rs::LightTransport transport;
          rs::TransportResult r;
          if (!rs::testing::RunLattice(transport, m.volume(), src, s, controls, r))
          {
            std::printf("FAIL: %s\n", transport.LastError().c_str());
            return 1;
          }
          const float minPhi =
            *std::min_element(r.scatteredIrradiance.begin(), r.scatteredIrradiance.end());
          const rs::EnergyBudget& b = r.budget;
          const double balance =
            b.latticeAbsorbed.x + b.latticeEscaped.x + b.latticeRemaining.x - b.latticeInjected.x;
          const bool good = r.lattice.minDensity >= 0.0 && minPhi >= 0.0f &&
            std::abs(balance) <= 1e-5 * b.latticeInjected.x;
          std::printf("%s %s, tau %.2f, source z %d, %2d steps: smallest density %.3g, "
                      "smallest fluence %.3g, balance %.2e\n",
            good ? "  ok " : "FAIL:", name, tau, sz, steps, r.lattice.minDensity,
            static_cast<double>(minPhi), balance / b.latticeInjected.x);
          ok &= good;
        }
      }
    }
  }
  return ok ? 0 : 1;
}
