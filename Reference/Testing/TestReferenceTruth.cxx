// Regression test of the reference renderer on the refracting validation
// scenes (Luneburg lens, graded-index scattering sphere) against the truth it
// rendered itself (RenderReferenceTruth, committed under
// Reference/Testing/Validation/truth/): FluenceMarching at 64 x 64 with other photon
// seeds. Asserted: the grids (sums of sigma_s, sigma_a and n) equal the
// truth's; chi2 = sum (a - t)^2 / sum (se_a^2 + se_t^2) < 2 over the pixels
// above 1% of the maximum (se_a covers the pixel jitter only, not our photon
// noise); the energy ratio within 2%. For the Luneburg lens (radius R, light
// along +x) the fluence maximum must lie within 1.5 voxels of the focus
// (R, 0, 0) on the far surface.
//   TestReferenceTruth <scene> <samplesPerPixel> <photonsPerLight>
#include "rsReferenceRenderer.h"
#include "rsValidationScenes.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#ifndef RS_VALIDATION_DIR
#error "RS_VALIDATION_DIR must name Reference/Testing/Validation"
#endif

int TestReferenceTruth(int argc, char* argv[])
{
  if (argc < 4)
  {
    std::printf("ERROR: usage: TestReferenceTruth <scene> <spp> <photonsPerLight>\n");
    return 1;
  }
  const std::string name = argv[1], dir = RS_VALIDATION_DIR;
  rs::validation::Scene scene;
  if (!rs::validation::FindScene(name, scene))
  {
    return 1;
  }
  const std::string side = rs::validation::ReadText(dir + "/truth/" + name + ".json");
  const std::vector<double> sumS = rs::validation::JsonNumbers(side, "sum_sigma_s");
  const std::vector<double> sumA = rs::validation::JsonNumbers(side, "sum_sigma_a");
  const std::vector<double> sumN = rs::validation::JsonNumbers(side, "sum_n");
  if (scene.name != name || sumS.size() != 3 || sumA.size() != 3 || sumN.size() != 1 ||
    scene.refractiveIndex.empty())
  {
    std::printf("ERROR: refracting scene %s or its truth sidecar missing\n", name.c_str());
    return 1;
  }
  bool ok = true;
  const double a = scene.Sum(0, 0), b = scene.Sum(1, 0), c = scene.Sum(2, 0);
  if (std::abs(a - sumS[0]) > 1e-6 * a || std::abs(b - sumA[0]) > 1e-6 * b ||
    std::abs(c - sumN[0]) > 1e-6 * c)
  {
    std::printf("ERROR: grids differ from the truth's\n");
    ok = false;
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
  cam.samplesPerPixel = std::atoi(argv[2]);
  rs::ReferenceSettings s;
  s.method = rs::ReferenceSettings::Method::FluenceMarching;
  s.threads = 2;
  s.seed = 77;
  s.photonsPerLight = std::strtoull(argv[3], nullptr, 10);
  const rs::ReferenceResult r =
    rs::RenderReference(scene.material(), scene.lights, cam, scene.environmentMap(), s);
  if (!r.ok)
  {
    std::printf("ERROR: %s\n", r.error.c_str());
    return 1;
  }
  const rs::validation::Comparison cmp =
    rs::validation::Compare(r.radiance, truth, &r.standardError, &seT);
  std::printf("%s: FluenceMarching %dx%d, %d spp, %llu photons (%.1f s) vs its truth: relative "
              "RMSE %.4f, energy ratio %.4f, chi2 %.3f (%d pixels)\n",
    name.c_str(), cam.width, cam.height, cam.samplesPerPixel,
    static_cast<unsigned long long>(s.photonsPerLight), r.seconds, cmp.rmse, cmp.energyRatio,
    cmp.chi2, cmp.selected);
  if (!(cmp.chi2 < 2.0) || !(std::abs(cmp.energyRatio - 1.0) < 0.02))
  {
    std::printf("ERROR: %s differs from its truth (chi2 %.3f, energy ratio %.4f)\n", name.c_str(),
      cmp.chi2, cmp.energyRatio);
    ok = false;
  }
  for (const auto& shape : scene.index)
  {
    if (shape.kind != "luneburg")
    {
      continue;
    }
    const rs::Grid g = scene.grid();
    std::size_t best = 0;
    for (std::size_t j = 0; j < g.numberOfPoints(); ++j)
    {
      if (r.fluence[3 * j] > r.fluence[3 * best])
      {
        best = j;
      }
    }
    const int x = static_cast<int>(best % g.dims[0]),
              y = static_cast<int>((best / g.dims[0]) % g.dims[1]),
              z = static_cast<int>(best / (static_cast<std::size_t>(g.dims[0]) * g.dims[1]));
    const glm::dvec3 peak = g.origin + glm::dvec3(x, y, z) * g.spacing;
    const glm::dvec3 focus(shape.v[0] + shape.v[3], shape.v[1], shape.v[2]);
    const double err = glm::length(peak - focus) / g.spacing.x;
    std::printf("Luneburg focus: fluence maximum at (%.3f, %.3f, %.3f), %.2f voxels from (%.3f, "
                "%.3f, %.3f)\n",
      peak.x, peak.y, peak.z, err, focus.x, focus.y, focus.z);
    if (!(err < 1.5))
    {
      std::printf("ERROR: the Luneburg lens focuses %.2f voxels from its focus\n", err);
      ok = false;
    }
  }
  return ok ? 0 : 1;
}
