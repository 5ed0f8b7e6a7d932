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
// Asserted:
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
}

int TestValidationFloor(int argc, char* argv[])
{
  const std::string name = argc > 1 ? argv[1] : "absorber";
  if (name != "absorber" && name != "cut")
  {
    std::printf("ERROR: unknown case '%s'\n", name.c_str());
    return 1;
  }
  // The cube [-0.5, 0.5]^3 as 33^3 points.
  const int n = 33;
  const double h = 1.0 / (n - 1);
  std::vector<float> ss(3 * static_cast<std::size_t>(n) * n * n, 0.0f);
  std::vector<float> sa(ss.size(), static_cast<float>(SigmaA));
  rs::MaterialVolume m;
  m.grid.dims = { { n, n, n } };
  m.grid.origin = glm::dvec3(-0.5);
  m.grid.spacing = glm::dvec3(h);
  m.sigma_s = ss.data();
  m.sigma_a = sa.data();

  rs::Light sun;
  sun.type = rs::Light::Type::Directional;
  sun.position = { -std::sin(Theta), 0.0, std::cos(Theta) };
  sun.focalPoint = { 0.0, 0.0, 0.0 };
  sun.intensity = 1.0;
  const std::vector<rs::Light> lights{ sun };

  rs::GroundPlane floor;
  floor.enabled = true;
  const bool cut = name == "cut";
  const double floorZ = cut ? -0.25 : -1.0;
  floor.origin = { 0.0, 0.0, floorZ };
  floor.normal = { 0.0, 0.0, 1.0 };
  floor.albedo = glm::dvec3(Albedo);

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
  rs::Camera camera;
  camera.position = { 0.3, -3.0, 2.0 };
  camera.focalPoint = { 0.3, 0.0, -0.7 };
  camera.viewUp = { 0.0, 0.0, 1.0 };
  camera.viewAngle = 40.0;
  camera.width = 64;
  camera.height = 48;
  camera.samplesPerPixel = 256;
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
