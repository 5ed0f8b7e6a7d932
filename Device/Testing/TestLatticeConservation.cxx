// Lattice conservation: what the lattice holds, absorbs and lets escape adds
// up to what was injected.
// a) A closed box at albedo 1 with reflecting walls keeps its photon count to
//    1e-4 (float32) over 1000 steps.
// b) A reflecting box with a uniform source S per voxel in a homogeneous
//    absorber reaches phi = S / (sigma_a V) within 1% at every voxel.
// c) With vacuum walls at albedo 0.5, 0.9, 0.99 and 0.999, bookkeeping
//    guards (1e-5): injected = absorbed + escaped + remaining, and the
//    absorbed tally equals sum(sigma_a phi V). Each for both lattices.
#include "rsDeviceTesting.h"
#include "rsLatticeTestUtilities.h"

int TestLatticeConservation(int, char*[])
{
  bool ok = true;
  rs::LightTransport transport;
  for (auto mode :
    { rs::TransportSettings::LatticeMode::Blocked, rs::TransportSettings::LatticeMode::Global })
  {
    const char* name = mode == rs::TransportSettings::LatticeMode::Blocked ? "blocked" : "global";
    char what[160];
    // a) closed box, albedo 1, one point source.
    {
      auto m =
        rslt::MakeMedium(18, 14, 16, [](int, int, int, float& s, float&, float&) { s = 1.0f; });
      std::vector<float> src(m.ss.size(), 0.0f);
      src[3 * m.index(5, 7, 9)] = 2.0f;
      src[3 * m.index(5, 7, 9) + 1] = 1.0f;
      src[3 * m.index(5, 7, 9) + 2] = 0.5f;
      rs::TransportSettings s;
      rs::testing::LatticeControls sControls;
      s.lattice = mode;
      sControls.reflectingBoundary = true;
      sControls.fixedSteps = 1000;
      rs::TransportResult r;
      if (!rs::testing::RunLattice(transport, m.volume(), src, s, sControls, r))
      {
        std::printf("FAIL: %s\n", transport.LastError().c_str());
        return 1;
      }
      for (int c = 0; c < 3; ++c)
      {
        std::snprintf(
          what, sizeof(what), "%s: albedo-1 reflecting box keeps its photons, ch %d", name, c);
        ok &= rslt::Check(what, r.budget.latticeRemaining[c], src[3 * m.index(5, 7, 9) + c], 1e-4);
      }
      ok &= r.budget.latticeAbsorbed.x == 0.0 && r.budget.latticeEscaped.x == 0.0;
    }
    // b) reflecting box, uniform source, homogeneous absorber with some scattering.
    {
      const float sigmaA = 0.05f;
      auto m = rslt::MakeMedium(12, 12, 12,
        [&](int, int, int, float& s, float& a, float&)
        {
          s = 0.5f;
          a = sigmaA;
        });
      std::vector<float> src(m.ss.size(), 0.3f);
      rs::TransportSettings s;
      rs::testing::LatticeControls sControls;
      s.lattice = mode;
      sControls.reflectingBoundary = true;
      s.convergenceThreshold = 1e-6;
      s.maxIterations = 100000;
      rs::TransportResult r;
      if (!rs::testing::RunLattice(transport, m.volume(), src, s, sControls, r))
      {
        std::printf("FAIL: %s\n", transport.LastError().c_str());
        return 1;
      }
      double worst = 0.0;
      for (int z = 0; z < 12; ++z)
        for (int y = 0; y < 12; ++y)
          for (int x = 0; x < 12; ++x)
          {
            const std::size_t i = m.index(x, y, z);
            const double V = rslt::VoxelVolume(m, x, y, z);
            worst =
              std::max(worst, std::abs(r.scatteredIrradiance[3 * i] / (0.3 / (sigmaA * V)) - 1.0));
          }
      std::snprintf(
        what, sizeof(what), "%s: uniform source in reflecting absorber, worst voxel", name);
      ok &= rslt::Check(what, 1.0 + worst, 1.0, 0.01);
    }
    // c) vacuum walls, energy balance at several albedos.
    for (double albedo : { 0.5, 0.9, 0.99, 0.999 })
    {
      const auto m = rslt::HomogeneousCube(20, albedo);
      const std::vector<float> src = rslt::PointSource(m, 10, 9, 8);
      rs::TransportSettings s;
      rs::testing::LatticeControls sControls;
      s.lattice = mode;
      s.convergenceThreshold = 1e-4;
      rs::TransportResult r;
      if (!rs::testing::RunLattice(transport, m.volume(), src, s, sControls, r))
      {
        std::printf("FAIL: %s\n", transport.LastError().c_str());
        return 1;
      }
      const rs::EnergyBudget& b = r.budget;
      std::snprintf(
        what, sizeof(what), "%s albedo %.3f: injected = absorbed+escaped+remaining", name, albedo);
      ok &= rslt::Bookkeeping(
        what, b.latticeAbsorbed.x + b.latticeEscaped.x + b.latticeRemaining.x, b.latticeInjected.x);
      double tally = 0.0;
      for (int z = 0; z < 20; ++z)
        for (int y = 0; y < 20; ++y)
          for (int x = 0; x < 20; ++x)
          {
            const std::size_t i = m.index(x, y, z);
            const double V = rslt::VoxelVolume(m, x, y, z);
            tally += m.sa[3 * i] * r.scatteredIrradiance[3 * i] * V;
          }
      std::snprintf(
        what, sizeof(what), "%s albedo %.3f: absorbed = sum(sigma_a phi V)", name, albedo);
      ok &= rslt::Bookkeeping(what, b.latticeAbsorbed.x, tally);
      std::printf("      (%llu steps, remaining fraction %.2e, converged %d)\n",
        static_cast<unsigned long long>(r.lattice.iterations), r.lattice.remainingFraction,
        r.lattice.converged ? 1 : 0);
    }
  }
  return ok ? 0 : 1;
}
