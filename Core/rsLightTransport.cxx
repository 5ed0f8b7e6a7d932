#include "rsLightTransport.h"

#include "rsLightRays.h"

#define CL_HPP_TARGET_OPENCL_VERSION 120
#define CL_HPP_MINIMUM_OPENCL_VERSION 120
#define CL_HPP_ENABLE_EXCEPTIONS
#include <CL/opencl.hpp>

#include "rsInitKernel.h"
#include "rsLatticeKernel.h"
#include "rsMarchKernel.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

namespace rs
{

namespace
{
// Russian roulette starts below this fraction of a ray's initial power.
constexpr double RouletteThreshold = 1e-4;
// Cells per brick edge for empty-space skipping.
constexpr int BrickSize = 4;
// Fixed-point units per unit of normalised power times h (see rsMarch.cl).
constexpr double FixedScale = 72057594037927936.0; // 2^56
// Refractive indices above this are rejected (the fixed-step integration of
// the ray equation is not meant for them).
constexpr double MaxIndex = 10.0;
// World coordinates and light strengths beyond this are rejected: the
// arithmetic on bounds, directions and powers would overflow (found by fuzzing).
constexpr double MaxMagnitude = 1e30;
// At most this many light rays are launched (each costs 72 bytes on the host
// before batching); more is an error that says how to need fewer.
constexpr double MaxRays = 33554432.0; // 2^25

struct Failure : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

std::string ClErrorName(cl_int code)
{
  switch (code)
  {
    case CL_DEVICE_NOT_FOUND:
      return "CL_DEVICE_NOT_FOUND";
    case CL_MEM_OBJECT_ALLOCATION_FAILURE:
      return "CL_MEM_OBJECT_ALLOCATION_FAILURE";
    case CL_OUT_OF_RESOURCES:
      return "CL_OUT_OF_RESOURCES";
    case CL_OUT_OF_HOST_MEMORY:
      return "CL_OUT_OF_HOST_MEMORY";
    case CL_BUILD_PROGRAM_FAILURE:
      return "CL_BUILD_PROGRAM_FAILURE";
    case CL_INVALID_VALUE:
      return "CL_INVALID_VALUE";
    case CL_INVALID_BUFFER_SIZE:
      return "CL_INVALID_BUFFER_SIZE";
    case CL_INVALID_WORK_GROUP_SIZE:
      return "CL_INVALID_WORK_GROUP_SIZE";
    case CL_INVALID_KERNEL_ARGS:
      return "CL_INVALID_KERNEL_ARGS";
    case CL_PLATFORM_NOT_FOUND_KHR:
      return "CL_PLATFORM_NOT_FOUND_KHR";
    default:
      return "OpenCL error " + std::to_string(code);
  }
}

std::string Env(const char* name)
{
  const char* v = std::getenv(name);
  return v ? std::string(v) : std::string();
}

std::string Lower(std::string s)
{
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

std::string FloatLiteral(double v)
{
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.9ef", v);
  return buf;
}

std::string DeviceTypeName(cl_device_type t)
{
  if (t & CL_DEVICE_TYPE_GPU)
  {
    return "GPU";
  }
  if (t & CL_DEVICE_TYPE_CPU)
  {
    return "CPU";
  }
  if (t & CL_DEVICE_TYPE_ACCELERATOR)
  {
    return "accelerator";
  }
  return "other";
}

struct Candidate
{
  int platform;
  int index;
  cl::Device device;
  std::string name;
  cl_device_type type;
};

std::vector<Candidate> Candidates()
{
  std::vector<Candidate> out;
  std::vector<cl::Platform> platforms;
  try
  {
    cl::Platform::get(&platforms);
  }
  catch (const cl::Error&)
  {
    return out; // no ICD or no platform
  }
  for (std::size_t p = 0; p < platforms.size(); ++p)
  {
    std::vector<cl::Device> devices;
    try
    {
      platforms[p].getDevices(CL_DEVICE_TYPE_ALL, &devices);
    }
    catch (const cl::Error&)
    {
      continue;
    }
    for (std::size_t d = 0; d < devices.size(); ++d)
    {
      Candidate c{ static_cast<int>(p), static_cast<int>(d), devices[d],
        devices[d].getInfo<CL_DEVICE_NAME>(), devices[d].getInfo<CL_DEVICE_TYPE>() };
      out.push_back(c);
    }
  }
  return out;
}

/**
 * Device specification: "auto" (first GPU, else first device), "gpu", "cpu",
 * "P:D" (platform and device indices), or a case-insensitive part of the
 * device name. The environment variable RS_OPENCL_DEVICE overrides it.
 */
Candidate Select(const std::string& requested)
{
  std::string spec = Env("RS_OPENCL_DEVICE");
  if (spec.empty())
  {
    spec = requested.empty() ? "auto" : requested;
  }
  const auto all = Candidates();
  if (all.empty())
  {
    throw Failure("No OpenCL platform or device found (is an OpenCL ICD such as "
                  "pocl-opencl-icd installed?)");
  }
  const std::string s = Lower(spec);
  auto pick = [&](cl_device_type t) -> const Candidate*
  {
    for (const auto& c : all)
    {
      if (c.type & t)
      {
        return &c;
      }
    }
    return nullptr;
  };
  const Candidate* found = nullptr;
  if (s == "auto")
  {
    found = pick(CL_DEVICE_TYPE_GPU);
    if (!found)
    {
      found = &all.front();
    }
  }
  else if (s == "gpu" || s == "cpu" || s == "accelerator")
  {
    found = pick(s == "gpu" ? CL_DEVICE_TYPE_GPU
                            : (s == "cpu" ? CL_DEVICE_TYPE_CPU : CL_DEVICE_TYPE_ACCELERATOR));
  }
  else
  {
    int p = -1, d = -1;
    char extra = 0;
    if (std::sscanf(s.c_str(), "%d:%d%c", &p, &d, &extra) == 2)
    {
      for (const auto& c : all)
      {
        if (c.platform == p && c.index == d)
        {
          found = &c;
        }
      }
    }
    else
    {
      for (const auto& c : all)
      {
        if (Lower(c.name).find(s) != std::string::npos)
        {
          found = &c;
          break;
        }
      }
    }
  }
  if (!found)
  {
    throw Failure("No OpenCL device matches \"" + spec + "\". Devices found:\n" + ListDevices());
  }
  return *found;
}

double EventSeconds(const cl::Event& e)
{
  try
  {
    const cl_ulong a = e.getProfilingInfo<CL_PROFILING_COMMAND_START>();
    const cl_ulong b = e.getProfilingInfo<CL_PROFILING_COMMAND_END>();
    return b > a ? static_cast<double>(b - a) * 1e-9 : 0.0;
  }
  catch (const cl::Error&)
  {
    return 0.0;
  }
}

cl::NDRange Range3(int x, int y, int z)
{
  return cl::NDRange(
    static_cast<std::size_t>(x), static_cast<std::size_t>(y), static_cast<std::size_t>(z));
}

std::size_t RoundUp(std::size_t n, std::size_t m)
{
  return (n + m - 1) / m * m;
}

cl_int4 Int4(int x, int y, int z)
{
  cl_int4 v;
  v.s[0] = x;
  v.s[1] = y;
  v.s[2] = z;
  v.s[3] = 0;
  return v;
}

cl_float4 Float4(double x, double y, double z, double w = 0.0)
{
  cl_float4 v;
  v.s[0] = static_cast<float>(x);
  v.s[1] = static_cast<float>(y);
  v.s[2] = static_cast<float>(z);
  v.s[3] = static_cast<float>(w);
  return v;
}

std::uint32_t Hash32(std::uint64_t x)
{
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  x ^= x >> 31;
  const auto v = static_cast<std::uint32_t>(x);
  return v ? v : 1u;
}
}

//------------------------------------------------------------------------------
int SmoothingPadding(double gradientSmoothing)
{
  return static_cast<int>(std::ceil(3.0 * gradientSmoothing)) + 2;
}

std::string ListDevices()
{
  std::ostringstream os;
  for (const auto& c : Candidates())
  {
    os << c.platform << ":" << c.index << " " << c.name << " (" << DeviceTypeName(c.type) << ")\n";
  }
  return os.str();
}

//------------------------------------------------------------------------------
std::string ValidateMaterial(const MaterialVolume& m)
{
  const Grid& g = m.grid;
  for (int a = 0; a < 3; ++a)
  {
    if (g.dims[a] < 2)
    {
      return "the material grid must be 3D with at least 2 points along each axis (dimensions " +
        std::to_string(g.dims[0]) + " x " + std::to_string(g.dims[1]) + " x " +
        std::to_string(g.dims[2]) + ")";
    }
    if (!(g.spacing[a] > 0.0) || !std::isfinite(g.spacing[a]))
    {
      return "the grid spacing must be positive and finite (axis " + std::to_string(a) + ": " +
        std::to_string(g.spacing[a]) + ")";
    }
    if (!std::isfinite(g.origin[a]))
    {
      return "the grid origin must be finite";
    }
    if (!(std::abs(g.lower()[a]) <= MaxMagnitude && std::abs(g.upper()[a]) <= MaxMagnitude))
    {
      return "the grid's bounds must lie within +-1e30 world units";
    }
  }
  if (!m.sigma_s || !m.sigma_a)
  {
    return "the scattering and absorption coefficients are missing";
  }
  const std::size_t n = g.numberOfPoints();
  auto checkSigma = [n](const float* s, const char* what) -> std::string
  {
    for (std::size_t i = 0; i < 3 * n; ++i)
    {
      if (!std::isfinite(s[i]) || s[i] < 0.0f)
      {
        std::ostringstream os;
        os << what << " must be finite and non-negative: point " << i / 3 << " channel " << i % 3
           << " holds " << s[i];
        return os.str();
      }
    }
    return std::string();
  };
  std::string err = checkSigma(m.sigma_s, "the scattering coefficient sigma_s");
  if (err.empty())
  {
    err = checkSigma(m.sigma_a, "the absorption coefficient sigma_a");
  }
  if (err.empty() && m.n)
  {
    for (std::size_t i = 0; i < n; ++i)
    {
      if (!std::isfinite(m.n[i]) || m.n[i] < 1.0f || m.n[i] > MaxIndex)
      {
        std::ostringstream os;
        os << "the refractive index n must lie in [1, " << MaxIndex << "]: point " << i << " holds "
           << m.n[i];
        return os.str();
      }
    }
  }
  return err;
}

//------------------------------------------------------------------------------
std::string ValidateLight(const Light& l)
{
  auto finite3 = [](const glm::dvec3& v)
  { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); };
  if (!finite3(l.position) || !finite3(l.focalPoint) || !finite3(l.color) ||
    !std::isfinite(l.intensity) || !std::isfinite(l.coneAngle))
  {
    return "light parameters must be finite";
  }
  if (l.intensity < 0.0 || l.color.x < 0.0 || l.color.y < 0.0 || l.color.z < 0.0)
  {
    return "light color and intensity must be non-negative";
  }
  auto big = [](const glm::dvec3& v)
  {
    return !(std::abs(v.x) <= MaxMagnitude && std::abs(v.y) <= MaxMagnitude &&
      std::abs(v.z) <= MaxMagnitude);
  };
  if (big(l.position) || big(l.focalPoint))
  {
    return "light position and focal point must lie within +-1e30 world units";
  }
  if (big(l.strength()))
  {
    return "light color x intensity must not exceed 1e30";
  }
  if (l.type != Light::Type::Point && glm::length(l.focalPoint - l.position) <= 0.0)
  {
    return "the light's position and focal point coincide, so it has no direction";
  }
  if (l.type == Light::Type::Spot && !(l.coneAngle > 0.0))
  {
    return "a spot light needs a cone angle above 0 degrees";
  }
  return std::string();
}

//------------------------------------------------------------------------------
struct LightTransport::Internals
{
  std::string Error;
  std::string DeviceKey;
  cl::Device Device;
  cl::Context Context;
  cl::CommandQueue Queue;  // marching (and everything else)
  cl::CommandQueue Queue2; // diffusion, concurrent with the marching
  std::string DeviceName;
  std::uint64_t DeviceMemory = 0;
  std::uint64_t MaxAlloc = 0;
  std::size_t MaxWorkGroup = 0;
  std::uint64_t LocalMemory = 0;
  std::map<std::string, cl::Program> Programs;

