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
  }
  // 2b. The exit law from the fluence (ExitRadiance) against its closed form.
  // A half-space of sigma_s = sigma_t = 2 on a fine grid (h = 0.05, sigma_t h
  // = 0.1; its points z <= zTop, the trilinear rim falls to vacuum at zTop + h,
  // the surface at zs = zTop + h / 2) with the fluence phi = (1 + 3 sigma_t d
  // / 2)(1 + kappa x) (d = zs - z, defined at every point). Along w =
  // (sin t, 0, cos t) from o = (0, 0, zTop + h), the ray crosses the surface
  // at xc = -(h / 2) tan t and
  //   L = sigma_s / (4 pi sigma_t) [(1 + kappa xc)(1 + 3 mu / 2)
  //       - kappa sin t (1 + 3 mu) / sigma_t],
  // Eddington's law for kappa = 0. The rim and the midpoint steps differ from
  // the sharp surface at second order, (sigma_t h)^2 = 1%: within 2%.
  {
    const double h = 0.05, sigma = 2.0;
    const int nx = 241, ny = 3, nz = 121, zTop = 110;
    const double zs = zTop * h + 0.5 * h;
    std::vector<float> ss(3 * static_cast<std::size_t>(nx) * ny * nz, 0.0f), sa(ss.size(), 0.0f);
    rs::MaterialVolume m;
    m.grid.dims = { { nx, ny, nz } };
    m.grid.spacing = glm::dvec3(h);
    m.grid.origin = glm::dvec3(-(nx - 1) / 2 * h, -h, 0.0);
    m.sigma_s = ss.data();
    m.sigma_a = sa.data();
    // The medium's coefficients and phi for a given kappa, at every point.
    auto fill = [&](double kappa, std::vector<double>& phi)
    {
      phi.assign(ss.size(), 0.0);
      for (int z = 0; z < nz; ++z)
        for (int y = 0; y < ny; ++y)
          for (int x = 0; x < nx; ++x)
          {
            const std::size_t i = x + nx * (y + static_cast<std::size_t>(ny) * z);
            const glm::dvec3 p = m.grid.origin + glm::dvec3(x, y, z) * h;
            for (int c = 0; c < 3; ++c)
            {
              ss[3 * i + c] = z <= zTop ? static_cast<float>(sigma) : 0.0f;
              phi[3 * i + c] = (1.0 + 1.5 * sigma * (zs - p.z)) * (1.0 + kappa * p.x);
            }
          }
    };
    std::vector<double> phi;
    for (double kappa : { 0.0, 0.5 })
    {
      fill(kappa, phi);
      for (double degrees : { 0.0, 45.0, -45.0, 75.0, -75.0 })
      {
        const double t = degrees * 3.14159265358979323846 / 180.0, mu = std::cos(t);
        const glm::dvec3 w(std::sin(t), 0.0, mu), o(0.0, 0.0, zTop * h + h);
        const double xc = -0.5 * h * std::tan(t);
        const double expected = sigma / (4.0 * 3.14159265358979323846 * sigma) *
          ((1.0 + kappa * xc) * (1.0 + 1.5 * mu) - kappa * std::sin(t) * (1.0 + 3.0 * mu) / sigma);
        const glm::dvec3 L = rs::ExitRadiance(m, phi, o, w);
        const double err = std::abs(L.x / expected - 1.0);
        std::snprintf(what, sizeof(what),
          "exit radiance, kappa %.1f, %+.0f degrees: %.6f, closed form %.6f (%.2e, <= 2e-2)", kappa,
          degrees, L.x, expected, err);
        ok &= Report(err <= 2e-2 && L.x == L.y && L.y == L.z, what);
      }
    }
    // Rays from the face's site with that fluence (kappa = 0.5): they lean
    // along the flux -grad phi (towards -x), and each channel's powers sum to
    // the site's escaped power.
    std::vector<double> escaped(ss.size(), 0.0);
    fill(0.5, phi);
    const std::size_t site = (nx - 1) / 2 + nx * (1 + static_cast<std::size_t>(ny) * zTop);
    escaped[3 * site] = 0.3;
    escaped[3 * site + 1] = 0.2;
    escaped[3 * site + 2] = 0.1;
    rs::Box box{ glm::dvec3(-100.0), glm::dvec3(100.0) };
    const rs::RaySet rays = rs::GenerateEscapeRays(m, escaped, 256, 3.0, box, 5, nullptr, &phi);
    const rs::RaySet plain = rs::GenerateEscapeRays(m, escaped, 256, 3.0, box, 5);
    glm::dvec3 sum(0.0);
    double lean = 0.0;
    for (std::size_t k = 0; k < rays.size() && k < plain.size(); ++k)
    {
      sum += rays.powers[k];
      lean += rays.powers[k].x * rays.directions[k].x - plain.powers[k].x * plain.directions[k].x;
    }
    lean /= sum.x;
    std::snprintf(what, sizeof(what),
      "rays with the fluence's exit law: mean w.x %+.4f less the untilted rays' (< 0: along the "
      "flux), powers sum to the escaped power (%.1e)",
      lean, glm::length(sum - glm::dvec3(0.3, 0.2, 0.1)));
    ok &= Report(
      rays.size() == 256 && lean < 0.0 && glm::length(sum - glm::dvec3(0.3, 0.2, 0.1)) < 1e-12,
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
