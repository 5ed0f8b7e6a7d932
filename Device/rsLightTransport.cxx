#include "rsLightTransport.h"

#include "rsDeviceCommon.h"
#include "rsEscapeRays.h"
#include "rsGroundPlaneMap.h"
#include "rsLatticePass.h"
#include "rsLightRays.h"
#include "rsLightTransportInternals.h"
#include "rsMarchPass.h"
#include "rsViewPass.h"

#include <algorithm>
#include <chrono>
#include <sstream>

namespace rs
{

using device::Failure;

namespace
{
// At most this many light rays are launched (each costs 72 bytes on the host
// before batching); more is an error that says how to need fewer.
constexpr double MaxRays = 33554432.0; // 2^25

double SecondsSince(const std::chrono::steady_clock::time_point& start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/** The rays of all lights into `box`; `powerNorm`: the largest channel of their total power. */
RaySet LaunchRays(const std::vector<Light>& lights, const Box& box, const Grid& g,
  const TransportSettings& settings, double& powerNorm)
{
  double estimate = 0.0;
  for (const auto& l : lights)
  {
    estimate += EstimateLightRays(l, box, g.voxelSize(), settings.raysPerVoxel);
  }
  if (!(estimate <= MaxRays))
  {
    std::ostringstream os;
    os << "the lights would launch about " << estimate << " rays, more than " << MaxRays
       << ": lower RaysPerVoxel, use a coarser grid (the ray density follows the smallest "
          "spacing) or move point lights closer";
    throw Failure(os.str());
  }
  RaySet rays;
  for (std::size_t i = 0; i < lights.size(); ++i)
  {
    rays.append(GenerateLightRays(
      lights[i], box, g.voxelSize(), settings.raysPerVoxel, settings.seed * 1000003ull + i));
  }
  glm::dvec3 sum(0.0);
  for (const auto& p : rays.powers)
  {
    sum += p;
  }
  powerNorm = std::max(sum.x, std::max(sum.y, sum.z));
  return rays;
}

/** Fluence = power-weighted path / voxel volume (dual cells, clipped to the bounds). */
std::vector<float> DirectIrradiance(
  const std::vector<cl_ulong>& phi, const Grid& g, double powerNorm)
{
  std::vector<float> out(3 * g.numberOfPoints());
  const double toPath = powerNorm * g.voxelSize() / device::FixedScale;
  std::size_t i = 0;
  for (int z = 0; z < g.dims[2]; ++z)
  {
    for (int y = 0; y < g.dims[1]; ++y)
    {
      for (int x = 0; x < g.dims[0]; ++x, ++i)
      {
        const double volume = device::DualCellVolume(g, x, y, z);
        for (int c = 0; c < 3; ++c)
        {
          out[3 * i + c] =
            static_cast<float>(static_cast<double>(phi[3 * i + c]) * toPath / volume);
        }
      }
    }
  }
  return out;
}
}

//------------------------------------------------------------------------------
void LightTransport::Internals::Check(
  const TransportSettings& settings, const MaterialVolume& material)
{
  std::string err = ValidateSettings(settings);
  if (err.empty())
  {
    err = ValidateMaterial(material);
  }
  if (!err.empty())
  {
    throw Failure(err);
  }
}

//------------------------------------------------------------------------------
/**
 * The diffuse light that left the medium, carried on (TransportSettings::
 * diffuseBounces). Each bounce re-emits the lattice's escaped power since the
 * last bounce as rays from the surface with the exit law of diffuse light
 * (GenerateEscapeRays) and, with a ground plane of non-zero albedo, the light the plane reflected
 * since the last bounce (its deposits, and on the first bounce also the
 * lights' unobstructed irradiance) as cosine-distributed rays from the plane
 * towards the launch box (GenerateFloorRays); marches them like light rays
 * (to the plane, other objects, concave parts; what they scatter is staged for
 * the lattice) and diffuses again. Their fluence (multiply scattered light) is
 * returned per point; their ray terms are added to the budget, with what they
 * carried as `reemitted` and `floorReflected`. Stops after a bounce whose rays
 * put back into the medium (absorbed + scattered) less than
 * ConvergenceThreshold of the power the light rays brought in (the lattice's
 * own accuracy: what a further bounce could add is below it).
 */
namespace
{
std::vector<float> CarryDiffuseLight(device::CLContext& ctx, const device::PreparedVolume& vol,
  const MaterialVolume& material, const std::vector<Light>& lights, const Box& box,
  double powerNorm, const TransportSettings& settings, std::uint64_t memoryLeft,
  device::LatticePass& lattice, const device::PlaneDeposits* plane, TransportResult& result)
{
  const Grid& g = material.grid;
  const std::size_t n = g.numberOfPoints();
  std::vector<float> fluence;
  if (settings.diffuseBounces <= 0)
  {
    return fluence;
  }
  device::CLBuffer<cl_ulong> acc(ctx, "diffuse fluence", 3 * n);
  acc.Fill(ctx.Queue(), cl_ulong(0));
  // The rays' batches share what is left with this accumulator.
  const std::uint64_t accBytes = 3 * n * sizeof(cl_ulong);
  const std::uint64_t raysMemory = memoryLeft > accBytes ? memoryLeft - accBytes : 0;
  const glm::dvec3 input = result.budget.entered;
  const double inputSum = input.x + input.y + input.z;
  const int raysPerSite = std::max(16, static_cast<int>(std::lround(4.0 * settings.raysPerVoxel)));
  const int raysPerTexel = std::max(4, static_cast<int>(std::lround(settings.raysPerVoxel)));
  const GroundPlane& gp = settings.plane;
  const bool floor = plane && gp.enabled && glm::length(gp.albedo) > 0.0;
  std::vector<double> floorTaken; // plane irradiance already reflected, per texel
  for (int bounce = 0; bounce < settings.diffuseBounces; ++bounce)
  {
    const std::uint64_t seed = settings.seed + 7919u * (bounce + 1);
    const std::vector<double> escaped = lattice.TakeEscaped(powerNorm);
    const std::vector<double> shape = lattice.TakeFluence(g);
    const RaySet fromMedium = GenerateEscapeRays(material, escaped, raysPerSite,
      std::ceil(3.0 * settings.gradientSmoothing), box, seed, plane && gp.enabled ? &gp : nullptr,
      &shape);
    RaySet fromFloor;
    if (floor)
    {
      PlaneIrradiance now = result.plane;
      now.deposited = now.missed = glm::dvec3(0.0);
      plane->Read(ctx.Queue(), powerNorm, now);
      const std::size_t texels = now.irradiance.size() / 3;
      floorTaken.resize(3 * texels, 0.0);
      std::vector<double> fresh(3 * texels);
      const glm::dvec3 U = gp.axisU(), V = gp.axisV();
      for (std::size_t t = 0; t < texels; ++t)
      {
        glm::dvec3 direct(0.0);
        if (bounce == 0)
        {
          const double a = static_cast<double>(t % now.nu) + 0.5;
          const double b = static_cast<double>(t / now.nu) + 0.5;
          direct = UnobstructedIrradiance(
            gp, lights, box, now.origin + a * now.texel * U + b * now.texel * V);
        }
        for (int c = 0; c < 3; ++c)
        {
          const double E = now.irradiance[3 * t + c];
          fresh[3 * t + c] = std::max(0.0, E - floorTaken[3 * t + c]) + direct[c];
          floorTaken[3 * t + c] = std::max(floorTaken[3 * t + c], E);
        }
      }
      fromFloor = GenerateFloorRays(gp, now, fresh, box, raysPerTexel, seed ^ 0xF1u);
      if (bounce == 0)
      {
        // The floor beyond the map, lit by the unobstructed light only: coarse
        // texels out to three box diagonals around the map.
        fromFloor.append(GenerateOuterFloorRays(gp, lights, box, now, raysPerTexel, seed ^ 0xF2u));
      }
    }
    if (fromMedium.size() == 0 && fromFloor.size() == 0)
    {
      break;
    }
    glm::dvec3 back(0.0);
    for (int kind = 0; kind < 2; ++kind)
    {
      const RaySet& rays = kind == 0 ? fromMedium : fromFloor;
      if (rays.size() == 0)
      {
        continue;
      }
      TransportResult part;
      device::MarchTargets targets;
      targets.fluence = &acc;
      targets.lattice = &lattice;
      targets.plane = plane;
      TransportSettings marchSettings = settings;
      marchSettings.seed = settings.seed + 104729u * (2 * bounce + kind + 1);
      device::MarchPass(ctx).Run(
        vol, rays, powerNorm, marchSettings, raysMemory, targets, part, nullptr, nullptr);
      EnergyBudget& b = result.budget;
      glm::dvec3 launched(0.0);
      for (const auto& P : rays.powers)
      {
        launched += P;
      }
      if (kind == 0)
      {
        // All of it left the lattice; what never entered the medium's bounds escaped.
        b.reemitted += launched;
        b.escaped += launched - part.budget.entered;
      }
      else
      {
        b.floorReflected += part.budget.entered; // what the floor sent into the medium's bounds
      }
      b.diffuseAbsorbed += part.budget.absorbed;
      b.scattered += part.budget.scattered;
      b.escaped += part.budget.escaped;
      b.inFlight += part.budget.inFlight;
      b.rouletteNet += part.budget.rouletteNet;
      result.raysTraced += part.raysTraced;
      result.steps += part.steps;
      result.chunks += part.chunks;
      result.marchSeconds += part.marchSeconds;
      result.transferSeconds += part.transferSeconds;
      back += part.budget.absorbed + part.budget.scattered;
    }
    ++result.lattice.bounces;
    lattice.InjectStage(0);
    lattice.InjectStage(1);
    lattice.Converge(settings, result.budget.scattered, result.lattice, nullptr);
    if (!(back.x + back.y + back.z >= settings.convergenceThreshold * inputSum))
    {
      break;
    }
  }
  std::vector<cl_ulong> fixed(3 * n);
  acc.Read(ctx.Queue(), fixed.data(), fixed.size());
  fluence = DirectIrradiance(fixed, g, powerNorm);
  return fluence;
}
}

//------------------------------------------------------------------------------
LightTransport::LightTransport()
  : Impl(new Internals)
{
}

LightTransport::~LightTransport() = default;

const std::string& LightTransport::LastError() const
{
  return this->Impl->Error;
}

//------------------------------------------------------------------------------
bool LightTransport::Run(const MaterialVolume& material, const std::vector<Light>& lights,
  const TransportSettings& requested, TransportResult& result, const ProgressCallback& progress,
  const ChunkCallback& chunk)
{
  const auto start = std::chrono::steady_clock::now();
  Internals& I = *this->Impl;
  device::CLContext& ctx = I.Context;
  result = TransportResult();
  const bool ok = ctx.Guard(I.Error,
    [&]
    {
      I.Check(requested, material);
      if (lights.empty())
      {
        throw Failure("there are no lights");
      }
      for (const auto& l : lights)
      {
        const std::string err = ValidateLight(l);
        if (!err.empty())
        {
          throw Failure(err);
        }
      }
      ctx.EnsureDevice(requested.device);
      result.deviceName = ctx.DeviceName();
      result.platformName = ctx.PlatformName();
      const TransportSettings settings = ResolveAutomatic(requested, ctx.IsCpu());
      result.latticeMode = settings.lattice;
      result.schedule = settings.schedule;

      // Launch the rays (host, GLM) into the box padded by the smoothing margin.
      const auto raysStart = std::chrono::steady_clock::now();
      const Grid& g = material.grid;
      const int pad = SmoothingPadding(settings.gradientSmoothing);
      const Box box{ g.lower() - static_cast<double>(pad) * g.spacing,
        g.upper() + static_cast<double>(pad) * g.spacing };
      double powerNorm = 0.0;
      const RaySet rays = LaunchRays(lights, box, g, settings, powerNorm);
      result.raySetupSeconds = SecondsSince(raysStart);
      if (!(powerNorm > 0.0))
      {
        throw Failure(rays.size() == 0
            ? "no light reaches the volume (check the lights' positions and directions)"
            : "the lights carry no power (color or intensity is zero)");
      }

      const std::size_t n = g.numberOfPoints();
      const std::uint64_t limit = ctx.MemoryLimit();
      // Reserve room for at least the smallest batch of rays when checking the volume.
      const std::uint64_t minRays =
        device::MarchPass::RayBytes(device::MarchPass::HistoryCapacity(settings), 0) *
        device::MarchPass::MinBatch;
      const bool global = settings.lattice == TransportSettings::LatticeMode::Global;
      const std::uint64_t latticeBytes =
        device::LatticePass::Bytes(g, settings.blockSize, global, settings.multipleScattering);
      device::PreparedVolume vol =
        device::InitPass(ctx).Run(material, settings, minRays + latticeBytes, result.initSeconds);

      device::LatticePass lattice(ctx);
      lattice.Setup(vol, material, settings, &I.Controls);
      device::CLBuffer<cl_ulong> accPhi(ctx, "fluence", 3 * n);
      accPhi.Fill(ctx.Queue(), cl_ulong(0));
      const std::uint64_t used = device::InitPass::Bytes(g, vol.pad) + latticeBytes;
      const std::uint64_t left = limit > used ? limit - used : 0;
      // Progress: marching first half when diffusing, the lattice the second.
      const double share = settings.multipleScattering ? 0.5 : 1.0;
      ProgressCallback marchProgress;
      if (progress)
      {
        marchProgress = [&progress, share](double p) { return progress(share * p); };
      }
      // Ground plane: the deposit map covers where the lights' rays can land.
      std::unique_ptr<device::PlaneDeposits> plane;
      if (settings.plane.enabled)
      {
        result.plane = PlaneMapGeometry(settings.plane, lights, box, g.voxelSize());
        if (result.plane.nu > 0)
        {
          plane.reset(new device::PlaneDeposits(ctx, vol, settings.plane, result.plane));
        }
      }
      device::MarchTargets targets;
      targets.fluence = &accPhi;
      targets.lattice = &lattice;
      targets.plane = plane.get();
      std::vector<cl::Event> marchEvents;
      targets.marchEvents = &marchEvents;
      device::MarchPass(ctx).Run(
        vol, rays, powerNorm, settings, left, targets, result, marchProgress, chunk);
      std::vector<cl_ulong> phi(3 * n);
      accPhi.Read(ctx.Queue(), phi.data(), phi.size());

      std::vector<float> escapeFluence;
      if (lattice.Active())
      {
        // Whatever is still staged (all of it when Sequential), then diffuse to convergence.
        lattice.InjectStage(0);
        lattice.InjectStage(1);
        lattice.Converge(settings, result.budget.scattered, result.lattice, progress);
        escapeFluence = CarryDiffuseLight(
          ctx, vol, material, lights, box, powerNorm, settings, left, lattice, plane.get(), result);
        lattice.Finish(g, powerNorm, result);
        result.concurrentSeconds = device::OverlapSeconds(marchEvents, lattice.Events());
        for (std::size_t i = 0; i < escapeFluence.size(); ++i)
        {
          result.scatteredIrradiance[i] += escapeFluence[i];
        }
      }
      else
      {
        result.scatteredIrradiance.assign(3 * n, 0.0f);
      }
      if (plane)
      {
        plane->Read(ctx.Queue(), powerNorm, result.plane);
      }
      if (settings.materialVersion != 0)
      {
        I.Cached.reset(new device::PreparedVolume(vol));
        I.CachedSignature = device::InitPass::Signature(material, settings, ctx.DeviceKey());
      }
      result.directIrradiance = DirectIrradiance(phi, g, powerNorm);
    });
  if (!ok)
  {
    result = TransportResult();
    return false;
  }
  result.totalSeconds = SecondsSince(start);
  return true;
}

//------------------------------------------------------------------------------
bool LightTransport::Render(const MaterialVolume& material, const std::vector<float>& irradiance,
  const std::vector<Light>& lights, const PlaneIrradiance& plane, const TransportSettings& settings,
  const ViewSettings& view, ViewResult& result, const ProgressCallback& progress)
{
  const auto start = std::chrono::steady_clock::now();
  Internals& I = *this->Impl;
  device::CLContext& ctx = I.Context;
  result = ViewResult();
  const bool ok = ctx.Guard(I.Error,
    [&]
    {
      I.Check(settings, material);
      std::string err = ValidateView(view);
      for (std::size_t l = 0; err.empty() && l < lights.size(); ++l)
      {
        err = ValidateLight(lights[l]);
      }
      const std::size_t n = material.grid.numberOfPoints();
      if (err.empty() && irradiance.size() != 3 * n)
      {
        err = "the irradiance volume does not match the material grid";
      }
      const std::size_t texels =
        static_cast<std::size_t>(std::max(plane.nu, 0)) * std::max(plane.nv, 0);
      if (err.empty() && view.plane.enabled && plane.irradiance.size() != 3 * texels)
      {
        err = "the ground plane's irradiance map does not match its size";
      }
      if (!err.empty())
      {
        throw Failure(err);
      }
      ctx.EnsureDevice(settings.device);

      // The prepared volume: reused when the material is the one of the last run.
      const std::string signature =
        device::InitPass::Signature(material, settings, ctx.DeviceKey());
      device::PreparedVolume vol;
      if (settings.materialVersion != 0 && I.Cached && I.CachedSignature == signature)
      {
        vol = *I.Cached;
      }
      else
      {
        double initSeconds = 0.0;
        // Room for the view pass's per-point buffers.
        vol = device::InitPass(ctx).Run(
          material, settings, device::ViewPass::Bytes(n, 0, 0, false), initSeconds);
        if (settings.materialVersion != 0)
        {
          I.Cached.reset(new device::PreparedVolume(vol));
          I.CachedSignature = signature;
        }
      }
      device::ViewPass(ctx, I.View)
        .Run(vol, material, irradiance, lights, plane, settings, view, result, progress);
    });
  if (!ok)
  {
    result = ViewResult();
    return false;
  }
  result.totalSeconds = SecondsSince(start);
  return true;
}

}
