// The ground plane against an independent truth: the reference renderer's
// path tracing with its own floor (Lambertian, shadow rays through the
// medium, rsReferenceRenderer.h), which shares no estimator with the light
// pass's plane deposits and the view pass's floor shading.
//
// Usage: TestValidationFloor <case>. A homogeneous cube [-0.5, 0.5]^3
// (sigma_a = 2, sigma_s = 0; sigma_t h = 1/16) and a floor of albedo 0.8,
// under a sun of irradiance E = 1 at 30 degrees from the vertical. Without
// scattering the floor's radiance has a closed form, L = albedo / pi * E
// cos(30 deg) outside the shadow, times the transmittance of the sun's and
// the camera's paths through the cube elsewhere:
//  - "absorber": the floor at z = -1, half a side below the cube. The sun's
//    rays that cross the cube from its top to its bottom face (the shadow's
//    core) carry exp(-sigma_a / cos(30 deg)) = 0.0993; the camera looks
//    at the core from above, beside the cube.
//  - "cut": the floor at z = -0.25 cuts the cube (and the padded box): light
//    and camera rays end on it, so nothing reaches the medium below it. The
//    camera looks down through the cube at floor points that the sun reaches
//    through the top face: exp(-sigma_a 0.75 / cos(30 deg)) exp(-sigma_a 0.75).
//  - "stand": a scattering cube (sigma_t = 16, sigma_t h = 0.5, albedo
//    0.95) on 33^3 points with 4 vacuum points around it, cut by the floor
//    at z = -0.25 + h/2 (between two planes of points). Light and camera rays
//    stop at the plane, the multiple-scattering lattice treats the points
//    behind it as vacuum and its escaping light lands on the plane, so the
//    medium behind the plane must not matter. Asserted: against the same
//    cube truncated at the plane (no medium behind it; the lattice's sites
//    are the same) the image within relative RMSE 0.03 and energy 0.01
//    (measured 0.0010, 0.9999), the power landing on the floor and the power
//    the diffuse light scatters above the plane within 0.5% (measured 0.03%
//    and 0.07%). The two scenes differ only in the half cell of medium above
//    the plane, 0.5% of the medium's height, which the rays see
//    interpolated towards 0 in the truncated cube. With the lattice blind to
//    the plane the cut cube read 1.5% more scattered power and 0.9% more on
//    the floor (its diffuse light spread below the plane and came back).
//    Printed, not asserted: the image against the reference renderer's path
//    tracing and the floor in the cube's shadow (measured 0.061 / 1.011 and
//    0.82: the lattice lets too little of the low-order light near the lit
//    face's edge out through the unlit wall, and holds the light scattered
//    near the cube's surface too long, Documentation/lattice-boltzmann.md,
//    section "Diffuse light that leaves the medium"). The energy budget
//    closes to 1e-5 (bookkeeping).
//  - "sparse": the plane map's noise where few light rays arrive. The cube
//    with sigma_a = 10 over the floor at z = -1: the sun's rays through its
//    core keep 1e-5 of their power, below the marching's Russian roulette
//    (1e-4), so one in ten survives, carrying 1e-4: at the default
//    RaysPerVoxel 4 a few survivors per texel, the salt-and-pepper of a dark
//    shadow. Asserted over 4 seeds, on the shadow's core kept clear of its
//    edges by more than the filter's reach: the texel-to-texel relative
//    standard deviation at most 0.75 (measured 0.32-0.51 with the map's
//    noise filter, rsPlaneFilter.h; 0.89-1.29 without it), and the mean of
//    the 4 seeds' core means within 0.28 of the closed form
//    cos(30 deg) exp(-sigma_a / cos(30 deg)) (4 standard deviations of that
//    mean: the survivors' count varies by 14% per seed).
// Asserted for "absorber" and "cut":
//  1. the reference's floor against the closed form, seen from above at a
//     lit point (exact: no medium on the paths) and at the shadow's core
//     (within 4 standard errors, + 1e-6);
//  2. our image (light pass + view pass) against the reference's, 64 x 48
//     pixels of the cube, its shadow and the lit floor: relative RMSE <= 5%
//     and image energy within 2% (the accuracy targets of the index-matched
//     scenes), our shadow's core against the closed form within 2%.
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
const double Theta = 30.0 * Pi / 180.0; // the sun from the vertical
const double SigmaA = 2.0;              // per world unit, cube of side 1
const double Albedo = 0.8;

