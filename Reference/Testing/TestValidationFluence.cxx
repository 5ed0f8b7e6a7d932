// Our fluence rate phi (light pass + lattice, rs::LightTransport) against the
// reference renderer's photon fluence (rs::ReferenceFluence: curved RK4
// flights, delta tracking, track-length tallies) in a validation scene: the
// check of the multiple-scattering model itself, without the view pass.
//
// Usage: TestValidationFluence <scene> <photonsPerLight> <radius> <absorbedLimit> <coreLimit>
//        <shellLimit> [halvesLimit controlScene]
// Reported: the absorbed power sum(sigma_a phi V) of both (channel 0), and
// the ratio of the mean phi over the points within radius / 2 of the origin
// (the core) and over radius / 2 < r < radius (the shell). Asserted:
// |absorbed ratio - 1| <= absorbedLimit, |core ratio - 1| <= coreLimit and
// |shell ratio - 1| <= shellLimit, regression limits set from the measured
// values in Reference/Testing/CMakeLists.txt. Also reported: the mean phi of
// the medium above and below y = 0 (two spacings clear of it). With
// halvesLimit and a control scene (index_step: the same cube without the
// step), the step's own error, (ours / reference) / (ours / reference of the
// control) for each half, is asserted within halvesLimit, and each half's
// ratio is printed against it (MISSED where off).
// graded_sphere is the scene most sensitive to the lattice's index-step
// transmissions (Documentation/lattice-boltzmann.md): n rises towards its
// core, and a rule that lets too little diffuse light up the steps holds it
// there, raising the core ratio.
#include "rsLightTransport.h"
#include "rsReferenceRenderer.h"
#include "rsValidationScenes.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#ifndef RS_VALIDATION_DIR
#error "RS_VALIDATION_DIR must name Reference/Testing/Validation"
#endif

namespace
{
struct Tally
{
  double absorbed = 0.0, core = 0.0, shell = 0.0, upper = 0.0, lower = 0.0;
  int coreCount = 0, shellCount = 0, upperCount = 0, lowerCount = 0;
};

Tally Measure(const rs::MaterialVolume& m, const std::vector<float>& phi, double radius)
{
  Tally t;
  const rs::Grid& g = m.grid;
  const double volume = g.spacing.x * g.spacing.y * g.spacing.z;
  for (int z = 0; z < g.dims[2]; ++z)
    for (int y = 0; y < g.dims[1]; ++y)
      for (int x = 0; x < g.dims[0]; ++x)
      {
        const std::size_t i = x + static_cast<std::size_t>(g.dims[0]) * (y + g.dims[1] * z);
        // Boundary points are vacuum in every validation scene: full dual cells suffice.
        t.absorbed += m.sigma_a[3 * i] * phi[3 * i] * volume;
        const glm::dvec3 p = g.origin + glm::dvec3(x, y, z) * g.spacing;
        const double r = glm::length(p);
        // The halves above and below y = 0, two spacings clear of it.
        if (m.sigma_s[3 * i] > 0.0f && std::abs(p.y) > 2.0 * g.spacing.y)
        {
          (p.y > 0.0 ? t.upper : t.lower) += phi[3 * i];
          ++(p.y > 0.0 ? t.upperCount : t.lowerCount);
        }
        if (r < 0.5 * radius)
        {
          t.core += phi[3 * i];
          ++t.coreCount;
        }
        else if (r < radius)
        {
          t.shell += phi[3 * i];
          ++t.shellCount;
        }
      }
  t.core /= t.coreCount > 0 ? t.coreCount : 1;
  t.shell /= t.shellCount > 0 ? t.shellCount : 1;
  t.upper /= t.upperCount > 0 ? t.upperCount : 1;
  t.lower /= t.lowerCount > 0 ? t.lowerCount : 1;
  return t;
}

struct Comparison
{
  Tally ours, truth;
  float lowest = 0.0f, highest = 0.0f; //!< of our scattered fluence
  double seconds = 0.0;                //!< the reference's
};

/** Our fluence and the reference's photon fluence in scene `name`. */
bool Compare(const std::string& name, unsigned long long photons, double radius, Comparison& c)
{
  rs::validation::Scene scene;
  if (!rs::validation::FindScene(name, scene))
  {
    return false;
  }
  if (scene.lights.empty())
  {
    std::printf("ERROR: scene %s has no light\n", name.c_str());
    return false;
  }
  const rs::MaterialVolume m = scene.material();

  rs::ReferenceSettings rs;
  rs.method = rs::ReferenceSettings::Method::FluenceMarching;
  rs.threads = 2;
  rs.seed = 19;
  rs.photonsPerLight = photons;
  const rs::ReferenceResult ref = rs::ReferenceFluence(m, scene.lights, rs);
  if (!ref.ok)
  {
    std::printf("ERROR: reference fluence failed: %s\n", ref.error.c_str());
    return false;
  }
  c.seconds = ref.seconds;

  rs::TransportSettings settings = rs::validation::Settings();
  rs::LightTransport transport;
  rs::TransportResult light;
  if (!transport.Run(m, scene.lights, settings, light))
  {
    std::printf("ERROR: light pass failed: %s\n", transport.LastError().c_str());
    return false;
  }
  std::vector<float> phi(light.directIrradiance.size());
  for (std::size_t i = 0; i < phi.size(); ++i)
  {
    phi[i] = light.directIrradiance[i] + light.scatteredIrradiance[i];
  }
  for (float v : light.scatteredIrradiance)
  {
    c.lowest = std::min(c.lowest, v);
    c.highest = std::max(c.highest, v);
  }
  c.ours = Measure(m, phi, radius);
  c.truth = Measure(m, ref.fluence, radius);
  return true;
}
}

