#include "rsLatticePass.h"

#include "rsDeviceCommon.h"
#include "rsDeviceTesting.h"
#include "rsLatticeKernel.h"

#include <algorithm>
#include <limits>
#include <sstream>

namespace rs
{
namespace device
{

namespace
{
/** Whether the medium at point i extinguishes light in some channel. */
bool Interacts(const MaterialVolume& m, std::size_t i)
{
  for (int c = 0; c < 3; ++c)
  {
    if (m.sigma_s[3 * i + c] + m.sigma_a[3 * i + c] > 0.0f)
    {
      return true;
    }
  }
  return false;
}
}

//------------------------------------------------------------------------------
LatticePass::Layout LatticePass::MakeLayout(const Grid& g, int blockSize, bool global)
{
  Layout l;
  const std::size_t n = g.numberOfPoints();
  l.stage = 3 * n;
  l.perPoint = n;
  l.f = 6 * n;
  l.fBuffers = global ? 3 : 2; // f (and f_alt), and the debts (index steps, vacuum faces)
  if (!global)
  {
    std::size_t blocks = 1;
    for (int a = 0; a < 3; ++a)
    {
      blocks *= static_cast<std::size_t>((g.dims[a] + blockSize - 1) / blockSize);
    }
    l.iface = blocks * 6 * blockSize * blockSize;
  }
  return l;
}

std::uint64_t LatticePass::Layout::Bytes(bool withLattice) const
{
  std::uint64_t bytes = 2 * this->stage * sizeof(cl_ulong);
  if (withLattice)
  {
    bytes += (this->fBuffers * this->f + 10 * this->perPoint + 2 * this->iface) * sizeof(cl_float4);
  }
  return bytes;
}

std::uint64_t LatticePass::Bytes(const Grid& g, int blockSize, bool global, bool active)
{
  return MakeLayout(g, blockSize, global).Bytes(active);
}

//------------------------------------------------------------------------------
void LatticePass::Setup(const PreparedVolume& vol, const MaterialVolume& m,
  const TransportSettings& settings, const testing::LatticeControls* controls)
{
  CLContext& ctx = this->Context;
  cl::CommandQueue& q = ctx.Queue();
  this->count = m.grid.numberOfPoints();
  this->planeHeight = GridPlaneHeight(settings.plane, m.grid);
  // The kernels' height above the plane, in units of h (rs_lattice_params::plane).
  const glm::dvec3 k = this->planeHeight.perIndex / vol.h;
  this->planeKernel = this->planeHeight.enabled
    ? Float4(k.x, k.y, k.z, this->planeHeight.atOrigin / vol.h)
    : Float4(0, 0, 0, 0);
  for (int a = 0; a < 3; ++a)
  {
    this->dims[a] = m.grid.dims[a];
  }
  const bool global = settings.lattice == TransportSettings::LatticeMode::Global;
  const Layout l = MakeLayout(m.grid, settings.blockSize, global);
  for (CLBuffer<cl_ulong>& b : this->stage)
  {
    b = CLBuffer<cl_ulong>(ctx, "stage", l.stage);
    b.Fill(q, cl_ulong(0));
  }
  this->active = settings.multipleScattering;
  if (!this->active)
  {
    return;
  }
  this->blocked = !global;
  this->concurrent = settings.schedule == TransportSettings::Schedule::Concurrent;
  this->blockEdge = settings.blockSize;
  this->stepsPerLaunch = settings.stepsPerLaunch;
  this->fixedSteps = controls ? controls->fixedSteps : 0;
  for (int a = 0; a < 3; ++a)
  {
    this->nb[a] = (this->dims[a] + this->blockEdge - 1) / this->blockEdge;
  }
  this->nBlocks = static_cast<std::size_t>(this->nb[0]) * this->nb[1] * this->nb[2];
  this->Build(settings,
    !controls                        ? 0
      : controls->reflectingBoundary ? 1
      : controls->reflectingSides    ? 2
                                     : 0);

  const cl_float4 zero = Float4(0, 0, 0);
  for (CLBuffer<cl_float4>* b : { &this->P0, &this->P1, &this->P2 })
  {
    *b = CLBuffer<cl_float4>(ctx, "P", l.perPoint);
  }
  this->f = CLBuffer<cl_float4>(ctx, "f", l.f);
  if (global)
  {
    this->fAlt = CLBuffer<cl_float4>(ctx, "f_alt", l.f);
    this->fAlt.Fill(q, zero);
  }
  for (CLBuffer<cl_float4>& b : this->iface)
  {
    b = CLBuffer<cl_float4>(ctx, "iface", l.iface);
    b.Fill(q, zero);
  }
  this->debt = CLBuffer<cl_float4>(ctx, "debt", l.f);
  this->debt.Fill(q, zero);
  this->spill = CLBuffer<cl_float4>(ctx, "spill", l.perPoint);
  this->fields = vol.fields;
  this->phi = CLBuffer<cl_float4>(ctx, "phi", l.perPoint);
  this->phiC = CLBuffer<cl_float4>(ctx, "phi_c", l.perPoint);
  this->dphi = CLBuffer<cl_float4>(ctx, "dphi", l.perPoint);
  this->escaped = CLBuffer<cl_float4>(ctx, "escaped", l.perPoint);
  this->escapedC = CLBuffer<cl_float4>(ctx, "escaped_c", l.perPoint);
  this->injected = CLBuffer<cl_float4>(ctx, "injected", l.perPoint);
  for (CLBuffer<cl_float4>* b : { &this->f, &this->phi, &this->phiC, &this->dphi, &this->escaped,
         &this->escapedC, &this->injected })
  {
    b->Fill(q, zero);
  }
  const std::size_t n = this->count;
  SetArgs(this->kParams, vol.fields, vol.nRaw, this->P0, this->P1, this->P2, this->Params());
  q.enqueueNDRangeKernel(this->kParams, cl::NullRange, LinearRange(n), cl::NDRange(LinearLocal));
  SetArgs(this->kSpill, this->P0, this->fields, this->spill, this->Params());
  q.enqueueNDRangeKernel(this->kSpill, cl::NullRange,
    GridRange(this->dims[0], this->dims[1], this->dims[2]), GridWorkGroup());
  this->SetupMonitor(m);
  q.finish();
}

//------------------------------------------------------------------------------
rs_lattice_params LatticePass::Params() const
{
  rs_lattice_params p{};
  p.dims = Int4(this->dims[0], this->dims[1], this->dims[2]);
  p.blocks = Int4(this->nb[0], this->nb[1], this->nb[2]);
  p.count = static_cast<cl_int>(this->count);
  p.inv_scale = static_cast<cl_float>(1.0 / FixedScale);
  p.num_sites = this->nSites;
  p.plane = this->planeKernel;
  return p;
}

//------------------------------------------------------------------------------
void LatticePass::Build(const TransportSettings& settings, int walls)
{
  CLContext& ctx = this->Context;
  const std::size_t b3 =
    static_cast<std::size_t>(this->blockEdge) * this->blockEdge * this->blockEdge;
  // rs_lbl_block holds the block's 6 densities per site in local memory.
  const std::size_t localBytes = 6 * b3 * sizeof(cl_float4);
  if (this->blocked && (b3 > ctx.MaxWorkGroup() || localBytes > ctx.LocalMemory()))
  {
    std::ostringstream os;
    os << "BlockSize " << this->blockEdge << " needs work-groups of " << b3 << " items and "
       << localBytes << " bytes of local memory; " << ctx.DeviceName() << " offers "
       << ctx.MaxWorkGroup() << " items and " << ctx.LocalMemory() << " bytes";
    throw Failure(os.str());
  }
  const Defines defines = { { "RS_BRICK", std::to_string(BrickSize) },
    // The global mode never launches rs_lbl_block, but its local arrays are
    // sized by RS_B: the smallest size keeps the program within every GPU's
    // local memory whatever BlockSize says.
    { "RS_B", std::to_string(this->blocked ? this->blockEdge : 2) },
    { "RS_STEPS", std::to_string(settings.stepsPerLaunch) },
    { "RS_REFLECT", std::to_string(walls) } };
  cl::Program& program = ctx.Program("rsLattice.cl", rsLatticeKernel, defines);
  this->kParams = cl::Kernel(program, "rs_lbl_params");
  this->kSpill = cl::Kernel(program, "rs_lbl_spill_weights");
  this->kInject = cl::Kernel(program, "rs_lbl_inject");
  this->kClear = cl::Kernel(program, "rs_lbl_clear");
  this->kBlock = cl::Kernel(program, "rs_lbl_block");
  if (this->blocked)
  {
    // What the compiled kernel allows can be less than the device's maximum.
    const std::size_t wg = this->kBlock.getWorkGroupInfo<CL_KERNEL_WORK_GROUP_SIZE>(ctx.Device());
    const cl_ulong local = this->kBlock.getWorkGroupInfo<CL_KERNEL_LOCAL_MEM_SIZE>(ctx.Device());
    if (wg < b3 || local > ctx.LocalMemory())
    {
      std::ostringstream os;
      os << "BlockSize " << this->blockEdge << " needs work-groups of " << b3
         << " items; the compiled lattice kernel allows " << wg << " on " << ctx.DeviceName()
         << " (local memory " << local << " of " << ctx.LocalMemory()
         << " bytes). Choose a smaller BlockSize.";
      throw Failure(os.str());
    }
  }
  this->kGlobal = cl::Kernel(program, "rs_lbl_global_step");
  this->kMonitor = cl::Kernel(program, "rs_lbl_monitor");
}

//------------------------------------------------------------------------------
void LatticePass::SetupMonitor(const MaterialVolume& m)
{
  // Monitored sites: a strided subset (at most ~4096) of the sites where the
  // medium interacts (sigma_t > 0 in some channel), in front of the plane.
  const std::size_t n = this->count;
  std::vector<cl_int> monitored;
  std::size_t scattering = 0;
  const int nx = this->dims[0], ny = this->dims[1];
  auto site = [&](std::size_t i)
  {
    const int x = static_cast<int>(i % nx), y = static_cast<int>((i / nx) % ny),
              z = static_cast<int>(i / (static_cast<std::size_t>(nx) * ny));
    return Interacts(m, i) && !this->planeHeight.Behind(x, y, z);
  };
  for (std::size_t i = 0; i < n; ++i)
  {
    scattering += site(i) ? 1 : 0;
  }
  const std::size_t stride = std::max<std::size_t>(1, scattering / 4096);
  for (std::size_t i = 0, k = 0; i < n; ++i)
  {
    if (site(i))
    {
      if (k++ % stride == 0)
      {
        monitored.push_back(static_cast<cl_int>(i));
      }
    }
  }
  this->nSites = static_cast<int>(monitored.size());
  this->mediumSites = scattering;
  this->sites =
    CLBuffer<cl_int>(this->Context, "sites", std::max<std::size_t>(monitored.size(), 1));
  if (!monitored.empty())
  {
    this->sites.Write(this->Context.Queue(), monitored, true);
  }
  this->sums = CLBuffer<cl_float4>(this->Context, "sums", 2 * MonitorGroups);
}

//------------------------------------------------------------------------------
CLBuffer<cl_ulong>& LatticePass::StageFor(std::uint64_t chunk, std::vector<cl::Event>& waits)
{
  const int p = (this->active && this->concurrent) ? static_cast<int>(chunk % 2) : 0;
  if (this->injectDone[p]())
  {
    waits.push_back(this->injectDone[p]);
  }
  return this->stage[p];
}

void LatticePass::AfterTransfer(std::uint64_t chunk, const cl::Event& transferDone)
{
  if (!this->active || !this->concurrent)
  {
    return;
  }
  this->InjectStage(static_cast<int>(chunk % 2), { transferDone });
  this->Launch();
  this->Context.DiffusionQueue().flush();
}

void LatticePass::InjectStage(int p, std::vector<cl::Event> waits)
{
  // The next transfer into this stage waits for its clear.
  this->injectDone[p] = this->Inject(this->stage[p], std::move(waits));
}

//------------------------------------------------------------------------------
cl::Event LatticePass::Inject(CLBuffer<cl_ulong>& source, std::vector<cl::Event> waits)
{
  cl::CommandQueue& q = this->Context.DiffusionQueue();
  const rs_lattice_params params = this->Params();
  SetArgs(
    this->kInject, source, this->f, this->injected, this->P0, this->fields, this->spill, params);
  cl::Event e, c;
  q.enqueueNDRangeKernel(this->kInject, cl::NullRange,
    GridRange(this->dims[0], this->dims[1], this->dims[2]), GridWorkGroup(),
    waits.empty() ? nullptr : &waits, &e);
  SetArgs(this->kClear, source, params);
  q.enqueueNDRangeKernel(this->kClear, cl::NullRange, LinearRange(3 * this->count),
    cl::NDRange(LinearLocal), nullptr, &c);
  this->events.push_back(e);
  this->events.push_back(c);
  return c;
}

//------------------------------------------------------------------------------
void LatticePass::Launch()
{
  cl::CommandQueue& q = this->Context.DiffusionQueue();
  const rs_lattice_params params = this->Params();
  cl::Event e;
  if (this->blocked)
  {
    SetArgs(this->kBlock, this->f, this->P0, this->P1, this->P2, this->iface[this->parity],
      this->iface[1 - this->parity], this->debt, this->phi, this->phiC, this->dphi, this->escaped,
      this->escapedC, params);
    const std::size_t b3 =
      static_cast<std::size_t>(this->blockEdge) * this->blockEdge * this->blockEdge;
    q.enqueueNDRangeKernel(
      this->kBlock, cl::NullRange, cl::NDRange(this->nBlocks * b3), cl::NDRange(b3), nullptr, &e);
    this->events.push_back(e);
    this->parity = 1 - this->parity;
  }
  else
  {
    this->dphi.Fill(q, Float4(0, 0, 0));
    for (int s = 0; s < this->stepsPerLaunch; ++s)
    {
      SetArgs(this->kGlobal, this->f, this->fAlt, this->P0, this->P1, this->P2, this->debt,
        this->phi, this->phiC, this->dphi, this->escaped, this->escapedC, params);
      q.enqueueNDRangeKernel(this->kGlobal, cl::NullRange,
        GridRange(this->dims[0], this->dims[1], this->dims[2]), GridWorkGroup(), nullptr, &e);
      this->events.push_back(e);
      std::swap(this->f, this->fAlt);
    }
  }
  this->steps += static_cast<std::uint64_t>(this->stepsPerLaunch);
}

//------------------------------------------------------------------------------
void LatticePass::Monitor(glm::dvec3& total, glm::dvec3& increment)
{
  total = increment = glm::dvec3(0.0);
  if (this->nSites == 0)
  {
    return;
  }
  cl::CommandQueue& q = this->Context.DiffusionQueue();
  SetArgs(this->kMonitor, this->phi, this->dphi, this->sites, this->sums,
    cl::Local(2 * MonitorLocal * sizeof(cl_float4)), this->Params());
  q.enqueueNDRangeKernel(this->kMonitor, cl::NullRange, cl::NDRange(MonitorGroups * MonitorLocal),
    cl::NDRange(MonitorLocal));
  cl_float4 sums[2 * MonitorGroups];
  this->sums.Read(q, sums, 2 * MonitorGroups);
  for (int g = 0; g < MonitorGroups; ++g)
  {
    total += Vec3(sums[2 * g]);
    increment += Vec3(sums[2 * g + 1]);
  }
}

//------------------------------------------------------------------------------
void LatticePass::Converge(const TransportSettings& settings, const glm::dvec3& expected,
  LatticeStats& stats, const ProgressCallback& progress)
{
  if (this->fixedSteps > 0)
  {
    while (this->steps < static_cast<std::uint64_t>(this->fixedSteps))
    {
      this->Launch();
    }
    this->Context.DiffusionQueue().finish();
    stats.converged = false;
    return;
  }
  glm::dvec3 lastDelta(-1.0);
  while (true)
  {
    this->Launch();
    glm::dvec3 total, delta;
    this->Monitor(total, delta);
    ++stats.launches;
    double fraction = 0.0;
    for (int c = 0; c < 3; ++c)
    {
      if (!(expected[c] > 0.0))
      {
        continue; // nothing was scattered in this channel
      }
      double remaining = std::numeric_limits<double>::infinity();
      if (total[c] > 0.0 && lastDelta[c] > 0.0)
      {
        const double r = delta[c] / lastDelta[c];
        if (delta[c] <= 0.0)
        {
          remaining = 0.0;
        }
        else if (r > 0.0 && r < 1.0)
        {
          remaining = delta[c] * r / (1.0 - r);
        }
      }
      fraction = std::max(fraction, total[c] > 0.0 ? remaining / total[c] : remaining);
    }
    stats.history.push_back(fraction);
    stats.increments.push_back(delta.x + delta.y + delta.z);
    stats.remainingFraction = fraction;
    if (fraction <= settings.convergenceThreshold)
    {
      stats.converged = true;
      break;
    }
    if (this->steps >= static_cast<std::uint64_t>(settings.maxIterations))
    {
      break;
    }
    lastDelta = delta;
    if (progress)
    {
      // Progress of the diffusion: how far the remaining fraction has come
      // down towards the threshold, on a log scale.
      const double f = std::isfinite(fraction)
        ? std::log(std::max(fraction, 1e-300)) / std::log(settings.convergenceThreshold)
        : 0.0;
      if (!progress(0.5 + 0.5 * glm::clamp(f, 0.0, 0.99)))
      {
        throw Failure("aborted");
      }
    }
  }
}

//------------------------------------------------------------------------------
std::vector<double> LatticePass::TakeEscaped(double powerNorm)
{
  const std::size_t n = this->count;
  std::vector<cl_float4> esc(n);
  this->escaped.Read(this->Context.DiffusionQueue(), esc.data(), n, true);
  this->escapedTaken.resize(3 * n, 0.0);
  std::vector<double> out(3 * n, 0.0);
  for (std::size_t i = 0; i < n; ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      const double total = esc[i].s[c];
      const double fresh = total - this->escapedTaken[3 * i + c];
      this->escapedTaken[3 * i + c] = total;
      out[3 * i + c] = fresh > 0.0 ? fresh * powerNorm : 0.0;
    }
  }
  return out;
}

//------------------------------------------------------------------------------
std::vector<double> LatticePass::TakeFluence(const Grid& g)
{
  const std::size_t n = this->count;
  std::vector<cl_float4> path(n);
  this->phi.Read(this->Context.DiffusionQueue(), path.data(), n, true);
  this->phiTaken.resize(3 * n, 0.0);
  std::vector<double> out(3 * n, 0.0);
  const double h = g.voxelSize();
  std::size_t i = 0;
  for (int z = 0; z < g.dims[2]; ++z)
  {
    for (int y = 0; y < g.dims[1]; ++y)
    {
      for (int x = 0; x < g.dims[0]; ++x, ++i)
      {
        const double volume = DualCellVolume(g, x, y, z);
        for (int c = 0; c < 3; ++c)
        {
          const double total = path[i].s[c];
          const double fresh = total - this->phiTaken[3 * i + c];
          this->phiTaken[3 * i + c] = total;
          out[3 * i + c] = fresh > 0.0 ? fresh * h / volume : 0.0;
        }
      }
    }
  }
  return out;
}

//------------------------------------------------------------------------------
void LatticePass::Finish(const Grid& g, double powerNorm, TransportResult& result)
{
  cl::CommandQueue& q = this->Context.DiffusionQueue();
  q.finish();
  const std::size_t n = this->count;
  result.lattice.iterations = this->steps;
  result.lattice.sites = this->mediumSites;
  for (const auto& e : this->events)
  {
    result.lattice.seconds += EventSeconds(e);
  }
  std::vector<cl_float4> phiH(n), aH(n), wH(n), escH(n), injH(n), fH(6 * n);
  const std::size_t nIface = this->nBlocks * 6 * this->blockEdge * this->blockEdge;
  std::vector<cl_float4> ifH(nIface), debtH(6 * n);
  this->phi.Read(q, phiH.data(), n, false);
  this->P1.Read(q, aH.data(), n, false);
  this->P2.Read(q, wH.data(), n, false);
  this->escaped.Read(q, escH.data(), n, false);
  this->injected.Read(q, injH.data(), n, false);
  this->f.Read(q, fH.data(), 6 * n, false);
  if (this->blocked)
  {
    this->iface[this->parity].Read(q, ifH.data(), nIface, false);
  }
  this->debt.Read(q, debtH.data(), 6 * n, false);
  q.finish();
  EnergyBudget& b = result.budget;
  result.scatteredIrradiance.assign(3 * n, 0.0f);
  result.latticeDensity.assign(3 * n, 0.0f);
  const double h = g.voxelSize();
  double minDensity = 0.0;
  std::size_t i = 0;
  for (int z = 0; z < g.dims[2]; ++z)
  {
    for (int y = 0; y < g.dims[1]; ++y)
    {
      for (int x = 0; x < g.dims[0]; ++x, ++i)
      {
        const double volume = DualCellVolume(g, x, y, z);
        // Each step's density sum F adds w F to the path and (1 - a) F to
        // the absorbed power: absorbed = path (1 - a) / w = sigma_a phi V.
        for (int c = 0; c < 3; ++c)
        {
          const double w = wH[i].s[c];
          b.latticeAbsorbed[c] +=
            w > 0.0 ? powerNorm * phiH[i].s[c] * (1.0 - double(aH[i].s[c])) / w : 0.0;
        }
        b.latticeEscaped += powerNorm * Vec3(escH[i]);
        b.latticeInjected += powerNorm * Vec3(injH[i]);
        glm::dvec3 density(0.0);
        for (int d = 0; d < 6; ++d)
        {
          density += Vec3(fH[d * n + i]);
          for (int c = 0; c < 3; ++c)
          {
            minDensity = std::min(minDensity, static_cast<double>(fH[d * n + i].s[c]));
          }
        }
        b.latticeRemaining += powerNorm * density;
        for (int c = 0; c < 3; ++c)
        {
          result.scatteredIrradiance[3 * i + c] =
            static_cast<float>(phiH[i].s[c] * powerNorm * h / volume);
          result.latticeDensity[3 * i + c] = static_cast<float>(density[c] * powerNorm);
        }
      }
    }
  }
  for (const auto& v : ifH)
  {
    b.latticeRemaining += powerNorm * Vec3(v);
    for (int c = 0; c < 3; ++c)
    {
      minDensity = std::min(minDensity, static_cast<double>(v.s[c]));
    }
  }
  result.lattice.minDensity = minDensity * powerNorm;
  // Density sent up an index step or out through a vacuum face ahead of its payment is owed.
  for (const auto& v : debtH)
  {
    b.latticeRemaining -= powerNorm * Vec3(v);
  }
}
}
}