/**
 * A camera looking straight down at the floor (parallel projection) over
 * x in [x0 - 0.1, x0 + 0.1], y in [-0.3, 0.3], 8 x 24 pixels.
 */
rs::Camera Down(double x0, int spp)
{
  rs::Camera c;
  c.position = { x0, 0.0, 0.9 };
  c.focalPoint = { x0, 0.0, -2.0 };
  c.viewUp = { 0.0, 1.0, 0.0 };
  c.parallelProjection = true;
  c.parallelScale = 0.3;
  c.width = 8;
  c.height = 24;
  c.samplesPerPixel = spp;
  return c;
}

/** Mean and relative standard deviation of channel 0 over the pixels. */
void Stats(const std::vector<float>& radiance, double& mean, double& relStd)
{
  double s = 0.0, s2 = 0.0;
  const std::size_t n = radiance.size() / 3;
  for (std::size_t i = 0; i < n; ++i)
  {
    s += radiance[3 * i];
    s2 += double(radiance[3 * i]) * radiance[3 * i];
  }
  mean = s / n;
  relStd = std::sqrt(std::max(0.0, s2 / n - mean * mean) * n / (n - 1)) / mean;
}

/**
 * A camera from (0.3, -3, 2) looking at (0.3, 0, focalZ) with the view angle
 * `angle`, 64 x 48 pixels at 256 samples: the cube, its shadow and the floor.
 */
rs::Camera Oblique(double focalZ, double angle)
{
  rs::Camera c;
  c.position = { 0.3, -3.0, 2.0 };
  c.focalPoint = { 0.3, 0.0, focalZ };
  c.viewUp = { 0.0, 0.0, 1.0 };
  c.viewAngle = angle;
  c.width = 64;
  c.height = 48;
  c.samplesPerPixel = 256;
  return c;
}

/** The sun of every case: irradiance 1, Theta from the vertical, from -x. */
rs::Light Sun()
{
  rs::Light sun;
  sun.type = rs::Light::Type::Directional;
  sun.position = { -std::sin(Theta), 0.0, std::cos(Theta) };
  sun.focalPoint = { 0.0, 0.0, 0.0 };
  sun.intensity = 1.0;
  return sun;
}

/** The floor z = height, albedo Albedo. */
rs::GroundPlane Floor(double height)
{
  rs::GroundPlane floor;
  floor.enabled = true;
  floor.origin = { 0.0, 0.0, height };
  floor.normal = { 0.0, 0.0, 1.0 };
  floor.albedo = glm::dvec3(Albedo);
  return floor;
}

/** The homogeneous cube [-0.5, 0.5]^3 as 33^3 points, its arrays in ss and sa. */
rs::MaterialVolume Cube(
  double sigmaS, double sigmaA, std::vector<float>& ss, std::vector<float>& sa)
{
  const int n = 33;
  ss.assign(3 * static_cast<std::size_t>(n) * n * n, static_cast<float>(sigmaS));
  sa.assign(ss.size(), static_cast<float>(sigmaA));
  rs::MaterialVolume m;
  m.grid.dims = { { n, n, n } };
  m.grid.origin = glm::dvec3(-0.5);
  m.grid.spacing = glm::dvec3(1.0 / (n - 1));
  m.sigma_s = ss.data();
  m.sigma_a = sa.data();
  return m;
}

