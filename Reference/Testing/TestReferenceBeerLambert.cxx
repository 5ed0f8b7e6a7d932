// Beer-Lambert through an absorbing slab in front of a uniform environment.
// The slab (sigma_a = 0.5, 1, 2 per unit in R, G, B on the point layers with
// 0.3 <= z <= 0.7, vacuum elsewhere) is seen by a parallel camera along -z:
// the trilinear profile's optical depth along z is sigma_a k h exactly (k the
// number of slab layers, h the spacing), so each pixel must read
// L_env exp(-sigma_a k h).
//  - FluenceMarching integrates it without Monte Carlo noise: relative error
//    below 1e-6 (aligned steps) for the parallel camera, and below 1e-5
//    against a fine quadrature for an oblique perspective camera.
//  - Refraction at the bounds: a wide box of uniform n = 1.5 and sigma_a = 0.5,
//    1 unit thick, seen by a parallel camera at 40 degrees from its normal:
//    the refracted path (Snell) is 1 / cos(theta_t) long, so each pixel reads
//    exp(-sigma_a / cos(theta_t)), sin(theta_t) = sin(40 deg) / 1.5, within 1e-6
//    (basic radiance L / n^2 is conserved; n = 1 at the camera and the sky).
//  - PathTracing (analog absorption, noisy): the slab pixels' mean within
//    4 standard errors of exp(-tau) in each channel.
#include "rsLightRays.h"
#include "rsReferenceRenderer.h"
#include "rsValidationScenes.h"

#include <cmath>
#include <cstdio>
#include <vector>

