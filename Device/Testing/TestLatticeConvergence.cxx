// Convergence of the lattice. In a finite medium the slowest diffusion mode
// decays with the time 3 sigma_t Ld^2 / (1 + 3 pi^2 Ld^2 / L^2) (per unit
// speed; Ld^2 = 1 / (3 sigma_a sigma_t) the diffusion length squared, L the
// extrapolated size), so the steps of the plain iteration to converge grow
// with the albedo and level off. Checks of the plain iteration (global
// lattice, no tail extrapolation): the steps grow from albedo 0.5 to 0.999;
// the growth from 0.99 to 0.999 follows the decay-time ratio within 35% (an
// infinite medium would give 10x); the residual estimate falls
// geometrically; and the result at albedo 0.999 with threshold 1e-3 differs
// from a run to 1e-7 by less than 2 * 1e-3. Checks of the extrapolated tail
// (the default): at albedo 0.99 and 0.999, global and blocked lattice,
// threshold 1e-3, the fluence field lies within 1e-3 (relative L2) of the
// plain run to 1e-7 in fewer steps, and the budget injected = absorbed +
// escaped + remaining still closes.
#include "rsDeviceTesting.h"
#include "rsLatticeTestUtilities.h"

#include <map>

namespace
{
using Mode = rs::TransportSettings::LatticeMode;

rs::TransportResult Run(rs::LightTransport& t, double albedo, double threshold, bool& ok,
  bool extrapolate = false, Mode mode = Mode::Automatic)
{
  const auto m = rslt::HomogeneousCube(32, albedo);
  const std::vector<float> src = rslt::PointSource(m, 16, 16, 16);
  rs::TransportSettings s;
  s.convergenceThreshold = threshold;
  s.maxIterations = 1000000;
  s.latticeExtrapolation = extrapolate;
  s.lattice = mode;
  rs::TransportResult r;
  if (!rs::testing::RunLattice(t, m.volume(), src, s, rs::testing::LatticeControls(), r))
  {
    std::printf("FAIL: %s\n", t.LastError().c_str());
    ok = false;
  }
  return r;
}

double DecayTime(double albedo, double L)
{
  const double pi = 3.14159265358979323846;
  const double sigmaT = 1.0, sigmaA = 1.0 - albedo;
  const double Ld2 = 1.0 / (3.0 * sigmaA * sigmaT);
  return 3.0 * sigmaT * Ld2 / (1.0 + 3.0 * pi * pi * Ld2 / (L * L));
}

double Total(const rs::TransportResult& r)
{
  double t = 0.0;
  for (std::size_t i = 0; i < r.scatteredIrradiance.size(); i += 3)
  {
    t += r.scatteredIrradiance[i];
  }
  return t;
}

/** Relative L2 distance of the scattered fluence fields (all channels). */
double FieldError(const rs::TransportResult& r, const rs::TransportResult& reference)
{
  double d2 = 0.0, r2 = 0.0;
  for (std::size_t i = 0; i < reference.scatteredIrradiance.size(); ++i)
  {
    const double d = double(r.scatteredIrradiance[i]) - reference.scatteredIrradiance[i];
    d2 += d * d;
    r2 += double(reference.scatteredIrradiance[i]) * reference.scatteredIrradiance[i];
  }
  return std::sqrt(d2 / r2);
}
}

