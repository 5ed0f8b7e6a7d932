// Our renderer (light pass + lattice + view pass, rs::LightTransport) against
// the ground truth of the validation scenes (Reference/Testing/Validation): Mitsuba 3's
// volpath for the index-matched scenes, the reference renderer's committed
// truth for the refracting ones (luneburg_lens, graded_sphere).
//
// The sky-lit scenes (`sky`, `skymap`: no lights, the environment lights
// the medium) are checked against the reference renderer's SkyTracing, camera
// paths with curved flights that share no estimator with ours; ours lights
// them with the environment's directional lights, as the filter does.
//
// Usage: TestValidationView <scene> <samplesPerPixel> <rmseLimit> <energyLimit>
//          [environmentLights (32, the filter's default)] [gradientSmoothing (0, the default)]
//          [raysPerVoxel (16; 4 for the sky-lit scenes, per environment light)]
// Ours is rendered at 64 x 64 with samplesPerPixel camera rays per pixel
// spread over the pixel (a box filter, as Mitsuba's box reconstruction), the
// 128 x 128 truth box-downsampled 2 x 2 to it. Settings: RaysPerVoxel 16 (4 per environment light
// for the sky-lit scenes), ConvergenceThreshold 1e-4, everything else the filter's defaults.
// Reported (and printed as a VALIDATION line for Documentation/validation.md):
// relative RMSE over the pixels above 1% of the maximum (sqrt(sum (a - t)^2 /
// sum t^2)), the ratio of total image energy,
// chi2 against the truth's standard errors, and both run times. Asserted:
// relative RMSE <= rmseLimit and |energy ratio - 1| <= energyLimit, limits set
// from the measured values in Reference/Testing/CMakeLists.txt (the validation
// targets are 0.10 and 0.05). For luneburg_lens also the focus: the brightest voxel of
// our direct irradiance against the lens's analytic focus (a Luneburg lens
// focuses parallel light on its surface, opposite the light), within 2 voxels.
#include "rsLightTransport.h"
#include "rsValidationScenes.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#ifndef RS_VALIDATION_DIR
#error "RS_VALIDATION_DIR must name Reference/Testing/Validation"
#endif

