// The extrapolation length of a conservative half-space (Milne's problem).
//
// A slab of albedo 1 between two vacuum faces, thick (about 48 mean free
// paths), lit near its front face: between the source and the back face the
// diffusion current is constant and the fluence falls linearly to zero at the
// extrapolated boundary, a distance lambda beyond the medium's surface. The
// exact transport value is lambda = 0.7104 / sigma_t (Case & Zweifel); the
// lattice must reach it within 8%. The slab is one-dimensional: a 2 x 2
// cross-section between the grid's reflecting walls (test mode), with vacuum
// voxels inside the grid at both ends. The surface lies half a site past the
// last medium site (the dual cell's face). Fitted region: the sites from 12
// mean free paths behind the source to 6 in front of the back face, where the
// fluence of a linear lattice solution is exactly linear. Each optical
// thickness per site tau = sigma_t h, for both lattices.
#include "rsDeviceTesting.h"
#include "rsLatticeTestUtilities.h"

namespace
{
/** Least-squares line y = a + b x. */
void Line(const std::vector<double>& x, const std::vector<double>& y, double& a, double& b)
{
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double n = static_cast<double>(x.size());
  for (std::size_t i = 0; i < x.size(); ++i)
  {
    sx += x[i];
    sy += y[i];
    sxx += x[i] * x[i];
    sxy += x[i] * y[i];
  }
  b = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  a = (sy - b * sx) / n;
}
}

int TestLatticeMilne(int, char*[])
{
  const double milne = 0.7104; // lambda sigma_t of the conservative half-space
  bool ok = true;
  for (const double tau : { 0.5, 1.0, 2.0, 4.0 })
  {
    for (const auto mode :
      { rs::TransportSettings::LatticeMode::Blocked, rs::TransportSettings::LatticeMode::Global })
    {
      const char* name = mode == rs::TransportSettings::LatticeMode::Blocked ? "blocked" : "global";
      // Medium sites 1 .. last, vacuum at 0 and last + 1; 48 mean free paths.
      const int last = static_cast<int>(std::lround(48.0 / tau));
      const int nx = last + 2;
      auto m = rslt::MakeMedium(nx, 2, 2,
        [&](int x, int, int, float& s, float& a, float&)
        {
          s = (x >= 1 && x <= last) ? static_cast<float>(tau) : 0.0f;
          a = 0.0f;
        });
      // The source: one mean free path inside the front face.
      const int xs = 1 + static_cast<int>(std::ceil(1.0 / tau));
      std::vector<float> src(m.ss.size(), 0.0f);
      for (int y = 0; y < 2; ++y)
      {
        for (int z = 0; z < 2; ++z)
        {
          for (int c = 0; c < 3; ++c)
          {
            src[3 * m.index(xs, y, z) + c] = 0.25f;
          }
        }
      }
      rs::TransportSettings s;
      s.lattice = mode;
      s.convergenceThreshold = 1e-7;
      s.maxIterations = 2000000;
      rs::testing::LatticeControls controls;
      controls.reflectingBoundary = true; // the grid's walls; the slab's faces stay vacuum
      rs::LightTransport transport;
      rs::TransportResult r;
      if (!rs::testing::RunLattice(transport, m.volume(), src, s, controls, r))
      {
        std::printf("FAIL: %s\n", transport.LastError().c_str());
        return 1;
      }
      // Fit in mean free paths from the source and the back face.
      std::vector<double> x, y;
      for (int k = 1; k <= last; ++k)
      {
        const double fromSource = (k - xs) * tau, toBack = (last - k) * tau;
        if (fromSource >= 12.0 && toBack >= 6.0)
        {
          x.push_back(k);
          y.push_back(r.scatteredIrradiance[3 * m.index(k, 0, 0)]);
        }
      }
      double a = 0, b = 0;
      Line(x, y, a, b);
      const double surface = last + 0.5;
      const double lambda = (-a / b - surface) * tau; // in mean free paths
      char what[160];
      std::snprintf(what, sizeof what,
        "%s, tau = %.1f: extrapolation length sigma_t lambda (fit %d sites)", name, tau,
        static_cast<int>(x.size()));
      ok &= rslt::Check(what, lambda, milne, 0.08);
      // Bookkeeping guard: everything injected leaves. Float32 per-site sums
      // of every step's escape (the global lattice adds to them once per
      // step, the blocked one once per launch of 8 steps, over 10^4 to 10^5
      // steps here).
      std::snprintf(what, sizeof what, "%s, tau = %.1f: escaped + remaining = injected", name, tau);
      ok &= rslt::Check(what, r.budget.latticeEscaped.x + r.budget.latticeRemaining.x,
        r.budget.latticeInjected.x,
        mode == rs::TransportSettings::LatticeMode::Blocked ? 1e-5 : 1e-4);
      std::printf("      %llu steps\n", static_cast<unsigned long long>(r.lattice.iterations));
    }
  }
  return ok ? 0 : 1;
}
