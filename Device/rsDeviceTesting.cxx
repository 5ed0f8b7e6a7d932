#include "rsDeviceTesting.h"

#include "rsDeviceCommon.h"
#include "rsLatticePass.h"
#include "rsLightRays.h"
#include "rsLightTransportInternals.h"
#include "rsMarchPass.h"

#include <cmath>

namespace rs
{
namespace testing
{

using device::Failure;

//------------------------------------------------------------------------------
void SetDeviceMemoryCap(std::uint64_t bytes)
{
  device::CLContext::TestMemoryCap() = bytes;
}

void SetExtraBuildOptions(const std::string& options)
{
  device::CLContext::TestBuildOptions() = options;
}

void SetLatticeControls(LightTransport& transport, const LatticeControls& controls)
{
  Access::Of(transport).Controls = controls;
}

const char* FailingBuildOptions()
{
  return "-DRS_INJECT_BUILD_ERROR";
}

//------------------------------------------------------------------------------
bool TracePaths(LightTransport& transport, const MaterialVolume& material,
  const std::vector<glm::dvec3>& origins, const std::vector<glm::dvec3>& directions,
  const TransportSettings& settings, int maxSteps, std::vector<std::vector<glm::dvec3>>& paths)
{
  auto& I = Access::Of(transport);
  device::CLContext& ctx = I.Context;
  paths.assign(origins.size(), {});
  return ctx.Guard(I.Error,
    [&]
    {
      I.Check(settings, material);
      ctx.EnsureDevice(settings.device);
      TransportResult result;
      device::PreparedVolume vol =
        device::InitPass(ctx).Run(material, settings, 0, result.initSeconds);
      RaySet rays;
      rays.origins = origins;
      for (const auto& d : directions)
      {
        rays.directions.push_back(glm::normalize(d));
        rays.powers.emplace_back(1.0);
      }
      const std::uint64_t limit = ctx.MemoryLimit();
      const std::uint64_t used = device::InitPass::Bytes(material.grid, vol.pad);
      device::MarchTargets targets;
      targets.pathMax = maxSteps;
      targets.paths = &paths;
      device::MarchPass(ctx).Run(
        vol, rays, 1.0, settings, limit > used ? limit - used : 0, targets, result, {}, {});
    });
}

//------------------------------------------------------------------------------
bool RunLattice(LightTransport& transport, const MaterialVolume& material,
  const std::vector<float>& source, const TransportSettings& settings,
  const LatticeControls& controls, TransportResult& result)
{
  auto& I = Access::Of(transport);
  device::CLContext& ctx = I.Context;
  result = TransportResult();
  return ctx.Guard(I.Error,
    [&]
    {
      I.Check(settings, material);
      const std::size_t n = material.grid.numberOfPoints();
      if (source.size() != 3 * n)
      {
        throw Failure("the lattice source must hold 3 values per point");
      }
      glm::dvec3 total(0.0);
      for (std::size_t i = 0; i < source.size(); ++i)
      {
        if (!std::isfinite(source[i]) || source[i] < 0.0f)
        {
          throw Failure("the lattice source must be finite and non-negative");
        }
        total[i % 3] += source[i];
      }
      const double powerNorm = std::max(total.x, std::max(total.y, total.z));
      if (!(powerNorm > 0.0))
      {
        throw Failure("the lattice source is zero");
      }
      ctx.EnsureDevice(settings.device);
      result.deviceName = ctx.DeviceName();
      result.platformName = ctx.PlatformName();
      TransportSettings s = ResolveAutomatic(settings, ctx.IsCpu());
      s.multipleScattering = true;
      const bool global = s.lattice == TransportSettings::LatticeMode::Global;
      device::PreparedVolume vol = device::InitPass(ctx).Run(material, s,
        device::LatticePass::Bytes(material.grid, s.blockSize, global, true), result.initSeconds);
      device::LatticePass lattice(ctx);
      lattice.Setup(vol, material, s, &controls);
      std::vector<cl_ulong> staged(3 * n);
      for (std::size_t i = 0; i < 3 * n; ++i)
      {
        staged[i] = static_cast<cl_ulong>(std::llround(source[i] / powerNorm * device::FixedScale));
      }
      device::CLBuffer<cl_ulong> src(ctx, "source", 3 * n);
      src.Write(ctx.Queue(), staged, true);
      lattice.Inject(src, {});
      lattice.Converge(s, total, result.lattice, {});
      lattice.Finish(material.grid, powerNorm, result);
    });
}

}
}
