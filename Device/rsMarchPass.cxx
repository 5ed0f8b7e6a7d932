#include "rsMarchPass.h"

#include "rsDeviceCommon.h"
#include "rsLatticePass.h"
#include "rsMarchKernel.h"
#include "rsPlaneFilter.h"

#include <algorithm>

namespace rs
{
namespace device
{

//------------------------------------------------------------------------------
PlaneDeposits::PlaneDeposits(CLContext& context, const PreparedVolume& vol, const GroundPlane& gp,
  const PlaneIrradiance& geometry)
{
  const std::size_t texels = static_cast<std::size_t>(geometry.nu) * geometry.nv;
  this->acc = CLBuffer<cl_ulong>(context, "plane_acc", 4 * texels);
  this->acc.Fill(context.Queue(), cl_ulong(0));
  const glm::dvec3 o = vol.ToKernel(gp.origin);
  const glm::dvec3 N = gp.unitNormal(), U = gp.axisU(), V = gp.axisV();
  const glm::dvec3 rel = geometry.origin - gp.origin;
  this->map = rs_plane_map{};
  this->map.origin = Float4(o.x, o.y, o.z, 1.0);
  this->map.normal = Float4(N.x, N.y, N.z);
  this->map.u = Float4(U.x, U.y, U.z);
  this->map.v = Float4(V.x, V.y, V.z);
  this->map.map =
    Float4(glm::dot(rel, U) / vol.h, glm::dot(rel, V) / vol.h, geometry.texel / vol.h, 0.0);
  this->map.dims.s[0] = geometry.nu;
  this->map.dims.s[1] = geometry.nv;
  this->map.scale = static_cast<cl_float>(FixedScale);
}

void PlaneDeposits::Read(cl::CommandQueue& q, double powerNorm, PlaneIrradiance& out) const
{
  const std::size_t texels = static_cast<std::size_t>(out.nu) * out.nv;
  std::vector<cl_ulong> fixed(4 * texels);
  this->acc.Read(q, fixed.data(), fixed.size());
  // Normalised power and square roots (rs_plane_deposit), filtered, then in W per area.
  std::vector<double> power(3 * texels), roots(texels);
  for (std::size_t t = 0; t < texels; ++t)
  {
    for (int c = 0; c < 3; ++c)
    {
      power[3 * t + c] = static_cast<double>(fixed[4 * t + c]) / FixedScale;
    }
    roots[t] = static_cast<double>(fixed[4 * t + 3]) / RootScale;
  }
  PlaneFilterDeposits(power, roots, out.nu, out.nv);
  out.irradiance.resize(3 * texels);
  const double area = out.texel * out.texel;
  for (std::size_t t = 0; t < texels; ++t)
  {
    for (int c = 0; c < 3; ++c)
    {
      const double P = power[3 * t + c] * powerNorm;
      out.deposited[c] += P;
      out.irradiance[3 * t + c] = static_cast<float>(P / area);
    }
  }
}

//------------------------------------------------------------------------------
std::uint64_t MarchPass::RayBytes(int hcap, int pathMax)
{
  // 9 float4/uint4 state and tally arrays, history (2 float4 per slot), count,
  // optional path.
  return 9 * sizeof(cl_float4) + static_cast<std::uint64_t>(hcap) * 2 * sizeof(cl_float4) +
    sizeof(cl_int) + static_cast<std::uint64_t>(pathMax) * sizeof(cl_float4);
}

int MarchPass::HistoryCapacity(const TransportSettings& settings)
{
  return settings.rayHistoryLength + MaxPieces(settings.stepSize) + 1;
}

Defines MarchPass::KernelDefines(const TransportSettings& settings)
{
  return { { "RS_BRICK", std::to_string(BrickSize) },
    { "RS_K", std::to_string(settings.rayHistoryLength) },
    { "RS_HCAP", std::to_string(MarchPass::HistoryCapacity(settings)) },
    { "RS_MAX_PIECES", std::to_string(MaxPieces(settings.stepSize)) },
    { "RS_STEP", FloatLiteral(settings.stepSize) },
    { "RS_ROULETTE", FloatLiteral(RouletteThreshold) },
    { "RS_ROOT_SCALE", FloatLiteral(RootScale) } };
}

//------------------------------------------------------------------------------
/** The device buffers of one batch of rays and their host copies. */
struct MarchPass::Batch
{
  std::size_t capacity = 0; // rays per batch
  std::size_t size = 0;     // rays in this batch
  int hcap = 0;
  CLBuffer<cl_float4> x, v, P, tAbs, tSc, tEsc, tEnt, tRou, hist, path;
  CLBuffer<cl_uint4> meta;
  CLBuffer<cl_int> count, alive;
  CLBuffer<cl_ulong> dummyAcc;
  cl::Kernel march, transfer;
  std::vector<cl_float4> hx, hv, hP, zero, rA, rS, rE, rN, rR, hpath;
  std::vector<cl_uint4> hmeta;

