#include "rsInitPass.h"

#include "rsDeviceCommon.h"
#include "rsInitKernel.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

namespace rs
{
namespace device
{

namespace
{
std::vector<float> GaussianWeights(double sigma)
{
  const int radius = static_cast<int>(std::ceil(3.0 * sigma));
  std::vector<float> w(2 * radius + 1, 1.0f);
  if (radius > 0)
  {
    double sum = 0.0;
    std::vector<double> d(w.size());
    for (int o = -radius; o <= radius; ++o)
    {
      d[o + radius] = std::exp(-0.5 * o * o / (sigma * sigma));
      sum += d[o + radius];
    }
    for (std::size_t i = 0; i < w.size(); ++i)
    {
      w[i] = static_cast<float>(d[i] / sum);
    }
  }
  return w;
}

/** Point, cell and brick counts of the padded grid. */
struct PaddedCounts
{
  std::size_t n = 1, np = 1, nc = 1, nb = 1;
  PaddedCounts(const Grid& g, int pad)
  {
    for (int a = 0; a < 3; ++a)
    {
      const std::size_t p = static_cast<std::size_t>(g.dims[a]) + 2 * pad;
      this->n *= static_cast<std::size_t>(g.dims[a]);
      this->np *= p;
      this->nc *= p - 1;
      this->nb *= (p - 1 + BrickSize - 1) / BrickSize;
    }
  }
};

template<class T>
std::uint64_t Payload(std::size_t count)
{
  return static_cast<std::uint64_t>(count) * sizeof(T);
}
}

//------------------------------------------------------------------------------
cl_int4 PreparedVolume::Dims() const
{
  return Int4(this->dims[0], this->dims[1], this->dims[2]);
}

cl_float4 PreparedVolume::Spacing() const
{
  return Float4(this->spacingK.x, this->spacingK.y, this->spacingK.z);
}

int PreparedVolume::MaxSteps(double stepSize) const
{
  return static_cast<int>(
    std::min(1e9, 16.0 * (this->pd[0] + this->pd[1] + this->pd[2]) / stepSize));
}

rs_volume PreparedVolume::Geometry() const
{
  rs_volume v{};
  v.spacing = this->Spacing();
  v.dims = this->Dims();
  v.pad = this->pad;
  return v;
}

rs_volume PreparedVolume::Geometry(double stepSize) const
{
  rs_volume v = this->Geometry();
  v.max_steps = this->MaxSteps(stepSize);
  return v;
}

//------------------------------------------------------------------------------
std::uint64_t InitPass::Bytes(const Grid& g, int pad)
{
  const PaddedCounts c(g, pad);
  // The float4 fields (sigma_s, sigma_a) and n at the points; the two
  // scratch grids of n, grad n, the medium and dilated flags and the two
  // grids of bending points at the padded points; cells, bricks; the
  // marching's two fixed-point accumulators (3 channels per point).
  return MaterialFieldPlanes() * Payload<cl_float4>(c.n) + Payload<cl_float>(c.n) +
    2 * Payload<cl_float>(c.np) + Payload<cl_float4>(c.np) + 4 * Payload<cl_uchar>(c.np) +
    Payload<cl_uchar>(c.nc) + Payload<cl_uchar>(c.nb) + 2 * Payload<cl_ulong>(3 * c.n);
}

//------------------------------------------------------------------------------
std::string InitPass::Signature(
  const MaterialVolume& m, const TransportSettings& s, const std::string& deviceKey)
{
  std::ostringstream os;
  os.precision(17);
  os << deviceKey << '|' << s.materialVersion << '|' << m.grid.dims[0] << ',' << m.grid.dims[1]
     << ',' << m.grid.dims[2] << '|' << m.grid.origin.x << ',' << m.grid.origin.y << ','
     << m.grid.origin.z << '|' << m.grid.spacing.x << ',' << m.grid.spacing.y << ','
     << m.grid.spacing.z << '|' << s.gradientSmoothing << '|' << s.stepSize << '|';
  for (const MaterialFieldInfo& f : MaterialFields)
  {
    os << static_cast<const void*>(m.*f.values);
  }
  return os.str();
}

//------------------------------------------------------------------------------
int InitPass::BendingReach(double stepSize)
{
  return static_cast<int>(std::floor(0.5 * stepSize)) + 1;
}

//------------------------------------------------------------------------------
PreparedVolume InitPass::Run(const MaterialVolume& m, const TransportSettings& settings,
  std::uint64_t reserveBytes, double& seconds)
{
  PreparedVolume vol;
  const Grid& g = m.grid;
  vol.pad = SmoothingPadding(settings.gradientSmoothing);
  vol.h = g.voxelSize();
  vol.spacingK = g.spacing / vol.h;
  vol.originPad = g.origin - static_cast<double>(vol.pad) * g.spacing;
  for (int a = 0; a < 3; ++a)
  {
    vol.dims[a] = g.dims[a];
    vol.pd[a] = g.dims[a] + 2 * vol.pad;
    vol.cd[a] = vol.pd[a] - 1;
    vol.bd[a] = (vol.cd[a] + BrickSize - 1) / BrickSize;
  }
  const PaddedCounts c(g, vol.pad);
  const std::size_t n = c.n;

  CLContext& ctx = this->Context;
  const std::uint64_t need = InitPass::Bytes(g, vol.pad) + reserveBytes;
  const std::uint64_t limit = ctx.MemoryLimit();
  // The largest single buffers: the material fields' planes, grad n (padded),
  // the lattice densities f.
  const std::uint64_t largest = std::max<std::uint64_t>(
    { Payload<cl_float4>(static_cast<std::size_t>(MaterialFieldPlanes()) * n),
      Payload<cl_float4>(c.np),
      settings.multipleScattering ? Payload<cl_float4>(6 * n) : Payload<cl_ulong>(3 * n) });
  if (need > limit || largest > ctx.MaxAlloc())
  {
    std::ostringstream os;
    os << "out of device memory: the volume (" << g.dims[0] << " x " << g.dims[1] << " x "
       << g.dims[2] << ") needs " << need / 1048576.0 << " MiB on " << ctx.DeviceName()
       << ", which offers " << limit / 1048576.0 << " MiB (largest buffer "
       << ctx.MaxAlloc() / 1048576.0 << " MiB)";
    throw Failure(os.str());
  }

  cl::CommandQueue& q = ctx.Queue();
  // Every float4 field as RGB + pad, a plane each; coefficients per h.
  std::vector<cl_float4> values(static_cast<std::size_t>(MaterialFieldPlanes()) * n);
  for (const MaterialFieldInfo& f : MaterialFields)
  {
    if (f.upload == FieldUpload::Index)
    {
      continue;
    }
    const float* v = m.*f.values;
    const double scale = f.upload == FieldUpload::PerVoxelLength ? vol.h : 1.0;
    const int nc = f.components;
    cl_float4* plane = values.data() + static_cast<std::size_t>(MaterialFieldPlane(f.field)) * n;
    for (std::size_t i = 0; i < n; ++i)
    {
      plane[i] = v ? Float4(v[nc * i] * scale, v[nc * i + (nc > 1 ? 1 : 0)] * scale,
                       v[nc * i + (nc > 1 ? 2 : 0)] * scale)
                   : Float4(f.neutral, f.neutral, f.neutral);
    }
  }
  vol.fields = CLBuffer<cl_float4>(ctx, "material_fields", values.size(), CL_MEM_READ_ONLY);
  vol.fields.Write(q, values, true); // blocking: `values` ends with this function
  std::vector<float> nIn(m.n ? std::vector<float>(m.n, m.n + n) : std::vector<float>(n, 1.0f));
  vol.nRaw = CLBuffer<cl_float>(ctx, "n", n, CL_MEM_READ_ONLY);
  vol.gradN = CLBuffer<cl_float4>(ctx, "grad_n", c.np);
  vol.flag = CLBuffer<cl_uchar>(ctx, "flag", c.np);
  vol.cellOcc = CLBuffer<cl_uchar>(ctx, "cell_occ", c.nc);
  vol.brickOcc = CLBuffer<cl_uchar>(ctx, "brick_occ", c.nb);
  vol.nRaw.Write(q, nIn);
  this->Launch(
    vol, GaussianWeights(settings.gradientSmoothing), BendingReach(settings.stepSize), seconds);
  return vol;
}

//------------------------------------------------------------------------------
void InitPass::Launch(
  PreparedVolume& vol, const std::vector<float>& weights, int reach, double& seconds)
{
  CLContext& ctx = this->Context;
  cl::CommandQueue& q = ctx.Queue();
  const std::size_t np = static_cast<std::size_t>(vol.pd[0]) * vol.pd[1] * vol.pd[2];
  const int radius = static_cast<int>(weights.size() / 2);
  cl::Program& program =
    ctx.Program("rsInit.cl", rsInitKernel, { { "RS_BRICK", std::to_string(BrickSize) } });

  CLBuffer<cl_float> a(ctx, "n_pad", np), b(ctx, "n_smooth", np);
  CLBuffer<cl_float> w(ctx, "weights", weights.size(), CL_MEM_READ_ONLY);
  CLBuffer<cl_uchar> medium(ctx, "medium", np);
  w.Write(q, weights);

  rs_init_params p{};
  p.volume = vol.Geometry();
  p.inv_2h = Float4(0.5 / vol.spacingK.x, 0.5 / vol.spacingK.y, 0.5 / vol.spacingK.z);
  p.radius = radius;
  p.eps = 1e-6f;
  const cl::NDRange padRange = GridRange(vol.pd[0], vol.pd[1], vol.pd[2]);
  std::vector<cl::Event> events;
  auto run = [&](cl::Kernel& k, const cl::NDRange& range)
  {
    cl::Event e;
    q.enqueueNDRangeKernel(k, cl::NullRange, range, GridWorkGroup(), nullptr, &e);
    events.push_back(e);
  };

  cl::Kernel padK(program, "rs_pad_index");
  SetArgs(padK, vol.nRaw, a, p);
  run(padK, padRange);

  cl::Kernel smooth(program, "rs_smooth_axis");
  CLBuffer<cl_float>* src = &a;
  CLBuffer<cl_float>* dst = &b;
  for (int axis = 0; axis < 3; ++axis)
  {
    p.axis = axis;
    SetArgs(smooth, *src, *dst, w, p);
    run(smooth, padRange);
    std::swap(src, dst);
  }

  cl::Kernel grad(program, "rs_gradient");
  SetArgs(grad, *src, vol.gradN, p);
  run(grad, padRange);

  cl::Kernel med(program, "rs_medium_points");
  SetArgs(med, vol.fields, vol.gradN, medium, p);
  run(med, padRange);

  cl::Kernel dil(program, "rs_dilate");
  SetArgs(dil, medium, vol.flag, p);
  run(dil, padRange);

  // The bending points, dilated as far as a step's gradient sample reaches.
  CLBuffer<cl_uchar> bendA(ctx, "bend", np), bendB(ctx, "bend_dilated", np);
  cl::Kernel bend(program, "rs_bending_points");
  SetArgs(bend, vol.gradN, bendA, p);
  run(bend, padRange);
  CLBuffer<cl_uchar>* bendSrc = &bendA;
  CLBuffer<cl_uchar>* bendDst = &bendB;
  for (int pass = 0; pass < reach; ++pass)
  {
    SetArgs(dil, *bendSrc, *bendDst, p);
    run(dil, padRange);
    std::swap(bendSrc, bendDst);
  }

  cl::Kernel cells(program, "rs_cell_occupancy");
  SetArgs(cells, vol.flag, *bendSrc, vol.cellOcc, p);
  run(cells, GridRange(vol.cd[0], vol.cd[1], vol.cd[2]));

  cl::Kernel bricks(program, "rs_brick_occupancy");
  SetArgs(bricks, vol.cellOcc, vol.brickOcc, p);
  run(bricks, GridRange(vol.bd[0], vol.bd[1], vol.bd[2]));

  q.finish();
  seconds = 0.0;
  for (const auto& e : events)
  {
    seconds += EventSeconds(e);
  }
}

}
}
