// Diffuse light that leaves the medium and lights what lies across vacuum,
// against the reference renderer, whose photons and paths fly through vacuum
// between scattering events and so carry this light by construction
// (rsReferenceRenderer.h; it shares no estimator with the lattice or the
// escape rays, Device/rsLightTransport.cxx CarryEscapedLight).
//
// Usage: TestValidationEscape <case>
//  - "gap": two spheres (radius 0.25, sigma_t = 16 per unit, albedo 0.99:
//    sigma_t h = 0.51 on 64^3 points over [-1, 1]^3) 4 spacings apart; a
//    spot light from below lights only sphere A (its cone ends 0.1 short of
//    sphere B). Asserted: the power scattered in sphere B, sum sigma_s phi V
//    over its points, within 10% of the reference photons' (the target;
//    measured 0.964, 0.898 with Eddington's exit law alone), sphere A's within
//    10%, the energy budget closes to
//    1e-5 (bookkeeping), and without the escape rays (DiffuseBounces 0)
//    sphere B scatters less than a tenth of the reference's (what the
//    lattice alone cannot carry).
//  - "floor": sphere A alone over a floor (z = -0.6, albedo 0.8) under a sun
//    at 30 degrees from the vertical; the floor seen from above inside the
//    sphere's shadow, where only light that scattered in the sphere arrives
//    (most of it light the lit floor reflected into the sphere's underside:
//    without the floor's reflection ours is 0.11 of the reference's there).
//    Asserted: its mean radiance within 10% of the reference renderer's path
//    tracing with its floor (the target), the budget closes to 1e-5.
#include "rsLightTransport.h"
#include "rsReferenceRenderer.h"
#include "rsValidationScenes.h"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace
{
const double Pi = 3.14159265358979323846;
const double SigmaT = 16.0, AlbedoMedium = 0.99, Radius = 0.25;
const glm::dvec3 CentreA(-0.35, 0.0, 0.0);

/** sum sigma_s phi V over the points within Radius of `centre` (channel 0). */
double ScatteredIn(const rs::MaterialVolume& m, const std::vector<float>& phi, glm::dvec3 centre)
{
  const rs::Grid& g = m.grid;
  const double volume = g.spacing.x * g.spacing.y * g.spacing.z;
  double sum = 0.0;
  std::size_t i = 0;
  for (int z = 0; z < g.dims[2]; ++z)
    for (int y = 0; y < g.dims[1]; ++y)
      for (int x = 0; x < g.dims[0]; ++x, ++i)
      {
        if (glm::length(g.origin + glm::dvec3(x, y, z) * g.spacing - centre) < Radius + g.spacing.x)
        {
          sum += m.sigma_s[3 * i] * phi[3 * i] * volume;
        }
      }
  return sum;
}

bool Check(const char* what, double ours, double truth, double tol)
{
  const double rel = ours / truth - 1.0;
  const bool ok = std::abs(rel) <= tol;
  std::printf("%s %s: ours %.6g, reference %.6g, ratio %.4f (target +- %.2f)\n",
    ok ? "ok   " : "ERROR:", what, ours, truth, ours / truth, tol);
  return ok;
}

}

