// The reference renderer's SkyTracing (camera paths lit by the environment
// alone, the truth of the refracting validation scenes) against closed forms:
//
// - White furnace: a non-absorbing medium under a uniform sky leaves the
//   radiance uniform, L = L_sky in every pixel, for any n: the walk carries
//   the basic radiance L / n^2, conserved along curved flights, and both of
//   its ends are in vacuum. Checked on a scattering sphere (tau = sigma_t R =
//   3) with n = 1.3 inside, with a Luneburg index, and with sigma_s differing
//   per channel (each channel walked on its own); every path ends in the sky
//   with weight 1, so the image equals L_sky to rounding: asserted within 1e-6.
// - Beer-Lambert: an absorbing box (no scattering) under a uniform sky: each
//   pixel through its centre is L_sky exp(-tau), tau the optical depth of the
//   trilinear medium along the straight ray (an independent midpoint
//   quadrature, rsValidationScenes.h Sampler). Delta tracking makes each path
//   0 or L_sky, so this is a statistical check over 1024 paths per pixel:
//   chi2 per value below 1.5 and no value off by more than 5 standard errors.
// - Refused: lights, no environment, a ground plane.
#include "rsReferenceRenderer.h"
#include "rsReferenceTestUtilities.h"
#include "rsValidationScenes.h"

#include <cmath>
#include <cstdio>

namespace
{

bool Check(bool ok, const char* what)
{
  if (!ok)
  {
    std::printf("ERROR: %s\n", what);
  }
  return ok;
}

rs::EnvironmentMap Sky(const glm::dvec3& L)
{
  rs::EnvironmentMap env;
  env.width = env.height = 1;
  env.radiance = { static_cast<float>(L.x), static_cast<float>(L.y), static_cast<float>(L.z) };
  return env;
}

rs::Camera SmallCamera()
{
  rs::Camera cam;
  cam.position = glm::dvec3(0.5, 0.6, 4.2);
  cam.viewAngle = 36.0;
  cam.width = cam.height = 16;
  cam.samplesPerPixel = 8;
  return cam;
}

/** Largest |L / L_sky - 1| over the pixels and channels. */
double FurnaceError(const rs::ReferenceResult& r, const glm::dvec3& sky)
{
  double worst = 0.0;
  for (std::size_t i = 0; i < r.radiance.size(); ++i)
  {
    worst = std::max(worst, std::abs(r.radiance[i] / sky[i % 3] - 1.0));
  }
  return worst;
}

}

