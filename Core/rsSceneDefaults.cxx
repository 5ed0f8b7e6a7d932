#include "rsSceneDefaults.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rs
{

//------------------------------------------------------------------------------
double Bounds::largestExtent() const
{
  const glm::dvec3 e = this->upper - this->lower;
  return std::max(e.x, std::max(e.y, e.z));
}

//------------------------------------------------------------------------------
glm::dvec3 AutoKeyLightDirection()
{
  return glm::normalize(glm::dvec3(0.3, 0.4, 1.0));
}

//------------------------------------------------------------------------------
void AutoKeyLight(Light& key, const Bounds& bounds)
{
  const glm::dvec3 u = AutoKeyLightDirection();
  const glm::dvec3 center = bounds.center();
  const double diagonal = bounds.diagonal();
  key.focalPoint = center;
  if (key.type == Light::Type::Directional)
  {
    key.position = center + 2.0 * diagonal * u;
  }
  else
  {
    key.position = center + 1.5 * diagonal * u;
    // Cover the bounding sphere (radius D/2) seen from distance 1.5 D.
    key.coneAngle = glm::degrees(std::asin(0.5 / 1.5)) + 1.0;
  }
}

namespace
{
/** The smallest dot(corner - from, N) over the corners of the grown box. */
double LowestCorner(
  const glm::dvec3& N, const glm::dvec3& from, const Bounds& bounds, const glm::dvec3& margin)
{
  const glm::dvec3 lo = bounds.lower, hi = bounds.upper;
  double lowest = std::numeric_limits<double>::infinity();
  for (int c = 0; c < 8; ++c)
  {
    const glm::dvec3 corner((c & 1) ? hi.x + margin.x : lo.x - margin.x,
      (c & 2) ? hi.y + margin.y : lo.y - margin.y, (c & 4) ? hi.z + margin.z : lo.z - margin.z);
    lowest = std::min(lowest, glm::dot(corner - from, N));
  }
  return lowest;
}
}

//------------------------------------------------------------------------------
double GroundPlaneClearance(
  const GroundPlane& plane, const Bounds& bounds, const glm::dvec3& margin)
{
  return LowestCorner(plane.unitNormal(), plane.origin, bounds, margin);
}

//------------------------------------------------------------------------------
void AutoGroundPlane(GroundPlane& plane, const Bounds& bounds, const glm::dvec3& margin)
{
  const glm::dvec3 N = plane.unitNormal();
  const glm::dvec3 center = bounds.center();
  const double lowest = LowestCorner(N, glm::dvec3(0.0), bounds, margin);
  plane.origin = center + (lowest - glm::dot(center, N)) * N;
}

//------------------------------------------------------------------------------
void AutoCamera(Camera& camera, const Bounds& bounds)
{
  glm::dvec3 dir = camera.position - camera.focalPoint;
  dir = glm::length(dir) > 0.0 && std::isfinite(glm::length(dir)) ? glm::normalize(dir)
                                                                  : glm::dvec3(0, 0, 1);
  const glm::dvec3 center = bounds.center();
  const double radius = std::max(bounds.radius(), 1e-30);
  const double distance = radius / std::sin(0.5 * glm::radians(camera.viewAngle));
  camera.focalPoint = center;
  camera.position = center + distance * dir;
  camera.parallelScale = radius;
}

//------------------------------------------------------------------------------
double AutoCheckerSize(const Bounds& bounds)
{
  const double extent = bounds.largestExtent();
  return extent > 0.0 && std::isfinite(extent) ? extent / 8.0 : 1.0;
}

//------------------------------------------------------------------------------
double ResolveCheckerSize(double size, const Bounds& bounds)
{
  return size > 0.0 ? size : AutoCheckerSize(bounds);
}

}
