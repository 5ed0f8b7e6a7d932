/**
 * @file FuzzMaterialValidation.cxx
 * @brief libFuzzer harness of the material-volume validation path of the core.
 *
 * The fuzz bytes become a small material grid (dimensions -1..6 per axis,
 * spacing, origin, sigma_s, sigma_a and optionally n, with any float or
 * double value including NaN, Inf, denormals and huge numbers), a light of any
 * type and a ray density. rs::ValidateMaterial and rs::ValidateLight must
 * return (never crash, never read outside the arrays, no undefined
 * behaviour); when both accept, rs::GenerateLightRays runs on the box the
 * light transport uses (bounds grown by the smoothing margin) and its rays
 * must be finite, of unit direction, of non-negative power and start on or in
 * the box.
 *
 * The ray count grows with (box size / voxel size)^2 x density, which a valid
 * grid makes arbitrarily large (e.g. spacing 1e-6 on one axis and 1 on the
 * others). The harness estimates the count first and skips the generation
 * above MaxRays, so that it does not time out or run out of memory; what the
 * core does with such inputs is noted in Documentation/hardening.md.
 *
 * Build and run: scripts/build-fuzzers.sh, then
 *   build-fuzz/FuzzMaterialValidation -runs=1000000 build-fuzz/corpus
 */
#include "rsLightRays.h"
#include "rsScene.h"
#include "rsSettings.h"

#include <fuzzer/FuzzedDataProvider.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <vector>

