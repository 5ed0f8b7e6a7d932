// The reference renderer against Mitsuba 3's volpath on the index-matched
// validation scenes (Reference/Testing/Validation/scenes.txt; truth images rendered by
// Reference/Testing/Validation/render_mitsuba_truth.py and committed under truth/).
//
// Usage: TestReferenceMitsuba <scene> <samplesPerPixel> [PathTracing|FluenceMarching]
// Ours is rendered at half the truth's size (64 x 64), the truth box-downsampled
// 2 x 2 to it (pixel averages both). Reported: relative RMSE over the pixels
// above 1% of the maximum (sqrt(sum (a - t)^2 / sum t^2)), the ratio of total
// image energy, and chi2 = sum (a - t)^2 / sum (se_a^2
// + se_t^2), the squared differences over the two renderers' combined variance
// (1 when they agree to within Monte Carlo noise). Asserted:
//  - both sides built the same grids (the sidecar's sums of sigma_s and
//    sigma_a within 1e-6);
//  - chi2 < 1.5 (for FluenceMarching the photon noise and the O(h^2) bias
//    are not in its standard errors: measured up to 1.31);
//  - the energy ratio within 4 combined standard errors of 1 (plus 1% for
//    FluenceMarching's O(h^2) bias; measured at most 0.46%), and within 2%;
//  - the slab scene also checks the grid convention: our point-sample
//    convention must match (the energy ratio within 4 standard errors), the
//    naive one (Mitsuba's texel centres spread over our bounds, spacing 2/64
//    instead of 2/63, 1.6% less optical depth) must not (beyond 5); and the
//    orientation: Mitsuba's image flipped or mirrored must differ from ours
//    (relative RMSE more than 5 times that of the image as is).
#include "rsReferenceRenderer.h"
#include "rsValidationScenes.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#ifndef RS_VALIDATION_DIR
#error "RS_VALIDATION_DIR must name Reference/Testing/Validation"
#endif