/** The "sparse" case (see the file comment). */
int SparseShadow()
{
  const double sigmaA = 10.0;
  std::vector<float> ss, sa;
  const rs::MaterialVolume m = Cube(0.0, sigmaA, ss, sa);
  const rs::Light sun = Sun();
  const rs::GroundPlane floor = Floor(-1.0);
  // The core of the shadow: the sun's rays from the cube's top face to its
  // bottom face land in x in [0.366, 0.789]; kept clear of its edges by more
  // than the filter's reach (4 texels = 0.125).
  const double x0 = 0.52, x1 = 0.64, y0 = -0.3, y1 = 0.3;
  const double truth = std::cos(Theta) * std::exp(-sigmaA / std::cos(Theta));
  rs::LightTransport transport;
  bool ok = true;
  double worstNoise = 0.0, sumRatio = 0.0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed)
  {
    rs::TransportSettings settings; // the defaults: RaysPerVoxel 4
    settings.multipleScattering = false;
    settings.plane = floor;
    settings.seed = seed;
    rs::TransportResult r;
    if (!transport.Run(m, { sun }, settings, r))
    {
      std::printf("ERROR: light pass failed: %s\n", transport.LastError().c_str());
      return 1;
    }
    const rs::PlaneIrradiance& map = r.plane;
    const glm::dvec3 U = floor.axisU(), V = floor.axisV();
    std::vector<float> core; // the core's texels, 3 channels each, for Stats
    for (int b = 0; b < map.nv; ++b)
    {
      for (int a = 0; a < map.nu; ++a)
      {
        const glm::dvec3 p = map.origin + (a + 0.5) * map.texel * U + (b + 0.5) * map.texel * V;
        if (p.x >= x0 && p.x <= x1 && p.y >= y0 && p.y <= y1)
        {
          const float* E = &map.irradiance[3 * (a + static_cast<std::size_t>(map.nu) * b)];
          core.insert(core.end(), E, E + 3);
        }
      }
    }
    const int count = static_cast<int>(core.size() / 3);
    double mean, noise;
    Stats(core, mean, noise);
    std::printf("seed %llu: shadow core (%d texels of %.4f): mean %.4g, closed form %.4g (ratio "
                "%.4f), texel-to-texel relative std %.3f\n",
      static_cast<unsigned long long>(seed), count, map.texel, mean, truth, mean / truth, noise);
    worstNoise = std::max(worstNoise, noise);
    sumRatio += mean / truth;
  }
  const bool quiet = worstNoise <= 0.75;
  std::printf("%s the plane map's noise in the shadow core, worst of 4 seeds: texel-to-texel "
              "relative std %.3f (limit 0.75)\n",
    quiet ? "ok   " : "ERROR:", worstNoise);
  const bool fair = std::abs(sumRatio / 4.0 - 1.0) <= 0.28;
  std::printf("%s the shadow core's mean over the 4 seeds: %.4f of the closed form (limit 1 +- "
              "0.28)\n",
    fair ? "ok   " : "ERROR:", sumRatio / 4.0);
  ok &= quiet && fair;
  return ok ? 0 : 1;
}

