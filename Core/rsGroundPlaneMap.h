/**
 * @file rsGroundPlaneMap.h
 * @brief Where the ground plane's deposit map lies (pure geometry).
 */
#ifndef rsGroundPlaneMap_h
#define rsGroundPlaneMap_h

#include "rsLightRays.h"
#include "rsView.h"

#include <vector>

namespace rs
{

/**
 * The ground plane's signed height (world units, along its unit normal) above
 * the grid point (x, y, z), a linear function of the indices. A point on or
 * behind an enabled plane is vacuum for the multiple-scattering lattice and
 * the escape rays: light and camera rays stop at the plane, so the medium
 * behind it is neither lit nor seen, and diffuse light that reaches the plane
 * lands on it.
 */
struct GridPlaneHeight
{
  bool enabled = false;
  glm::dvec3 perIndex{ 0.0 }; // height change per grid index along x, y, z
  double atOrigin = 0.0;      // height of the grid's point (0, 0, 0)

  GridPlaneHeight() = default;
  GridPlaneHeight(const GroundPlane& plane, const Grid& grid);
  double operator()(int x, int y, int z) const
  {
    return this->perIndex.x * x + this->perIndex.y * y + this->perIndex.z * z + this->atOrigin;
  }
  bool Behind(int x, int y, int z) const { return this->enabled && !((*this)(x, y, z) > 0.0); }
};

/**
 * The ground plane's deposit map: a rectangle on the plane covering where the
 * rays of `lights` through `box` land (the box corners projected along the
 * light rays, and orthogonally), grown by a quarter of its size for light
 * refracted outwards, limited to 4 box diagonals around the box's foot, with
 * texels of the voxel size h (coarser when it would exceed 1024 per side).
 * Empty (nu = 0) when no light ray can reach the plane's front.
 */
PlaneIrradiance PlaneMapGeometry(
  const GroundPlane& plane, const std::vector<Light>& lights, const Box& box, double h);

/**
 * Irradiance of the plane at its point p from the lights whose straight path
 * to p misses `box` (W / world unit^2): what reaches the floor unobstructed.
 */
glm::dvec3 UnobstructedIrradiance(
  const GroundPlane& plane, const std::vector<Light>& lights, const Box& box, const glm::dvec3& p);

/**
 * The light the floor reflects back towards the medium: from each texel of
 * `map` with irradiance E (`irradiance`, 3 per texel, W / unit^2), the power
 * albedo E texel^2 (the plane's uniform albedo; the checkerboard is a view
 * setting), as `raysPerTexel` rays from jittered points of the texel with a
 * cosine (Lambertian) distribution about the normal. Only rays that hit `box`
 * are kept, each starting where it enters the box. Deterministic for a seed.
 */
RaySet GenerateFloorRays(const GroundPlane& plane, const PlaneIrradiance& map,
  const std::vector<double>& irradiance, const Box& box, int raysPerTexel, std::uint64_t seed);

/**
 * GenerateFloorRays for the floor around `map`, out to three box diagonals
 * beyond it, where only the unobstructed light arrives: texels of 4 map
 * texels, each lit by UnobstructedIrradiance at its centre.
 */
RaySet GenerateOuterFloorRays(const GroundPlane& plane, const std::vector<Light>& lights,
  const Box& box, const PlaneIrradiance& map, int raysPerTexel, std::uint64_t seed);

}

#endif
