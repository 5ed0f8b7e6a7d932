// The rays that carry the diffuse light leaving the medium onwards
// (rsEscapeRays.h) and the floor's reflected light (rsGroundPlaneMap.h):
//  - the exit law's sampler EddingtonCosine against its pdf mu + 3 mu^2 / 2:
//    the share of 10^6 samples in each of 10 bins of mu within 4 binomial
//    standard deviations of the pdf's integral over the bin, and the mean
//    cosine 17/24 (= int mu pdf) within 4 standard errors;
//  - GenerateEscapeRays on a slab's face: the normal is the face's axis,
//    every ray leaves into the face's half-space, they start one spacing out,
//    and their powers sum to the escaped power (to 1e-12: nothing is lost);
//  - the exit law tilted by the flux along the face (TangentialFluxRatio):
//    rho from a linear fluence exactly, clamped at 2/3, and the rays'
//    power-weighted mean tangential cosine 3 |rho| / 16 within 1% (4096
//    stratified rays, less the same rays' mean without the tilt), each channel's powers summing to
//    its escaped power;
//  - GenerateFloorRays under a box: every ray points up and starts on the
//    box, and a texel's rays carry albedo E texel^2 / K each.
#include "rsEscapeRays.h"
#include "rsGroundPlaneMap.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace
{
bool Report(bool ok, const char* what)
{
  std::printf("%s %s\n", ok ? "  ok " : "ERROR:", what);
  return ok;
}
}