/** The "stand" case (see the file comment). */
int StandingCube()
{
  const int cube = 33, margin = 4, n = cube + 2 * margin;
  const double h = 1.0 / (cube - 1);
  const double sigmaT = 16.0, albedo = 0.95;
  const double floorZ = -0.25 + 0.5 * h;
  const rs::GroundPlane floor = Floor(floorZ);
  const std::vector<rs::Light> lights{ Sun() };

  const rs::Camera camera = Oblique(-0.4, 36.0);

  // [0] the cube cut by the plane, [1] the cube truncated at the plane.
  std::vector<float> ss[2], sa[2];
  rs::MaterialVolume m[2];
  for (int k = 0; k < 2; ++k)
  {
    ss[k].assign(3 * static_cast<std::size_t>(n) * n * n, 0.0f);
    sa[k].assign(ss[k].size(), 0.0f);
    m[k].grid.dims = { { n, n, n } };
    m[k].grid.origin = glm::dvec3(-0.5 - margin * h);
    m[k].grid.spacing = glm::dvec3(h);
    for (int z = margin; z < margin + cube; ++z)
    {
      if (k == 1 && !(-0.5 + (z - margin) * h > floorZ))
      {
        continue;
      }
      for (int y = margin; y < margin + cube; ++y)
      {
        for (int x = margin; x < margin + cube; ++x)
        {
          const std::size_t i = x + n * (y + static_cast<std::size_t>(n) * z);
          for (int c = 0; c < 3; ++c)
          {
            ss[k][3 * i + c] = static_cast<float>(albedo * sigmaT);
            sa[k][3 * i + c] = static_cast<float>((1.0 - albedo) * sigmaT);
          }
        }
      }
    }
    m[k].sigma_s = ss[k].data();
    m[k].sigma_a = sa[k].data();
  }

  rs::TransportSettings settings = rs::validation::Settings();
  settings.plane = floor;
  rs::ViewSettings view;
  view.camera = camera;
  view.camera.samplesPerPixel = 16;
  view.plane = floor;
  rs::LightTransport transport;
  rs::ViewResult image[2], shadow;
  double deposited[2], scattered[2];
  bool ok = true;
  for (int k = 0; k < 2; ++k)
  {
    rs::TransportResult light;
    if (!transport.Run(m[k], lights, settings, light))
    {
      std::printf("ERROR: light pass failed: %s\n", transport.LastError().c_str());
      return 1;
    }
    const double budget = rs::validation::BudgetError(light);
    std::printf("%s bookkeeping (%s cube): energy budget closes to %.2e (tolerance 1e-5); %d "
                "bounces of diffuse light\n",
      budget <= 1e-5 ? "ok   " : "ERROR:", k == 0 ? "cut" : "truncated", budget,
      light.lattice.bounces);
    ok &= budget <= 1e-5;
    std::vector<float> phi(light.directIrradiance);
    for (std::size_t i = 0; i < phi.size(); ++i)
    {
      phi[i] += light.scatteredIrradiance[i];
    }
    deposited[k] = light.plane.deposited.x;
    // sigma_s phi_scattered V over the medium above the plane (its points above z = -0.25 + h).
    scattered[k] = 0.0;
    for (std::size_t i = 0; i < phi.size() / 3; ++i)
    {
      const int z = static_cast<int>(i / (static_cast<std::size_t>(n) * n));
      if (-0.5 + (z - margin) * h > floorZ + 0.6 * h)
      {
        scattered[k] += ss[k][3 * i] * light.scatteredIrradiance[3 * i] * h * h * h;
      }
    }
    if (!transport.Render(m[k], phi, lights, light.plane, settings, view, image[k]))
    {
      std::printf("ERROR: view pass failed: %s\n", transport.LastError().c_str());
      return 1;
    }
    if (k == 0)
    {
      rs::ViewSettings down = view;
      down.camera = Down(0.7, 16);
      if (!transport.Render(m[k], phi, lights, light.plane, settings, down, shadow))
      {
        std::printf("ERROR: view pass failed: %s\n", transport.LastError().c_str());
        return 1;
      }
    }
  }
  const rs::validation::Comparison same =
    rs::validation::Compare(image[0].radiance, image[1].radiance, nullptr, nullptr);
  const bool sameOk = same.rmse <= 0.03 && std::abs(same.energyRatio - 1.0) <= 0.01;
  std::printf("%s the cube cut by the plane against the cube truncated at it: relative RMSE "
              "%.4f (limit 0.03), energy ratio %.4f (limit 1 +- 0.01)\n",
    sameOk ? "ok   " : "ERROR:", same.rmse, same.energyRatio);
  ok &= sameOk;
  const bool bulkOk = std::abs(deposited[0] / deposited[1] - 1.0) <= 0.005 &&
    std::abs(scattered[0] / scattered[1] - 1.0) <= 0.005;
  std::printf("%s power landing on the floor: cut %.6g, truncated %.6g (ratio %.4f); power "
              "scattered by the diffuse light above the plane: cut %.6g, truncated %.6g (ratio "
              "%.4f) (limits 1 +- 0.005)\n",
    bulkOk ? "ok   " : "ERROR:", deposited[0], deposited[1], deposited[0] / deposited[1],
    scattered[0], scattered[1], scattered[0] / scattered[1]);
  ok &= bulkOk;

  // The reference renderer's path tracing with its floor, which stops at the plane too.
  rs::ReferenceSettings rsSettings;
  rsSettings.threads = 2;
  rsSettings.plane = floor;
  const rs::ReferenceResult truth = rs::RenderReference(m[0], lights, camera, nullptr, rsSettings);
  const rs::ReferenceResult truthShadow =
    rs::RenderReference(m[0], lights, Down(0.7, 2048), nullptr, rsSettings);
  if (!truth.ok || !truthShadow.ok)
  {
    std::printf("ERROR: reference failed: %s%s\n", truth.error.c_str(), truthShadow.error.c_str());
    return 1;
  }
  const rs::validation::Comparison cmp =
    rs::validation::Compare(image[0].radiance, truth.radiance, nullptr, &truth.standardError);
  const bool met = cmp.rmse <= 0.05 && std::abs(cmp.energyRatio - 1.0) <= 0.02;
  std::printf("%s stand: ours against the reference (%d spp): relative RMSE %.4f, energy ratio "
              "%.4f (targets 0.05, 1 +- 0.02; first flights near the surface)\n",
    met ? "ok   " : "MISSED", camera.samplesPerPixel, cmp.rmse, cmp.energyRatio);
  double oursShadow, truthMean, noise;
  Stats(shadow.radiance, oursShadow, noise);
  Stats(truthShadow.radiance, truthMean, noise);
  std::printf("%s stand: the floor in the cube's shadow (x in [0.6, 0.8]): ours %.6g, reference "
              "%.6g, ratio %.4f (target 1 +- 0.10)\n",
    std::abs(oursShadow / truthMean - 1.0) <= 0.1 ? "ok   " : "MISSED", oursShadow, truthMean,
    oursShadow / truthMean);
  return ok ? 0 : 1;
}
}

