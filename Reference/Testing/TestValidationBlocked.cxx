// The paper's Fig. 6: the blocked lattice (b^3 blocks in local
// memory exchanging density through interface buffers, the paper's §III-C)
// against one global lattice over the volume, "a single light in a
// homogeneous material", through the whole renderer (light pass, lattice,
// view pass) on a validation scene of Reference/Testing/Validation/scenes.txt.
//
// Usage: TestValidationBlocked <scene> <spp> <convergedRmseLimit>
//          <convergedEnergyLimit> <steps> [<steps> ...]
//
// a) Converged (the filter's Concurrent schedule, ConvergenceThreshold 1e-4 as
//    TestValidationView): the two images agree, relative RMSE <=
//    convergedRmseLimit and |energy ratio - 1| <= convergedEnergyLimit. The
//    lattice is linear and time-invariant and the fluence is its time
//    integral, so a packet delayed at a block face adds the same fluence
//    later (Documentation/lattice-boltzmann.md, "Blocks").
// b) The same fixed number of lattice steps after all of the scattered power
//    was injected (Sequential schedule, each listed step count, ascending):
//    density that crosses a block face waits in the interface buffer until
//    the next launch, so the blocked lattice's scattered fluence is lower than
//    the global one's at every step count (strictly, by more than 1e-3), its
//    relative deficit shrinks as the step count grows (for the counts given),
//    and the power still held in the blocked lattice and its buffers is
//    larger. Both lattices conserve: injected = absorbed + escaped + remaining
//    within 1e-3.
// The marching pass is bit-for-bit repeatable, so the direct irradiance is the
// same in every run and the images differ only by the lattice.
//
// Printed for Documentation/validation.md (Reference/Testing/Validation/make_paper_figures.py):
// FIG6,<scene>,<steps or converged>,<relative RMSE>,<image energy ratio>,
// <scattered-fluence ratio>,<global steps>,<blocked steps>,<global s>,<blocked s>.
// With RS_VALIDATION_OUTPUT set, the 64 x 64 float32 RGB images (row 0 at the
// bottom) are written there as <scene>.fig6.<global|blocked>.<steps|converged>.f32.
#include "rsDeviceTesting.h"
#include "rsLightTransport.h"
#include "rsValidationScenes.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

#ifndef RS_VALIDATION_DIR
#error "RS_VALIDATION_DIR must name Reference/Testing/Validation"
#endif

namespace
{
struct Rendered
{
  std::vector<float> image; //!< view pass, 64 x 64 RGB
  double scattered = 0.0;   //!< sum of the scattered irradiance over the grid (all channels)
  double remaining = 0.0;   //!< power still in the lattice (all channels)
  double balance = 0.0; //!< |injected - absorbed - escaped - remaining| / injected, worst channel
  std::uint64_t steps = 0; //!< lattice steps run
  double seconds = 0.0;    //!< wall clock of light pass + view pass
  bool ok = false;
};

Rendered Render(rs::LightTransport& transport, const rs::validation::Scene& scene, int spp,
  rs::TransportSettings::LatticeMode mode, int fixedSteps)
{
  Rendered out;
  const auto start = std::chrono::steady_clock::now();
  const rs::MaterialVolume m = scene.material();
  rs::TransportSettings settings = rs::validation::Settings();
  settings.materialVersion = 1;
  settings.lattice = mode;
  rs::testing::LatticeControls controls;
  if (fixedSteps > 0)
  {
    settings.schedule = rs::TransportSettings::Schedule::Sequential;
    controls.fixedSteps = fixedSteps;
  }
  rs::testing::SetLatticeControls(transport, controls);
  rs::TransportResult light;
  if (!transport.Run(m, scene.lights, settings, light))
  {
    std::printf("ERROR: light pass failed: %s\n", transport.LastError().c_str());
    return out;
  }
  std::vector<float> phi(light.directIrradiance.size());
  for (std::size_t i = 0; i < phi.size(); ++i)
  {
    phi[i] = light.directIrradiance[i] + light.scatteredIrradiance[i];
    out.scattered += light.scatteredIrradiance[i];
  }
  const rs::EnergyBudget& b = light.budget;
  for (int c = 0; c < 3; ++c)
  {
    out.remaining += b.latticeRemaining[c];
    if (b.latticeInjected[c] > 0.0)
    {
      out.balance = std::max(out.balance,
        std::abs(b.latticeInjected[c] - b.latticeAbsorbed[c] - b.latticeEscaped[c] -
          b.latticeRemaining[c]) /
          b.latticeInjected[c]);
    }
  }
  out.steps = light.lattice.iterations;
  rs::ViewSettings view;
  view.camera = scene.camera;
  view.camera.width = scene.camera.width / 2;
  view.camera.height = scene.camera.height / 2;
  view.camera.samplesPerPixel = spp;
  view.environment = scene.environmentMap();
  rs::ViewResult image;
  if (!transport.Render(m, phi, scene.lights, rs::PlaneIrradiance(), settings, view, image))
  {
    std::printf("ERROR: view pass failed: %s\n", transport.LastError().c_str());
    return out;
  }
  out.image = image.radiance;
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out.ok = true;
  return out;
}

void Write(const std::string& name, const std::string& what, const std::vector<float>& image)
{
  const char* dir = std::getenv("RS_VALIDATION_OUTPUT");
  if (!dir)
  {
    return;
  }
  const std::string path = std::string(dir) + "/" + name + ".fig6." + what + ".f32";
  if (FILE* f = std::fopen(path.c_str(), "wb"))
  {
    std::fwrite(image.data(), sizeof(float), image.size(), f);
    std::fclose(f);
  }
}
}