int TestValidationEscape(int argc, char* argv[])
{
  const std::string name = argc > 1 ? argv[1] : "gap";
  if (name != "gap" && name != "floor")
  {
    std::printf("ERROR: unknown case '%s'\n", name.c_str());
    return 1;
  }
  const bool gap = name == "gap";
  const int n = 64;
  const double h = 2.0 / (n - 1);
  const glm::dvec3 centreB = CentreA + glm::dvec3(2.0 * Radius + 4.0 * h, 0.0, 0.0);
  std::vector<float> ss(3 * static_cast<std::size_t>(n) * n * n, 0.0f), sa(ss.size(), 0.0f);
  rs::MaterialVolume m;
  m.grid.dims = { { n, n, n } };
  m.grid.origin = glm::dvec3(-1.0);
  m.grid.spacing = glm::dvec3(h);
  std::size_t i = 0;
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x, ++i)
      {
        const glm::dvec3 p = m.grid.origin + glm::dvec3(x, y, z) * h;
        if (glm::length(p - CentreA) <= Radius || (gap && glm::length(p - centreB) <= Radius))
        {
          for (int c = 0; c < 3; ++c)
          {
            ss[3 * i + c] = static_cast<float>(AlbedoMedium * SigmaT);
            sa[3 * i + c] = static_cast<float>((1.0 - AlbedoMedium) * SigmaT);
          }
        }
      }
  m.sigma_s = ss.data();
  m.sigma_a = sa.data();

  rs::Light light;
  rs::GroundPlane floor;
  if (gap)
  {
    // From below sphere A; the cone's edge passes 0.1 short of sphere B's
    // nearest point (x = centreB.x - Radius at the height of the centres).
    light.type = rs::Light::Type::Spot;
    light.position = CentreA + glm::dvec3(0.0, 0.0, -0.95);
    light.focalPoint = CentreA;
    light.coneAngle = std::atan((centreB.x - Radius - 0.1 - CentreA.x) / 0.95) * 180.0 / Pi;
    light.intensity = 1.0;
  }
  else
  {
    const double theta = 30.0 * Pi / 180.0;
    light.type = rs::Light::Type::Directional;
    light.position = CentreA + glm::dvec3(-std::sin(theta), 0.0, std::cos(theta));
    light.focalPoint = CentreA;
    floor.enabled = true;
    floor.origin = { 0.0, 0.0, -0.6 };
    floor.normal = { 0.0, 0.0, 1.0 };
    floor.albedo = glm::dvec3(0.8);
  }
  const std::vector<rs::Light> lights{ light };

  rs::TransportSettings settings;
  settings.raysPerVoxel = 16.0;
  settings.convergenceThreshold = 1e-4;
  settings.plane = floor;
  rs::LightTransport transport;
  rs::TransportResult ours, without;
  rs::TransportSettings off = settings;
  off.diffuseBounces = 0;
  if (!transport.Run(m, lights, settings, ours) || !transport.Run(m, lights, off, without))
  {
    std::printf("ERROR: light pass failed: %s\n", transport.LastError().c_str());
    return 1;
  }
  std::printf("%s: %d bounces of escaped light, re-emitted %.4g W of %.4g W escaped from the "
              "lattice (light in %.4g W)\n",
    name.c_str(), ours.lattice.bounces, ours.budget.reemitted.x, ours.budget.latticeEscaped.x,
    ours.budget.entered.x);
  bool ok = true;
  const double budget = rs::validation::BudgetError(ours);
  std::printf("%s bookkeeping: energy budget closes to %.2e (tolerance 1e-5)\n",
    budget <= 1e-5 ? "ok   " : "ERROR:", budget);
  ok &= budget <= 1e-5;

  if (gap)
  {
    rs::ReferenceSettings rs;
    rs.method = rs::ReferenceSettings::Method::FluenceMarching;
    rs.threads = 2;
    rs.seed = 23;
    rs.photonsPerLight = 1u << 20;
    const rs::ReferenceResult ref = rs::ReferenceFluence(m, lights, rs);
    if (!ref.ok)
    {
      std::printf("ERROR: reference fluence failed: %s\n", ref.error.c_str());
      return 1;
    }
    auto total = [](const rs::TransportResult& r)
    {
      std::vector<float> phi(r.directIrradiance.size());
      for (std::size_t k = 0; k < phi.size(); ++k)
      {
        phi[k] = r.directIrradiance[k] + r.scatteredIrradiance[k];
      }
      return phi;
    };
    const double truthB = ScatteredIn(m, ref.fluence, centreB);
    const double truthA = ScatteredIn(m, ref.fluence, CentreA);
    const double oursB = ScatteredIn(m, total(ours), centreB);
    const double noneB = ScatteredIn(m, total(without), centreB);
    std::printf("gap: reference scatters %.4g W in A, %.4g W in B (%.2f%% of A's; %llu photons)\n",
      truthA, truthB, 100.0 * truthB / truthA, static_cast<unsigned long long>(rs.photonsPerLight));
    std::printf("gap: without escape rays B scatters %.4g W (%.3f of the reference's)\n", noneB,
      noneB / truthB);
    // The physics issue's target for B: within 10% of the reference.
    ok &= Check("power scattered in the unlit sphere B", oursB, truthB, 0.10);
    ok &= Check(
      "power scattered in the lit sphere A", ScatteredIn(m, total(ours), CentreA), truthA, 0.10);
    if (!(noneB < 0.1 * truthB))
    {
      std::printf("ERROR: without escape rays B already scatters %.4g W\n", noneB);
      ok = false;
    }
  }
  else
  {
    // The floor inside the shadow (centred at x = 0, semi-axes 0.29 along x,
    // 0.25 along y), seen straight down beside the sphere (x >= 0 > -0.1).
    rs::Camera down;
    down.position = { 0.1, 0.0, 0.9 };
    down.focalPoint = { 0.1, 0.0, -2.0 };
    down.viewUp = { 0.0, 1.0, 0.0 };
    down.parallelProjection = true;
    down.parallelScale = 0.1;
    down.width = 10;
    down.height = 10;
    down.samplesPerPixel = 4096;
    rs::ReferenceSettings rs;
    rs.threads = 2;
    rs.seed = 29;
    rs.plane = floor;
    const rs::ReferenceResult ref = rs::RenderReference(m, lights, down, nullptr, rs);
    if (!ref.ok)
    {
      std::printf("ERROR: reference failed: %s\n", ref.error.c_str());
      return 1;
    }
    auto mean = [](const std::vector<float>& v)
    {
      double s = 0.0;
      for (std::size_t k = 0; k < v.size(); k += 3)
      {
        s += v[k];
      }
      return s / (v.size() / 3);
    };
    double var = 0.0;
    for (std::size_t k = 0; k < ref.standardError.size(); k += 3)
    {
      var += double(ref.standardError[k]) * ref.standardError[k];
    }
    const double truth = mean(ref.radiance), se = std::sqrt(var) / (ref.standardError.size() / 3);
    rs::ViewSettings view;
    view.camera = down;
    view.camera.samplesPerPixel = 16;
    view.plane = floor;
    double shadow[2];
    for (int k = 0; k < 2; ++k)
    {
      const rs::TransportResult& r = k == 0 ? ours : without;
      std::vector<float> phi(r.directIrradiance);
      for (std::size_t j = 0; j < phi.size(); ++j)
      {
        phi[j] += r.scatteredIrradiance[j];
      }
      rs::ViewResult image;
      if (!transport.Render(m, phi, lights, r.plane, k == 0 ? settings : off, view, image))
      {
        std::printf("ERROR: view pass failed: %s\n", transport.LastError().c_str());
        return 1;
      }
      shadow[k] = mean(image.radiance);
    }
    std::printf("floor: reference radiance in the shadow %.6g +- %.2g (%d spp, %.1f s); without "
                "escape rays ours is %.6g (%.3f of it)\n",
      truth, se, down.samplesPerPixel, ref.seconds, shadow[1], shadow[1] / truth);
    ok &= Check("floor radiance inside the translucent sphere's shadow", shadow[0], truth, 0.10);
  }
  return ok ? 0 : 1;
}
