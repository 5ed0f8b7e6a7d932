// Energy sanity of the reference renderer on a non-absorbing sphere (albedo
// 1, optical radius 3, radius 0.7 on a 40^3 grid) under a directional light
// of irradiance E = 1:
//  - power in: the beam loses E times the integral over its cross-section of
//    1 - exp(-tau) (tau by quadrature through the trilinear field); with
//    albedo 1 all of it is scattered and must leave the sphere;
//  - power out from the images: a parallel camera along -w sees the radiant
//    intensity J(w) = sum of L times the pixel area; the power is the
//    integral of J over the sphere of directions (48 Fibonacci directions,
//    PathTracing). Asserted equal within 4 standard errors plus 1% (the
//    direction quadrature).
//  - the photon pass's units: the power entering the box equals E times the
//    box's projected area within 4 binomial standard errors, and with albedo 1
//    none is absorbed and all of it escapes (within 1e-9).
//  - the same balance in a refracting medium with FluenceMarching: the
//    sphere's n = 1 + 0.4 (1 - r^2 / R^2) bends the light; the power out of
//    32 parallel images (16 x 16, 2 samples per pixel; radiance in vacuum
//    from the marched basic radiance L / n^2) must equal the photon power
//    that scattered at least once (entered - escaped unscattered), within 3%
//    (photon noise of the fluence and its O(h^2) bias; measured 1.0017).
//    Dropping the 1 / n^2 of the source term gives 1.26.
#include "rsLightRays.h"
#include "rsReferenceRenderer.h"
#include "rsReferenceTestUtilities.h"
#include "rsValidationScenes.h"

#include <cmath>
#include <cstdio>