int TestValidationView(int argc, char* argv[])
{
  if (argc < 5)
  {
    std::printf("ERROR: usage: TestValidationView <scene> <spp> <rmseLimit> <energyLimit>\n");
    return 1;
  }
  const std::string name = argv[1];
  const int spp = std::atoi(argv[2]);
  const double rmseLimit = std::atof(argv[3]), energyLimit = std::atof(argv[4]);
  const int environmentLights = argc > 5 ? std::atoi(argv[5]) : 32;
  const std::string dir = RS_VALIDATION_DIR;
  rs::validation::Scene scene;
  if (!rs::validation::FindScene(name, scene))
  {
    return 1;
  }
  const int W = scene.camera.width, H = scene.camera.height;
  const std::vector<float> full = rs::validation::ReadFloats(
    dir + "/truth/" + name + ".f32", 3 * static_cast<std::size_t>(W) * H);
  const std::vector<float> seT = rs::validation::ReadFloats(
    dir + "/truth/" + name + ".se64.f32", 3 * static_cast<std::size_t>(W / 2) * (H / 2));
  if (full.empty())
  {
    std::printf("ERROR: truth image of %s missing\n", name.c_str());
    return 1;
  }
  const std::vector<float> truth = rs::validation::Downsample(full, W, H);
  const std::string side = rs::validation::ReadText(dir + "/truth/" + name + ".json");
  const std::vector<double> truthSeconds = rs::validation::JsonNumbers(side, "seconds");

  const auto start = std::chrono::steady_clock::now();
  const rs::MaterialVolume m = scene.material();
  rs::TransportSettings settings = rs::validation::Settings();
  settings.materialVersion = 1;
  if (argc > 6)
  {
    settings.gradientSmoothing = std::atof(argv[6]);
  }
  // Sky-lit: RaysPerVoxel 4 (the filter's default) per environment light. The
  // 32 lights then march 8 x the rays of a one-light scene at 16; the images
  // read the same to 4 digits as at 16 (graded_sphere_sky 0.0593 / 1.0090) at
  // a third of the time.
  if (scene.skyLit)
  {
    settings.raysPerVoxel = 4.0;
  }
  if (argc > 7)
  {
    settings.raysPerVoxel = std::atof(argv[7]);
  }
  std::vector<rs::Light> lights = scene.lights;
  if (scene.skyLit)
  {
    const rs::Grid g = m.grid;
    const glm::dvec3 lo = g.lower(), hi = g.upper();
    lights = rs::EnvironmentLights(
      scene.env, environmentLights, 0.5 * (lo + hi), 0.5 * glm::length(hi - lo), nullptr);
  }
  rs::LightTransport transport;
  rs::TransportResult light;
  std::vector<float> phi(3 * m.grid.numberOfPoints(), 0.0f);
  if (!lights.empty())
  {
    if (!transport.Run(m, lights, settings, light))
    {
      std::printf("ERROR: light pass failed: %s\n", transport.LastError().c_str());
      return 1;
    }
    for (std::size_t i = 0; i < phi.size(); ++i)
    {
      phi[i] = light.directIrradiance[i] + light.scatteredIrradiance[i];
    }
  }
  rs::ViewSettings view;
  view.camera = scene.camera;
  view.camera.width = W / 2;
  view.camera.height = H / 2;
  view.camera.samplesPerPixel = spp;
  view.environment = scene.environmentMap();
  rs::ViewResult image;
  if (!transport.Render(m, phi, lights, rs::PlaneIrradiance(), settings, view, image))
  {
    std::printf("ERROR: view pass failed: %s\n", transport.LastError().c_str());
    return 1;
  }
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const rs::validation::Comparison whole =
    rs::validation::Compare(image.radiance, truth, nullptr, seT.empty() ? nullptr : &seT);
  // The sky-lit scenes' background is the same exact environment in both
  // images: they are compared on the pixels whose camera ray crossed the
  // medium (our transmittance below 0.99 in some channel).
  std::vector<char> medium(image.radiance.size() / 3, 1);
  for (std::size_t p = 0; p < medium.size(); ++p)
  {
    medium[p] = !scene.skyLit ||
      std::min({ image.transmittance[3 * p], image.transmittance[3 * p + 1],
        image.transmittance[3 * p + 2] }) < 0.99f;
  }
  const rs::validation::Comparison cmp = scene.skyLit
    ? rs::validation::Compare(image.radiance, truth, nullptr, seT.empty() ? nullptr : &seT, &medium)
    : whole;
  if (scene.skyLit)
  {
    std::printf("%s: the whole image (background included): relative RMSE %.4f, energy ratio "
                "%.4f; the medium's pixels (%d) below\n",
      name.c_str(), whole.rmse, whole.energyRatio, cmp.selected);
    std::printf("VALIDATION-WHOLE,%s,%.5f,%.5f\n", name.c_str(), whole.rmse, whole.energyRatio);
  }
  std::printf("%s: ours %dx%d at %d spp (%.1f s, %llu lattice steps), truth %.0f s: relative "
              "RMSE %.4f (%d pixels), energy ratio %.4f, chi2 %.1f\n",
    name.c_str(), view.camera.width, view.camera.height, spp, seconds,
    static_cast<unsigned long long>(light.lattice.iterations),
    truthSeconds.empty() ? 0.0 : truthSeconds[0], cmp.rmse, cmp.selected, cmp.energyRatio,
    cmp.chi2);
  std::printf("VALIDATION,%s,%.5f,%.5f,%.1f,%.0f\n", name.c_str(), cmp.rmse, cmp.energyRatio,
    seconds, truthSeconds.empty() ? 0.0 : truthSeconds[0]);
  bool ok = true;
  if (!(cmp.rmse <= rmseLimit))
  {
    std::printf("ERROR: %s relative RMSE %.4f above %.4f\n", name.c_str(), cmp.rmse, rmseLimit);
    ok = false;
  }
  if (!(std::abs(cmp.energyRatio - 1.0) <= energyLimit))
  {
    std::printf("ERROR: %s energy ratio %.4f off by more than %.4f\n", name.c_str(),
      cmp.energyRatio, energyLimit);
    ok = false;
  }
  if (name == "luneburg_lens" && !light.directIrradiance.empty())
  {
    // Light travels along +x; the focus is the lens's surface point (R, 0, 0).
    const rs::Grid g = m.grid;
    std::size_t best = 0;
    for (std::size_t i = 0; i < g.numberOfPoints(); ++i)
    {
      if (light.directIrradiance[3 * i] > light.directIrradiance[3 * best])
      {
        best = i;
      }
    }
    const int x = static_cast<int>(best % g.dims[0]);
    const int y = static_cast<int>((best / g.dims[0]) % g.dims[1]);
    const int z = static_cast<int>(best / (static_cast<std::size_t>(g.dims[0]) * g.dims[1]));
    const glm::dvec3 p = g.origin + glm::dvec3(x, y, z) * g.spacing;
    const double error = glm::length(p - glm::dvec3(0.75, 0.0, 0.0)) / g.spacing.x;
    std::printf("luneburg_lens: brightest voxel of the direct irradiance at (%.3f, %.3f, %.3f), "
                "%.2f voxels from the analytic focus (0.75, 0, 0)\n",
      p.x, p.y, p.z, error);
    std::printf("VALIDATION-FOCUS,%s,%.3f\n", name.c_str(), error);
    if (!(error <= 2.0))
    {
      std::printf("ERROR: the lens's focus is %.2f voxels from the analytic one\n", error);
      ok = false;
    }
  }
  if (const char* out = std::getenv("RS_VALIDATION_OUTPUT"))
  {
    // Images for the validation page: ours at 64 x 64, float32 RGB, row 0 at the bottom.
    const std::string path = std::string(out) + "/" + name + ".ours.f32";
    if (FILE* f = std::fopen(path.c_str(), "wb"))
    {
      std::fwrite(image.radiance.data(), sizeof(float), image.radiance.size(), f);
      std::fclose(f);
    }
  }
  return ok ? 0 : 1;
}
