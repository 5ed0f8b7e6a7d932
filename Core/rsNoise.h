/**
 * @file rsNoise.h
 * @brief Seeded 3D gradient (Perlin) noise and its fractal sum, for heterogeneous densities.
 *
 * Pure C++ with GLM, header only. GradientNoise() is Perlin's improved noise
 * (quintic fade, 12 edge gradients) whose lattice gradients come from an
 * integer hash of the cell corner and the seed instead of a permutation
 * table, so every seed gives an independent, deterministic field of period
 * 2^32 cells. Its value is 0 on every lattice point and lies in about
 * [-1, 1]. FractalNoise() sums `octaves` such fields (lacunarity 2, gain 0.5)
 * and divides by the sum of the amplitudes, so it stays in [-1, 1] (clamped)
 * with mean about 0 for any octave count.
 */
#ifndef rsNoise_h
#define rsNoise_h

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace rs
{

/** An integer hash (a 32-bit finalizer) of a lattice corner and a seed. */
inline std::uint32_t NoiseHash(std::int64_t x, std::int64_t y, std::int64_t z, std::uint32_t seed)
{
  std::uint32_t h = seed * 0x9E3779B9u;
  for (std::int64_t v : { x, y, z })
  {
    h ^= static_cast<std::uint32_t>(v) + 0x7F4A7C15u + (h << 6) + (h >> 2);
    h ^= h >> 16;
    h *= 0x85EBCA6Bu;
    h ^= h >> 13;
    h *= 0xC2B2AE35u;
    h ^= h >> 16;
  }
  return h;
}

/** Dot product of one of the 12 cube-edge gradients (chosen by `hash`) with d. */
inline double NoiseGradient(std::uint32_t hash, const glm::dvec3& d)
{
  switch (hash % 12u)
  {
    case 0:
      return d.x + d.y;
    case 1:
      return -d.x + d.y;
    case 2:
      return d.x - d.y;
    case 3:
      return -d.x - d.y;
    case 4:
      return d.x + d.z;
    case 5:
      return -d.x + d.z;
    case 6:
      return d.x - d.z;
    case 7:
      return -d.x - d.z;
    case 8:
      return d.y + d.z;
    case 9:
      return -d.y + d.z;
    case 10:
      return d.y - d.z;
    default:
      return -d.y - d.z;
  }
}

/** Perlin gradient noise at p (lattice spacing 1), in about [-1, 1]. */
inline double GradientNoise(const glm::dvec3& p, std::uint32_t seed)
{
  const glm::dvec3 cell = glm::floor(p);
  const glm::dvec3 f = p - cell;
  const glm::dvec3 u = f * f * f * (f * (f * 6.0 - 15.0) + 10.0); // quintic fade
  const auto ix = static_cast<std::int64_t>(cell.x);
  const auto iy = static_cast<std::int64_t>(cell.y);
  const auto iz = static_cast<std::int64_t>(cell.z);
  double corner[8];
  for (int c = 0; c < 8; ++c)
  {
    const int dx = c & 1, dy = (c >> 1) & 1, dz = (c >> 2) & 1;
    corner[c] =
      NoiseGradient(NoiseHash(ix + dx, iy + dy, iz + dz, seed), f - glm::dvec3(dx, dy, dz));
  }
  const double x00 = corner[0] + u.x * (corner[1] - corner[0]);
  const double x10 = corner[2] + u.x * (corner[3] - corner[2]);
  const double x01 = corner[4] + u.x * (corner[5] - corner[4]);
  const double x11 = corner[6] + u.x * (corner[7] - corner[6]);
  const double y0 = x00 + u.y * (x10 - x00);
  const double y1 = x01 + u.y * (x11 - x01);
  return y0 + u.z * (y1 - y0);
}

/**
 * Fractal sum of `octaves` (at least 1) gradient noises at p, lacunarity 2
 * and gain 0.5, normalised by the sum of the amplitudes and clamped to
 * [-1, 1]. Each octave uses its own seed (derived from `seed`).
 */
inline double FractalNoise(const glm::dvec3& p, int octaves, std::uint32_t seed)
{
  octaves = std::max(1, octaves);
  double sum = 0.0, amplitude = 1.0, norm = 0.0, frequency = 1.0;
  for (int o = 0; o < octaves; ++o)
  {
    sum += amplitude * GradientNoise(p * frequency, seed + 0x632BE5ABu * static_cast<unsigned>(o));
    norm += amplitude;
    amplitude *= 0.5;
    frequency *= 2.0;
  }
  return std::clamp(sum / norm, -1.0, 1.0);
}

}

#endif