namespace
{
constexpr double MaxRays = 20000.0;
constexpr double MaxDensity = 64.0;

[[noreturn]] void Fail(const char* what)
{
  std::fprintf(stderr, "FuzzMaterialValidation: %s\n", what);
  std::abort();
}

/** A double: often ordinary, sometimes special or arbitrary bits. */
double PickDouble(FuzzedDataProvider& fdp, double lo, double hi)
{
  static const double special[] = { 0.0, -0.0, 1.0, -1.0, 0.5, 2.0, 1e-3, 1e3, 1e-300, 1e300,
    -1e300, std::numeric_limits<double>::denorm_min(), std::numeric_limits<double>::min(),
    std::numeric_limits<double>::max(), std::numeric_limits<double>::lowest(),
    std::numeric_limits<double>::epsilon(), std::numeric_limits<double>::infinity(),
    -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN() };
  switch (fdp.ConsumeIntegralInRange<int>(0, 7))
  {
    case 0:
      return special[fdp.ConsumeIntegralInRange<std::size_t>(
        0, sizeof(special) / sizeof(special[0]) - 1)];
    case 1:
    {
      const std::uint64_t bits = fdp.ConsumeIntegral<std::uint64_t>();
      double d;
      std::memcpy(&d, &bits, sizeof d);
      return d;
    }
    default:
      return fdp.ConsumeFloatingPointInRange<double>(lo, hi);
  }
}

/** A float coefficient: mostly in [lo, hi], sometimes special. */
float PickFloat(FuzzedDataProvider& fdp, float lo, float hi)
{
  static const float special[] = { 0.0f, -0.0f, 1.0f, -1.0f, 0.999999f, 10.0f, 10.00001f, 1e-38f,
    1e38f, std::numeric_limits<float>::denorm_min(), std::numeric_limits<float>::max(),
    std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity(),
    std::numeric_limits<float>::quiet_NaN() };
  switch (fdp.ConsumeIntegralInRange<int>(0, 15))
  {
    case 0:
      return special[fdp.ConsumeIntegralInRange<std::size_t>(
        0, sizeof(special) / sizeof(special[0]) - 1)];
    case 1:
    {
      const std::uint32_t bits = fdp.ConsumeIntegral<std::uint32_t>();
      float f;
      std::memcpy(&f, &bits, sizeof f);
      return f;
    }
    default:
      return fdp.ConsumeFloatingPointInRange<float>(lo, hi);
  }
}

glm::dvec3 PickVec(FuzzedDataProvider& fdp, double lo, double hi)
{
  const double x = PickDouble(fdp, lo, hi);
  const double y = PickDouble(fdp, lo, hi);
  const double z = PickDouble(fdp, lo, hi);
  return glm::dvec3(x, y, z);
}

bool Finite(const glm::dvec3& v)
{
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

double MaxAbs(const glm::dvec3& v)
{
  return std::max(std::abs(v.x), std::max(std::abs(v.y), std::abs(v.z)));
}

/** An upper bound on the loop trips of GenerateLightRays (see rsLightRays.cxx). */
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  FuzzedDataProvider fdp(data, size);

  rs::MaterialVolume material;
  for (int a = 0; a < 3; ++a)
  {
    material.grid.dims[a] = fdp.ConsumeIntegralInRange<int>(-1, 6);
  }
  material.grid.spacing = PickVec(fdp, 1e-3, 10.0);
  material.grid.origin = PickVec(fdp, -100.0, 100.0);
  const int nx = std::max(material.grid.dims[0], 0), ny = std::max(material.grid.dims[1], 0),
            nz = std::max(material.grid.dims[2], 0);
  const std::size_t np = static_cast<std::size_t>(nx) * ny * nz;
  // Exactly sized arrays, so that ASan sees any read past their end.
  std::vector<float> ss(3 * np), sa(3 * np), n(np);
  for (auto& v : ss)
  {
    v = PickFloat(fdp, 0.0f, 2.0f);
  }
  for (auto& v : sa)
  {
    v = PickFloat(fdp, 0.0f, 2.0f);
  }
  for (auto& v : n)
  {
    v = PickFloat(fdp, 1.0f, 3.0f);
  }
  material.sigma_s = fdp.ConsumeIntegralInRange<int>(0, 31) ? ss.data() : nullptr;
  material.sigma_a = fdp.ConsumeIntegralInRange<int>(0, 31) ? sa.data() : nullptr;
  material.n = fdp.ConsumeBool() ? n.data() : nullptr;

  rs::Light light;
  light.type = static_cast<rs::Light::Type>(fdp.ConsumeIntegralInRange<int>(0, 2));
  light.position = PickVec(fdp, -200.0, 200.0);
  light.focalPoint = PickVec(fdp, -200.0, 200.0);
  light.color = PickVec(fdp, 0.0, 1.0);
  light.intensity = PickDouble(fdp, 0.0, 10.0);
  light.coneAngle = PickDouble(fdp, 0.0, 180.0);
  const double rpv = fdp.ConsumeFloatingPointInRange<double>(0.01, MaxDensity);
  const double smoothing = fdp.ConsumeFloatingPointInRange<double>(0.0, 16.0);
  const std::uint64_t seed = fdp.ConsumeIntegral<std::uint64_t>();
  const rs::Grid& g0 = material.grid;

  static const bool print = std::getenv("RS_FUZZ_PRINT") != nullptr;
  if (print)
  {
    std::fprintf(stderr,
      "dims %d %d %d spacing %.17g %.17g %.17g origin %.17g %.17g %.17g sigma_s %s sigma_a %s "
      "n %s\nlight type %d position %.17g %.17g %.17g focal %.17g %.17g %.17g color %.17g %.17g "
      "%.17g intensity %.17g cone %.17g\nraysPerVoxel %.17g smoothing %.17g seed %llu\n",
      g0.dims[0], g0.dims[1], g0.dims[2], g0.spacing.x, g0.spacing.y, g0.spacing.z, g0.origin.x,
      g0.origin.y, g0.origin.z, material.sigma_s ? "set" : "null",
      material.sigma_a ? "set" : "null", material.n ? "set" : "null", static_cast<int>(light.type),
      light.position.x, light.position.y, light.position.z, light.focalPoint.x, light.focalPoint.y,
      light.focalPoint.z, light.color.x, light.color.y, light.color.z, light.intensity,
      light.coneAngle, rpv, smoothing, static_cast<unsigned long long>(seed));
    for (std::size_t i = 0; i < np; ++i)
    {
      std::fprintf(stderr, "  point %zu: sigma_s %g %g %g sigma_a %g %g %g n %g\n", i, ss[3 * i],
        ss[3 * i + 1], ss[3 * i + 2], sa[3 * i], sa[3 * i + 1], sa[3 * i + 2], n[i]);
    }
  }
  const std::string materialError = rs::ValidateMaterial(material);
  const std::string lightError = rs::ValidateLight(light);
  if (!materialError.empty() || !lightError.empty())
  {
    return 0;
  }
  // Accepted: the arrays must really be valid.
  for (std::size_t i = 0; i < 3 * np; ++i)
  {
    if (!(ss[i] >= 0.0f && sa[i] >= 0.0f && std::isfinite(ss[i]) && std::isfinite(sa[i])))
    {
      Fail("ValidateMaterial accepted a negative or non-finite coefficient");
    }
  }
  for (std::size_t i = 0; material.n && i < np; ++i)
  {
    if (!(n[i] >= 1.0f && n[i] <= 10.0f))
    {
      Fail("ValidateMaterial accepted a refractive index outside [1, 10]");
    }
  }

  // The box of rs::LightTransport::Run: the bounds grown by the smoothing margin.
  const rs::Grid& g = material.grid;
  const int pad = static_cast<int>(std::ceil(3.0 * smoothing)) + 2;
  const rs::Box box{ g.lower() - static_cast<double>(pad) * g.spacing,
    g.upper() + static_cast<double>(pad) * g.spacing };
  const double h = g.voxelSize();
  // Findings of this fuzzer, now rejected by the validators (regression
  // reproducers in Testing/Fuzz/known; Documentation/hardening.md):
  //  1. grid bounds beyond ~1e154 overflowed the bounds and projections;
  //  2. light coordinates beyond ~1e154 gave an infinite-length direction;
  //  3. color x intensity near 1.8e308 gave rays of infinite power.
  // Both 1 and 2 ended in a float-to-integer conversion of NaN (undefined
  // behaviour) in rsLightRays.cxx. The validators now reject magnitudes
  // above 1e30; assert that nothing larger gets through.
  const double limit = 1e30;
  if (!(MaxAbs(g.lower()) <= limit && MaxAbs(g.upper()) <= limit) ||
    !(MaxAbs(light.position) <= limit && MaxAbs(light.focalPoint) <= limit) ||
    !(MaxAbs(light.strength()) <= limit))
  {
    Fail("a validator accepted a magnitude above 1e30");
  }
  //  4. the ray count grows with (box size / voxel size)^2 x density without
  //     bound; rs::LightTransport::Run now rejects more than 2^25 rays using
  //     rs::EstimateLightRays. The harness generates at most MaxRays.
  //  5. a denormal spacing made the ray cell 0 and the estimate NaN; the
  //     spacing must now be at least 1e-30.
  const double estimate = rs::EstimateLightRays(light, box, h, rpv);
  if (!(estimate >= 0.0))
  {
    Fail("EstimateLightRays returned a negative or NaN count");
  }
  if (!(estimate <= MaxRays))
  {
    return 0;
  }
  const rs::RaySet rays = rs::GenerateLightRays(light, box, h, rpv, seed);
  if (rays.origins.size() != rays.directions.size() || rays.origins.size() != rays.powers.size())
  {
    Fail("ray arrays of different sizes");
  }
  if (static_cast<double>(rays.size()) > estimate)
  {
    Fail("more rays than EstimateLightRays promised");
  }
  const glm::dvec3 extent = box.hi - box.lo;
  for (std::size_t i = 0; i < rays.size(); ++i)
  {
    const glm::dvec3& o = rays.origins[i];
    const glm::dvec3& d = rays.directions[i];
    const glm::dvec3& p = rays.powers[i];
    if (!Finite(o) || !Finite(d) || !Finite(p))
    {
      Fail("a ray with a non-finite origin, direction or power");
    }
    if (std::abs(glm::length(d) - 1.0) > 1e-6)
    {
      Fail("a ray direction that is not a unit vector");
    }
    if (p.x < 0.0 || p.y < 0.0 || p.z < 0.0)
    {
      Fail("a ray with negative power");
    }
    for (int a = 0; a < 3; ++a)
    {
      const double tol = 1e-6 * (extent[a] + std::abs(box.lo[a]) + std::abs(box.hi[a]));
      if (o[a] < box.lo[a] - tol || o[a] > box.hi[a] + tol)
      {
        Fail("a ray that starts outside the box");
      }
    }
  }
  return 0;
}
