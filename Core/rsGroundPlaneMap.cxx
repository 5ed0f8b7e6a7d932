#include "rsGroundPlaneMap.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rs
{

//------------------------------------------------------------------------------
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

}