int TestValidationFluence(int argc, char* argv[])
{
  if (argc < 7)
  {
    std::printf("ERROR: usage: TestValidationFluence <scene> <photonsPerLight> <radius> "
                "<absorbedLimit> <coreLimit> <shellLimit> [halvesLimit controlScene]\n");
    return 1;
  }
  const std::string name = argv[1];
  const unsigned long long photons = std::strtoull(argv[2], nullptr, 10);
  const double radius = std::atof(argv[3]);
  const double absorbedLimit = std::atof(argv[4]), coreLimit = std::atof(argv[5]);
  const double shellLimit = std::atof(argv[6]);
  Comparison c;
  if (!Compare(name, photons, radius, c))
  {
    return 1;
  }
  const Tally &ours = c.ours, &truth = c.truth;
  const double absorbedRatio = ours.absorbed / truth.absorbed;
  const double coreRatio = ours.core / truth.core, shellRatio = ours.shell / truth.shell;
  std::printf("%s: absorbed power ours %.4f W, reference %.4f W (%llu photons, %.1f s): ratio "
              "%.4f; mean phi ours / reference: core (r < %.3f) %.4f, shell %.4f\n",
    name.c_str(), ours.absorbed, truth.absorbed, photons, c.seconds, absorbedRatio, 0.5 * radius,
    coreRatio, shellRatio);
  std::printf(
    "VALIDATION-FLUENCE,%s,%.5f,%.5f,%.5f\n", name.c_str(), absorbedRatio, coreRatio, shellRatio);
  const double upperRatio = ours.upper / truth.upper, lowerRatio = ours.lower / truth.lower;
  std::printf("%s: mean phi of the medium ours / reference: above y = 0 %.4f, below %.4f\n",
    name.c_str(), upperRatio, lowerRatio);
  std::printf("%s: scattered phi in [%g, %g]\n", name.c_str(), c.lowest, c.highest);
  bool ok = true;
  // The lattice's hop up an index step draws up to 20% from the opposite
  // direction (T_up > 1): its fluence must still be a fluence, >= 0.
  if (!(c.lowest >= -1e-6f * c.highest))
  {
    std::printf("ERROR: negative scattered fluence %g (largest %g)\n", c.lowest, c.highest);
    ok = false;
  }
  if (!(std::abs(absorbedRatio - 1.0) <= absorbedLimit))
  {
    std::printf(
      "ERROR: absorbed power ratio %.4f off by more than %.4f\n", absorbedRatio, absorbedLimit);
    ok = false;
  }
  if (!(std::abs(coreRatio - 1.0) <= coreLimit))
  {
    std::printf("ERROR: core fluence ratio %.4f off by more than %.4f\n", coreRatio, coreLimit);
    ok = false;
  }
  if (!(std::abs(shellRatio - 1.0) <= shellLimit))
  {
    std::printf("ERROR: shell fluence ratio %.4f off by more than %.4f\n", shellRatio, shellLimit);
    ok = false;
  }
  if (argc > 8)
  {
    const double halvesLimit = std::atof(argv[7]);
    const std::string control = argv[8];
    Comparison k;
    if (!Compare(control, photons, radius, k))
    {
      return 1;
    }
    const double upperControl = k.ours.upper / k.truth.upper;
    const double lowerControl = k.ours.lower / k.truth.lower;
    std::printf("%s (control): mean phi ours / reference: above y = 0 %.4f, below %.4f\n",
      control.c_str(), upperControl, lowerControl);
    const char* half[2] = { "above", "below" };
    const double ratio[2] = { upperRatio, lowerRatio };
    const double own[2] = { upperRatio / upperControl, lowerRatio / lowerControl };
    for (int h = 0; h < 2; ++h)
    {
      std::printf("%s %s y = 0: the step's own error %.4f (limit 1 +- %.2f)\n",
        std::abs(own[h] - 1.0) <= halvesLimit ? "ok   " : "ERROR:", half[h], own[h], halvesLimit);
      ok &= std::abs(own[h] - 1.0) <= halvesLimit;
      std::printf("%s %s y = 0: ours / reference %.4f (target 1 +- %.2f)\n",
        std::abs(ratio[h] - 1.0) <= halvesLimit ? "ok    " : "MISSED", half[h], ratio[h],
        halvesLimit);
    }
  }
  return ok ? 0 : 1;
}