  // The prepared volume of a run (Init pass output), in kernel units.
  struct Volume
  {
    int dims[3];
    int pad;
    int pd[3]; // padded points
    int cd[3]; // padded cells
    int bd[3]; // bricks
    double h;
    glm::dvec3 originPad; // world position of padded point (0,0,0)
    glm::dvec3 spacingK;  // spacing / h
    cl::Buffer sigmaS, sigmaA, gradN, flag, cellOcc, brickOcc;
    cl::Buffer nRaw; // n of the material points (unsmoothed), for the lattice
  };

  struct Lattice;

  /** The message for an OpenCL failure: out of device memory, or the call that failed. */
  static std::string Describe(const cl::Error& e)
  {
    const cl_int code = e.err();
    if (code == CL_MEM_OBJECT_ALLOCATION_FAILURE || code == CL_OUT_OF_RESOURCES ||
      code == CL_OUT_OF_HOST_MEMORY || code == CL_INVALID_BUFFER_SIZE)
    {
      return std::string("out of device memory (") + e.what() + ": " + ClErrorName(code) + ")";
    }
    return std::string("OpenCL call ") + e.what() + " failed: " + ClErrorName(code);
  }

  /**
   * After a failed or aborted pass: waits for both queues so that the device
   * is usable for the next run, and forgets the device if even that fails.
   */
  void Recover()
  {
    try
    {
      if (this->Queue())
      {
        this->Queue.finish();
        this->Queue2.finish();
      }
    }
    catch (const cl::Error&)
    {
      this->DeviceKey.clear();
    }
  }

  /** The ground plane's deposit map on the device (rs_plane_deposit). */
  struct PlaneArgs
  {
    cl::Buffer acc; // 3 fixed-point channels per texel
    cl_float4 o, n, u, v, map;
    cl_int2 dims;
  };

  // The volume prepared by the last Run() or Render(), reused by Render()
  // when TransportSettings::materialVersion and the signature match.
  std::unique_ptr<Volume> Cached;
  std::string CachedSignature;

  void EnsureDevice(const TransportSettings& settings)
  {
    const Candidate c = Select(settings.device);
    const std::string key = std::to_string(c.platform) + ":" + std::to_string(c.index) + c.name;
    if (key == this->DeviceKey)
    {
      return;
    }
    this->Programs.clear();
    this->Device = c.device;
    this->Context = cl::Context(c.device);
    this->Queue = cl::CommandQueue(this->Context, c.device, CL_QUEUE_PROFILING_ENABLE);
    this->Queue2 = cl::CommandQueue(this->Context, c.device, CL_QUEUE_PROFILING_ENABLE);
    this->MaxWorkGroup = c.device.getInfo<CL_DEVICE_MAX_WORK_GROUP_SIZE>();
    this->LocalMemory = c.device.getInfo<CL_DEVICE_LOCAL_MEM_SIZE>();
    this->DeviceName = c.name;
    this->DeviceMemory = c.device.getInfo<CL_DEVICE_GLOBAL_MEM_SIZE>();
    this->MaxAlloc = c.device.getInfo<CL_DEVICE_MAX_MEM_ALLOC_SIZE>();
    this->DeviceKey = key;
  }

  cl::Program& Program(const char* name, const char* source, const std::string& options)
  {
    const std::string key = std::string(name) + "|" + options;
    auto it = this->Programs.find(key);
    if (it != this->Programs.end())
    {
      return it->second;
    }
    cl::Program program(this->Context, std::string(source));
    try
    {
      program.build({ this->Device }, options.c_str());
    }
    catch (const cl::Error&)
    {
      std::string log;
      try
      {
        log = program.getBuildInfo<CL_PROGRAM_BUILD_LOG>(this->Device);
      }
      catch (const cl::Error&)
      {
      }
      if (log.size() > 4000)
      {
        log = log.substr(0, 4000) + "\n[...]";
      }
      throw Failure(std::string("OpenCL kernel build failed for ") + name + " on " +
        this->DeviceName + " with options \"" + options + "\":\n" + log);
    }
    return this->Programs.emplace(key, program).first->second;
  }

  std::uint64_t MemoryLimit(const TransportSettings& settings) const
  {
    std::uint64_t limit = this->DeviceMemory;
    std::uint64_t cap = settings.deviceMemoryCap;
    const std::string env = Env("RS_TEST_DEVICE_MEMORY_CAP");
    if (!env.empty())
    {
      cap = std::strtoull(env.c_str(), nullptr, 10);
    }
    if (cap > 0)
    {
      limit = std::min(limit, cap);
    }
    return limit;
  }

  std::string BuildOptions(const TransportSettings& settings) const
  {
    std::string extra = settings.extraBuildOptions;
    const std::string env = Env("RS_TEST_KERNEL_DEFINES");
    if (!env.empty())
    {
      extra += " " + env;
    }
    return "-cl-std=CL1.2 -DRS_BRICK=" + std::to_string(BrickSize) + " " + extra;
  }

  cl::Buffer Alloc(std::size_t bytes, cl_mem_flags flags = CL_MEM_READ_WRITE)
  {
    return cl::Buffer(this->Context, flags, std::max<std::size_t>(bytes, 16));
  }

  /** The Init pass. */
  Volume Prepare(const MaterialVolume& m, const TransportSettings& settings,
    std::size_t reserveBytes, double& seconds);

  /**
   * Marches `rays` (world units); accumulates the fluence path into accPhi
   * and the scattered power into the lattice's stage buffers when given.
   */
  void March(Volume& vol, const RaySet& rays, double powerNorm, const TransportSettings& settings,
    std::uint64_t memoryLeft, cl::Buffer* accPhi, Lattice* lattice, const PlaneArgs* plane,
    int pathMax, std::vector<std::vector<glm::dvec3>>* paths, TransportResult& result,
    const ProgressCallback& progress, const ChunkCallback& chunk);
};

namespace
{
int Padding(double smoothing)
{
  return SmoothingPadding(smoothing);
}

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

/** Bytes of device memory the Init pass needs. */
std::uint64_t VolumeBytes(const Grid& g, int pad)
{
  const std::uint64_t n = g.numberOfPoints();
  std::uint64_t np = 1, nc = 1, nb = 1;
  for (int a = 0; a < 3; ++a)
  {
    const std::uint64_t p = static_cast<std::uint64_t>(g.dims[a]) + 2 * pad;
    np *= p;
    nc *= p - 1;
    nb *= (p - 1 + BrickSize - 1) / BrickSize;
  }
  // sigma_s, sigma_a (float4), n input; two float scratch grids, grad_n
  // (float4), two flag grids, cells, bricks; the two accumulators (3 ulong).
  return n * (16 + 16 + 4) + np * (4 + 4 + 16 + 1 + 1) + nc + nb + n * 48;
}

std::uint64_t RayBytes(int hcap, int pathMax)
{
  // 9 float4/uint4 state and tally arrays, history (2 float4 per slot), count,
  // optional path.
  return 9 * 16 + static_cast<std::uint64_t>(hcap) * 32 + 4 +
    static_cast<std::uint64_t>(pathMax) * 16;
}

int MaxPieces(double stepSize)
{
  return 3 * (static_cast<int>(std::floor(2.0 * stepSize)) + 1) + 1;
}
}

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

/** Volume of the dual cell of point (x, y, z), clipped to the points' bounds. */
/** What the prepared volume depends on, for reusing it (TransportSettings::materialVersion). */
std::string VolumeSignature(
  const MaterialVolume& m, const TransportSettings& s, const std::string& deviceKey)
{
  std::ostringstream os;
  os.precision(17);
  os << deviceKey << '|' << s.materialVersion << '|' << m.grid.dims[0] << ',' << m.grid.dims[1]
     << ',' << m.grid.dims[2] << '|' << m.grid.origin.x << ',' << m.grid.origin.y << ','
     << m.grid.origin.z << '|' << m.grid.spacing.x << ',' << m.grid.spacing.y << ','
     << m.grid.spacing.z << '|' << s.gradientSmoothing << '|' << static_cast<const void*>(m.sigma_s)
     << static_cast<const void*>(m.sigma_a) << static_cast<const void*>(m.n);
  return os.str();
}

/**
 * The ground plane's deposit map: a rectangle on the plane covering where the
 * rays of `lights` through `box` land (the box corners projected along the
 * light rays, and orthogonally), grown by a quarter of its size for light
 * refracted outwards, limited to 4 box diagonals around the box's foot, with
 * texels of the voxel size h (coarser when it would exceed 1024 per side).
 */
PlaneIrradiance PlaneMapGeometry(
  const GroundPlane& plane, const std::vector<Light>& lights, const Box& box, double h)
{
  PlaneIrradiance map;
  const glm::dvec3 N = plane.unitNormal(), U = plane.axisU(), V = plane.axisV();
  double lo[2] = { std::numeric_limits<double>::infinity(),
    std::numeric_limits<double>::infinity() };
  double hi[2] = { -lo[0], -lo[1] };
  auto add = [&](const glm::dvec3& p)
  {
    const glm::dvec3 r = p - plane.origin;
    const double a = glm::dot(r, U), b = glm::dot(r, V);
    lo[0] = std::min(lo[0], a);
    lo[1] = std::min(lo[1], b);
    hi[0] = std::max(hi[0], a);
    hi[1] = std::max(hi[1], b);
  };
  bool any = false;
  for (int i = 0; i < 8; ++i)
  {
    const glm::dvec3 c(
      (i & 1) ? box.hi.x : box.lo.x, (i & 2) ? box.hi.y : box.lo.y, (i & 4) ? box.hi.z : box.lo.z);
    add(c - glm::dot(c - plane.origin, N) * N);
    for (const Light& l : lights)
    {
      const glm::dvec3 d = l.type == Light::Type::Directional
        ? glm::normalize(l.focalPoint - l.position)
        : glm::normalize(c - l.position);
      const double dn = glm::dot(d, N);
      if (dn < 0.0)
      {
        const double t = glm::dot(plane.origin - c, N) / dn;
        if (t > 0.0)
        {
          add(c + t * d);
          any = true;
        }
      }
    }
  }
  if (!any)
  {
    return map; // no light ray can reach the plane's front
  }
  const glm::dvec3 foot = 0.5 * (box.lo + box.hi);
  const glm::dvec3 fr = foot - plane.origin;
  const double fc[2] = { glm::dot(fr, U), glm::dot(fr, V) };
  const double limit = 4.0 * glm::length(box.hi - box.lo);
  const double grow = 0.25 * std::max(hi[0] - lo[0], hi[1] - lo[1]) + 2.0 * h;
  for (int a = 0; a < 2; ++a)
  {
    lo[a] = std::max(lo[a] - grow, fc[a] - limit);
    hi[a] = std::min(hi[a] + grow, fc[a] + limit);
  }
  const double size = std::max(hi[0] - lo[0], hi[1] - lo[1]);
  map.texel = std::max(h, size / 1024.0);
  map.nu = std::max(1, static_cast<int>(std::ceil((hi[0] - lo[0]) / map.texel)));
  map.nv = std::max(1, static_cast<int>(std::ceil((hi[1] - lo[1]) / map.texel)));
  map.origin = plane.origin + lo[0] * U + lo[1] * V;
  return map;
}

double VoxelVolume(const Grid& g, int x, int y, int z)
{
  const int p[3] = { x, y, z };
  double v = 1.0;
  for (int a = 0; a < 3; ++a)
  {
    v *= g.spacing[a] * ((p[a] == 0 || p[a] == g.dims[a] - 1) ? 0.5 : 1.0);
  }
  return v;
}
}

