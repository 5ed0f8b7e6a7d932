// The rays that carry the diffuse light leaving the medium onwards
// (rsEscapeRays.h) and the floor's reflected light (rsGroundPlaneMap.h):
//  - the exit law's sampler EddingtonCosine against its pdf mu + 3 mu^2 / 2:
//    the share of 10^6 samples in each of 10 bins of mu within 4 binomial
//    standard deviations of the pdf's integral over the bin, and the mean
//    cosine 17/24 (= int mu pdf) within 4 standard errors;
//  - GenerateEscapeRays on a slab's face: the normal is the face's axis,
//    every ray leaves into the face's half-space, they start one spacing out,
//    and their powers sum to the escaped power (to 1e-12: nothing is lost);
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