int TestReferenceMitsuba(int argc, char* argv[])
{
  if (argc < 3)
  {
    std::printf("ERROR: usage: TestReferenceMitsuba <scene> <samplesPerPixel> [method]\n");
    return 1;
  }
  const std::string name = argv[1];
  const int spp = std::atoi(argv[2]);
  const bool march = argc > 3 && std::strcmp(argv[3], "FluenceMarching") == 0;
  const std::string dir = RS_VALIDATION_DIR;
  bool ok = true;
  rs::validation::Scene scene;
  if (!rs::validation::FindScene(name, scene))
  {
    return 1;
  }
  const std::string side = rs::validation::ReadText(dir + "/truth/" + name + ".json");
  const std::vector<double> sumS = rs::validation::JsonNumbers(side, "sum_sigma_s");
  const std::vector<double> sumA = rs::validation::JsonNumbers(side, "sum_sigma_a");
  const std::vector<double> truthSpp = rs::validation::JsonNumbers(side, "spp");
  if (sumS.size() != 3 || sumA.size() != 3)
  {
    std::printf(
      "ERROR: sidecar %s/truth/%s.json missing or without grid sums\n", dir.c_str(), name.c_str());
    return 1;
  }
  for (int c = 0; c < 3; ++c)
  {
    const double a = scene.Sum(0, c), b = scene.Sum(1, c);
    if (std::abs(a - sumS[c]) > 1e-6 * std::max(1.0, std::abs(a)) ||
      std::abs(b - sumA[c]) > 1e-6 * std::max(1.0, std::abs(b)))
    {
      std::printf("ERROR: grids differ from Mitsuba's: sums %.9g %.9g vs %.9g %.9g\n", a, b,
        sumS[c], sumA[c]);
      ok = false;
    }
  }
  const int W = scene.camera.width, H = scene.camera.height;
  const std::vector<float> full = rs::validation::ReadFloats(
    dir + "/truth/" + name + ".f32", 3 * static_cast<std::size_t>(W) * H);
  const std::vector<float> seT = rs::validation::ReadFloats(
    dir + "/truth/" + name + ".se64.f32", 3 * static_cast<std::size_t>(W / 2) * (H / 2));
  if (full.empty() || seT.empty())
  {
    std::printf("ERROR: truth image of %s missing\n", name.c_str());
    return 1;
  }
  const std::vector<float> truth = rs::validation::Downsample(full, W, H);

  rs::Camera cam = scene.camera;
  cam.width = W / 2;
  cam.height = H / 2;
  cam.samplesPerPixel = spp;
  rs::ReferenceSettings settings;
  settings.method = march ? rs::ReferenceSettings::Method::FluenceMarching
                          : rs::ReferenceSettings::Method::PathTracing;
  settings.threads = 2;
  settings.photonsPerLight = 1 << 22;
  const rs::MaterialVolume m = scene.material();
  const rs::ReferenceResult r =
    rs::RenderReference(m, scene.lights, cam, scene.environmentMap(), settings);
  if (!r.ok)
  {
    std::printf("ERROR: %s\n", r.error.c_str());
    return 1;
  }
  const rs::validation::Comparison cmp =
    rs::validation::Compare(r.radiance, truth, &r.standardError, &seT);
  // Standard error of the total energy of both images.
  double sumT = 0.0, varSum = 0.0;
  for (std::size_t i = 0; i < truth.size(); ++i)
  {
    sumT += truth[i];
    varSum += double(seT[i]) * seT[i] + double(r.standardError[i]) * r.standardError[i];
  }
  const double energySE = std::sqrt(varSum) / sumT;
  std::printf("%s: ours %s %dx%d at %d spp (%.1f s), Mitsuba %g spp: relative RMSE %.4f "
              "(%d pixels), energy ratio %.4f +- %.4f, chi2 %.3f\n",
    name.c_str(), march ? "FluenceMarching" : "PathTracing", cam.width, cam.height, spp, r.seconds,
    truthSpp.empty() ? 0.0 : truthSpp[0], cmp.rmse, cmp.selected, cmp.energyRatio, energySE,
    cmp.chi2);
  if (!(cmp.chi2 < 1.5))
  {
    std::printf("ERROR: %s differs from Mitsuba beyond Monte Carlo noise (chi2 %.3f >= 1.5)\n",
      name.c_str(), cmp.chi2);
    ok = false;
  }
  if (!(std::abs(cmp.energyRatio - 1.0) < 4.0 * energySE + (march ? 0.01 : 0.0)) ||
    !(std::abs(cmp.energyRatio - 1.0) < 0.02))
  {
    std::printf("ERROR: %s energy ratio %.4f not within 4 standard errors (%.4f) and 2%% of 1\n",
      name.c_str(), cmp.energyRatio, energySE);
    ok = false;
  }
  if (name == "slab")
  {
    // The naive convention: 64 texel centres spread over our bounds.
    rs::MaterialVolume naive = m;
    const double h = (scene.hi - scene.lo) / scene.n;
    naive.grid.origin = glm::dvec3(scene.lo + 0.5 * h);
    naive.grid.spacing = glm::dvec3(h);
    const rs::ReferenceResult rn =
      rs::RenderReference(naive, scene.lights, cam, scene.environmentMap(), settings);
    const rs::validation::Comparison cn =
      rs::validation::Compare(rn.radiance, truth, &rn.standardError, &seT);
    std::printf("slab with the naive grid convention (spacing 2/64): relative RMSE %.4f, energy "
                "ratio %.5f, chi2 %.3f\n",
      cn.rmse, cn.energyRatio, cn.chi2);
    if (!(std::abs(cn.energyRatio - 1.0) > 5.0 * energySE))
    {
      std::printf("ERROR: the slab does not tell the grid conventions apart\n");
      ok = false;
    }
    // Orientation: the slab covers the lower right quadrant only; Mitsuba's
    // image flipped upside down or mirrored must not match.
    std::vector<float> flipped(truth.size()), mirrored(truth.size());
    const int w = cam.width, hgt = cam.height;
    for (int j = 0; j < hgt; ++j)
    {
      for (int i = 0; i < w; ++i)
      {
        for (int c = 0; c < 3; ++c)
        {
          flipped[3 * (i + w * j) + c] = truth[3 * (i + w * (hgt - 1 - j)) + c];
          mirrored[3 * (i + w * j) + c] = truth[3 * ((w - 1 - i) + w * j) + c];
        }
      }
    }
    const double rf = rs::validation::Compare(r.radiance, flipped, nullptr, nullptr).rmse;
    const double rm = rs::validation::Compare(r.radiance, mirrored, nullptr, nullptr).rmse;
    std::printf("slab orientation: relative RMSE %.4f as is, %.4f flipped, %.4f mirrored\n",
      cmp.rmse, rf, rm);
    if (!(rf > 5.0 * cmp.rmse && rm > 5.0 * cmp.rmse))
    {
      std::printf("ERROR: the slab does not pin down the image orientation\n");
      ok = false;
    }
  }
  return ok ? 0 : 1;
}
