#include "rsPlaneFilter.h"

#include <algorithm>
#include <cstddef>

namespace rs
{
namespace
{
/** A summed-area table of one value per texel: Sum(a0, b0, a1, b1) over the inclusive box. */
struct AreaSums
{
  int nu = 0, nv = 0;
  std::vector<double> s; // (nu + 1) (nv + 1)

  AreaSums(const std::vector<double>& v, int nu_, int nv_, int stride, int offset)
    : nu(nu_)
    , nv(nv_)
    , s(static_cast<std::size_t>(nu_ + 1) * (nv_ + 1), 0.0)
  {
    for (int b = 0; b < nv; ++b)
    {
      double row = 0.0;
      for (int a = 0; a < nu; ++a)
      {
        row +=
          v[static_cast<std::size_t>(stride) * (a + static_cast<std::size_t>(nu) * b) + offset];
        this->at(a + 1, b + 1) = this->at(a + 1, b) + row;
      }
    }
  }
  double& at(int a, int b) { return this->s[a + static_cast<std::size_t>(this->nu + 1) * b]; }
  double Sum(int a0, int b0, int a1, int b1)
  {
    return this->at(a1 + 1, b1 + 1) - this->at(a0, b1 + 1) - this->at(a1 + 1, b0) +
      this->at(a0, b0);
  }
};
}

//------------------------------------------------------------------------------
void PlaneFilterDeposits(std::vector<double>& power, const std::vector<double>& roots, int nu,
  int nv, double minHits, int maxRadius)
{
  const std::size_t texels = static_cast<std::size_t>(std::max(nu, 0)) * std::max(nv, 0);
  if (texels == 0 || power.size() != 3 * texels || roots.size() != texels)
  {
    return;
  }
  std::vector<double> lum(texels);
  for (std::size_t t = 0; t < texels; ++t)
  {
    lum[t] = (power[3 * t] + power[3 * t + 1] + power[3 * t + 2]) / 3.0;
  }
  AreaSums L(lum, nu, nv, 1, 0), S(roots, nu, nv, 1, 0);
  // The spreads, added to a difference array per channel and summed up after.
  std::vector<double> diff(3 * static_cast<std::size_t>(nu + 1) * (nv + 1), 0.0);
  std::vector<double> out(power.size(), 0.0);
  auto spread = [&](int a0, int b0, int a1, int b1, const double* p)
  {
    const double n = static_cast<double>(a1 - a0 + 1) * (b1 - b0 + 1);
    for (int c = 0; c < 3; ++c)
    {
      const double v = p[c] / n;
      auto d = [&](int a, int b) -> double&
      { return diff[3 * (a + static_cast<std::size_t>(nu + 1) * b) + c]; };
      d(a0, b0) += v;
      d(a1 + 1, b0) -= v;
      d(a0, b1 + 1) -= v;
      d(a1 + 1, b1 + 1) += v;
    }
  };
  for (int b = 0; b < nv; ++b)
  {
    for (int a = 0; a < nu; ++a)
    {
      const std::size_t t = a + static_cast<std::size_t>(nu) * b;
      const double* p = &power[3 * t];
      if (!(p[0] > 0.0 || p[1] > 0.0 || p[2] > 0.0))
      {
        continue;
      }
      const double root = roots[t];
      if (!(lum[t] > 0.0) || root * root >= minHits * lum[t])
      {
        for (int c = 0; c < 3; ++c)
        {
          out[3 * t + c] += p[c];
        }
        continue;
      }
      int r = 1;
      for (; r < maxRadius; ++r)
      {
        const int a0 = std::max(0, a - r), a1 = std::min(nu - 1, a + r);
        const int b0 = std::max(0, b - r), b1 = std::min(nv - 1, b + r);
        const double l = L.Sum(a0, b0, a1, b1), root = S.Sum(a0, b0, a1, b1);
        if (root * root >= minHits * l)
        {
          break;
        }
      }
      spread(std::max(0, a - r), std::max(0, b - r), std::min(nu - 1, a + r),
        std::min(nv - 1, b + r), p);
    }
  }
  // Integrate the difference array.
  for (int c = 0; c < 3; ++c)
  {
    std::vector<double> acc(static_cast<std::size_t>(nu + 1) * (nv + 1), 0.0);
    for (int b = 0; b < nv; ++b)
    {
      for (int a = 0; a < nu; ++a)
      {
        const std::size_t k = a + static_cast<std::size_t>(nu + 1) * b;
        double v = diff[3 * k + c];
        if (a > 0)
        {
          v += acc[k - 1];
        }
        if (b > 0)
        {
          v += acc[k - (nu + 1)];
        }
        if (a > 0 && b > 0)
        {
          v -= acc[k - (nu + 1) - 1];
        }
        acc[k] = v;
        out[3 * (a + static_cast<std::size_t>(nu) * b) + c] += v;
      }
    }
  }
  power.swap(out);
}

}
