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
 * The ground plane's deposit map: a rectangle on the plane covering where the
 * rays of `lights` through `box` land (the box corners projected along the
 * light rays, and orthogonally), grown by a quarter of its size for light
 * refracted outwards, limited to 4 box diagonals around the box's foot, with
 * texels of the voxel size h (coarser when it would exceed 1024 per side).
 * Empty (nu = 0) when no light ray can reach the plane's front.
 */
PlaneIrradiance PlaneMapGeometry(
  const GroundPlane& plane, const std::vector<Light>& lights, const Box& box, double h);

}

#endif