//------------------------------------------------------------------------------
/**
 * The lattice-Boltzmann diffusion on the device (see rsLattice.cl): its
 * buffers, the injection of the marching's scattered power (staged by the
 * transfer in two alternating fixed-point buffers), launches, the monitor of
 * the convergence test and the final read-back.
 */
struct LightTransport::Internals::Lattice
{
  Internals* I = nullptr;
  bool active = false; // false: only the stage buffers (MultipleScattering off)
  bool blocked = true;
  bool concurrent = true;
  int dims[3] = { 0, 0, 0 };
  std::size_t count = 0;
  int B = 4;
  int nb[3] = { 0, 0, 0 };
  std::size_t nBlocks = 0;
  int stepsPerLaunch = 8;
  int parity = 0; // interface half that the next launch reads
  std::uint64_t steps = 0;
  cl::Buffer stage[2];
  cl::Buffer P0, P1, P2, f, fAlt, iface[2], phi, phiC, dphi, absorbed, escaped, injected, sites,
    sums, spill, sigmaS;
  cl::Kernel kParams, kSpill, kInject, kClear, kBlock, kGlobal, kMonitor;
  cl::Event injectDone[2];
  std::vector<cl::Event> events; // for the device time
  int nSites = 0;
  static constexpr int MonitorGroups = 16;
  static constexpr int MonitorLocal = 64;

  /** Device memory of the lattice on the grid g. */
  static std::uint64_t Bytes(const Grid& g, int B, bool global, bool active)
  {
    const std::uint64_t count = g.numberOfPoints();
    std::uint64_t bytes = 2 * 24 * count; // the two stages
    if (active)
    {
      // f (and its double buffer), P0-P2, phi, phiC, dphi, absorbed, escaped,
      // injected, spill.
      bytes += count * (96 * (global ? 2 : 1) + 48 + 112);
      if (!global)
      {
        std::uint64_t blocks = 1;
        for (int a = 0; a < 3; ++a)
        {
          blocks *= static_cast<std::uint64_t>((g.dims[a] + B - 1) / B);
        }
        bytes += 2 * blocks * 6 * B * B * 16;
      }
    }
    return bytes;
  }

