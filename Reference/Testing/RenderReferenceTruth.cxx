// Not a test: renders the truth of a refracting validation scene with the
// reference renderer, as render_mitsuba_truth.py does for the index-matched
// ones: FluenceMarching for the scenes with lights, SkyTracing (camera paths
// lit by the environment alone) for the sky-lit ones.
//   RefractiveScatteringReferenceTests RenderReferenceTruth <scene> <dir> [photonsPerLight] [spp]
// Writes <dir>/<scene>.f32 (float32 RGB at the scene's camera size, row 0 at
// the bottom), <scene>.se64.f32 (standard error of the 2 x 2-downsampled image:
// FluenceMarching from 4 passes with independent photon seeds, SkyTracing from
// the pixels' own sample variance) and <scene>.json. SkyTracing's spp defaults
// to the scene's `spp`; photonsPerLight is then ignored.
#include "rsReferenceRenderer.h"
#include "rsValidationScenes.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#ifndef RS_VALIDATION_DIR
#error "RS_VALIDATION_DIR must name Reference/Testing/Validation"
#endif

namespace
{

void WriteFloats(const std::string& path, const std::vector<float>& v)
{
  std::ofstream(path, std::ios::binary)
    .write(reinterpret_cast<const char*>(v.data()),
      static_cast<std::streamsize>(v.size() * sizeof(float)));
}

/**
 * <dir>/<scene>.f32, .se64.f32 and the .json sidecar; `renderer` is the JSON
 * object's members after the renderer's name.
 */
void WriteTruth(const rs::validation::Scene& scene, const std::string& dir,
  const std::vector<float>& radiance, const std::vector<float>& se, const std::string& renderer,
  double seconds)
{
  WriteFloats(dir + "/" + scene.name + ".f32", radiance);
  WriteFloats(dir + "/" + scene.name + ".se64.f32", se);
  std::ofstream js(dir + "/" + scene.name + ".json");
  js.precision(17);
  js << "{\n \"scene\": \"" << scene.name << "\",\n \"width\": " << scene.camera.width
     << ",\n \"height\": " << scene.camera.height
     << ",\n \"format\": \"float32 RGB, little endian, row 0 at the bottom (pixel (i, j) at 3 (i + "
        "width j))\",\n \"units\": \"radiance W / (unit^2 sr)\",\n \"renderer\": {\"name\": "
        "\"rs::RenderReference\", "
     << renderer << "},\n \"seconds\": " << seconds << ",\n \"grid\": {\"sum_sigma_s\": ["
     << scene.Sum(0, 0) << ", " << scene.Sum(0, 1) << ", " << scene.Sum(0, 2)
     << "], \"sum_sigma_a\": [" << scene.Sum(1, 0) << ", " << scene.Sum(1, 1) << ", "
     << scene.Sum(1, 2) << "], \"sum_n\": [" << scene.Sum(2, 0) << "]}\n}\n";
}

/** The sky-lit scenes: one SkyTracing pass; the truth's standard error from its pixels'. */
int RenderSkyTruth(const rs::validation::Scene& scene, const std::string& dir, int spp)
{
  rs::Camera cam = scene.camera;
  cam.samplesPerPixel = spp;
  const int W = cam.width, H = cam.height;
  rs::ReferenceSettings s;
  s.method = rs::ReferenceSettings::Method::SkyTracing;
  s.seed = 1000;
  const rs::ReferenceResult r =
    rs::RenderReference(scene.material(), {}, cam, scene.environmentMap(), s);
  if (!r.ok)
  {
    std::printf("ERROR: %s\n", r.error.c_str());
    return 1;
  }
  // The standard error of a 2 x 2 mean: sqrt(sum se^2) / 4.
  std::vector<float> var(r.standardError.size());
  for (std::size_t i = 0; i < var.size(); ++i)
  {
    var[i] = r.standardError[i] * r.standardError[i];
  }
  std::vector<float> se = rs::validation::Downsample(var, W, H);
  for (float& x : se)
  {
    x = std::sqrt(x) / 2.0f; // Downsample averages: sqrt(mean se^2) / 2 = sqrt(sum se^2) / 4
  }
  WriteTruth(scene, dir, r.radiance, se,
    "\"method\": \"SkyTracing\", \"spp\": " + std::to_string(spp) + ", \"stepSize\": 0.25",
    r.seconds);
  std::printf("%s: SkyTracing, %d spp, %.1f s\n", scene.name.c_str(), spp, r.seconds);
  return 0;
}

}

int RenderReferenceTruth(int argc, char* argv[])
{
  if (argc < 3)
  {
    std::printf("ERROR: usage: RenderReferenceTruth <scene> <dir> [photonsPerLight] [spp]\n");
    return 1;
  }
  const std::string name = argv[1], dir = argv[2];
  const std::uint64_t photons = argc > 3 ? std::strtoull(argv[3], nullptr, 10) : (1ull << 23);
  rs::validation::Scene scene;
  if (!rs::validation::FindScene(name, scene))
  {
    return 1;
  }
  const int spp = argc > 4 ? std::atoi(argv[4]) : (scene.skyLit ? scene.spp : 16);
  if (scene.skyLit)
  {
    return RenderSkyTruth(scene, dir, spp);
  }
  rs::Camera cam = scene.camera;
  cam.samplesPerPixel = spp;
  const int W = cam.width, H = cam.height, passes = 4;
  const rs::MaterialVolume m = scene.material();
  std::vector<std::vector<float>> images;
  double seconds = 0.0;
  for (int p = 0; p < passes; ++p)
  {
    rs::ReferenceSettings s;
    s.method = rs::ReferenceSettings::Method::FluenceMarching;
    s.photonsPerLight = photons;
    s.seed = 1000 + p;
    const rs::ReferenceResult r =
      rs::RenderReference(m, scene.lights, cam, scene.environmentMap(), s);
    if (!r.ok)
    {
      std::printf("ERROR: %s\n", r.error.c_str());
      return 1;
    }
    seconds += r.seconds;
    images.push_back(r.radiance);
    std::printf("pass %d: %.1f s\n", p, r.seconds);
  }
  std::vector<float> mean(images[0].size(), 0.0f);
  for (std::size_t i = 0; i < mean.size(); ++i)
  {
    double s = 0.0;
    for (const auto& img : images)
    {
      s += img[i];
    }
    mean[i] = static_cast<float>(s / passes);
  }
  std::vector<std::vector<float>> small;
  for (const auto& img : images)
  {
    small.push_back(rs::validation::Downsample(img, W, H));
  }
  std::vector<float> se(small[0].size());
  for (std::size_t i = 0; i < se.size(); ++i)
  {
    double s = 0.0, s2 = 0.0;
    for (const auto& img : small)
    {
      s += img[i];
      s2 += double(img[i]) * img[i];
    }
    const double mu = s / passes;
    se[i] = static_cast<float>(std::sqrt(std::max(0.0, s2 / passes - mu * mu) / (passes - 1)));
  }
  WriteTruth(scene, dir, mean, se,
    "\"method\": \"FluenceMarching\", \"photonsPerLight\": " + std::to_string(photons) +
      ", \"passes\": " + std::to_string(passes) + ", \"spp\": " + std::to_string(spp) +
      ", \"stepSize\": 0.25",
    seconds);
  std::printf("%s: %d passes, %.1f s\n", name.c_str(), passes, seconds);
  return 0;
}