int TestValidationBlocked(int argc, char* argv[])
{
  if (argc < 6)
  {
    std::printf("ERROR: usage: TestValidationBlocked <scene> <spp> <convergedRmseLimit> "
                "<convergedEnergyLimit> <steps> [<steps> ...]\n");
    return 1;
  }
  const std::string name = argv[1];
  const int spp = std::atoi(argv[2]);
  const double rmseLimit = std::atof(argv[3]), energyLimit = std::atof(argv[4]);
  std::vector<int> stepCounts;
  for (int i = 5; i < argc; ++i)
  {
    stepCounts.push_back(std::atoi(argv[i]));
  }
  const std::string dir = RS_VALIDATION_DIR;
  rs::validation::Scene scene;
  if (!rs::validation::FindScene(name, scene))
  {
    return 1;
  }
  using Mode = rs::TransportSettings::LatticeMode;
  rs::LightTransport transport;
  bool ok = true;

  auto report = [&](const std::string& what, const Rendered& g, const Rendered& b)
  {
    const rs::validation::Comparison cmp =
      rs::validation::Compare(b.image, g.image, nullptr, nullptr);
    const double fluenceRatio = g.scattered > 0.0 ? b.scattered / g.scattered : 0.0;
    std::printf("%s %s: blocked vs global: relative RMSE %.3g, image energy ratio %.6f, "
                "scattered-fluence ratio %.6f; steps %llu / %llu; remaining in the lattice "
                "%.4g / %.4g W; balance %.1e / %.1e; %.1f s / %.1f s\n",
      name.c_str(), what.c_str(), cmp.rmse, cmp.energyRatio, fluenceRatio,
      static_cast<unsigned long long>(g.steps), static_cast<unsigned long long>(b.steps),
      g.remaining, b.remaining, g.balance, b.balance, g.seconds, b.seconds);
    std::printf("FIG6,%s,%s,%.3e,%.6f,%.6f,%llu,%llu,%.1f,%.1f\n", name.c_str(), what.c_str(),
      cmp.rmse, cmp.energyRatio, fluenceRatio, static_cast<unsigned long long>(g.steps),
      static_cast<unsigned long long>(b.steps), g.seconds, b.seconds);
    Write(name, "global." + what, g.image);
    Write(name, "blocked." + what, b.image);
    for (const Rendered* r : { &g, &b })
    {
      // A bookkeeping guard (the lattice's tallies add up), not physics.
      if (!(r->balance <= 1e-5))
      {
        std::printf("ERROR: %s %s: bookkeeping: lattice budget off by %.2e of the injected power\n",
          name.c_str(), what.c_str(), r->balance);
        ok = false;
      }
    }
    return std::make_pair(cmp, fluenceRatio);
  };

  // a) converged
  const Rendered g = Render(transport, scene, spp, Mode::Global, 0);
  const Rendered b = Render(transport, scene, spp, Mode::Blocked, 0);
  if (!g.ok || !b.ok)
  {
    return 1;
  }
  const auto converged = report("converged", g, b);
  if (!(converged.first.rmse <= rmseLimit))
  {
    std::printf("ERROR: %s converged: blocked vs global relative RMSE %.5f above %.5f\n",
      name.c_str(), converged.first.rmse, rmseLimit);
    ok = false;
  }
  if (!(std::abs(converged.first.energyRatio - 1.0) <= energyLimit))
  {
    std::printf("ERROR: %s converged: blocked / global image energy %.5f off by more than %.5f\n",
      name.c_str(), converged.first.energyRatio, energyLimit);
    ok = false;
  }

  // b) the same fixed number of steps
  double lastDeficit = 2.0;
  int lastSteps = 0;
  for (int steps : stepCounts)
  {
    if (steps <= lastSteps)
    {
      std::printf("ERROR: step counts must ascend\n");
      return 1;
    }
    const Rendered gs = Render(transport, scene, spp, Mode::Global, steps);
    const Rendered bs = Render(transport, scene, spp, Mode::Blocked, steps);
    if (!gs.ok || !bs.ok)
    {
      return 1;
    }
    const auto fixed = report(std::to_string(steps), gs, bs);
    const double deficit = 1.0 - fixed.second;
    if (!(deficit > 1e-3))
    {
      std::printf("ERROR: %s after %d steps: the blocked lattice's scattered fluence is not "
                  "below the global one's (ratio %.5f)\n",
        name.c_str(), steps, fixed.second);
      ok = false;
    }
    if (!(deficit < lastDeficit))
    {
      std::printf("ERROR: %s: the blocked lattice's deficit did not shrink from %d to %d steps "
                  "(%.5f, then %.5f)\n",
        name.c_str(), lastSteps, steps, lastDeficit, deficit);
      ok = false;
    }
    if (!(bs.remaining > gs.remaining))
    {
      std::printf("ERROR: %s after %d steps: the blocked lattice holds %.4g W, not more than the "
                  "global one's %.4g W\n",
        name.c_str(), steps, bs.remaining, gs.remaining);
      ok = false;
    }
    lastDeficit = deficit;
    lastSteps = steps;
  }
  return ok ? 0 : 1;
}
