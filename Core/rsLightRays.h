/**
 * @file rsLightRays.h
 * @brief Launching light rays from directional, point and spot lights (paper Sec. III-A).
 *
 * Pure C++ with GLM. Rays are generated for a box (the material grid's bounds
 * grown by the index-smoothing margin), stratified and jittered:
 *  - directional: one ray per cell of a lattice across the beam whose cells
 *    have the area h^2 / raysPerVoxel (h the voxel size); each carries E times
 *    its cell area. The lattice is aligned with the voxel faces, so that at
 *    normal incidence every voxel column gets the same number of rays.
 *  - point and spot: one ray per texel of a cube map around the light whose
 *    resolution keeps raysPerVoxel rays per voxel face at the far side of the
 *    box; a ray jittered uniformly in its texel carries I times the solid angle
 *    density of the cube map at that direction times the texel area, which is
 *    unbiased. Spots keep the directions inside their cone (hard edge).
 * Only rays that hit the box are kept, each starting where it enters the box
 * (or at the light, when the light is inside it).
 */
#ifndef rsLightRays_h
#define rsLightRays_h

#include "rsScene.h"

#include <cstdint>

namespace rs
{

/** An axis-aligned box. */
struct Box
{
  glm::dvec3 lo{ 0.0 };
  glm::dvec3 hi{ 0.0 };
  bool contains(const glm::dvec3& p) const;
  /** Entry and exit parameters of the line o + t d, or false when it misses. */
  bool intersect(const glm::dvec3& o, const glm::dvec3& d, double& t0, double& t1) const;
};

/**
 * Rays of one light into `box`. `h` is the voxel size, `raysPerVoxel` the ray
 * density across the beam per voxel face area. Deterministic for a given seed.
 */
RaySet GenerateLightRays(
  const Light& light, const Box& box, double h, double raysPerVoxel, std::uint64_t seed);

/**
 * Upper bound of the number of rays GenerateLightRays would launch (the
 * lattice cells or cube-map texels it visits), without generating them.
 */
double EstimateLightRays(const Light& light, const Box& box, double h, double raysPerVoxel);

/** Exact solid angle of the cube-map patch [s0, s1] x [t0, t1] of a unit cube face. */
double CubeFaceSolidAngle(double s0, double t0, double s1, double t1);

}

#endif
