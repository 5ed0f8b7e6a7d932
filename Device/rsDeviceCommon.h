/**
 * @file rsDeviceCommon.h
 * @brief Constants and small helpers shared by the passes (device layer, internal).
 */
#ifndef rsDeviceCommon_h
#define rsDeviceCommon_h

#include "rsCLBuffer.h"
#include "rsScene.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>

namespace rs
{
namespace device
{

// Russian roulette starts below this fraction of a ray's initial power.
constexpr double RouletteThreshold = 1e-4;
// Cells per brick edge for empty-space skipping.
constexpr int BrickSize = 4;
// Fixed-point units per unit of normalised power times h (see rsMarch.cl, rs_add_fixed).
constexpr double FixedScale = 72057594037927936.0; // 2^56
// Fixed-point units per unit of sqrt(normalised power) of the plane map's
// fourth channel (rsMarch.cl RS_ROOT_SCALE): 2^48, so that 10^8 hits of the
// whole power cannot overflow.
constexpr double RootScale = 281474976710656.0;

inline std::size_t RoundUp(std::size_t n, std::size_t m)
{
  return (n + m - 1) / m * m;
}

// Every kernel is launched with an explicit work-group size and a global
// size rounded up to it (the kernels bounds-check). Left to the driver, the
// size can follow the global size, and a driver that compiles a variant per
// work-group size (PoCL does) compiles again whenever a ray count or a grid
// changes.
// Work-group of the 1-D kernels without local memory.
constexpr std::size_t LinearLocal = 64;
// Work-group of the 3-D grid kernels without local memory: rows of 64 points
// along x. A CPU device runs a group's work items one after another, so a
// row streams through each plane of the grid rather than jumping to the next
// row every few points (Documentation/performance.md); on a GPU a row is
// coalesced.
constexpr std::size_t GridLocal[3] = { 64, 1, 1 };

inline cl::NDRange LinearRange(std::size_t n)
{
  return cl::NDRange(RoundUp(n, LinearLocal));
}

/** The range of a grid kernel over x * y * z points, rounded up to GridLocal. */
inline cl::NDRange GridRange(int x, int y, int z)
{
  return cl::NDRange(RoundUp(static_cast<std::size_t>(x), GridLocal[0]),
    RoundUp(static_cast<std::size_t>(y), GridLocal[1]),
    RoundUp(static_cast<std::size_t>(z), GridLocal[2]));
}

inline cl::NDRange GridWorkGroup()
{
  return cl::NDRange(GridLocal[0], GridLocal[1], GridLocal[2]);
}

inline cl_int4 Int4(int x, int y, int z, int w = 0)
{
  cl_int4 v;
  v.s[0] = x;
  v.s[1] = y;
  v.s[2] = z;
  v.s[3] = w;
  return v;
}

inline cl_float4 Float4(double x, double y, double z, double w = 0.0)
{
  cl_float4 v;
  v.s[0] = static_cast<float>(x);
  v.s[1] = static_cast<float>(y);
  v.s[2] = static_cast<float>(z);
  v.s[3] = static_cast<float>(w);
  return v;
}

inline glm::dvec3 Vec3(const cl_float4& v)
{
  return glm::dvec3(v.s[0], v.s[1], v.s[2]);
}

/** A float literal for a build option that reproduces the float exactly. */
inline std::string FloatLiteral(double v)
{
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.9ef", v);
  return buf;
}

/** A non-zero 32-bit seed from a 64-bit value (SplitMix64 finaliser). */
inline std::uint32_t Hash32(std::uint64_t x)
{
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  x ^= x >> 31;
  const auto v = static_cast<std::uint32_t>(x);
  return v ? v : 1u;
}

/** Volume of the dual cell of point (x, y, z), clipped to the points' bounds. */
inline double DualCellVolume(const Grid& g, int x, int y, int z)
{
  const int p[3] = { x, y, z };
  double v = 1.0;
  for (int a = 0; a < 3; ++a)
  {
    v *= g.spacing[a] * ((p[a] == 0 || p[a] == g.dims[a] - 1) ? 0.5 : 1.0);
  }
  return v;
}

/** Straight pieces a ray step of `stepSize` voxels can be cut into by grid planes. */
inline int MaxPieces(double stepSize)
{
  return 3 * (static_cast<int>(std::floor(2.0 * stepSize)) + 1) + 1;
}

}
}

#endif