  Batch(CLContext& ctx, std::size_t B, int historyCapacity, int pathMax)
    : capacity(B)
    , hcap(historyCapacity)
    , x(ctx, "ray_x", B)
    , v(ctx, "ray_v", B)
    , P(ctx, "ray_P", B)
    , tAbs(ctx, "tally_absorbed", B)
    , tSc(ctx, "tally_scattered", B)
    , tEsc(ctx, "tally_escaped", B)
    , tEnt(ctx, "tally_entered", B)
    , tRou(ctx, "tally_roulette", B)
    , hist(ctx, "history", 2 * B * static_cast<std::size_t>(historyCapacity))
    , path(ctx, "path", B * static_cast<std::size_t>(std::max(pathMax, 0)))
    , meta(ctx, "ray_meta", B)
    , count(ctx, "hist_count", B)
    , alive(ctx, "alive", 1)
    , dummyAcc(ctx, "no_acc", 2)
    , hx(B)
    , hv(B)
    , hP(B)
    , zero(B, Float4(0, 0, 0))
    , rA(B)
    , rS(B)
    , rE(B)
    , rN(B)
    , rR(B)
    , hmeta(B)
  {
  }
};

//------------------------------------------------------------------------------
void MarchPass::Run(const PreparedVolume& vol, const RaySet& rays, double powerNorm,
  const TransportSettings& settings, std::uint64_t memoryLeft, const MarchTargets& targets,
  TransportResult& result, const ProgressCallback& progress, const ChunkCallback& chunk)
{
  CLContext& ctx = this->Context;
  const int hcap = MarchPass::HistoryCapacity(settings);
  const int pathMax = targets.pathMax;
  cl::Program& program =
    ctx.Program("rsMarch.cl", rsMarchKernel, MarchPass::KernelDefines(settings));

  // Rays per batch: what fits in a quarter of the memory left, at most 2^20.
  const std::uint64_t perRay = MarchPass::RayBytes(hcap, pathMax);
  std::uint64_t batch = std::max<std::uint64_t>(MinBatch, memoryLeft / 4 / perRay);
  batch = std::min<std::uint64_t>(batch, std::uint64_t(1) << 20);
  // The history (2 float4 per slot) is the largest buffer of a batch.
  batch = std::min<std::uint64_t>(
    batch, ctx.MaxAlloc() / (static_cast<std::uint64_t>(hcap) * 2 * sizeof(cl_float4)));
  batch = std::min<std::uint64_t>(batch, std::max<std::size_t>(rays.size(), 1));
  if (batch * perRay > memoryLeft)
  {
    throw Failure("out of device memory: no room left for the light rays");
  }

  Batch b(ctx, static_cast<std::size_t>(batch), hcap, pathMax);
  b.march = cl::Kernel(program, "rs_march");
  b.transfer = cl::Kernel(program, "rs_transfer");
  const PlaneDeposits* plane = targets.plane;
  rs_march_params params{};
  params.volume = vol.Geometry(settings.stepSize);
  params.path_max = pathMax;
  if (plane)
  {
    params.plane = plane->map;
  }
  else
  {
    params.plane.map = Float4(0, 0, 1, 0);
    params.plane.scale = static_cast<cl_float>(FixedScale);
  }
  // The buffers after the rays' state and tallies.
  SetArgsFrom(b.march, RS_MARCH_ARG_HISTORY, b.hist, b.count, vol.fields, vol.gradN, vol.flag,
    vol.cellOcc, vol.brickOcc, b.alive, b.path, plane ? plane->acc : b.dummyAcc);

  const std::size_t total = rays.size();
  const std::size_t nBatches = (total + b.capacity - 1) / b.capacity;
  for (std::size_t b0 = 0, bi = 0; b0 < total; b0 += b.capacity, ++bi)
  {
    const std::size_t nb = std::min(b.capacity, total - b0);
    this->Upload(b, vol, rays, b0, nb, powerNorm, settings.seed, params);
    this->Chunks(b, targets, bi, nBatches, result, progress, chunk);
    this->Tally(b, vol, b0, powerNorm, targets, result);
  }
}

//------------------------------------------------------------------------------
void MarchPass::Upload(Batch& b, const PreparedVolume& vol, const RaySet& rays, std::size_t b0,
  std::size_t nb, double powerNorm, std::uint64_t seed, rs_march_params& params)
{
  cl::CommandQueue& q = this->Context.Queue();
  b.size = nb;
  for (std::size_t i = 0; i < nb; ++i)
  {
    const glm::dvec3 x = (rays.origins[b0 + i] - vol.originPad) / vol.h;
    const glm::dvec3& d = rays.directions[b0 + i];
    const glm::dvec3 P = rays.powers[b0 + i] / powerNorm;
    b.hx[i] = Float4(x.x, x.y, x.z);
    b.hv[i] = Float4(d.x, d.y, d.z);
    b.hP[i] = Float4(P.x, P.y, P.z, std::max(P.x, std::max(P.y, P.z)));
    cl_uint4 meta;
    meta.s[0] = Hash32((seed << 32) ^ (b0 + i));
    meta.s[1] = cl_uint(RS_ALIVE);
    meta.s[2] = 0; // steps
    meta.s[3] = cl_uint(RS_FLAG_INIT_V);
    b.hmeta[i] = meta;
  }
  b.x.Write(q, b.hx.data(), nb);
  b.v.Write(q, b.hv.data(), nb);
  b.P.Write(q, b.hP.data(), nb);
  b.meta.Write(q, b.hmeta.data(), nb);
  for (CLBuffer<cl_float4>* t : { &b.tAbs, &b.tSc, &b.tEsc, &b.tEnt, &b.tRou })
  {
    t->Write(q, b.zero.data(), nb);
  }
  SetArgs(b.march, b.x, b.v, b.P, b.meta, b.tAbs, b.tSc, b.tEsc, b.tEnt, b.tRou);
  params.num_rays = static_cast<cl_int>(nb);
  SetArgsFrom(b.march, RS_MARCH_ARG_PARAMS, params);
}

//------------------------------------------------------------------------------
void MarchPass::Chunks(Batch& b, const MarchTargets& targets, std::size_t bi, std::size_t nBatches,
  TransportResult& result, const ProgressCallback& progress, const ChunkCallback& chunk)
{
  cl::CommandQueue& q = this->Context.Queue();
  const std::size_t nb = b.size;
  LatticePass* lattice = targets.lattice;
  const bool transfer = targets.fluence != nullptr;
  rs_transfer_params tp{};
  tp.num_rays = static_cast<cl_int>(nb);
  tp.scale = static_cast<cl_float>(FixedScale);
  tp.with_scatter = lattice && lattice->Active() ? 1 : 0;
  SetArgs(b.transfer, b.hist, b.count, transfer ? *targets.fluence : b.dummyAcc, b.dummyAcc, tp);

  const cl::NDRange rayRange = LinearRange(nb);
  const cl::NDRange slotRange = LinearRange(nb * static_cast<std::size_t>(b.hcap));
  const cl::NDRange local(LinearLocal);
  cl_int nAlive = static_cast<cl_int>(nb);
  while (nAlive > 0)
  {
    b.alive.Fill(q, cl_int(0));
    cl::Event em, et;
    q.enqueueNDRangeKernel(b.march, cl::NullRange, rayRange, local, nullptr, &em);
    if (transfer)
    {
      std::vector<cl::Event> waits;
      if (lattice)
      {
        SetArg(b.transfer, RS_TRANSFER_ARG_ACC_SC, lattice->StageFor(result.chunks, waits));
      }
      q.enqueueNDRangeKernel(
        b.transfer, cl::NullRange, slotRange, local, waits.empty() ? nullptr : &waits, &et);
      q.flush();
      if (lattice)
      {
        // Diffuse what this chunk deposited while the next chunk marches.
        lattice->AfterTransfer(result.chunks, et);
      }
    }
    b.alive.Read(q, &nAlive, 1);
    result.marchSeconds += EventSeconds(em);
    if (targets.marchEvents)
    {
      targets.marchEvents->push_back(em);
    }
    if (transfer)
    {
      result.transferSeconds += EventSeconds(et);
    }
    if (chunk)
    {
      chunk(result.chunks);
    }
    ++result.chunks;
    if (progress)
    {
      const double done =
        (static_cast<double>(bi) + 1.0 - static_cast<double>(nAlive) / static_cast<double>(nb)) /
        static_cast<double>(nBatches);
      if (!progress(std::min(done, 1.0)))
      {
        throw Failure("aborted");
      }
    }
  }
}

//------------------------------------------------------------------------------
void MarchPass::Tally(Batch& b, const PreparedVolume& vol, std::size_t b0, double powerNorm,
  const MarchTargets& targets, TransportResult& result)
{
  cl::CommandQueue& q = this->Context.Queue();
  const std::size_t nb = b.size;
  // Tallies of the batch, summed in double in ray order (deterministic).
  b.P.Read(q, b.hP.data(), nb, false);
  b.meta.Read(q, b.hmeta.data(), nb, false);
  b.tAbs.Read(q, b.rA.data(), nb, false);
  b.tSc.Read(q, b.rS.data(), nb, false);
  b.tEsc.Read(q, b.rE.data(), nb, false);
  b.tEnt.Read(q, b.rN.data(), nb, false);
  b.tRou.Read(q, b.rR.data(), nb, true);
  auto add = [powerNorm](glm::dvec3& acc, const cl_float4& v) { acc += powerNorm * Vec3(v); };
  for (std::size_t i = 0; i < nb; ++i)
  {
    add(result.budget.absorbed, b.rA[i]);
    add(result.budget.scattered, b.rS[i]);
    add(result.budget.escaped, b.rE[i]);
    add(result.budget.entered, b.rN[i]);
    add(result.budget.rouletteNet, b.rR[i]);
    // Capped (or still alive) rays that entered the medium: still in flight.
    const cl_uint state = b.hmeta[i].s[1];
    if ((state == cl_uint(RS_CAPPED) || state == cl_uint(RS_ALIVE)) &&
      (b.hmeta[i].s[3] & cl_uint(RS_FLAG_ENTERED)))
    {
      add(result.budget.inFlight, b.hP[i]);
    }
    result.steps += b.hmeta[i].s[2];
  }
  result.raysTraced += nb;

  const int pathMax = targets.pathMax;
  if (targets.paths && pathMax > 0)
  {
    b.hpath.resize(nb * static_cast<std::size_t>(pathMax));
    b.path.Read(q, b.hpath.data(), b.hpath.size());
    for (std::size_t i = 0; i < nb; ++i)
    {
      std::vector<glm::dvec3>& out = (*targets.paths)[b0 + i];
      const unsigned n = std::min<unsigned>(b.hmeta[i].s[2], static_cast<unsigned>(pathMax));
      for (unsigned s = 0; s < n; ++s)
      {
        const cl_float4& p = b.hpath[i * pathMax + s];
        out.push_back(vol.originPad + vol.h * Vec3(p));
      }
    }
  }
}

}
}