int TestReferenceSky(int, char*[])
{
  bool ok = true;
  const glm::dvec3 skyL(0.5, 1.0, 2.0);
  const rs::EnvironmentMap sky = Sky(skyL);
  rs::ReferenceSettings s;
  s.method = rs::ReferenceSettings::Method::SkyTracing;
  s.threads = 2;

  // White furnace, n = 1.3 inside a scattering sphere, then a Luneburg index.
  const int N = 24;
  const double R = 0.7, st = 3.0 / R;
  const rs::reftest::SphereVolume sphere(N, R, glm::dvec3(st), glm::dvec3(0.0));
  std::vector<float> n(sphere.grid.numberOfPoints(), 1.0f), lune(n);
  for (int z = 1; z < N - 1; ++z)
  {
    for (int y = 1; y < N - 1; ++y)
    {
      for (int x = 1; x < N - 1; ++x)
      {
        const glm::dvec3 p = sphere.grid.origin + glm::dvec3(x, y, z) * sphere.grid.spacing;
        const double r = glm::length(p) / R;
        const std::size_t j = x + static_cast<std::size_t>(N) * (y + N * z);
        if (r < 1.0)
        {
          n[j] = 1.3f;
          lune[j] = static_cast<float>(std::sqrt(2.0 - r * r));
        }
      }
    }
  }
  rs::MaterialVolume m = sphere.material();
  m.n = n.data();
  const rs::ReferenceResult a = rs::RenderReference(m, {}, SmallCamera(), &sky, s);
  const double ea = a.ok ? FurnaceError(a, skyL) : 1.0;
  m.n = lune.data();
  const rs::ReferenceResult b = rs::RenderReference(m, {}, SmallCamera(), &sky, s);
  const double eb = b.ok ? FurnaceError(b, skyL) : 1.0;
  // sigma_s per channel (x 0.5, 1, 2): each channel's own walk.
  const rs::reftest::SphereVolume coloured(
    N, R, glm::dvec3(0.5 * st, st, 2.0 * st), glm::dvec3(0.0));
  rs::MaterialVolume mc = coloured.material();
  mc.n = n.data();
  const rs::ReferenceResult c = rs::RenderReference(mc, {}, SmallCamera(), &sky, s);
  const double ec = c.ok ? FurnaceError(c, skyL) : 1.0;
  // Not met trivially: with albedo 0.9 the sphere is darker than the sky.
  const rs::reftest::SphereVolume grey(N, R, glm::dvec3(0.9 * st), glm::dvec3(0.1 * st));
  rs::MaterialVolume mg = grey.material();
  mg.n = n.data();
  const rs::ReferenceResult g = rs::RenderReference(mg, {}, SmallCamera(), &sky, s);
  const std::size_t mid = 3 * (8 + 16 * 8) + 1;
  const double centre09 = g.ok ? g.radiance[mid] / skyL.y : 1.0;
  std::printf("White furnace (albedo 1, tau 3): largest |L / L_sky - 1| %.2e (n = 1.3), %.2e "
              "(Luneburg), %.2e (sigma_s per channel); %.1f s\n",
    ea, eb, ec, a.seconds + b.seconds + c.seconds);
  std::printf("  with albedo 0.9 the centre pixel reads %.3f of the sky\n", centre09);
  ok &= Check(centre09 < 0.8, "an absorbing sphere under the sky is not darker than the sky");
  ok &= Check(a.ok && ea < 1e-6, "the furnace with n = 1.3 is not uniform");
  ok &= Check(b.ok && eb < 1e-6, "the furnace with a Luneburg index is not uniform");
  ok &= Check(c.ok && ec < 1e-6, "the furnace with sigma_s per channel is not uniform");

  // Beer-Lambert through an absorbing box.
  rs::reftest::SphereVolume slab(N, 0.0, glm::dvec3(0.0), glm::dvec3(0.0));
  for (int z = 0; z < N; ++z)
  {
    for (int y = 0; y < N; ++y)
    {
      for (int x = 0; x < N; ++x)
      {
        const glm::dvec3 p = slab.grid.origin + glm::dvec3(x, y, z) * slab.grid.spacing;
        if (std::abs(p.x) < 0.6 && std::abs(p.y) < 0.5 && std::abs(p.z) < 0.3)
        {
          const std::size_t j = x + static_cast<std::size_t>(N) * (y + N * z);
          slab.sa[3 * j] = 1.0f;
          slab.sa[3 * j + 1] = 2.0f;
          slab.sa[3 * j + 2] = 4.0f;
        }
      }
    }
  }
  rs::ReferenceSettings centre = s;
  centre.pixelJitter = false;
  rs::Camera cam = SmallCamera();
  cam.samplesPerPixel = 1024;
  const rs::MaterialVolume ms = slab.material();
  const rs::ReferenceResult d = rs::RenderReference(ms, {}, cam, &sky, centre);
  const rs::validation::Sampler sampler{ ms };
  double chi2 = 0.0, worst = 0.0, darkest = 1.0;
  int values = 0;
  const double aspect = double(cam.width) / cam.height;
  for (int j = 0; d.ok && j < cam.height; ++j)
  {
    for (int i = 0; i < cam.width; ++i)
    {
      glm::dvec3 o, dir;
      rs::CameraRay(cam, (2.0 * (i + 0.5) / cam.width - 1.0) * aspect,
        2.0 * (j + 0.5) / cam.height - 1.0, o, dir);
      const glm::dvec3 tau = sampler.OpticalDepth(o, dir, 10.0, 1e-4);
      for (int k = 0; k < 3; ++k)
      {
        const double expect = skyL[k] * std::exp(-tau[k]);
        const std::size_t v = 3 * (i + static_cast<std::size_t>(cam.width) * j) + k;
        const double got = d.radiance[v], se = d.standardError[v];
        darkest = std::min(darkest, expect / skyL[k]);
        if (se > 0.0)
        {
          const double z = (got - expect) / se;
          chi2 += z * z;
          worst = std::max(worst, std::abs(z));
          ++values;
        }
        else
        {
          // Every path alike: all came through (likely only where T^1024 is
          // not tiny) or all were absorbed (likely only where (1 - T)^1024 is not).
          const double T = expect / skyL[k];
          const bool through = std::abs(got - skyL[k]) <= 1e-6 * skyL[k];
          const bool absorbed = got == 0.0;
          const double p = through ? std::pow(T, 1024.0)
            : absorbed             ? std::pow(1.0 - T, 1024.0)
                                   : 0.0;
          if (!(p > 1e-6))
          {
            std::printf("ERROR: pixel %d %d channel %d: %g against %g\n", i, j, k, got, expect);
            worst = 1e9;
          }
        }
      }
    }
  }
  chi2 /= std::max(values, 1);
  std::printf("Beer-Lambert through an absorbing box: chi2 per value %.3f over %d values, largest "
              "|z| %.2f (transmittance down to %.3f)\n",
    chi2, values, worst, darkest);
  ok &= Check(d.ok && values > 100 && chi2 < 1.5 && worst < 5.0 && darkest < 0.2,
    "the absorbing box is not Beer-Lambert");

  // Refused inputs.
  rs::Light sun;
  sun.type = rs::Light::Type::Directional;
  const rs::ReferenceResult withLight = rs::RenderReference(m, { sun }, SmallCamera(), &sky, s);
  const rs::ReferenceResult withoutSky = rs::RenderReference(m, {}, SmallCamera(), nullptr, s);
  rs::ReferenceSettings withPlane = s;
  withPlane.plane.enabled = true;
  const rs::ReferenceResult plane = rs::RenderReference(m, {}, SmallCamera(), &sky, withPlane);
  ok &= Check(!withLight.ok && !withLight.error.empty() && !withoutSky.ok && !plane.ok,
    "SkyTracing accepts lights, no environment or a ground plane");
  return ok ? 0 : 1;
}