int TestReferenceBeerLambert(int, char*[])
{
  bool ok = true;
  const int n = 21;
  rs::Grid grid;
  grid.dims = { n, n, n };
  grid.origin = glm::dvec3(0.0);
  grid.spacing = glm::dvec3(1.0 / (n - 1));
  const std::size_t np = grid.numberOfPoints();
  std::vector<float> ss(3 * np, 0.0f), sa(3 * np, 0.0f);
  const double sigma[3] = { 0.5, 1.0, 2.0 };
  int layers = 0;
  for (int z = 0; z < n; ++z)
  {
    const double pz = z * grid.spacing.z;
    if (pz < 0.3 - 1e-9 || pz > 0.7 + 1e-9)
    {
      continue;
    }
    ++layers;
    for (std::size_t i = 0; i < static_cast<std::size_t>(n) * n; ++i)
    {
      for (int c = 0; c < 3; ++c)
      {
        sa[3 * (i + static_cast<std::size_t>(n) * n * z) + c] = static_cast<float>(sigma[c]);
      }
    }
  }
  rs::MaterialVolume m;
  m.grid = grid;
  m.sigma_s = ss.data();
  m.sigma_a = sa.data();
  rs::EnvironmentMap env;
  env.width = env.height = 1;
  env.radiance = { 2.0f, 2.0f, 2.0f };

  rs::Camera cam;
  cam.parallelProjection = true;
  cam.position = glm::dvec3(0.5, 0.5, 3.0);
  cam.focalPoint = glm::dvec3(0.5, 0.5, 0.0);
  cam.parallelScale = 0.45; // all rays through the slab's interior
  cam.width = cam.height = 16;
  cam.samplesPerPixel = 4;
  rs::ReferenceSettings s;
  s.method = rs::ReferenceSettings::Method::FluenceMarching;
  s.threads = 2;
  const rs::ReferenceResult march = rs::RenderReference(m, {}, cam, &env, s);
  if (!march.ok)
  {
    std::printf("ERROR: %s\n", march.error.c_str());
    return 1;
  }
  double worst = 0.0;
  for (std::size_t p = 0; p < march.radiance.size() / 3; ++p)
  {
    for (int c = 0; c < 3; ++c)
    {
      const double expected = 2.0 * std::exp(-sigma[c] * layers * grid.spacing.z);
      worst = std::max(worst, std::abs(march.radiance[3 * p + c] / expected - 1.0));
    }
  }
  std::printf("parallel camera, %d layers (tau = %.3f, %.3f, %.3f): FluenceMarching max relative "
              "error %.3g (%.2f s)\n",
    layers, sigma[0] * layers * grid.spacing.z, sigma[1] * layers * grid.spacing.z,
    sigma[2] * layers * grid.spacing.z, worst, march.seconds);
  if (!(worst < 1e-6))
  {
    std::printf("ERROR: Beer-Lambert error %.3g >= 1e-6 (parallel camera)\n", worst);
    ok = false;
  }

  // Oblique perspective camera, pixel centres, against a fine quadrature.
  rs::Camera persp;
  persp.position = glm::dvec3(1.3, 0.9, 2.6);
  persp.focalPoint = glm::dvec3(0.5, 0.5, 0.5);
  persp.viewAngle = 30.0;
  persp.width = persp.height = 16;
  s.pixelJitter = false;
  const rs::ReferenceResult oblique = rs::RenderReference(m, {}, persp, &env, s);
  const rs::validation::Sampler sampler{ m };
  rs::Box box{ grid.lower(), grid.upper() };
  double worstOblique = 0.0;
  int through = 0;
  for (int j = 0; j < persp.height; ++j)
  {
    for (int i = 0; i < persp.width; ++i)
    {
      glm::dvec3 o, d;
      CameraRay(
        persp, (2.0 * (i + 0.5) / persp.width - 1.0), 2.0 * (j + 0.5) / persp.height - 1.0, o, d);
      double t0 = 0.0, t1 = 0.0;
      glm::dvec3 tau(0.0);
      if (box.intersect(o, d, t0, t1))
      {
        tau = sampler.OpticalDepth(o + t0 * d, d, t1 - t0, 1e-4);
        ++through;
      }
      for (int c = 0; c < 3; ++c)
      {
        const double expected = 2.0 * std::exp(-tau[c]);
        const double got = oblique.radiance[3 * (i + persp.width * j) + c];
        worstOblique = std::max(worstOblique, std::abs(got / expected - 1.0));
      }
    }
  }
  std::printf("oblique perspective camera (%d rays through the box): max relative error %.3g\n",
    through, worstOblique);
  if (through < 100 || !(worstOblique < 1e-5))
  {
    std::printf("ERROR: oblique Beer-Lambert error %.3g >= 1e-5\n", worstOblique);
    ok = false;
  }

  {
    rs::Grid wide;
    wide.dims = { 41, 41, 11 };
    wide.spacing = glm::dvec3(0.1);
    const std::size_t nw = wide.numberOfPoints();
    std::vector<float> zero(3 * nw, 0.0f), absorb(3 * nw, 0.5f), index(nw, 1.5f);
    rs::MaterialVolume glass;
    glass.grid = wide;
    glass.sigma_s = zero.data();
    glass.sigma_a = absorb.data();
    glass.n = index.data();
    const double theta = 40.0 * 3.14159265358979323846 / 180.0;
    rs::Camera tilted;
    tilted.parallelProjection = true;
    tilted.parallelScale = 0.3;
    tilted.focalPoint = glm::dvec3(2.0, 2.0, 1.0);
    tilted.position = tilted.focalPoint + 3.0 * glm::dvec3(-std::sin(theta), 0.0, std::cos(theta));
    tilted.width = tilted.height = 8;
    const rs::ReferenceResult r = rs::RenderReference(glass, {}, tilted, &env, s);
    const double cosT = std::sqrt(1.0 - std::pow(std::sin(theta) / 1.5, 2));
    const double expected = 2.0 * std::exp(-0.5 / cosT);
    double worstGlass = r.ok ? 0.0 : 1e30;
    for (float v : r.radiance)
    {
      worstGlass = std::max(worstGlass, std::abs(v / expected - 1.0));
    }
    std::printf("refracting slab n = 1.5 at 40 degrees: %.6f expected %.6f (straight: %.6f), max "
                "relative error %.3g\n",
      r.ok ? r.radiance[0] : 0.0, expected, 2.0 * std::exp(-0.5 / std::cos(theta)), worstGlass);
    if (!(worstGlass < 1e-6))
    {
      std::printf("ERROR: refraction at the bounds: error %.3g >= 1e-6\n", worstGlass);
      ok = false;
    }
  }

  // PathTracing: analog, so compare the mean over the image within its standard error.
  rs::ReferenceSettings pt;
  pt.threads = 2;
  cam.samplesPerPixel = 256;
  const rs::ReferenceResult traced = rs::RenderReference(m, {}, cam, &env, pt);
  for (int c = 0; c < 3; ++c)
  {
    double sum = 0.0, var = 0.0;
    const std::size_t count = traced.radiance.size() / 3;
    for (std::size_t p = 0; p < count; ++p)
    {
      sum += traced.radiance[3 * p + c];
      var += double(traced.standardError[3 * p + c]) * traced.standardError[3 * p + c];
    }
    const double mean = sum / count, se = std::sqrt(var) / count;
    const double expected = 2.0 * std::exp(-sigma[c] * layers * grid.spacing.z);
    std::printf("PathTracing channel %d: %.5f +- %.5f, expected %.5f (%.2f standard errors)\n", c,
      mean, se, expected, (mean - expected) / se);
    if (!(std::abs(mean - expected) < 4.0 * se) || !(se < 0.01 * expected))
    {
      std::printf("ERROR: PathTracing transmittance of channel %d off by %.2f standard errors\n", c,
        (mean - expected) / se);
      ok = false;
    }
  }
  return ok ? 0 : 1;
}
