// The reference renderer's two methods agree on an index-matched scattering
// sphere (radius 0.7 on a 40^3 grid, albedo 0.9, optical radius 3, sigma_t h =
// 0.22) under a directional light and a spot light: PathTracing (camera paths
// with next-event estimation) and FluenceMarching (photon fluence, then camera
// marches) share no code beyond the medium lookups. Asserted on a 32 x 32
// image: chi2 = sum (a - b)^2 / sum (var_a + var_b) < 2 (var_a the path
// tracer's per-pixel variance; var_b the marching's, from two photon seeds),
// and the total energies within 4 combined standard errors plus 1.5% (the
// fluence's O(h^2) dual-cell bias). Also: PathTracing repeats bit for bit
// with 1 and 2 threads, FluenceMarching with the same seed and thread count.
#include "rsReferenceRenderer.h"
#include "rsReferenceTestUtilities.h"
#include "rsValidationScenes.h"

#include <cmath>
#include <cstdio>

int TestReferenceModes(int, char*[])
{
  const double st = 3.0 / 0.7;
  const rs::reftest::SphereVolume sphere(40, 0.7, glm::dvec3(0.9 * st), glm::dvec3(0.1 * st));
  const rs::MaterialVolume m = sphere.material();
  rs::Light sun;
  sun.type = rs::Light::Type::Directional;
  sun.position = glm::dvec3(2.0, 1.0, 0.6);
  sun.color = glm::dvec3(1.0, 0.8, 0.6);
  rs::Light spot;
  spot.type = rs::Light::Type::Spot;
  spot.position = glm::dvec3(-0.5, 2.5, 1.5);
  spot.intensity = 4.0;
  spot.coneAngle = 10.0;
  const std::vector<rs::Light> lights{ sun, spot };
  rs::Camera cam;
  cam.position = glm::dvec3(0.5, 0.6, 4.2);
  cam.viewAngle = 30.0;
  cam.width = cam.height = 32;
  cam.samplesPerPixel = 1024;
  rs::ReferenceSettings pt;
  pt.threads = 2;
  const rs::ReferenceResult a = rs::RenderReference(m, lights, cam, nullptr, pt);
  rs::ReferenceSettings fm = pt;
  fm.method = rs::ReferenceSettings::Method::FluenceMarching;
  fm.photonsPerLight = 1 << 20;
  fm.seed = 7;
  cam.samplesPerPixel = 16;
  const rs::ReferenceResult b1 = rs::RenderReference(m, lights, cam, nullptr, fm);
  fm.seed = 8;
  const rs::ReferenceResult b2 = rs::RenderReference(m, lights, cam, nullptr, fm);
  if (!a.ok || !b1.ok || !b2.ok)
  {
    std::printf("ERROR: %s%s\n", a.error.c_str(), b1.error.c_str());
    return 1;
  }
  std::vector<float> b(a.radiance.size()), seB(a.radiance.size());
  double sumA = 0.0, sumB = 0.0, varA = 0.0, varB = 0.0;
  for (std::size_t i = 0; i < b.size(); ++i)
  {
    b[i] = 0.5f * (b1.radiance[i] + b2.radiance[i]);
    // The difference of two independent runs has twice the variance of one; the mean half of one.
    seB[i] = 0.5f * std::abs(b1.radiance[i] - b2.radiance[i]);
    sumA += a.radiance[i];
    sumB += b[i];
    varA += double(a.standardError[i]) * a.standardError[i];
    varB += double(seB[i]) * seB[i];
  }
  const rs::validation::Comparison cmp =
    rs::validation::Compare(a.radiance, b, &a.standardError, &seB);
  const double ratio = sumA / sumB, se = std::sqrt(varA + varB) / sumB;
  std::printf(
    "PathTracing %.1f s, FluenceMarching %.1f + %.1f s (%llu photons each): relative RMSE "
    "%.4f, energy ratio %.4f +- %.4f, chi2 %.3f (%d pixels)\n",
    a.seconds, b1.seconds, b2.seconds, static_cast<unsigned long long>(b1.photons), cmp.rmse, ratio,
    se, cmp.chi2, cmp.selected);
  bool ok = true;
  {
    rs::Camera small = cam;
    small.width = small.height = 16;
    small.samplesPerPixel = 8;
    rs::ReferenceSettings one = pt;
    one.threads = 1;
    const rs::ReferenceResult p1 = rs::RenderReference(m, lights, small, nullptr, one);
    const rs::ReferenceResult p2 = rs::RenderReference(m, lights, small, nullptr, pt);
    rs::ReferenceSettings f = fm;
    f.photonsPerLight = 1 << 16;
    const rs::ReferenceResult f1 = rs::RenderReference(m, lights, small, nullptr, f);
    const rs::ReferenceResult f2 = rs::RenderReference(m, lights, small, nullptr, f);
    if (p1.radiance != p2.radiance || f1.radiance != f2.radiance || f1.fluence != f2.fluence)
    {
      std::printf("ERROR: the reference renderer is not deterministic\n");
      ok = false;
    }
  }
  if (!(cmp.chi2 < 2.0))
  {
    std::printf("ERROR: the methods differ beyond their noise (chi2 %.3f)\n", cmp.chi2);
    ok = false;
  }
  if (!(std::abs(ratio - 1.0) < 4.0 * se + 0.015))
  {
    std::printf("ERROR: energy ratio %.4f\n", ratio);
    ok = false;
  }
  return ok ? 0 : 1;
}