int TestValidationFloor(int argc, char* argv[])
{
  const std::string name = argc > 1 ? argv[1] : "absorber";
  if (name == "stand")
  {
    return StandingCube();
  }
  if (name == "sparse")
  {
    return SparseShadow();
  }
  if (name != "absorber" && name != "cut")
  {
    std::printf("ERROR: unknown case '%s'\n", name.c_str());
    return 1;
  }
  std::vector<float> ss, sa;
  const rs::MaterialVolume m = Cube(0.0, SigmaA, ss, sa);
  const std::vector<rs::Light> lights{ Sun() };
  const bool cut = name == "cut";
  const double floorZ = cut ? -0.25 : -1.0;
  const rs::GroundPlane floor = Floor(floorZ);

  const double lit = Albedo / Pi * std::cos(Theta);
  const double depth = 0.5 - std::max(floorZ, -0.5); // the cube above the floor
  const double core =
    lit * std::exp(-SigmaA * depth / std::cos(Theta)) * (cut ? std::exp(-SigmaA * depth) : 1.0);
  // absorber: the sun's rays from the cube's top face to its bottom face
  // reach the floor (z = -1) within x in [0.366, 0.789], y in [-0.5, 0.5];
  // cut: the floor points under the cube that the sun reaches through its
  // top face, x in [-0.067, 0.5] (the camera's x in [0, 0.2]).
  const double xCore = cut ? 0.1 : 0.65;

  bool ok = true;
  rs::ReferenceSettings rsSettings;
  rsSettings.threads = 2;
  rsSettings.plane = floor;
  // 1. The reference's floor against the closed form.
  {
    const rs::ReferenceResult a =
      rs::RenderReference(m, lights, Down(-0.8, 4), nullptr, rsSettings);
    const rs::ReferenceResult b =
      rs::RenderReference(m, lights, Down(xCore, 8192), nullptr, rsSettings);
    if (!a.ok || !b.ok)
    {
      std::printf("ERROR: reference failed: %s%s\n", a.error.c_str(), b.error.c_str());
      return 1;
    }
    double litErr = 0.0;
    for (std::size_t i = 0; i < a.radiance.size(); i += 3)
    {
      litErr = std::max(litErr, std::abs(a.radiance[i] / lit - 1.0));
    }
    double mean, relStd, var = 0.0;
    Stats(b.radiance, mean, relStd);
    for (std::size_t i = 0; i < b.standardError.size(); i += 3)
    {
      var += double(b.standardError[i]) * b.standardError[i];
    }
    const double se = std::sqrt(var) / (b.standardError.size() / 3);
    std::printf("reference floor: lit, worst pixel rel. error %.1e; shadow core mean %.6f +- %.6f "
                "(closed form %.6f)\n",
      litErr, mean, se, core);
    if (!(litErr <= 1e-6) || !(std::abs(mean - core) <= 4.0 * se + 1e-6))
    {
      std::printf("ERROR: the reference's floor does not match the closed form\n");
      ok = false;
    }
  }

  // 2. Our image against the reference's.
  const rs::Camera camera = Oblique(-0.7, 40.0);
  const rs::ReferenceResult truth = rs::RenderReference(m, lights, camera, nullptr, rsSettings);
  if (!truth.ok)
  {
    std::printf("ERROR: reference failed: %s\n", truth.error.c_str());
    return 1;
  }
  rs::TransportSettings settings = rs::validation::Settings();
  settings.multipleScattering = false;
  settings.plane = floor;
  settings.materialVersion = 1;
  rs::LightTransport transport;
  rs::TransportResult light;
  if (!transport.Run(m, lights, settings, light))
  {
    std::printf("ERROR: light pass failed: %s\n", transport.LastError().c_str());
    return 1;
  }
  std::vector<float> phi(light.directIrradiance);
  rs::ViewSettings view;
  view.camera = camera;
  view.camera.samplesPerPixel = 16;
  view.plane = floor;
  rs::ViewResult image;
  if (!transport.Render(m, phi, lights, light.plane, settings, view, image))
  {
    std::printf("ERROR: view pass failed: %s\n", transport.LastError().c_str());
    return 1;
  }
  const rs::validation::Comparison cmp =
    rs::validation::Compare(image.radiance, truth.radiance, nullptr, &truth.standardError);
  std::printf("%s: ours against the reference (%d spp, %.1f s): relative RMSE %.4f "
              "(%d pixels), energy ratio %.4f, chi2 %.1f\n",
    name.c_str(), camera.samplesPerPixel, truth.seconds, cmp.rmse, cmp.selected, cmp.energyRatio,
    cmp.chi2);
  if (!(cmp.rmse <= 0.05) || !(std::abs(cmp.energyRatio - 1.0) <= 0.02))
  {
    std::printf("ERROR: %s misses the targets (RMSE <= 0.05, energy within 0.02)\n", name.c_str());
    ok = false;
  }
  rs::ViewResult down;
  view.camera = Down(xCore, 16);
  if (!transport.Render(m, phi, lights, light.plane, settings, view, down))
  {
    std::printf("ERROR: view pass failed: %s\n", transport.LastError().c_str());
    return 1;
  }
  double oursCore, oursNoise;
  Stats(down.radiance, oursCore, oursNoise);
  std::printf("our shadow core: mean %.6f, closed form %.6f (ratio %.4f); pixel-to-pixel relative "
              "standard deviation %.4f (the plane map's noise at RaysPerVoxel %g)\n",
    oursCore, core, oursCore / core, oursNoise, settings.raysPerVoxel);
  if (!(std::abs(oursCore / core - 1.0) <= 0.02))
  {
    std::printf("ERROR: our shadow's core is off the closed form by more than 2%%\n");
    ok = false;
  }
  return ok ? 0 : 1;
}
