// Single scattering in an optically thin medium against a quadrature. A
// sphere (radius 0.6 on a 24^3 grid, sigma_s = 0.3, 0.2, 0.1, sigma_a = 0.1:
// optical radius <= 0.24) is lit by a coloured directional light and a point
// light. With maxScatteringOrder = 1 each pixel centre's radiance is
//   L = sum over lights of integral sigma_s(x) / (4 pi) E_l(x) T_light(x) T_cam(x) ds,
// E_l the light's irradiance at x (E, or I / r^2), the transmittances along
// the straight segments, all by midpoint quadrature (steps of h / 8) through
// an independent trilinear sampler. Asserted:
//  - PathTracing: the image's sum within 4 standard errors of the quadrature's
//    and chi2 < 1.5 over the pixels (unbiased, 512 samples per pixel);
//  - FluenceMarching (fluence of the unscattered photons, marched once):
//    the sum within 1% and the relative RMSE below 2% (the dual-cell average
//    of phi and photon noise);
//  - multiple scattering adds less than 25% here (the medium is thin: the
//    full PathTracing image exceeds the single-scattering one by tau-order).
#include "rsLightRays.h"
#include "rsReferenceRenderer.h"
#include "rsReferenceTestUtilities.h"
#include "rsValidationScenes.h"

#include <cmath>
#include <cstdio>

int TestReferenceSingleScattering(int, char*[])
{
  const double pi = 3.14159265358979323846;
  const rs::reftest::SphereVolume sphere(
    24, 0.6, glm::dvec3(0.3, 0.2, 0.1), glm::dvec3(0.1, 0.1, 0.1));
  const rs::MaterialVolume m = sphere.material();
  rs::Light sun;
  sun.type = rs::Light::Type::Directional;
  sun.position = glm::dvec3(1.0, 2.0, 0.5);
  sun.color = glm::dvec3(1.0, 0.7, 0.4);
  sun.intensity = 2.0;
  rs::Light bulb;
  bulb.type = rs::Light::Type::Point;
  bulb.position = glm::dvec3(-1.6, 0.4, 1.2);
  bulb.intensity = 3.0;
  const std::vector<rs::Light> lights{ sun, bulb };
  rs::Camera cam;
  cam.position = glm::dvec3(0.4, -0.5, 3.5);
  cam.viewAngle = 30.0;
  cam.width = cam.height = 24;
  cam.samplesPerPixel = 512;

  // Quadrature at the pixel centres.
  const rs::validation::Sampler sampler{ m };
  const rs::Box box{ m.grid.lower(), m.grid.upper() };
  const double dt = m.grid.spacing.x / 8.0;
  std::vector<float> q(3 * cam.width * cam.height, 0.0f);
  for (int j = 0; j < cam.height; ++j)
  {
    for (int i = 0; i < cam.width; ++i)
    {
      glm::dvec3 o, d;
      rs::CameraRay(
        cam, (2.0 * (i + 0.5) / cam.width - 1.0), 2.0 * (j + 0.5) / cam.height - 1.0, o, d);
      double t0, t1;
      if (!box.intersect(o, d, t0, t1))
      {
        continue;
      }
      const int n = static_cast<int>(std::ceil((t1 - t0) / dt));
      const double h = (t1 - t0) / n;
      glm::dvec3 tauCam(0.0), L(0.0);
      for (int k = 0; k < n; ++k)
      {
        const glm::dvec3 x = o + (t0 + (k + 0.5) * h) * d;
        const glm::dvec3 ext = sampler.Extinction(x);
        const glm::dvec3 tc = glm::exp(-(tauCam + 0.5 * h * ext)); // to the sample's middle
        tauCam += h * ext;
        const glm::dvec3 ss = sampler.Scattering(x);
        if (ss == glm::dvec3(0.0))
        {
          continue;
        }
        for (const rs::Light& l : lights)
        {
          glm::dvec3 wl, E;
          double dist;
          if (l.type == rs::Light::Type::Directional)
          {
            wl = -glm::normalize(l.focalPoint - l.position);
            dist = 10.0;
            E = l.strength();
          }
          else
          {
            wl = l.position - x;
            dist = glm::length(wl);
            wl /= dist;
            E = l.strength() / (dist * dist);
          }
          double a0, a1;
          box.intersect(x, wl, a0, a1);
          const double len = std::min(std::max(a1, 0.0), dist);
          const glm::dvec3 tl = glm::exp(-sampler.OpticalDepth(x, wl, len, dt));
          L += h * ss / (4.0 * pi) * E * tl * tc;
        }
      }
      for (int c = 0; c < 3; ++c)
      {
        q[3 * (i + cam.width * j) + c] = static_cast<float>(L[c]);
      }
    }
  }
  double sumQ = 0.0;
  for (float v : q)
  {
    sumQ += v;
  }

  bool ok = true;
  rs::ReferenceSettings s;
  s.threads = 2;
  s.pixelJitter = false;
  s.maxScatteringOrder = 1;
  const rs::ReferenceResult pt = rs::RenderReference(m, lights, cam, nullptr, s);
  s.method = rs::ReferenceSettings::Method::FluenceMarching;
  s.photonsPerLight = 1 << 21;
  cam.samplesPerPixel = 1;
  const rs::ReferenceResult fm = rs::RenderReference(m, lights, cam, nullptr, s);
  s.method = rs::ReferenceSettings::Method::PathTracing;
  s.maxScatteringOrder = -1;
  cam.samplesPerPixel = 512;
  const rs::ReferenceResult all = rs::RenderReference(m, lights, cam, nullptr, s);
  if (!pt.ok || !fm.ok || !all.ok)
  {
    std::printf("ERROR: %s %s\n", pt.error.c_str(), fm.error.c_str());
    return 1;
  }
  double sumP = 0.0, varP = 0.0, sumF = 0.0, sumAll = 0.0;
  for (std::size_t i = 0; i < q.size(); ++i)
  {
    sumP += pt.radiance[i];
    varP += double(pt.standardError[i]) * pt.standardError[i];
    sumF += fm.radiance[i];
    sumAll += all.radiance[i];
  }
  const double seP = std::sqrt(varP);
  const rs::validation::Comparison cp =
    rs::validation::Compare(pt.radiance, q, &pt.standardError, nullptr);
  const rs::validation::Comparison cf = rs::validation::Compare(fm.radiance, q, nullptr, nullptr);
  std::printf(
    "quadrature sum %.6f; PathTracing %.6f +- %.6f (%.2f SE), relative RMSE %.4f, chi2 "
    "%.3f (%.1f s); FluenceMarching ratio %.4f, relative RMSE %.4f (%.1f s); all orders / "
    "single %.4f\n",
    sumQ, sumP, seP, (sumP - sumQ) / seP, cp.rmse, cp.chi2, pt.seconds, sumF / sumQ, cf.rmse,
    fm.seconds, sumAll / sumP);
  if (!(std::abs(sumP - sumQ) < 4.0 * seP) || !(cp.chi2 < 1.5))
  {
    std::printf("ERROR: PathTracing single scattering differs from the quadrature\n");
    ok = false;
  }
  if (!(std::abs(sumF / sumQ - 1.0) < 0.01) || !(cf.rmse < 0.02))
  {
    std::printf("ERROR: FluenceMarching single scattering differs from the quadrature\n");
    ok = false;
  }
  if (!(sumAll / sumP > 1.0 && sumAll / sumP < 1.25))
  {
    std::printf("ERROR: multiple scattering is not a small addition in a thin medium\n");
    ok = false;
  }
  return ok ? 0 : 1;
}