int TestEscapeRays(int, char*[])
{
  bool ok = true;
  char what[200];
  // 1. The exit law's sampler.
  {
    const int N = 1000000, B = 10;
    std::vector<int> count(B, 0);
    double sum = 0.0, sum2 = 0.0;
    // Low-discrepancy (golden ratio) u, so that the test does not depend on a generator.
    for (int i = 0; i < N; ++i)
    {
      const double u = std::fmod(0.5 + 0.6180339887498949 * i, 1.0);
      const double mu = rs::EddingtonCosine(u);
      count[std::min(B - 1, static_cast<int>(mu * B))]++;
      sum += mu;
      sum2 += mu * mu;
    }
    auto cdf = [](double m) { return 0.5 * (m * m + m * m * m); };
    double worst = 0.0;
    for (int b = 0; b < B; ++b)
    {
      const double p = cdf((b + 1.0) / B) - cdf(double(b) / B);
      const double sd = std::sqrt(N * p * (1.0 - p));
      worst = std::max(worst, std::abs(count[b] - N * p) / sd);
    }
    std::snprintf(what, sizeof(what),
      "exit law: bin counts against the pdf's integrals, worst %.2f standard deviations (<= 4)",
      worst);
    ok &= Report(worst <= 4.0, what);
    const double mean = sum / N, se = std::sqrt((sum2 / N - mean * mean) / N);
    std::snprintf(what, sizeof(what),
      "exit law: mean cosine %.6f, expected 17/24 = %.6f (+- 4 x %.1e)", mean, 17.0 / 24.0, se);
    ok &= Report(std::abs(mean - 17.0 / 24.0) <= 4.0 * se, what);
  }
  // 2. Escape rays from a slab's face: the medium fills z <= 4 of a 9^3 grid.
  {
    const int n = 9;
    std::vector<float> ss(3 * n * n * n, 0.0f), sa(ss.size(), 0.0f);
    for (int z = 0; z <= 4; ++z)
      for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x)
        {
          const std::size_t i = x + n * (y + static_cast<std::size_t>(n) * z);
          for (int c = 0; c < 3; ++c)
          {
            ss[3 * i + c] = 1.0f;
          }
        }
    rs::MaterialVolume m;
    m.grid.dims = { { n, n, n } };
    m.grid.spacing = glm::dvec3(0.5);
    m.sigma_s = ss.data();
    m.sigma_a = sa.data();
    const glm::dvec3 normal = rs::MediumNormal(m, 4, 4, 4);
    std::snprintf(what, sizeof(what), "the face's normal (%.3f, %.3f, %.3f) is +z", normal.x,
      normal.y, normal.z);
    ok &= Report(glm::length(normal - glm::dvec3(0, 0, 1)) < 1e-12, what);
    std::vector<double> escaped(ss.size(), 0.0);
    const std::size_t site = 4 + n * (4 + static_cast<std::size_t>(n) * 4);
    escaped[3 * site] = 0.3;
    escaped[3 * site + 1] = 0.2;
    escaped[3 * site + 2] = 0.1;
    rs::Box box{ glm::dvec3(-10.0), glm::dvec3(10.0) };
    const rs::RaySet rays = rs::GenerateEscapeRays(m, escaped, 64, 3.0, box, 7);
    glm::dvec3 total(0.0);
    bool up = true, start = true;
    for (std::size_t k = 0; k < rays.size(); ++k)
    {
      total += rays.powers[k];
      up &= rays.directions[k].z > 0.0;
      start &= glm::length(rays.origins[k] - glm::dvec3(2.0, 2.0, 2.5)) < 1e-12;
    }
    std::snprintf(
      what, sizeof(what), "%zu escape rays: all leave the face, from one spacing out", rays.size());
    ok &= Report(rays.size() == 64 && up && start, what);
    std::snprintf(what, sizeof(what), "escape rays carry (%.12f, %.12f, %.12f) of (0.3, 0.2, 0.1)",
      total.x, total.y, total.z);
    ok &= Report(glm::length(total - glm::dvec3(0.3, 0.2, 0.1)) < 1e-12, what);

    // 2b. The exit law tilted by the flux along the face. The fluence
    // phi = (1 + 0.1 x) (1 + 0.3 (4 - z)) (x, z in spacings) grows along +x
    // and into the medium; channel c has sigma_t = 1, 2, 4. At the face the
    // normal part of the gradient is not flux along it, and the central
    // difference of a linear phi is exact: rho = -2 (0.1 / h) / (3 sigma_t
    // 1.4) x-hat.
    std::vector<float> ssTilt(ss);
    for (std::size_t i = 0; i < ssTilt.size(); i += 3)
    {
      ssTilt[i + 1] *= 2.0f;
      ssTilt[i + 2] *= 4.0f;
    }
    rs::MaterialVolume tilt = m;
    tilt.sigma_s = ssTilt.data();
    std::vector<double> phi(ss.size(), 0.0);
    for (int z = 0; z <= 4; ++z)
      for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x)
        {
          const std::size_t i = x + n * (y + static_cast<std::size_t>(n) * z);
          for (int c = 0; c < 3; ++c)
          {
            phi[3 * i + c] = (1.0 + 0.1 * x) * (1.0 + 0.3 * (4 - z));
          }
        }
    const double sigmaT[3] = { 1.0, 2.0, 4.0 };
    double worst = 0.0;
    glm::dvec3 rho[3];
    for (int c = 0; c < 3; ++c)
    {
      rho[c] = rs::TangentialFluxRatio(tilt, phi, 4, 4, 4, c, normal);
      const glm::dvec3 expected(-2.0 * (0.1 / 0.5) / (3.0 * sigmaT[c] * 1.4), 0.0, 0.0);
      worst = std::max(worst, glm::length(rho[c] - expected));
    }
    std::snprintf(what, sizeof(what),
      "tangential flux ratio rho = J_t / J_n: x components %.6f, %.6f, %.6f, worst error %.1e "
      "(<= 1e-12)",
      rho[0].x, rho[1].x, rho[2].x, worst);
    ok &= Report(worst <= 1e-12, what);
    // A steep gradient is clamped to |rho| = 2/3, where L stays >= 0 at grazing exit.
    std::vector<double> steep(phi);
    steep[3 * (5 + n * (4 + static_cast<std::size_t>(n) * 4))] *= 100.0;
    const double clamped = glm::length(rs::TangentialFluxRatio(tilt, steep, 4, 4, 4, 0, normal));
    std::snprintf(what, sizeof(what), "a steep gradient's |rho| %.12f is clamped to 2/3", clamped);
    ok &= Report(std::abs(clamped - 2.0 / 3.0) < 1e-12, what);
    // The rays' powers follow L ~ 2 + 3 mu + 3 rho . w: the power-weighted
    // mean of w . rho-hat is int mu L (w . rho-hat) / int mu L = 3 |rho| / 16,
    // and each channel's powers still sum to the escaped power.
    const int K = 4096;
    // The same seed without the fluence gives the same directions with equal
    // powers: their mean w.x (the strata's residual, about 1e-4) is taken off.
    const rs::RaySet tilted = rs::GenerateEscapeRays(tilt, escaped, K, 3.0, box, 11, nullptr, &phi);
    const rs::RaySet plain = rs::GenerateEscapeRays(tilt, escaped, K, 3.0, box, 11);
    glm::dvec3 sum(0.0), lean(0.0);
    for (std::size_t k = 0; k < tilted.size() && k < plain.size(); ++k)
    {
      sum += tilted.powers[k];
      lean += tilted.powers[k] * tilted.directions[k].x - plain.powers[k] * plain.directions[k].x;
    }
    double worstLean = 0.0;
    for (int c = 0; c < 3; ++c)
    {
      const double expected = -3.0 * glm::length(rho[c]) / 16.0;
      worstLean = std::max(worstLean, std::abs(lean[c] / sum[c] / expected - 1.0));
    }
    std::snprintf(what, sizeof(what),
      "tilted exit law: mean w.x %.5f, %.5f, %.5f against -3 |rho| / 16 = %.5f, %.5f, %.5f "
      "(worst %.2e, <= 1e-2); powers sum to the escaped power (%.1e)",
      lean.x / sum.x, lean.y / sum.y, lean.z / sum.z, -3.0 * glm::length(rho[0]) / 16.0,
      -3.0 * glm::length(rho[1]) / 16.0, -3.0 * glm::length(rho[2]) / 16.0, worstLean,
      glm::length(sum - glm::dvec3(0.3, 0.2, 0.1)));
    ok &= Report(tilted.size() == static_cast<std::size_t>(K) && worstLean <= 1e-2 &&
        glm::length(sum - glm::dvec3(0.3, 0.2, 0.1)) < 1e-12,
      what);
  }
  // 3. Floor rays: one lit texel under a box.
  {
    rs::GroundPlane plane;
    plane.enabled = true;
    plane.origin = glm::dvec3(0.0, 0.0, -2.0);
    plane.albedo = glm::dvec3(0.5);
    rs::PlaneIrradiance map;
    map.texel = 0.1;
    map.nu = map.nv = 1;
    map.origin = glm::dvec3(-0.05, -0.05, -2.0);
    const std::vector<double> E{ 2.0, 2.0, 2.0 };
    rs::Box box{ glm::dvec3(-1.0), glm::dvec3(1.0) };
    const rs::RaySet rays = rs::GenerateFloorRays(plane, map, E, box, 256, 3);
    bool up = true, onBox = true, power = true;
    for (std::size_t k = 0; k < rays.size(); ++k)
    {
      up &= rays.directions[k].z > 0.0;
      onBox &= std::abs(rays.origins[k].z + 1.0) < 1e-9 ||
        std::abs(std::abs(rays.origins[k].x) - 1.0) < 1e-9 ||
        std::abs(std::abs(rays.origins[k].y) - 1.0) < 1e-9;
      power &= std::abs(rays.powers[k].x - 0.5 * 2.0 * 0.01 / 256) < 1e-15;
    }
    // The box subtends a cone of half-angle atan(1 / 1) at least around the
    // normal: more than sin^2(45 deg) = half of the cosine-weighted rays hit it.
    std::snprintf(what, sizeof(what),
      "%zu of 256 floor rays reach the box: up, starting on it, albedo E texel^2 / K each",
      rays.size());
    ok &= Report(rays.size() > 128 && rays.size() < 256 && up && onBox && power, what);
  }
  return ok ? 0 : 1;
}
