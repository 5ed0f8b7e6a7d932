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
    bytes += (this->fBuffers * this->f + 14 * this->perPoint + 2 * this->iface) * sizeof(cl_float4);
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
  for (CLBuffer<cl_float4>& b : this->dphiRing)
  {
    b = CLBuffer<cl_float4>(ctx, "dphi", l.perPoint);
    b.Fill(q, zero);
  }
  for (CLBuffer<cl_float4>& b : this->snapshot)
  {
    b = CLBuffer<cl_float4>(ctx, "escaped_before", l.perPoint);
    b.Fill(q, zero);
  }
  this->escaped = CLBuffer<cl_float4>(ctx, "escaped", l.perPoint);
  this->escapedC = CLBuffer<cl_float4>(ctx, "escaped_c", l.perPoint);
  this->injected = CLBuffer<cl_float4>(ctx, "injected", l.perPoint);
  for (CLBuffer<cl_float4>* b :
    { &this->f, &this->phi, &this->phiC, &this->escaped, &this->escapedC, &this->injected })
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
    { "RS_CONTIGUOUS_SHARES", ctx.IsCpu() ? "1" : "0" }, { "RS_REFLECT", std::to_string(walls) } };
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
  this->kMoments = cl::Kernel(program, "rs_lbl_tail_moments");
  this->kContent = cl::Kernel(program, "rs_lbl_content");
  this->kChange = cl::Kernel(program, "rs_lbl_tail_change");
  this->kTailApply = cl::Kernel(program, "rs_lbl_tail_apply");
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
  this->sums = CLBuffer<cl_float4>(this->Context, "sums", MaxGroupSlots * MonitorItems);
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
      this->iface[1 - this->parity], this->debt, this->phi, this->phiC, this->Dphi(0),
      this->escaped, this->escapedC, params);
    const std::size_t b3 =
      static_cast<std::size_t>(this->blockEdge) * this->blockEdge * this->blockEdge;
    q.enqueueNDRangeKernel(
      this->kBlock, cl::NullRange, cl::NDRange(this->nBlocks * b3), cl::NDRange(b3), nullptr, &e);
    this->events.push_back(e);
    this->parity = 1 - this->parity;
  }
  else
  {
    this->Dphi(0).Fill(q, Float4(0, 0, 0));
    for (int s = 0; s < this->stepsPerLaunch; ++s)
    {
      SetArgs(this->kGlobal, this->f, this->fAlt, this->P0, this->P1, this->P2, this->debt,
        this->phi, this->phiC, this->Dphi(0), this->escaped, this->escapedC, params);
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
  SetArgs(this->kMonitor, this->phi, this->Dphi(0), this->sites, this->sums, this->Params());
  const GroupTotals t = this->SumGroups(this->kMonitor, 2);
  total = t[0];
  increment = t[1];
}

//------------------------------------------------------------------------------
LatticePass::GroupTotals LatticePass::SumGroups(cl::Kernel& kernel, int slots)
{
  cl::CommandQueue& q = this->Context.DiffusionQueue();
  q.enqueueNDRangeKernel(
    kernel, cl::NullRange, cl::NDRange(MonitorItems), cl::NDRange(MonitorLocal));
  // The work-items' partial sums, added here in double precision.
  std::vector<cl_float4> sums(static_cast<std::size_t>(slots) * MonitorItems);
  this->sums.Read(q, sums.data(), sums.size());
  GroupTotals t;
  t.fill(glm::dvec3(0.0));
  for (int g = 0; g < MonitorItems; ++g)
  {
    for (int j = 0; j < slots; ++j)
    {
      t[j] += Vec3(sums[static_cast<std::size_t>(slots) * g + j]);
    }
  }
  return t;
}

//------------------------------------------------------------------------------
void LatticePass::BeginTrackedLaunch()
{
  // The oldest slots become the newest launch's: its increment, and the
  // escaped tally before it.
  ++this->tracked;
  cl::CommandQueue& q = this->Context.DiffusionQueue();
  q.enqueueCopyBuffer(
    this->escaped.Get(), this->Snapshot(0).Get(), 0, 0, CLBuffer<cl_float4>::Bytes(this->count));
}

void LatticePass::Moments()
{
  SetArgs(this->kMoments, this->Dphi(0), this->Dphi(1), this->Dphi(2), this->phi, this->P1,
    this->P2, this->escaped, this->Snapshot(0), this->sums, this->Params());
  const GroupTotals t = this->SumGroups(this->kMoments, MaxGroupSlots); // RS_TAIL_MOMENTS
  LaunchMoments m;
  for (int j = 0; j <= TailOrder; ++j)
  {
    m.g[j] = t[j];
  }
  m.phi2 = t[3];
  m.absorbed = t[4];
  m.escaped = t[5];
  // The fit reads the newest launches' moments only.
  if (this->history.size() == HistoryLength)
  {
    this->history.erase(this->history.begin());
  }
  this->history.push_back(m);
}

glm::dvec3 LatticePass::Content()
{
  const cl_int nIface = this->blocked ? static_cast<cl_int>(this->iface[this->parity].Size()) : 0;
  SetArgs(this->kContent, this->f, this->debt, this->iface[this->parity], nIface, this->sums,
    this->Params());
  return this->SumGroups(this->kContent, 1)[0];
}

namespace
{
/** Solves the n x n system A x = b (n <= 3) by Gaussian elimination with pivoting. */
bool SolveSmall(int n, double A[3][3], double b[3], double x[3])
{
  for (int c = 0; c < n; ++c)
  {
    int pivot = c;
    for (int r = c + 1; r < n; ++r)
    {
      if (std::abs(A[r][c]) > std::abs(A[pivot][c]))
      {
        pivot = r;
      }
    }
    if (!(std::abs(A[pivot][c]) > 0.0))
    {
      return false;
    }
    std::swap(A[c], A[pivot]);
    std::swap(b[c], b[pivot]);
    for (int r = c + 1; r < n; ++r)
    {
      const double f = A[r][c] / A[c][c];
      for (int k = c; k < n; ++k)
      {
        A[r][k] -= f * A[c][k];
      }
      b[r] -= f * b[c];
    }
  }
  for (int c = n - 1; c >= 0; --c)
  {
    double s = b[c];
    for (int k = c + 1; k < n; ++k)
    {
      s -= A[c][k] * x[k];
    }
    x[c] = s / A[c][c];
  }
  return std::isfinite(x[0]) && std::isfinite(x[n - 1]);
}

/** Whether the recurrence h_n = sum_i p_i h_(n-i) (order m) decays: its impulse response. */
bool Decays(int m, const double* p)
{
  double h[3] = { 1.0, 0.0, 0.0 }; // h_n, h_(n-1), h_(n-2)
  for (int n = 0; n < 20000; ++n)
  {
    double next = 0.0;
    for (int i = 0; i < m; ++i)
    {
      next += p[i] * h[i];
    }
    h[2] = h[1];
    h[1] = h[0];
    h[0] = next;
    if (std::abs(h[0]) + std::abs(h[1]) + std::abs(h[2]) < 1e-12)
    {
      return true;
    }
    if (!(std::abs(h[0]) < 1e12))
    {
      return false;
    }
  }
  return false;
}
}

LatticePass::TailFit LatticePass::Fit()
{
  TailFit fit;
  const std::size_t n = this->history.size();
  if (n < static_cast<std::size_t>(TailOrder + 1))
  {
    return fit;
  }
  // D(i, j): the increments of launches k - i and k - j (k the newest) dotted.
  auto D = [&](int i, int j, int c)
  {
    if (i > j)
    {
      std::swap(i, j);
    }
    return this->history[n - 1 - i].g[j - i][c];
  };
  for (int c = 0; c < 3; ++c)
  {
    const double d00 = D(0, 0, c);
    const double phi2 = this->history[n - 1].phi2[c];
    if (!(d00 > 0.0) || !(phi2 > 0.0))
    {
      continue; // no increment in this channel: nothing to extrapolate
    }
    // Least squares d_k ~ sum_(i=1..m) p_i d_(k-i): normal equations. Once
    // the faster of the two modes has died out the two increments before
    // are nearly parallel and the second-order fit is ill-posed: then the
    // first order (one mode).
    int m = TailOrder;
    const double d12 = D(1, 2, c), d11 = D(1, 1, c), d22 = D(2, 2, c);
    const double independence = 1.0 - d12 * d12 / (d11 * d22);
    fit.order[c] = m = independence > TailIndependence ? 2 : 1;
    double A[3][3] = {}, b[3] = {}, p[3] = {};
    for (int l = 1; l <= m; ++l)
    {
      for (int i = 1; i <= m; ++i)
      {
        A[l - 1][i - 1] = D(i, l, c);
      }
      b[l - 1] = D(0, l, c);
    }
    if (!SolveSmall(m, A, b, p) || !Decays(m, p))
    {
      return this->history.back().fit = TailFit{};
    }
    double psum = 0.0;
    for (int i = 0; i < m; ++i)
    {
      psum += p[i];
    }
    // sum_(n>k) d_n = sum_a w_a d_(k-a), w_a = sum_(i>a) p_i / (1 - sum p).
    for (int a = 0; a < m; ++a)
    {
      double s = 0.0;
      for (int i = a + 1; i <= m; ++i)
      {
        s += p[i - 1];
      }
      fit.w[c][a] = s / (1.0 - psum);
    }
    double tail2 = 0.0, loss = 0.0;
    for (int a = 0; a < m; ++a)
    {
      for (int bb = 0; bb < m; ++bb)
      {
        tail2 += fit.w[c][a] * fit.w[c][bb] * D(a, bb, c);
      }
      loss +=
        fit.w[c][a] * (this->history[n - 1 - a].absorbed[c] + this->history[n - 1 - a].escaped[c]);
    }
    fit.tail[c] = std::sqrt(std::max(tail2, 0.0) / phi2);
    fit.loss[c] = loss;
  }
  fit.valid = true;
  // The extrapolated result's change over the newest launch: d_k plus this
  // tail minus the tail after the launch before.
  const TailFit& before = this->history[n - 2].fit;
  if (before.valid)
  {
    cl_float4 cj[3] = { Float4(0, 0, 0), Float4(0, 0, 0), Float4(0, 0, 0) };
    for (int c = 0; c < 3; ++c)
    {
      for (int j = 0; j <= TailOrder; ++j)
      {
        cj[j].s[c] = static_cast<cl_float>((j == 0 ? 1.0 : 0.0) +
          (j < TailOrder ? fit.w[c][j] : 0.0) - (j > 0 ? before.w[c][j - 1] : 0.0));
      }
    }
    SetArgs(this->kChange, this->Dphi(0), this->Dphi(1), this->Dphi(2), cj[0], cj[1], cj[2],
      this->sums, this->Params());
    const glm::dvec3 v2 = this->SumGroups(this->kChange, 1)[0];
    for (int c = 0; c < 3; ++c)
    {
      const double phi2 = this->history[n - 1].phi2[c];
      fit.change[c] = phi2 > 0.0 && v2[c] > 0.0 ? std::sqrt(v2[c] / phi2) : -1.0;
    }
  }
  this->history.back().fit = fit;
  return fit;
}

glm::dvec3 LatticePass::TailMismatch(const TailFit& fit, const glm::dvec3& content)
{
  glm::dvec3 m(0.0);
  for (int c = 0; c < 3; ++c)
  {
    if (content[c] > 0.0 && fit.loss[c] > 0.0)
    {
      m[c] = std::abs(content[c] / fit.loss[c] - 1.0) * fit.tail[c];
    }
    else if (content[c] > 0.0 || fit.loss[c] > 0.0)
    {
      // Content the fit does not carry, or a tail where the lattice holds
      // none (debts of negative reflections outweigh the densities).
      m[c] = std::numeric_limits<double>::infinity();
    }
  }
  return m;
}

bool LatticePass::ExtrapolateTail(const TailFit& fit, const glm::dvec3& R)
{
  if (!fit.valid)
  {
    return false;
  }
  cl_float4 w[TailOrder] = { Float4(0, 0, 0), Float4(0, 0, 0) };
  for (int c = 0; c < 3; ++c)
  {
    if (!(R[c] > 0.0) && !(fit.loss[c] > 0.0))
    {
      continue; // nothing to hand on in this channel
    }
    if (!(R[c] > 0.0) || !(fit.loss[c] > 0.0))
    {
      return false; // content and tail disagree: keep iterating
    }
    // What the tail hands on is the lattice's content exactly.
    const double scale = R[c] / fit.loss[c];
    for (int a = 0; a < TailOrder; ++a)
    {
      w[a].s[c] = static_cast<cl_float>(scale * fit.w[c][a]);
    }
  }
  cl::CommandQueue& q = this->Context.DiffusionQueue();
  SetArgs(this->kTailApply, this->f, this->debt, this->phi, this->phiC, this->Dphi(0),
    this->Dphi(1), this->escaped, this->escapedC, this->Snapshot(0), this->Snapshot(1), w[0], w[1],
    this->Params());
  cl::Event e;
  q.enqueueNDRangeKernel(this->kTailApply, cl::NullRange, LinearRange(this->count),
    cl::NDRange(LinearLocal), nullptr, &e);
  this->events.push_back(e);
  if (this->blocked)
  {
    for (CLBuffer<cl_float4>& b : this->iface)
    {
      b.Fill(q, Float4(0, 0, 0));
    }
  }
  return true;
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
  // Per channel: the monitored fluence's last increment, and with the
  // extrapolation the fit's relative change after each launch.
  glm::dvec3 lastDelta(-1.0);
  std::vector<double> changes[3];
  const bool extrapolate = settings.latticeExtrapolation;
  this->history.clear();
  while (true)
  {
    if (extrapolate)
    {
      this->BeginTrackedLaunch();
    }
    this->Launch();
    glm::dvec3 total, delta;
    this->Monitor(total, delta);
    ++stats.launches;
    TailFit fit;
    if (extrapolate)
    {
      this->Moments();
      fit = this->Fit();
    }
    // fraction: the monitored fluence still to come over the accumulated,
    // from the geometric tail r / (1 - r) of the increments (what the
    // iteration still misses). error: the relative error of the result:
    // this fraction, or less where the tail's fit estimates its own error.
    double fraction = 0.0, error = 0.0;
    glm::dvec3 est(0.0);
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
      const double fc = total[c] > 0.0 ? remaining / total[c] : remaining;
      fraction = std::max(fraction, fc);
      // The extrapolated result's changes fall geometrically (the modes
      // beyond the fit's decay): what is still to change is the geometric
      // tail of the last change.
      // The ratio is the largest of the last three (the changes fall
      // unevenly while the fit settles).
      est[c] = std::numeric_limits<double>::infinity();
      changes[c].push_back(fit.valid ? fit.change[c] : -1.0);
      const std::size_t nc = changes[c].size();
      if (nc >= 4)
      {
        double qc = 0.0;
        for (std::size_t j = nc - 3; j < nc; ++j)
        {
          const double a = changes[c][j - 1], b = changes[c][j];
          qc = (a > 0.0 && b > 0.0) ? std::max(qc, b / a) : 2.0;
        }
        est[c] = qc < 1.0 ? changes[c][nc - 1] * qc / (1.0 - qc) : est[c];
      }
      error = std::max(error, std::min(fc, TailErrorMargin * est[c]));
    }
    stats.history.push_back(fraction);
    stats.increments.push_back(delta.x + delta.y + delta.z);
    stats.remainingFraction = fraction;
    stats.errorEstimate = error;
    if (error <= settings.convergenceThreshold && fit.valid)
    {
      // Energy check of the fit: the tail must hand on what the lattice
      // holds. Where the modes the fit misses carry part of it (a dense
      // spectrum, as in heterogeneous media), the scaled tail would put
      // that part in the wrong place: it counts as error, and the
      // iteration goes on.
      const glm::dvec3 content = this->Content();
      const glm::dvec3 mismatch = TailMismatch(fit, content);
      const double worst = std::max(mismatch.x, std::max(mismatch.y, mismatch.z));
      if (worst > error)
      {
        error = std::min(fraction, worst);
        stats.errorEstimate = error;
      }
      if (worst <= settings.convergenceThreshold)
      {
        stats.extrapolated = this->ExtrapolateTail(fit, content);
      }
    }
    if (error <= settings.convergenceThreshold)
    {
      if (stats.extrapolated || fraction <= settings.convergenceThreshold)
      {
        stats.converged = true;
        break;
      }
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
      const double f = std::isfinite(error)
        ? std::log(std::max(error, 1e-300)) / std::log(settings.convergenceThreshold)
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
