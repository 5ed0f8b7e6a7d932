// The ground plane map's noise filter (rsPlaneFilter.h) on synthetic maps
// built from hits, as rs_plane_deposit accumulates them (power per channel,
// and the square root of each hit's luminance):
//  - bookkeeping: the map's total power, per channel, is unchanged (1e-12)
//    for a map of 4000 hits with powers spread over 4 decades;
//  - a texel of 100 equal hits (a caustic) keeps its power; a lone hit in an
//    empty map is spread evenly over (2 PlaneFilterMaxRadius + 1)^2 texels;
//  - a uniform truth sampled by 0.4 equal hits per texel (Poisson): the
//    texel-to-texel relative standard deviation falls from 1/sqrt(0.4) =
//    1.58 to at most 0.5 (about 1/sqrt(PlaneFilterMinHits) with the square's
//    lumps), and the mean over the map stays within 1e-12 of the unfiltered;
//  - sizes that do not match leave the map unchanged.
#include "rsPlaneFilter.h"
#include "rsRandom.h"

#include <cmath>
#include <cstdio>
#include <vector>

namespace
{
struct Map
{
  int nu, nv;
  std::vector<double> power, roots;
  Map(int u, int v)
    : nu(u)
    , nv(v)
    , power(3 * static_cast<std::size_t>(u) * v, 0.0)
    , roots(static_cast<std::size_t>(u) * v, 0.0)
  {
  }
  void Hit(int a, int b, double r, double g, double bl)
  {
    const std::size_t t = a + static_cast<std::size_t>(this->nu) * b;
    this->power[3 * t] += r;
    this->power[3 * t + 1] += g;
    this->power[3 * t + 2] += bl;
    this->roots[t] += std::sqrt((r + g + bl) / 3.0);
  }
  double Total(int c) const
  {
    double s = 0.0;
    for (std::size_t t = 0; t < this->roots.size(); ++t)
    {
      s += this->power[3 * t + c];
    }
    return s;
  }
  double At(int a, int b) const
  {
    return this->power[3 * (a + static_cast<std::size_t>(this->nu) * b)];
  }
};

bool Report(bool ok, const char* what)
{
  std::printf("%s %s\n", ok ? "  ok " : "FAIL:", what);
  return ok;
}

/** Relative std of channel 0 over the texels at least `margin` from the edges. */
double Noise(const Map& m, int margin, double& mean)
{
  double s = 0.0, s2 = 0.0;
  int n = 0;
  for (int b = margin; b < m.nv - margin; ++b)
  {
    for (int a = margin; a < m.nu - margin; ++a)
    {
      s += m.At(a, b);
      s2 += m.At(a, b) * m.At(a, b);
      ++n;
    }
  }
  mean = s / n;
  return std::sqrt(std::max(0.0, s2 / n - mean * mean)) / mean;
}
}

int TestPlaneFilter(int, char*[])
{
  bool ok = true;
  rs::Random rng(12345);
  {
    Map m(40, 30);
    for (int k = 0; k < 4000; ++k)
    {
      const double P = std::pow(10.0, -4.0 * rng.uniform());
      m.Hit(static_cast<int>(rng.uniform() * 40) % 40, static_cast<int>(rng.uniform() * 30) % 30, P,
        0.5 * P, 0.25 * P);
    }
    const double before[3] = { m.Total(0), m.Total(1), m.Total(2) };
    rs::PlaneFilterDeposits(m.power, m.roots, m.nu, m.nv);
    double worst = 0.0;
    for (int c = 0; c < 3; ++c)
    {
      worst = std::max(worst, std::abs(m.Total(c) / before[c] - 1.0));
    }
    std::printf("      total power after filtering: worst relative change %.1e\n", worst);
    ok &= Report(worst <= 1e-12, "bookkeeping: the filter keeps the map's power (1e-12)");
  }
  {
    Map m(31, 31);
    for (int k = 0; k < 100; ++k)
    {
      m.Hit(5, 5, 1.0, 1.0, 1.0);
    }
    m.Hit(20, 20, 1.0, 1.0, 1.0);
    rs::PlaneFilterDeposits(m.power, m.roots, m.nu, m.nv);
    ok &= Report(m.At(5, 5) == 100.0, "a texel of 100 equal hits keeps its power");
    const int R = rs::PlaneFilterMaxRadius;
    const double share = 1.0 / ((2 * R + 1) * (2 * R + 1));
    bool even = true;
    for (int b = 20 - R - 1; b <= 20 + R + 1; ++b)
    {
      for (int a = 20 - R - 1; a <= 20 + R + 1; ++a)
      {
        const bool inside = std::abs(a - 20) <= R && std::abs(b - 20) <= R;
        even &= std::abs(m.At(a, b) - (inside ? share : 0.0)) <= 1e-15;
      }
    }
    ok &= Report(even, "a lone hit is spread evenly over the largest square");
  }
  {
    Map m(64, 64);
    // 0.4 hits per texel on average, Poisson: a uniform truth of 0.4.
    for (int k = 0; k < static_cast<int>(0.4 * 64 * 64); ++k)
    {
      m.Hit(static_cast<int>(rng.uniform() * 64) % 64, static_cast<int>(rng.uniform() * 64) % 64,
        1.0, 1.0, 1.0);
    }
    double meanBefore, meanAfter;
    const double before = Noise(m, 0, meanBefore);
    rs::PlaneFilterDeposits(m.power, m.roots, m.nu, m.nv);
    const double after = Noise(m, 0, meanAfter);
    std::printf("      0.4 hits per texel: relative std %.3f before, %.3f after (limit 0.5); "
                "mean %.6f before, %.6f after\n",
      before, after, meanBefore, meanAfter);
    ok &= Report(after <= 0.5, "sparse hits: the filtered map's noise");
    ok &= Report(std::abs(meanAfter / meanBefore - 1.0) <= 1e-12, "sparse hits: the mean is kept");
  }
  {
    Map m(8, 8);
    m.Hit(3, 3, 1.0, 1.0, 1.0);
    const std::vector<double> copy = m.power;
    std::vector<double> shortRoots(10, 1.0);
    rs::PlaneFilterDeposits(m.power, shortRoots, m.nu, m.nv);
    ok &= Report(m.power == copy, "mismatched sizes leave the map unchanged");
  }
  return ok ? 0 : 1;
}