  void Setup(Volume& vol, const MaterialVolume& m, const TransportSettings& settings)
  {
    this->count = m.grid.numberOfPoints();
    for (int a = 0; a < 3; ++a)
    {
      this->dims[a] = m.grid.dims[a];
    }
    for (cl::Buffer& b : this->stage)
    {
      b = I->Alloc(this->count * 24);
      I->Queue.enqueueFillBuffer(b, cl_ulong(0), 0, this->count * 24);
    }
    this->active = settings.multipleScattering;
    if (!this->active)
    {
      return;
    }
    this->blocked = settings.lattice == TransportSettings::LatticeMode::Blocked;
    this->concurrent = settings.schedule == TransportSettings::Schedule::Concurrent;
    this->B = settings.blockSize;
    this->stepsPerLaunch = settings.stepsPerLaunch;
    const std::size_t b3 = static_cast<std::size_t>(this->B) * this->B * this->B;
    if (this->blocked && (b3 > I->MaxWorkGroup || 6 * b3 * 16 > I->LocalMemory))
    {
      std::ostringstream os;
      os << "BlockSize " << this->B << " needs work-groups of " << b3 << " items and "
         << 6 * b3 * 16 << " bytes of local memory; " << I->DeviceName << " offers "
         << I->MaxWorkGroup << " items and " << I->LocalMemory << " bytes";
      throw Failure(os.str());
    }
    for (int a = 0; a < 3; ++a)
    {
      this->nb[a] = (this->dims[a] + this->B - 1) / this->B;
    }
    this->nBlocks = static_cast<std::size_t>(this->nb[0]) * this->nb[1] * this->nb[2];

    std::string options = I->BuildOptions(settings) + " -DRS_B=" + std::to_string(this->B) +
      " -DRS_STEPS=" + std::to_string(this->stepsPerLaunch) +
      " -DRS_REFLECT=" + (settings.reflectingBoundary ? "1" : "0");
    cl::Program& program = I->Program("rsLattice.cl", rsLatticeKernel, options);
    this->kParams = cl::Kernel(program, "rs_lbl_params");
    this->kSpill = cl::Kernel(program, "rs_lbl_spill_weights");
    this->kInject = cl::Kernel(program, "rs_lbl_inject");
    this->kClear = cl::Kernel(program, "rs_lbl_clear");
    this->kBlock = cl::Kernel(program, "rs_lbl_block");
    if (this->blocked)
    {
      // What the compiled kernel allows can be less than the device's maximum.
      const std::size_t wg = this->kBlock.getWorkGroupInfo<CL_KERNEL_WORK_GROUP_SIZE>(I->Device);
      const cl_ulong local = this->kBlock.getWorkGroupInfo<CL_KERNEL_LOCAL_MEM_SIZE>(I->Device);
      if (wg < b3 || local > I->LocalMemory)
      {
        std::ostringstream os;
        os << "BlockSize " << this->B << " needs work-groups of " << b3
           << " items; the compiled lattice kernel allows " << wg << " on " << I->DeviceName
           << " (local memory " << local << " of " << I->LocalMemory
           << " bytes). Choose a smaller BlockSize.";
        throw Failure(os.str());
      }
    }
    this->kGlobal = cl::Kernel(program, "rs_lbl_global_step");
    this->kMonitor = cl::Kernel(program, "rs_lbl_monitor");

    const std::size_t n = this->count;
    this->P0 = I->Alloc(n * 16);
    this->P1 = I->Alloc(n * 16);
    this->P2 = I->Alloc(n * 16);
    this->f = I->Alloc(n * 96);
    if (!this->blocked)
    {
      this->fAlt = I->Alloc(n * 96);
      I->Queue.enqueueFillBuffer(this->fAlt, cl_float(0), 0, n * 96);
    }
    const std::size_t ifaceBytes = this->blocked ? this->nBlocks * 6 * this->B * this->B * 16 : 16;
    for (cl::Buffer& b : this->iface)
    {
      b = I->Alloc(ifaceBytes);
      I->Queue.enqueueFillBuffer(b, cl_float(0), 0, ifaceBytes);
    }
    this->spill = I->Alloc(n * 16);
    this->sigmaS = vol.sigmaS;
    this->phi = I->Alloc(n * 16);
    this->phiC = I->Alloc(n * 16);
    this->dphi = I->Alloc(n * 16);
    this->absorbed = I->Alloc(n * 16);
    this->escaped = I->Alloc(n * 16);
    this->injected = I->Alloc(n * 16);
    for (cl::Buffer* b : { &this->f, &this->phi, &this->phiC, &this->dphi, &this->absorbed,
           &this->escaped, &this->injected })
    {
      const std::size_t bytes = (b == &this->f) ? n * 96 : n * 16;
      I->Queue.enqueueFillBuffer(*b, cl_float(0), 0, bytes);
    }
    this->kParams.setArg(0, vol.sigmaS);
    this->kParams.setArg(1, vol.sigmaA);
    this->kParams.setArg(2, vol.nRaw);
    this->kParams.setArg(3, this->P0);
    this->kParams.setArg(4, this->P1);
    this->kParams.setArg(5, this->P2);
    this->kParams.setArg(6, static_cast<cl_int>(n));
    I->Queue.enqueueNDRangeKernel(this->kParams, cl::NullRange, cl::NDRange(RoundUp(n, 64)));
    const cl_int4 d = Int4(this->dims[0], this->dims[1], this->dims[2]);
    this->kSpill.setArg(0, this->P0);
    this->kSpill.setArg(1, this->sigmaS);
    this->kSpill.setArg(2, this->spill);
    this->kSpill.setArg(3, d);
    I->Queue.enqueueNDRangeKernel(
      this->kSpill, cl::NullRange, Range3(this->dims[0], this->dims[1], this->dims[2]));

    // Monitored sites: a strided subset (at most ~4096) of the sites where the
    // medium interacts (sigma_t > 0 in some channel).
    std::vector<cl_int> monitored;
    std::size_t scattering = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
      scattering += Interacts(m, i) ? 1 : 0;
    }
    const std::size_t stride = std::max<std::size_t>(1, scattering / 4096);
    for (std::size_t i = 0, k = 0; i < n; ++i)
    {
      if (Interacts(m, i))
      {
        if (k++ % stride == 0)
        {
          monitored.push_back(static_cast<cl_int>(i));
        }
      }
    }
    this->nSites = static_cast<int>(monitored.size());
    this->sites = I->Alloc(std::max<std::size_t>(monitored.size(), 1) * 4);
    if (!monitored.empty())
    {
      I->Queue.enqueueWriteBuffer(this->sites, CL_TRUE, 0, monitored.size() * 4, monitored.data());
    }
    this->sums = I->Alloc(2 * MonitorGroups * 16);
    I->Queue.finish();
  }

  /** The stage buffer the transfer of `chunk` writes, and what it must wait for. */
  cl::Buffer& StageFor(std::uint64_t chunk, std::vector<cl::Event>& waits)
  {
    const int p = (this->active && this->concurrent) ? static_cast<int>(chunk % 2) : 0;
    if (this->injectDone[p]())
    {
      waits.push_back(this->injectDone[p]);
    }
    return this->stage[p];
  }

  void AfterTransfer(std::uint64_t chunk, const cl::Event& transferDone)
  {
    if (!this->active || !this->concurrent)
    {
      return;
    }
    this->Inject(static_cast<int>(chunk % 2), { transferDone });
    this->Launch();
    I->Queue2.flush();
  }

  void Inject(int p, std::vector<cl::Event> waits)
  {
    int a = 0;
    this->kInject.setArg(a++, this->stage[p]);
    this->kInject.setArg(a++, this->f);
    this->kInject.setArg(a++, this->injected);
    this->kInject.setArg(a++, this->P0);
    this->kInject.setArg(a++, this->sigmaS);
    this->kInject.setArg(a++, this->spill);
    this->kInject.setArg(a++, Int4(this->dims[0], this->dims[1], this->dims[2]));
    this->kInject.setArg(a++, static_cast<cl_float>(1.0 / FixedScale));
    cl::Event e, c;
    I->Queue2.enqueueNDRangeKernel(this->kInject, cl::NullRange,
      Range3(this->dims[0], this->dims[1], this->dims[2]), cl::NullRange,
      waits.empty() ? nullptr : &waits, &e);
    this->kClear.setArg(0, this->stage[p]);
    this->kClear.setArg(1, static_cast<cl_int>(this->count));
    I->Queue2.enqueueNDRangeKernel(this->kClear, cl::NullRange,
      cl::NDRange(RoundUp(3 * this->count, 64)), cl::NullRange, nullptr, &c);
    this->injectDone[p] = c; // the next transfer into this stage waits for the clear
    this->events.push_back(e);
    this->events.push_back(c);
  }

  /** One launch: stepsPerLaunch LBL steps. */
  void Launch()
  {
    const cl_int4 d = Int4(this->dims[0], this->dims[1], this->dims[2]);
    cl::Event e;
    if (this->blocked)
    {
      int a = 0;
      this->kBlock.setArg(a++, this->f);
      this->kBlock.setArg(a++, this->P0);
      this->kBlock.setArg(a++, this->P1);
      this->kBlock.setArg(a++, this->P2);
      this->kBlock.setArg(a++, this->iface[this->parity]);
      this->kBlock.setArg(a++, this->iface[1 - this->parity]);
      this->kBlock.setArg(a++, this->phi);
      this->kBlock.setArg(a++, this->phiC);
      this->kBlock.setArg(a++, this->dphi);
      this->kBlock.setArg(a++, this->absorbed);
      this->kBlock.setArg(a++, this->escaped);
      this->kBlock.setArg(a++, d);
      this->kBlock.setArg(a++, Int4(this->nb[0], this->nb[1], this->nb[2]));
      const std::size_t b3 = static_cast<std::size_t>(this->B) * this->B * this->B;
      I->Queue2.enqueueNDRangeKernel(
        this->kBlock, cl::NullRange, cl::NDRange(this->nBlocks * b3), cl::NDRange(b3), nullptr, &e);
      this->events.push_back(e);
      this->parity = 1 - this->parity;
    }
    else
    {
      I->Queue2.enqueueFillBuffer(this->dphi, cl_float(0), 0, this->count * 16);
      for (int s = 0; s < this->stepsPerLaunch; ++s)
      {
        int a = 0;
        this->kGlobal.setArg(a++, this->f);
        this->kGlobal.setArg(a++, this->fAlt);
        this->kGlobal.setArg(a++, this->P0);
        this->kGlobal.setArg(a++, this->P1);
        this->kGlobal.setArg(a++, this->P2);
        this->kGlobal.setArg(a++, this->phi);
        this->kGlobal.setArg(a++, this->phiC);
        this->kGlobal.setArg(a++, this->dphi);
        this->kGlobal.setArg(a++, this->absorbed);
        this->kGlobal.setArg(a++, this->escaped);
        this->kGlobal.setArg(a++, d);
        I->Queue2.enqueueNDRangeKernel(this->kGlobal, cl::NullRange,
          Range3(this->dims[0], this->dims[1], this->dims[2]), cl::NullRange, nullptr, &e);
        this->events.push_back(e);
        std::swap(this->f, this->fAlt);
      }
    }
    this->steps += static_cast<std::uint64_t>(this->stepsPerLaunch);
  }

  /**
   * Accumulated fluence of the monitored sites and the last launch's
   * increment, per channel (normalised).
   */
  void Monitor(glm::dvec3& total, glm::dvec3& increment)
  {
    total = increment = glm::dvec3(0.0);
    if (this->nSites == 0)
    {
      return;
    }
    this->kMonitor.setArg(0, this->phi);
    this->kMonitor.setArg(1, this->dphi);
    this->kMonitor.setArg(2, this->sites);
    this->kMonitor.setArg(3, static_cast<cl_int>(this->nSites));
    this->kMonitor.setArg(4, this->sums);
    this->kMonitor.setArg(5, cl::Local(2 * MonitorLocal * 16));
    I->Queue2.enqueueNDRangeKernel(this->kMonitor, cl::NullRange,
      cl::NDRange(MonitorGroups * MonitorLocal), cl::NDRange(MonitorLocal));
    cl_float4 sums[2 * MonitorGroups];
    I->Queue2.enqueueReadBuffer(this->sums, CL_TRUE, 0, sizeof(sums), sums);
    for (int g = 0; g < MonitorGroups; ++g)
    {
      total += glm::dvec3(sums[2 * g].s[0], sums[2 * g].s[1], sums[2 * g].s[2]);
      increment += glm::dvec3(sums[2 * g + 1].s[0], sums[2 * g + 1].s[1], sums[2 * g + 1].s[2]);
    }
  }

  /**
   * Runs launches until the estimated remaining fluence falls under the
   * threshold (geometric tail from the ratio of successive increments), or
   * maxIterations, or exactly fixedSteps.
   */
  void Converge(const TransportSettings& settings, const glm::dvec3& expected, LatticeStats& stats,
    const ProgressCallback& progress)
  {
    if (settings.fixedSteps > 0)
    {
      while (this->steps < static_cast<std::uint64_t>(settings.fixedSteps))
      {
        this->Launch();
      }
      I->Queue2.finish();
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

  /** Reads back the fluence and the budget. */
  void Finish(const Grid& g, double powerNorm, TransportResult& result)
  {
    I->Queue2.finish();
    const std::size_t n = this->count;
    result.lattice.iterations = this->steps;
    for (const auto& e : this->events)
    {
      result.lattice.seconds += EventSeconds(e);
    }
    std::vector<cl_float4> phiH(n), absH(n), escH(n), injH(n), fH(6 * n);
    const std::size_t nIface = this->nBlocks * 6 * this->B * this->B;
    std::vector<cl_float4> ifH(nIface);
    I->Queue2.enqueueReadBuffer(this->phi, CL_FALSE, 0, n * 16, phiH.data());
    I->Queue2.enqueueReadBuffer(this->absorbed, CL_FALSE, 0, n * 16, absH.data());
    I->Queue2.enqueueReadBuffer(this->escaped, CL_FALSE, 0, n * 16, escH.data());
    I->Queue2.enqueueReadBuffer(this->injected, CL_FALSE, 0, n * 16, injH.data());
    I->Queue2.enqueueReadBuffer(this->f, CL_FALSE, 0, n * 96, fH.data());
    if (this->blocked)
    {
      I->Queue2.enqueueReadBuffer(this->iface[this->parity], CL_FALSE, 0, nIface * 16, ifH.data());
    }
    I->Queue2.finish();
    auto v3 = [](const cl_float4& v) { return glm::dvec3(v.s[0], v.s[1], v.s[2]); };
    EnergyBudget& b = result.budget;
    result.scatteredIrradiance.assign(3 * n, 0.0f);
    result.latticeDensity.assign(3 * n, 0.0f);
    const double h = g.voxelSize();
    std::size_t i = 0;
    for (int z = 0; z < g.dims[2]; ++z)
    {
      for (int y = 0; y < g.dims[1]; ++y)
      {
        for (int x = 0; x < g.dims[0]; ++x, ++i)
        {
          const double volume = VoxelVolume(g, x, y, z);
          b.latticeAbsorbed += powerNorm * v3(absH[i]);
          b.latticeEscaped += powerNorm * v3(escH[i]);
          b.latticeInjected += powerNorm * v3(injH[i]);
          glm::dvec3 density(0.0);
          for (int d = 0; d < 6; ++d)
          {
            density += v3(fH[d * n + i]);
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
      b.latticeRemaining += powerNorm * v3(v);
    }
  }
};

//------------------------------------------------------------------------------
LightTransport::Internals::Volume LightTransport::Internals::Prepare(const MaterialVolume& m,
  const TransportSettings& settings, std::size_t reserveBytes, double& seconds)
{
  Volume vol;
  const Grid& g = m.grid;
  vol.pad = Padding(settings.gradientSmoothing);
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
  const std::size_t n = g.numberOfPoints();
  const std::size_t np = static_cast<std::size_t>(vol.pd[0]) * vol.pd[1] * vol.pd[2];
  const std::size_t nc = static_cast<std::size_t>(vol.cd[0]) * vol.cd[1] * vol.cd[2];
  const std::size_t nb = static_cast<std::size_t>(vol.bd[0]) * vol.bd[1] * vol.bd[2];

  const std::uint64_t need = VolumeBytes(g, vol.pad) + reserveBytes;
  const std::uint64_t limit = this->MemoryLimit(settings);
  // The largest single buffers: grad n (padded), the lattice densities f.
  const std::uint64_t largest =
    std::max<std::uint64_t>(np * 16, settings.multipleScattering ? n * 96 : n * 24);
  if (need > limit || largest > this->MaxAlloc)
  {
    std::ostringstream os;
    os << "out of device memory: the volume (" << g.dims[0] << " x " << g.dims[1] << " x "
       << g.dims[2] << ") needs " << need / 1048576.0 << " MiB on " << this->DeviceName
       << ", which offers " << limit / 1048576.0 << " MiB (largest buffer "
       << this->MaxAlloc / 1048576.0 << " MiB)";
    throw Failure(os.str());
  }

  // Coefficients per h, as float4 (RGB + pad).
  std::vector<cl_float4> ss(n), sa(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    ss[i] =
      Float4(m.sigma_s[3 * i] * vol.h, m.sigma_s[3 * i + 1] * vol.h, m.sigma_s[3 * i + 2] * vol.h);
    sa[i] =
      Float4(m.sigma_a[3 * i] * vol.h, m.sigma_a[3 * i + 1] * vol.h, m.sigma_a[3 * i + 2] * vol.h);
  }
  std::vector<float> nIn(m.n ? std::vector<float>(m.n, m.n + n) : std::vector<float>(n, 1.0f));
  const std::vector<float> weights = GaussianWeights(settings.gradientSmoothing);
  const int radius = static_cast<int>(weights.size() / 2);

  const std::string options = this->BuildOptions(settings);
  cl::Program& program = this->Program("rsInit.cl", rsInitKernel, options);

  vol.sigmaS = this->Alloc(n * 16, CL_MEM_READ_ONLY);
  vol.sigmaA = this->Alloc(n * 16, CL_MEM_READ_ONLY);
  vol.nRaw = this->Alloc(n * 4, CL_MEM_READ_ONLY);
  cl::Buffer& nBuf = vol.nRaw;
  cl::Buffer a = this->Alloc(np * 4), b = this->Alloc(np * 4);
  cl::Buffer w = this->Alloc(weights.size() * 4, CL_MEM_READ_ONLY);
  vol.gradN = this->Alloc(np * 16);
  cl::Buffer medium = this->Alloc(np);
  vol.flag = this->Alloc(np);
  vol.cellOcc = this->Alloc(nc);
  vol.brickOcc = this->Alloc(nb);

  cl::CommandQueue& q = this->Queue;
  q.enqueueWriteBuffer(vol.sigmaS, CL_FALSE, 0, n * 16, ss.data());
  q.enqueueWriteBuffer(vol.sigmaA, CL_FALSE, 0, n * 16, sa.data());
  q.enqueueWriteBuffer(nBuf, CL_FALSE, 0, n * 4, nIn.data());
  q.enqueueWriteBuffer(w, CL_FALSE, 0, weights.size() * 4, weights.data());

  const cl_int4 dims = Int4(vol.dims[0], vol.dims[1], vol.dims[2]);
  const cl_int4 pd = Int4(vol.pd[0], vol.pd[1], vol.pd[2]);
  const cl_int4 cdv = Int4(vol.cd[0], vol.cd[1], vol.cd[2]);
  const cl_int4 bdv = Int4(vol.bd[0], vol.bd[1], vol.bd[2]);
  const cl::NDRange padRange = Range3(vol.pd[0], vol.pd[1], vol.pd[2]);
  std::vector<cl::Event> events;
  auto run = [&](cl::Kernel& k, const cl::NDRange& range)
  {
    cl::Event e;
    q.enqueueNDRangeKernel(k, cl::NullRange, range, cl::NullRange, nullptr, &e);
    events.push_back(e);
  };

  cl::Kernel padK(program, "rs_pad_index");
  padK.setArg(0, nBuf);
  padK.setArg(1, a);
  padK.setArg(2, dims);
  padK.setArg(3, vol.pad);
  run(padK, padRange);

  cl::Kernel smooth(program, "rs_smooth_axis");
  cl::Buffer* src = &a;
  cl::Buffer* dst = &b;
  for (int axis = 0; axis < 3; ++axis)
  {
    smooth.setArg(0, *src);
    smooth.setArg(1, *dst);
    smooth.setArg(2, w);
    smooth.setArg(3, radius);
    smooth.setArg(4, axis);
    smooth.setArg(5, pd);
    run(smooth, padRange);
    std::swap(src, dst);
  }

  cl::Kernel grad(program, "rs_gradient");
  grad.setArg(0, *src);
  grad.setArg(1, vol.gradN);
  grad.setArg(2, pd);
  grad.setArg(3, Float4(0.5 / vol.spacingK.x, 0.5 / vol.spacingK.y, 0.5 / vol.spacingK.z));
  run(grad, padRange);

  cl::Kernel med(program, "rs_medium_points");
  med.setArg(0, vol.sigmaS);
  med.setArg(1, vol.sigmaA);
  med.setArg(2, vol.gradN);
  med.setArg(3, medium);
  med.setArg(4, dims);
  med.setArg(5, vol.pad);
  med.setArg(6, 1e-6f);
  run(med, padRange);

  cl::Kernel dil(program, "rs_dilate");
  dil.setArg(0, medium);
  dil.setArg(1, vol.flag);
  dil.setArg(2, pd);
  run(dil, padRange);

  cl::Kernel cells(program, "rs_cell_occupancy");
  cells.setArg(0, vol.flag);
  cells.setArg(1, vol.cellOcc);
  cells.setArg(2, pd);
  run(cells, Range3(vol.cd[0], vol.cd[1], vol.cd[2]));

  cl::Kernel bricks(program, "rs_brick_occupancy");
  bricks.setArg(0, vol.cellOcc);
  bricks.setArg(1, vol.brickOcc);
  bricks.setArg(2, cdv);
  bricks.setArg(3, bdv);
  run(bricks, Range3(vol.bd[0], vol.bd[1], vol.bd[2]));

  q.finish();
  seconds = 0.0;
  for (const auto& e : events)
  {
    seconds += EventSeconds(e);
  }
  return vol;
}

//------------------------------------------------------------------------------
void LightTransport::Internals::March(Volume& vol, const RaySet& rays, double powerNorm,
  const TransportSettings& settings, std::uint64_t memoryLeft, cl::Buffer* accPhi, Lattice* lattice,
  const PlaneArgs* plane, int pathMax, std::vector<std::vector<glm::dvec3>>* paths,
  TransportResult& result, const ProgressCallback& progress, const ChunkCallback& chunk)
{
  const int k = settings.rayHistoryLength;
  const int maxPieces = MaxPieces(settings.stepSize);
  const int hcap = k + maxPieces + 1;
  const int maxSteps =
    static_cast<int>(std::min(1e9, 16.0 * (vol.pd[0] + vol.pd[1] + vol.pd[2]) / settings.stepSize));

  std::string options = this->BuildOptions(settings);
  options += " -DRS_K=" + std::to_string(k) + " -DRS_HCAP=" + std::to_string(hcap) +
    " -DRS_MAX_PIECES=" + std::to_string(maxPieces) +
    " -DRS_STEP=" + FloatLiteral(settings.stepSize) +
    " -DRS_ROULETTE=" + FloatLiteral(RouletteThreshold);
  cl::Program& program = this->Program("rsMarch.cl", rsMarchKernel, options);
  cl::Kernel march(program, "rs_march");
  cl::Kernel transfer(program, "rs_transfer");

  // Rays per batch: what fits in a quarter of the memory left, at most 2^20.
  const std::uint64_t perRay = RayBytes(hcap, pathMax);
  std::uint64_t batch = std::max<std::uint64_t>(256, memoryLeft / 4 / perRay);
  batch = std::min<std::uint64_t>(batch, std::uint64_t(1) << 20);
  batch = std::min<std::uint64_t>(batch, this->MaxAlloc / (static_cast<std::uint64_t>(hcap) * 32));
  batch = std::min<std::uint64_t>(batch, std::max<std::size_t>(rays.size(), 1));
  if (batch * perRay > memoryLeft)
  {
    throw Failure("out of device memory: no room left for the light rays");
  }

  const std::size_t B = static_cast<std::size_t>(batch);
  cl::Buffer bx = this->Alloc(B * 16), bv = this->Alloc(B * 16), bP = this->Alloc(B * 16);
  cl::Buffer bmeta = this->Alloc(B * 16);
  cl::Buffer tAbs = this->Alloc(B * 16), tSc = this->Alloc(B * 16), tEsc = this->Alloc(B * 16);
  cl::Buffer tEnt = this->Alloc(B * 16), tRou = this->Alloc(B * 16);
  cl::Buffer hist = this->Alloc(B * static_cast<std::size_t>(hcap) * 32);
  cl::Buffer count = this->Alloc(B * 4);
  cl::Buffer alive = this->Alloc(4);
  cl::Buffer path = this->Alloc(B * static_cast<std::size_t>(std::max(pathMax, 0)) * 16);
  cl::Buffer dummyAcc = this->Alloc(16);

  const cl_int4 dims = Int4(vol.dims[0], vol.dims[1], vol.dims[2]);
  const cl_float4 spacing = Float4(vol.spacingK.x, vol.spacingK.y, vol.spacingK.z);
  cl::CommandQueue& q = this->Queue;

  std::vector<cl_float4> hx(B), hv(B), hP(B), zero(B, Float4(0, 0, 0));
  std::vector<cl_uint4> hmeta(B);
  std::vector<cl_float4> rA(B), rS(B), rE(B), rN(B), rR(B);
  std::vector<cl_float4> hpath;

  const std::size_t total = rays.size();
  const std::size_t nBatches = (total + B - 1) / B;
  for (std::size_t b0 = 0, bi = 0; b0 < total; b0 += B, ++bi)
  {
    const std::size_t nb = std::min(B, total - b0);
    for (std::size_t i = 0; i < nb; ++i)
    {
      const glm::dvec3 x = (rays.origins[b0 + i] - vol.originPad) / vol.h;
      const glm::dvec3& d = rays.directions[b0 + i];
      const glm::dvec3 P = rays.powers[b0 + i] / powerNorm;
      hx[i] = Float4(x.x, x.y, x.z);
      hv[i] = Float4(d.x, d.y, d.z);
      hP[i] = Float4(P.x, P.y, P.z, std::max(P.x, std::max(P.y, P.z)));
      cl_uint4 meta;
      meta.s[0] = Hash32((settings.seed << 32) ^ (b0 + i));
      meta.s[1] = 0;  // alive
      meta.s[2] = 0;  // steps
      meta.s[3] = 2u; // RS_FLAG_INIT_V
      hmeta[i] = meta;
    }
    q.enqueueWriteBuffer(bx, CL_FALSE, 0, nb * 16, hx.data());
    q.enqueueWriteBuffer(bv, CL_FALSE, 0, nb * 16, hv.data());
    q.enqueueWriteBuffer(bP, CL_FALSE, 0, nb * 16, hP.data());
    q.enqueueWriteBuffer(bmeta, CL_FALSE, 0, nb * 16, hmeta.data());
    for (cl::Buffer* t : { &tAbs, &tSc, &tEsc, &tEnt, &tRou })
    {
      q.enqueueWriteBuffer(*t, CL_FALSE, 0, nb * 16, zero.data());
    }

    int a = 0;
    march.setArg(a++, bx);
    march.setArg(a++, bv);
    march.setArg(a++, bP);
    march.setArg(a++, bmeta);
    march.setArg(a++, tAbs);
    march.setArg(a++, tSc);
    march.setArg(a++, tEsc);
    march.setArg(a++, tEnt);
    march.setArg(a++, tRou);
    march.setArg(a++, hist);
    march.setArg(a++, count);
    march.setArg(a++, vol.sigmaS);
    march.setArg(a++, vol.sigmaA);
    march.setArg(a++, vol.gradN);
    march.setArg(a++, vol.flag);
    march.setArg(a++, vol.cellOcc);
    march.setArg(a++, vol.brickOcc);
    march.setArg(a++, alive);
    march.setArg(a++, path);
    march.setArg(a++, pathMax);
    march.setArg(a++, maxSteps);
    march.setArg(a++, static_cast<cl_int>(nb));
    march.setArg(a++, dims);
    march.setArg(a++, vol.pad);
    march.setArg(a++, spacing);
    const cl_float4 off = Float4(0, 0, 0, 0);
    march.setArg(a++, plane ? plane->acc : dummyAcc);
    march.setArg(a++, plane ? plane->o : off);
    march.setArg(a++, plane ? plane->n : off);
    march.setArg(a++, plane ? plane->u : off);
    march.setArg(a++, plane ? plane->v : off);
    march.setArg(a++, plane ? plane->map : Float4(0, 0, 1, 0));
    cl_int2 noDims;
    noDims.s[0] = noDims.s[1] = 0;
    march.setArg(a++, plane ? plane->dims : noDims);
    march.setArg(a++, static_cast<cl_float>(FixedScale));

    transfer.setArg(0, hist);
    transfer.setArg(1, count);
    transfer.setArg(2, accPhi ? *accPhi : dummyAcc);
    transfer.setArg(3, dummyAcc);
    transfer.setArg(4, static_cast<cl_int>(nb));
    transfer.setArg(5, static_cast<cl_float>(FixedScale));
    transfer.setArg(6, static_cast<cl_int>(lattice && lattice->active ? 1 : 0));

    const cl::NDRange rayRange(RoundUp(nb, 64));
    const cl::NDRange slotRange(RoundUp(nb * static_cast<std::size_t>(hcap), 256));
    cl_int nAlive = static_cast<cl_int>(nb);
    while (nAlive > 0)
    {
      const cl_int zeroCount = 0;
      q.enqueueFillBuffer(alive, zeroCount, 0, sizeof(cl_int));
      cl::Event em, et;
      q.enqueueNDRangeKernel(march, cl::NullRange, rayRange, cl::NullRange, nullptr, &em);
      if (accPhi)
      {
        std::vector<cl::Event> waits;
        transfer.setArg(3, lattice ? lattice->StageFor(result.chunks, waits) : dummyAcc);
        q.enqueueNDRangeKernel(
          transfer, cl::NullRange, slotRange, cl::NullRange, waits.empty() ? nullptr : &waits, &et);
        q.flush();
        if (lattice)
        {
          // Diffuse what this chunk deposited while the next chunk marches.
          lattice->AfterTransfer(result.chunks, et);
        }
      }
      q.enqueueReadBuffer(alive, CL_TRUE, 0, sizeof(cl_int), &nAlive);
      result.marchSeconds += EventSeconds(em);
      if (accPhi)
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

    // Tallies of the batch, summed in double in ray order (deterministic).
    q.enqueueReadBuffer(bP, CL_FALSE, 0, nb * 16, hP.data());
    q.enqueueReadBuffer(bmeta, CL_FALSE, 0, nb * 16, hmeta.data());
    q.enqueueReadBuffer(tAbs, CL_FALSE, 0, nb * 16, rA.data());
    q.enqueueReadBuffer(tSc, CL_FALSE, 0, nb * 16, rS.data());
    q.enqueueReadBuffer(tEsc, CL_FALSE, 0, nb * 16, rE.data());
    q.enqueueReadBuffer(tEnt, CL_FALSE, 0, nb * 16, rN.data());
    q.enqueueReadBuffer(tRou, CL_TRUE, 0, nb * 16, rR.data());
    auto add = [powerNorm](glm::dvec3& acc, const cl_float4& v)
    { acc += powerNorm * glm::dvec3(v.s[0], v.s[1], v.s[2]); };
    for (std::size_t i = 0; i < nb; ++i)
    {
      add(result.budget.absorbed, rA[i]);
      add(result.budget.scattered, rS[i]);
      add(result.budget.escaped, rE[i]);
      add(result.budget.entered, rN[i]);
      add(result.budget.rouletteNet, rR[i]);
      // Capped (or still alive) rays that entered the medium: still in flight.
      if ((hmeta[i].s[1] == 3u || hmeta[i].s[1] == 0u) && (hmeta[i].s[3] & 1u))
      {
        add(result.budget.inFlight, hP[i]);
      }
      result.steps += hmeta[i].s[2];
    }
    result.raysTraced += nb;

    if (paths && pathMax > 0)
    {
      hpath.resize(nb * static_cast<std::size_t>(pathMax));
      q.enqueueReadBuffer(path, CL_TRUE, 0, hpath.size() * 16, hpath.data());
      for (std::size_t i = 0; i < nb; ++i)
      {
        std::vector<glm::dvec3>& out = (*paths)[b0 + i];
        const unsigned n = std::min<unsigned>(hmeta[i].s[2], static_cast<unsigned>(pathMax));
        for (unsigned s = 0; s < n; ++s)
        {
          const cl_float4& p = hpath[i * pathMax + s];
          out.push_back(vol.originPad + vol.h * glm::dvec3(p.s[0], p.s[1], p.s[2]));
        }
      }
    }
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

namespace
{
std::string ValidateSettings(const TransportSettings& s)
{
  if (s.rayHistoryLength < 1 || s.rayHistoryLength > 4096)
  {
    return "RayHistoryLength must lie in [1, 4096]";
  }
  if (!(s.stepSize >= 0.01 && s.stepSize <= 4.0))
  {
    return "StepSize must lie in [0.01, 4] voxels";
  }
  if (!(s.gradientSmoothing >= 0.0 && s.gradientSmoothing <= 16.0))
  {
    return "GradientSmoothing must lie in [0, 16] voxels";
  }
  if (!(s.raysPerVoxel >= 0.01 && s.raysPerVoxel <= 4096.0))
  {
    return "RaysPerVoxel must lie in [0.01, 4096]";
  }
  if (s.blockSize < 2 || s.blockSize > 16)
  {
    return "BlockSize must lie in [2, 16]";
  }
  if (s.stepsPerLaunch < 1 || s.stepsPerLaunch > 1024)
  {
    return "StepsPerLaunch must lie in [1, 1024]";
  }
  if (!(s.convergenceThreshold >= 0.0 && s.convergenceThreshold <= 1.0))
  {
    return "ConvergenceThreshold must lie in [0, 1]";
  }
  if (s.maxIterations < 1)
  {
    return "MaxIterations must be at least 1";
  }
  return std::string();
}

std::string ValidateSettingsAndMaterial(const TransportSettings& s, const MaterialVolume& m)
{
  const std::string err = ValidateSettings(s);
  return err.empty() ? ValidateMaterial(m) : err;
}
}

//------------------------------------------------------------------------------
bool LightTransport::Run(const MaterialVolume& material, const std::vector<Light>& lights,
  const TransportSettings& settings, TransportResult& result, const ProgressCallback& progress,
  const ChunkCallback& chunk)
{
  const auto start = std::chrono::steady_clock::now();
  Internals& I = *this->Impl;
  I.Error.clear();
  result = TransportResult();
  try
  {
    std::string err = ValidateSettingsAndMaterial(settings, material);
    if (!err.empty())
    {
      throw Failure(err);
    }
    if (lights.empty())
    {
      throw Failure("there are no lights");
    }
    for (const auto& l : lights)
    {
      err = ValidateLight(l);
      if (!err.empty())
      {
        throw Failure(err);
      }
    }

    I.EnsureDevice(settings);
    result.deviceName = I.DeviceName;

    // Launch the rays (host, GLM) into the box padded by the smoothing margin.
    const auto raysStart = std::chrono::steady_clock::now();
    const Grid& g = material.grid;
    const int pad = Padding(settings.gradientSmoothing);
    Box box{ g.lower() - static_cast<double>(pad) * g.spacing,
      g.upper() + static_cast<double>(pad) * g.spacing };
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
    double powerNorm = 0.0;
    {
      glm::dvec3 sum(0.0);
      for (const auto& p : rays.powers)
      {
        sum += p;
      }
      powerNorm = std::max(sum.x, std::max(sum.y, sum.z));
    }
    result.raySetupSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - raysStart).count();
    if (!(powerNorm > 0.0))
    {
      throw Failure(rays.size() == 0
          ? "no light reaches the volume (check the lights' positions and directions)"
          : "the lights carry no power (color or intensity is zero)");
    }

    const std::size_t n = g.numberOfPoints();
    const std::uint64_t limit = I.MemoryLimit(settings);
    const int hcap = settings.rayHistoryLength + MaxPieces(settings.stepSize) + 1;
    // Reserve room for at least a small batch of rays when checking the volume.
    const std::uint64_t minRays = RayBytes(hcap, 0) * 256;
    const bool global = settings.lattice == TransportSettings::LatticeMode::Global;
    const std::uint64_t latticeBytes =
      Internals::Lattice::Bytes(g, settings.blockSize, global, settings.multipleScattering);
    Internals::Volume vol =
      I.Prepare(material, settings, minRays + latticeBytes, result.initSeconds);

    Internals::Lattice lattice;
    lattice.I = &I;
    lattice.Setup(vol, material, settings);
    cl::Buffer accPhi = I.Alloc(n * 24);
    I.Queue.enqueueFillBuffer(accPhi, cl_ulong(0), 0, n * 24);
    const std::uint64_t used = VolumeBytes(g, vol.pad) + latticeBytes;
    const std::uint64_t left = limit > used ? limit - used : 0;
    // Progress: marching first half when diffusing, the lattice the second.
    const double share = settings.multipleScattering ? 0.5 : 1.0;
    ProgressCallback marchProgress;
    if (progress)
    {
      marchProgress = [&progress, share](double p) { return progress(share * p); };
    }
    // Ground plane: the deposit map covers where the lights' rays can land.
    std::unique_ptr<Internals::PlaneArgs> planeArgs;
    if (settings.plane.enabled)
    {
      result.plane = PlaneMapGeometry(settings.plane, lights, box, g.voxelSize());
      if (result.plane.nu > 0)
      {
        planeArgs.reset(new Internals::PlaneArgs);
        const std::size_t texels = static_cast<std::size_t>(result.plane.nu) * result.plane.nv;
        planeArgs->acc = I.Alloc(texels * 24);
        I.Queue.enqueueFillBuffer(planeArgs->acc, cl_ulong(0), 0, texels * 24);
        const GroundPlane& gp = settings.plane;
        const glm::dvec3 o = (gp.origin - vol.originPad) / vol.h;
        const glm::dvec3 N = gp.unitNormal(), U = gp.axisU(), V = gp.axisV();
        const glm::dvec3 rel = result.plane.origin - gp.origin;
        planeArgs->o = Float4(o.x, o.y, o.z, 1.0);
        planeArgs->n = Float4(N.x, N.y, N.z);
        planeArgs->u = Float4(U.x, U.y, U.z);
        planeArgs->v = Float4(V.x, V.y, V.z);
        planeArgs->map = Float4(
          glm::dot(rel, U) / vol.h, glm::dot(rel, V) / vol.h, result.plane.texel / vol.h, 0.0);
        planeArgs->dims.s[0] = result.plane.nu;
        planeArgs->dims.s[1] = result.plane.nv;
      }
    }
    I.March(vol, rays, powerNorm, settings, left, &accPhi, &lattice, planeArgs.get(), 0, nullptr,
      result, marchProgress, chunk);
    if (planeArgs)
    {
      const std::size_t texels = static_cast<std::size_t>(result.plane.nu) * result.plane.nv;
      std::vector<cl_ulong> acc(3 * texels);
      I.Queue.enqueueReadBuffer(planeArgs->acc, CL_TRUE, 0, texels * 24, acc.data());
      result.plane.irradiance.resize(3 * texels);
      const double toPower = powerNorm / FixedScale;
      const double area = result.plane.texel * result.plane.texel;
      for (std::size_t t = 0; t < texels; ++t)
      {
        for (int c = 0; c < 3; ++c)
        {
          const double P = static_cast<double>(acc[3 * t + c]) * toPower;
          result.plane.deposited[c] += P;
          result.plane.irradiance[3 * t + c] = static_cast<float>(P / area);
        }
      }
    }

    std::vector<cl_ulong> phi(3 * n);
    I.Queue.enqueueReadBuffer(accPhi, CL_TRUE, 0, n * 24, phi.data());

    if (lattice.active)
    {
      // Whatever is still staged (all of it when Sequential), then diffuse to convergence.
      lattice.Inject(0, {});
      lattice.Inject(1, {});
      lattice.Converge(settings, result.budget.scattered, result.lattice, progress);
      lattice.Finish(g, powerNorm, result);
    }
    else
    {
      result.scatteredIrradiance.assign(3 * n, 0.0f);
    }

    if (settings.materialVersion != 0)
    {
      I.Cached.reset(new Internals::Volume(vol));
      I.CachedSignature = VolumeSignature(material, settings, I.DeviceKey);
    }

    // Fluence = power-weighted path / voxel volume (dual cells, clipped to the bounds).
    result.directIrradiance.resize(3 * n);
    const double toPath = powerNorm * g.voxelSize() / FixedScale;
    std::size_t i = 0;
    for (int z = 0; z < g.dims[2]; ++z)
    {
      for (int y = 0; y < g.dims[1]; ++y)
      {
        for (int x = 0; x < g.dims[0]; ++x, ++i)
        {
          const double volume = VoxelVolume(g, x, y, z);
          for (int c = 0; c < 3; ++c)
          {
            result.directIrradiance[3 * i + c] =
              static_cast<float>(static_cast<double>(phi[3 * i + c]) * toPath / volume);
          }
        }
      }
    }
  }
  catch (const Failure& f)
  {
    I.Error = f.what();
  }
  catch (const cl::Error& e)
  {
    I.Error = Internals::Describe(e);
  }
  catch (const std::bad_alloc&)
  {
    I.Error = "out of host memory";
  }
  if (!I.Error.empty())
  {
    I.Recover();
    result = TransportResult();
    return false;
  }
  result.totalSeconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return true;
}

//------------------------------------------------------------------------------
bool LightTransport::RunLattice(const MaterialVolume& material, const std::vector<float>& source,
  const TransportSettings& settings, TransportResult& result)
{
  Internals& I = *this->Impl;
  I.Error.clear();
  result = TransportResult();
  try
  {
    std::string err = ValidateSettingsAndMaterial(settings, material);
    const std::size_t n = material.grid.numberOfPoints();
    if (err.empty() && source.size() != 3 * n)
    {
      err = "the lattice source must hold 3 values per point";
    }
    glm::dvec3 total(0.0);
    for (std::size_t i = 0; err.empty() && i < source.size(); ++i)
    {
      if (!std::isfinite(source[i]) || source[i] < 0.0f)
      {
        err = "the lattice source must be finite and non-negative";
      }
      total[i % 3] += source[i];
    }
    if (!err.empty())
    {
      throw Failure(err);
    }
    const double powerNorm = std::max(total.x, std::max(total.y, total.z));
    if (!(powerNorm > 0.0))
    {
      throw Failure("the lattice source is zero");
    }
    I.EnsureDevice(settings);
    result.deviceName = I.DeviceName;
    TransportSettings s = settings;
    s.multipleScattering = true;
    const bool global = s.lattice == TransportSettings::LatticeMode::Global;
    Internals::Volume vol = I.Prepare(material, s,
      Internals::Lattice::Bytes(material.grid, s.blockSize, global, true), result.initSeconds);
    Internals::Lattice lattice;
    lattice.I = &I;
    lattice.Setup(vol, material, s);
    std::vector<cl_ulong> staged(3 * n);
    for (std::size_t i = 0; i < 3 * n; ++i)
    {
      staged[i] = static_cast<cl_ulong>(std::llround(source[i] / powerNorm * FixedScale));
    }
    I.Queue.enqueueWriteBuffer(lattice.stage[0], CL_TRUE, 0, 3 * n * 8, staged.data());
    lattice.Inject(0, {});
    lattice.Converge(s, total, result.lattice, {});
    lattice.Finish(material.grid, powerNorm, result);
  }
  catch (const Failure& f)
  {
    I.Error = f.what();
  }
  catch (const cl::Error& e)
  {
    I.Error = std::string("OpenCL call ") + e.what() + " failed: " + ClErrorName(e.err());
  }
  return I.Error.empty();
}

//------------------------------------------------------------------------------
bool LightTransport::TracePaths(const MaterialVolume& material,
  const std::vector<glm::dvec3>& origins, const std::vector<glm::dvec3>& directions,
  const TransportSettings& settings, int maxSteps, std::vector<std::vector<glm::dvec3>>& paths)
{
  Internals& I = *this->Impl;
  I.Error.clear();
  paths.assign(origins.size(), {});
  try
  {
    std::string err = ValidateSettingsAndMaterial(settings, material);
    if (!err.empty())
    {
      throw Failure(err);
    }
    I.EnsureDevice(settings);
    TransportResult result;
    Internals::Volume vol = I.Prepare(material, settings, 0, result.initSeconds);
    RaySet rays;
    rays.origins = origins;
    for (const auto& d : directions)
    {
      rays.directions.push_back(glm::normalize(d));
      rays.powers.emplace_back(1.0);
    }
    const std::uint64_t limit = I.MemoryLimit(settings);
    const std::uint64_t used = VolumeBytes(material.grid, vol.pad);
    I.March(vol, rays, 1.0, settings, limit > used ? limit - used : 0, nullptr, nullptr, nullptr,
      maxSteps, &paths, result, {}, {});
  }
  catch (const Failure& f)
  {
    I.Error = f.what();
  }
  catch (const cl::Error& e)
  {
    I.Error = std::string("OpenCL call ") + e.what() + " failed: " + ClErrorName(e.err());
  }
  return I.Error.empty();
}

//------------------------------------------------------------------------------
bool LightTransport::Render(const MaterialVolume& material, const std::vector<float>& irradiance,
  const std::vector<Light>& lights, const PlaneIrradiance& plane, const TransportSettings& settings,
  const ViewSettings& view, ViewResult& result, const ProgressCallback& progress)
{
  const auto start = std::chrono::steady_clock::now();
  Internals& I = *this->Impl;
  I.Error.clear();
  result = ViewResult();
  try
  {
    std::string err = ValidateSettingsAndMaterial(settings, material);
    if (err.empty())
    {
      err = ValidateView(view);
    }
    for (std::size_t l = 0; err.empty() && l < lights.size(); ++l)
    {
      err = ValidateLight(lights[l]);
    }
    const Grid& g = material.grid;
    const std::size_t n = g.numberOfPoints();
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
    I.EnsureDevice(settings);
    cl::CommandQueue& q = I.Queue;

    // The prepared volume: reused when the material is the one of the last run.
    const std::string signature = VolumeSignature(material, settings, I.DeviceKey);
    Internals::Volume vol;
    if (settings.materialVersion != 0 && I.Cached && I.CachedSignature == signature)
    {
      vol = *I.Cached;
    }
    else
    {
      double initSeconds = 0.0;
      vol = I.Prepare(material, settings, 32 * n, initSeconds);
      if (settings.materialVersion != 0)
      {
        I.Cached.reset(new Internals::Volume(vol));
        I.CachedSignature = signature;
      }
    }

    // sigma_t and the in-scattering source S = sigma_s phi / (4 pi n^2), per h.
    const double h = vol.h;
    std::vector<cl_float4> st(n), src(n);
    for (std::size_t i = 0; i < n; ++i)
    {
      const double ni = material.n ? material.n[i] : 1.0;
      const double k = h / (4.0 * 3.14159265358979323846 * ni * ni);
      st[i] = Float4(h * (material.sigma_s[3 * i] + material.sigma_a[3 * i]),
        h * (material.sigma_s[3 * i + 1] + material.sigma_a[3 * i + 1]),
        h * (material.sigma_s[3 * i + 2] + material.sigma_a[3 * i + 2]));
      src[i] = Float4(k * material.sigma_s[3 * i] * irradiance[3 * i],
        k * material.sigma_s[3 * i + 1] * irradiance[3 * i + 1],
        k * material.sigma_s[3 * i + 2] * irradiance[3 * i + 2]);
    }
    const int W = view.camera.width, H = view.camera.height;
    const std::size_t pixels = static_cast<std::size_t>(W) * H;
    const std::uint64_t need = n * 32 + pixels * (view.exitDirections ? 52 : 36) + texels * 16;
    const std::uint64_t limit = I.MemoryLimit(settings);
    const std::uint64_t used = VolumeBytes(g, vol.pad);
    if (used + need > limit)
    {
      std::ostringstream os;
      os << "out of device memory: the view pass needs " << (used + need) / 1048576.0 << " MiB on "
         << I.DeviceName << ", which offers " << limit / 1048576.0 << " MiB";
      throw Failure(os.str());
    }
    cl::Buffer bSt = I.Alloc(n * 16, CL_MEM_READ_ONLY), bSrc = I.Alloc(n * 16, CL_MEM_READ_ONLY);
    q.enqueueWriteBuffer(bSt, CL_FALSE, 0, n * 16, st.data());
    q.enqueueWriteBuffer(bSrc, CL_FALSE, 0, n * 16, src.data());

    // Camera, plane, environment and lights in kernel units (h, from the padded origin).
    auto K = [&](const glm::dvec3& p) { return (p - vol.originPad) / h; };
    const Camera& cam = view.camera;
    const glm::dvec3 f = glm::normalize(cam.focalPoint - cam.position);
    const glm::dvec3 r = glm::normalize(glm::cross(f, cam.viewUp));
    const glm::dvec3 u = glm::cross(r, f);
    std::vector<cl_float4> P(13 + 4 * lights.size(), Float4(0, 0, 0, 0));
    const glm::dvec3 cp = K(cam.position);
    P[0] = Float4(cp.x, cp.y, cp.z, cam.parallelProjection ? 1.0 : 0.0);
    P[1] = Float4(f.x, f.y, f.z, std::tan(0.5 * cam.viewAngle * 3.14159265358979323846 / 180.0));
    P[2] = Float4(r.x, r.y, r.z, cam.parallelScale / h);
    P[3] = Float4(u.x, u.y, u.z, static_cast<double>(W) / H);
    const GroundPlane& gp = view.plane;
    if (gp.enabled)
    {
      const glm::dvec3 o = K(gp.origin), N = gp.unitNormal(), U = gp.axisU(), V = gp.axisV();
      P[4] = Float4(o.x, o.y, o.z, 1.0);
      P[5] = Float4(N.x, N.y, N.z, gp.checkerboard ? 1.0 : 0.0);
      P[6] = Float4(U.x, U.y, U.z, gp.checkerSize / h);
      P[7] = Float4(V.x, V.y, V.z, gp.checkerDarkFactor);
      P[8] = Float4(gp.albedo.x, gp.albedo.y, gp.albedo.z);
      const glm::dvec3 rel = plane.origin - gp.origin;
      P[9] = Float4(glm::dot(rel, U) / h, glm::dot(rel, V) / h, plane.texel / h, h);
    }
    else
    {
      P[9] = Float4(0, 0, 1, h);
    }
    const EnvironmentMap* env =
      view.environment && !view.environment->empty() ? view.environment : nullptr;
    if (env)
    {
      const glm::dvec3 eu = glm::normalize(env->up);
      const glm::dvec3 er = glm::normalize(env->right - glm::dot(env->right, eu) * eu);
      const glm::dvec3 ef = glm::cross(eu, er);
      P[10] = Float4(eu.x, eu.y, eu.z, 1.0);
      P[11] = Float4(er.x, er.y, er.z);
      P[12] = Float4(ef.x, ef.y, ef.z);
    }
    for (std::size_t l = 0; l < lights.size(); ++l)
    {
      const Light& L = lights[l];
      const double type =
        L.type == Light::Type::Directional ? 0.0 : (L.type == Light::Type::Point ? 1.0 : 2.0);
      const glm::dvec3 pos = K(L.position);
      const glm::dvec3 dir = glm::length(L.focalPoint - L.position) > 0.0
        ? glm::normalize(L.focalPoint - L.position)
        : glm::dvec3(0.0, 0.0, -1.0);
      const glm::dvec3 E = L.strength();
      P[13 + 4 * l] = Float4(type, std::cos(L.coneAngle * 3.14159265358979323846 / 180.0), 0, 0);
      P[14 + 4 * l] = Float4(pos.x, pos.y, pos.z);
      P[15 + 4 * l] = Float4(dir.x, dir.y, dir.z);
      P[16 + 4 * l] = Float4(E.x, E.y, E.z);
    }
    cl::Buffer bP = I.Alloc(P.size() * 16, CL_MEM_READ_ONLY);
    q.enqueueWriteBuffer(bP, CL_FALSE, 0, P.size() * 16, P.data());

    std::vector<cl_float4> planeE(std::max<std::size_t>(texels, 1), Float4(0, 0, 0));
    for (std::size_t t = 0; gp.enabled && t < texels; ++t)
    {
      planeE[t] =
        Float4(plane.irradiance[3 * t], plane.irradiance[3 * t + 1], plane.irradiance[3 * t + 2]);
    }
    cl::Buffer bPlane = I.Alloc(planeE.size() * 16, CL_MEM_READ_ONLY);
    q.enqueueWriteBuffer(bPlane, CL_FALSE, 0, planeE.size() * 16, planeE.data());
    const std::size_t envPixels = env ? static_cast<std::size_t>(env->width) * env->height : 1;
    std::vector<cl_float4> envData(envPixels, Float4(0, 0, 0));
    for (std::size_t t = 0; env && t < envPixels; ++t)
    {
      envData[t] = Float4(env->radiance[3 * t], env->radiance[3 * t + 1], env->radiance[3 * t + 2]);
    }
    cl::Buffer bEnv = I.Alloc(envPixels * 16, CL_MEM_READ_ONLY);
    q.enqueueWriteBuffer(bEnv, CL_FALSE, 0, envPixels * 16, envData.data());

    cl::Buffer bRad = I.Alloc(pixels * 16), bT = I.Alloc(pixels * 16);
    cl::Buffer bExit = I.Alloc(view.exitDirections ? pixels * 16 : 16);
    cl::Buffer bSteps = I.Alloc(pixels * 4);

    std::string options = I.BuildOptions(settings);
    const int k = settings.rayHistoryLength;
    const int maxPieces = MaxPieces(settings.stepSize);
    options += " -DRS_K=" + std::to_string(k) + " -DRS_HCAP=" + std::to_string(k + maxPieces + 1) +
      " -DRS_MAX_PIECES=" + std::to_string(maxPieces) +
      " -DRS_STEP=" + FloatLiteral(settings.stepSize) +
      " -DRS_ROULETTE=" + FloatLiteral(RouletteThreshold);
    cl::Program& program = I.Program("rsMarch.cl", rsMarchKernel, options);
    cl::Kernel kv(program, "rs_view");
    if (gp.enabled && texels > 0)
    {
      // The unobstructed light, blurred like the deposits, into the map.
      cl::Kernel kd(program, "rs_plane_direct_map");
      cl_int4 mapCounts = Int4(plane.nu, plane.nv, static_cast<int>(lights.size()));
      kd.setArg(0, bPlane);
      kd.setArg(1, bP);
      kd.setArg(2, mapCounts);
      kd.setArg(3, Int4(vol.dims[0], vol.dims[1], vol.dims[2]));
      kd.setArg(4, vol.pad);
      kd.setArg(5, Float4(vol.spacingK.x, vol.spacingK.y, vol.spacingK.z));
      cl::Event e;
      q.enqueueNDRangeKernel(kd, cl::NullRange,
        cl::NDRange(RoundUp(static_cast<std::size_t>(plane.nu), 8),
          RoundUp(static_cast<std::size_t>(plane.nv), 8)),
        cl::NDRange(8, 8), nullptr, &e);
      e.wait();
      result.seconds += EventSeconds(e);
    }
    const int maxSteps = static_cast<int>(
      std::min(1e9, 16.0 * (vol.pd[0] + vol.pd[1] + vol.pd[2]) / settings.stepSize));
    cl_int4 image = Int4(W, H, cam.samplesPerPixel);
    image.s[3] = static_cast<cl_int>(Hash32(settings.seed));
    cl_int4 counts =
      Int4(gp.enabled ? plane.nu : 0, gp.enabled ? plane.nv : 0, static_cast<int>(lights.size()));
    counts.s[3] = maxSteps;
    cl_int2 envDims;
    envDims.s[0] = env ? env->width : 1;
    envDims.s[1] = env ? env->height : 1;
    int a = 0;
    kv.setArg(a++, vol.gradN);
    kv.setArg(a++, bSt);
    kv.setArg(a++, bSrc);
    kv.setArg(a++, vol.cellOcc);
    kv.setArg(a++, vol.brickOcc);
    kv.setArg(a++, bPlane);
    kv.setArg(a++, bEnv);
    kv.setArg(a++, bP);
    kv.setArg(a++, bRad);
    kv.setArg(a++, bT);
    kv.setArg(a++, bExit);
    kv.setArg(a++, bSteps);
    kv.setArg(a++, Int4(vol.dims[0], vol.dims[1], vol.dims[2]));
    kv.setArg(a++, vol.pad);
    kv.setArg(a++, Float4(vol.spacingK.x, vol.spacingK.y, vol.spacingK.z));
    kv.setArg(a++, image);
    kv.setArg(a++, counts);
    kv.setArg(a++, envDims);
    const int rowArg = a;
    // Bands of rows, so that progress is reported and an abort stops promptly.
    const int rows = std::max(1, std::min(H, static_cast<int>(65536 / std::max(W, 1))));
    for (int row0 = 0; row0 < H; row0 += rows)
    {
      kv.setArg(rowArg, row0);
      kv.setArg(rowArg + 1, rows);
      kv.setArg(rowArg + 2, static_cast<cl_int>(view.exitDirections ? 1 : 0));
      cl::Event e;
      q.enqueueNDRangeKernel(kv, cl::NullRange,
        cl::NDRange(RoundUp(static_cast<std::size_t>(W), 8),
          RoundUp(static_cast<std::size_t>(std::min(rows, H - row0)), 8)),
        cl::NDRange(8, 8), nullptr, &e);
      e.wait();
      result.seconds += EventSeconds(e);
      if (progress && !progress(std::min(1.0, static_cast<double>(row0 + rows) / H)))
      {
        throw Failure("aborted");
      }
    }
    std::vector<cl_float4> rad(pixels), tr(pixels), ex(view.exitDirections ? pixels : 0);
    std::vector<cl_uint> steps(pixels);
    q.enqueueReadBuffer(bRad, CL_FALSE, 0, pixels * 16, rad.data());
    q.enqueueReadBuffer(bT, CL_FALSE, 0, pixels * 16, tr.data());
    if (view.exitDirections)
    {
      q.enqueueReadBuffer(bExit, CL_FALSE, 0, pixels * 16, ex.data());
    }
    q.enqueueReadBuffer(bSteps, CL_TRUE, 0, pixels * 4, steps.data());
    result.radiance.resize(3 * pixels);
    result.transmittance.resize(3 * pixels);
    result.exitDirection.resize(view.exitDirections ? 3 * pixels : 0);
    for (std::size_t p = 0; p < pixels; ++p)
    {
      for (int c = 0; c < 3; ++c)
      {
        result.radiance[3 * p + c] = rad[p].s[c];
        result.transmittance[3 * p + c] = tr[p].s[c];
        if (view.exitDirections)
        {
          result.exitDirection[3 * p + c] = ex[p].s[c];
        }
      }
      result.steps += steps[p];
    }
  }
  catch (const Failure& f)
  {
    I.Error = f.what();
  }
  catch (const cl::Error& e)
  {
    I.Error = Internals::Describe(e);
  }
  catch (const std::bad_alloc&)
  {
    I.Error = "out of host memory";
  }
  if (!I.Error.empty())
  {
    I.Recover();
    result = ViewResult();
    return false;
  }
  result.totalSeconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return true;
}

}
