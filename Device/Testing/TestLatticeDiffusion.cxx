// Diffusion theory: an isotropic point source in a large
// homogeneous cube (96^3, mean free path 1 voxel, albedo 0.99). Away from the
// source and the walls the fluence is phi ~ exp(-mu_eff r) / r, so the slope of
// ln(r phi) against r must equal -mu_eff = -sqrt(3 sigma_a sigma_t) within 5%,
// along an axis and along the body diagonal. The naive mapping of the lattice
// scattering parameter (s = sigma_s h) is printed for comparison. The same
// fits' amplitudes A (r phi = A exp(-mu r)) are printed against S / (4 pi D),
// the physics target of 5%: missed along the axis (Documentation/lattice-boltzmann.md).
#include "rsDeviceTesting.h"
#include "rsLatticeTestUtilities.h"

namespace
{
/** Least-squares slope of y(x); its intercept in *icpt. */
double Slope(const std::vector<double>& x, const std::vector<double>& y, double* icpt)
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
  const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  *icpt = (sy - slope * sx) / n;
  return slope;
}
}

int TestLatticeDiffusion(int, char*[])
{
  const int N = 96, c = 48;
  const float sigmaT = 1.0f, albedo = 0.99f;
  auto m = rslt::MakeMedium(N, N, N,
    [&](int, int, int, float& s, float& a, float&)
    {
      s = albedo * sigmaT;
      a = (1.0f - albedo) * sigmaT;
    });
  std::vector<float> src(m.ss.size(), 0.0f);
  for (int ch = 0; ch < 3; ++ch)
  {
    src[3 * m.index(c, c, c) + ch] = 1.0f;
  }
  rs::TransportSettings s;
  s.convergenceThreshold = 1e-5;
  rs::LightTransport transport;
  rs::TransportResult r;
  if (!rs::testing::RunLattice(transport, m.volume(), src, s, rs::testing::LatticeControls(), r))
  {
    std::printf("FAIL: %s\n", transport.LastError().c_str());
    return 1;
  }
  std::printf("%llu lattice steps, %.3f s device time, %.3g site updates/s\n",
    static_cast<unsigned long long>(r.lattice.iterations), r.lattice.seconds,
    static_cast<double>(r.lattice.iterations) * N * N * N / r.lattice.seconds);
  const double muEff = std::sqrt(3.0 * (1.0 - albedo) * sigmaT * sigmaT);
  bool ok = true;
  for (int diagonal = 0; diagonal < 2; ++diagonal)
  {
    std::vector<double> x, y;
    for (int k = 1; k < 40; ++k)
    {
      const double rr = diagonal ? k * std::sqrt(3.0) : k;
      if (rr < 8.0 || rr > 32.0)
      {
        continue;
      }
      const std::size_t i = diagonal ? m.index(c + k, c + k, c + k) : m.index(c + k, c, c);
      x.push_back(rr);
      y.push_back(std::log(rr * r.scatteredIrradiance[3 * i]));
    }
    double icpt = 0.0;
    const double slope = Slope(x, y, &icpt);
    ok &= rslt::Check(diagonal ? "slope of ln(r phi) along the body diagonal (-mu_eff)"
                               : "slope of ln(r phi) along the x axis (-mu_eff)",
      -slope, muEff, 0.05);
    // The same fit's amplitude A of r phi = A exp(-mu r), against S / (4 pi D)
    // with S = 1 W injected and D = 1 / (3 sigma_t).
    const double amplitude = std::exp(icpt) / (3.0 * sigmaT / (4.0 * M_PI));
    std::printf("%s amplitude along the %s: %.4f of S / (4 pi D) (target 1 +- 0.05)\n",
      std::abs(amplitude - 1.0) <= 0.05 ? "  ok  " : "MISSED",
      diagonal ? "body diagonal" : "x axis", amplitude);
  }
  // What the naive mapping s = sigma_s h would give in a continuum: the
  // lattice diffusion coefficient h (2 - s) / (6 s).
  const double sNaive = albedo * sigmaT;
  const double muNaive = std::sqrt((1.0 - albedo) * sigmaT * 6.0 * sNaive / (2.0 - sNaive));
  std::printf("      naive mapping s = sigma_s h would give mu = %.4f (%.0f%% off); matched %.4f\n",
    muNaive, 100.0 * (muNaive / muEff - 1.0), muEff);
  return ok ? 0 : 1;
}