int TestReferenceEnergy(int, char*[])
{
  const double pi = 3.14159265358979323846;
  const double st = 3.0 / 0.7;
  const rs::reftest::SphereVolume sphere(40, 0.7, glm::dvec3(st), glm::dvec3(0.0));
  const rs::MaterialVolume m = sphere.material();
  rs::Light sun;
  sun.type = rs::Light::Type::Directional;
  sun.position = glm::dvec3(0.3, 0.4, 1.0);
  const glm::dvec3 d = glm::normalize(sun.focalPoint - sun.position);
  bool ok = true;

  // Power removed from the beam.
  const rs::validation::Sampler sampler{ m };
  glm::dvec3 u = glm::normalize(glm::cross(d, glm::dvec3(1, 0, 0))), w = glm::cross(d, u);
  const int nq = 160;
  const double R = 0.75, cell = 2.0 * R / nq, hq = m.grid.spacing.x / 8.0;
  double removed = 0.0;
  for (int b = 0; b < nq; ++b)
  {
    for (int a = 0; a < nq; ++a)
    {
      const double x = -R + (a + 0.5) * cell, y = -R + (b + 0.5) * cell;
      const glm::dvec3 o = x * u + y * w - 2.0 * d;
      removed += cell * cell * (1.0 - std::exp(-sampler.OpticalDepth(o, d, 4.0, hq).x));
    }
  }

  // Power leaving, from parallel images all around.
  const int K = 48;
  double out = 0.0, var = 0.0, seconds = 0.0;
  rs::ReferenceSettings s;
  s.threads = 2;
  for (int k = 0; k < K; ++k)
  {
    const double z = 1.0 - (2.0 * k + 1.0) / K, r = std::sqrt(1.0 - z * z);
    const double phi = pi * (3.0 - std::sqrt(5.0)) * k;
    const glm::dvec3 dir(r * std::cos(phi), r * std::sin(phi), z);
    rs::Camera cam;
    cam.parallelProjection = true;
    cam.parallelScale = 0.8;
    cam.position = 3.0 * dir;
    cam.viewUp = std::abs(dir.y) < 0.9 ? glm::dvec3(0, 1, 0) : glm::dvec3(1, 0, 0);
    cam.width = cam.height = 24;
    cam.samplesPerPixel = 32;
    s.seed = 100 + k;
    const rs::ReferenceResult img = rs::RenderReference(m, { sun }, cam, nullptr, s);
    if (!img.ok)
    {
      std::printf("ERROR: %s\n", img.error.c_str());
      return 1;
    }
    seconds += img.seconds;
    const double area = std::pow(2.0 * cam.parallelScale / cam.height, 2);
    for (std::size_t p = 0; p < img.radiance.size(); p += 3)
    {
      out += 4.0 * pi / K * area * img.radiance[p];
      var += std::pow(4.0 * pi / K * area * img.standardError[p], 2);
    }
  }
  const double se = std::sqrt(var);
  std::printf("albedo 1 sphere: power removed from the beam %.5f W, power out of the images %.5f "
              "+- %.5f W (ratio %.4f, %.1f s)\n",
    removed, out, se, out / removed, seconds);
  if (!(std::abs(out - removed) < 4.0 * se + 0.01 * removed))
  {
    std::printf("ERROR: power out %.5f != power in %.5f\n", out, removed);
    ok = false;
  }

  // The photon pass: power entering the box.
  rs::ReferenceSettings fs;
  fs.threads = 2;
  fs.photonsPerLight = 1 << 18;
  const rs::ReferenceResult f = rs::ReferenceFluence(m, { sun }, fs);
  const glm::dvec3 ext = m.grid.upper() - m.grid.lower();
  const double projected =
    std::abs(d.x) * ext.y * ext.z + std::abs(d.y) * ext.x * ext.z + std::abs(d.z) * ext.x * ext.y;
  const double disc = pi * std::pow(0.5 * glm::length(ext), 2);
  const double p = projected / disc;
  const double seIn = disc * std::sqrt(p * (1.0 - p) / fs.photonsPerLight);
  std::printf("photons: entered %.5f W, expected E A = %.5f +- %.5f W; absorbed %.3g, escaped "
              "%.5f W (%.1f s)\n",
    f.powerEntered.x, projected, seIn, f.powerAbsorbed.x, f.powerEscaped.x, f.seconds);
  if (!(std::abs(f.powerEntered.x - projected) < 4.0 * seIn))
  {
    std::printf("ERROR: photon power entering the box is not E times its projected area\n");
    ok = false;
  }
  if (!(std::abs(f.powerEscaped.x - f.powerEntered.x) < 1e-9 * f.powerEntered.x) ||
    f.powerAbsorbed.x != 0.0)
  {
    std::printf("ERROR: photon budget does not close at albedo 1\n");
    ok = false;
  }

  // Refracting sphere, FluenceMarching: one photon pass, many views.
  {
    std::vector<float> index(m.grid.numberOfPoints(), 1.0f);
    for (int z = 0; z < 40; ++z)
      for (int y = 0; y < 40; ++y)
        for (int x = 0; x < 40; ++x)
        {
          const glm::dvec3 q = m.grid.origin + glm::dvec3(x, y, z) * m.grid.spacing;
          const double r = glm::length(q) / 0.7;
          if (r < 1.0)
          {
            index[x + 40 * (y + 40 * z)] = static_cast<float>(1.0 + 0.4 * (1.0 - r * r));
          }
        }
    rs::MaterialVolume lens = m;
    lens.n = index.data();
    rs::ReferenceSettings gs;
    gs.threads = 2;
    gs.method = rs::ReferenceSettings::Method::FluenceMarching;
    gs.photonsPerLight = 1 << 19;
    const rs::ReferenceResult phi = rs::ReferenceFluence(lens, { sun }, gs);
    gs.fluence = &phi.fluence;
    const int KG = 32;
    double outG = 0.0, secondsG = phi.seconds;
    for (int k = 0; k < KG; ++k)
    {
      const double z = 1.0 - (2.0 * k + 1.0) / KG, r = std::sqrt(1.0 - z * z);
      const double ang = pi * (3.0 - std::sqrt(5.0)) * k;
      const glm::dvec3 dir(r * std::cos(ang), r * std::sin(ang), z);
      rs::Camera cam;
      cam.parallelProjection = true;
      cam.parallelScale = 0.8;
      cam.position = 3.0 * dir;
      cam.viewUp = std::abs(dir.y) < 0.9 ? glm::dvec3(0, 1, 0) : glm::dvec3(1, 0, 0);
      cam.width = cam.height = 16;
      cam.samplesPerPixel = 2;
      const rs::ReferenceResult img = rs::RenderReference(lens, { sun }, cam, nullptr, gs);
      if (!img.ok)
      {
        std::printf("ERROR: %s\n", img.error.c_str());
        return 1;
      }
      secondsG += img.seconds;
      const double area = std::pow(2.0 * cam.parallelScale / cam.height, 2);
      for (std::size_t p3 = 0; p3 < img.radiance.size(); p3 += 3)
      {
        outG += 4.0 * pi / KG * area * img.radiance[p3];
      }
    }
    const double scattered = phi.powerEntered.x - phi.powerEscapedUnscattered.x;
    std::printf(
      "refracting albedo 1 sphere (n up to 1.4): photon power scattered %.5f W, power out "
      "of the images %.5f W (ratio %.4f, %.1f s)\n",
      scattered, outG, outG / scattered, secondsG);
    if (!(std::abs(outG / scattered - 1.0) < 0.03))
    {
      std::printf(
        "ERROR: refracting sphere: power out %.5f != power scattered %.5f\n", outG, scattered);
      ok = false;
    }
  }
  return ok ? 0 : 1;
}