int TestLatticeConvergence(int, char*[])
{
  bool ok = true;
  rs::LightTransport t;
  const double L = 31.0 + 2.0 * 0.7104; // extrapolated size (vacuum walls)
  std::vector<double> steps;
  // The plain global lattice (the default on CPU devices) to 1e-3; the
  // extrapolated tail's checks below compare with these runs too.
  std::map<double, rs::TransportResult> plainGlobal;
  for (double albedo : { 0.5, 0.9, 0.99, 0.999 })
  {
    const rs::TransportResult& r = plainGlobal[albedo] =
      Run(t, albedo, 1e-3, ok, false, Mode::Global);
    steps.push_back(static_cast<double>(r.lattice.iterations));
    std::printf("albedo %.3f: %6llu steps to converge (decay time %.1f), remaining %.2e\n", albedo,
      static_cast<unsigned long long>(r.lattice.iterations), DecayTime(albedo, L),
      r.lattice.remainingFraction);
    ok &= r.lattice.converged;
  }
  for (std::size_t i = 1; i < steps.size(); ++i)
  {
    if (!(steps[i] > steps[i - 1]))
    {
      std::printf("FAIL: steps do not grow with the albedo\n");
      ok = false;
    }
  }
  ok &= rslt::Check("step growth 0.99 -> 0.999 vs decay-time ratio", steps[3] / steps[2],
    DecayTime(0.999, L) / DecayTime(0.99, L), 0.35);

  // Geometric fall of the residual over the late launches at albedo 0.999.
  const rs::TransportResult fine = Run(t, 0.999, 1e-7, ok, false, Mode::Global);
  const auto& h = fine.lattice.history;
  std::vector<double> ratios;
  for (std::size_t i = h.size() / 2; i + 1 < h.size(); ++i)
  {
    if (std::isfinite(h[i]) && std::isfinite(h[i + 1]) && h[i] > 0)
    {
      ratios.push_back(h[i + 1] / h[i]);
    }
  }
  double mean = 0.0, var = 0.0;
  for (double q : ratios)
  {
    mean += q / ratios.size();
  }
  for (double q : ratios)
  {
    var += (q - mean) * (q - mean) / ratios.size();
  }
  const bool geometric = ratios.size() >= 5 && mean < 1.0 && std::sqrt(var) < 0.05;
  std::printf("%s residual ratio over the last %zu launches: mean %.4f, std %.4f\n",
    geometric ? "  ok " : "FAIL:", ratios.size(), mean, std::sqrt(var));
  ok &= geometric;

  const rs::TransportResult& coarse = plainGlobal[0.999];
  const double diff = std::abs(Total(coarse) / Total(fine) - 1.0);
  std::printf("%s threshold 1e-3 vs 1e-7 at albedo 0.999: total fluence differs by %.2e (< 2e-3)\n",
    diff < 2e-3 ? "  ok " : "FAIL:", diff);
  ok &= diff < 2e-3;

  // The extrapolated tail against the plain iteration to 1e-7.
  for (Mode mode : { Mode::Global, Mode::Blocked })
  {
    for (double albedo : { 0.99, 0.999 })
    {
      const bool global = mode == Mode::Global;
      const rs::TransportResult reference =
        global && albedo == 0.999 ? fine : Run(t, albedo, 1e-7, ok, false, mode);
      const rs::TransportResult plain =
        global ? plainGlobal[albedo] : Run(t, albedo, 1e-3, ok, false, mode);
      const rs::TransportResult tail = Run(t, albedo, 1e-3, ok, true, mode);
      const char* name = global ? "global" : "blocked";
      const double err = FieldError(tail, reference);
      const bool fewer = tail.lattice.iterations < plain.lattice.iterations;
      std::printf("%s %s lattice, albedo %.3f: %llu steps extrapolated (%s), %llu plain "
                  "(%.2fx); field vs 1e-7 %.2e extrapolated (< 1e-3), %.2e plain; "
                  "estimated error %.2e\n",
        fewer && err < 1e-3 && tail.lattice.extrapolated ? "  ok " : "FAIL:", name, albedo,
        static_cast<unsigned long long>(tail.lattice.iterations),
        tail.lattice.extrapolated ? "yes" : "no",
        static_cast<unsigned long long>(plain.lattice.iterations),
        double(plain.lattice.iterations) / double(tail.lattice.iterations), err,
        FieldError(plain, reference), tail.lattice.errorEstimate);
      ok &= fewer && err < 1e-3 && tail.lattice.extrapolated && tail.lattice.converged;
      const rs::EnergyBudget& b = tail.budget;
      char what[96];
      std::snprintf(what, sizeof(what),
        "%s, albedo %.3f: injected = absorbed + escaped + remaining", name, albedo);
      ok &= rslt::Bookkeeping(
        what, b.latticeInjected.x, b.latticeAbsorbed.x + b.latticeEscaped.x + b.latticeRemaining.x);
    }
  }
  return ok ? 0 : 1;
}
