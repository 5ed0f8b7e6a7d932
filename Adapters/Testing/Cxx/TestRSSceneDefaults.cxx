// The automatic scene placement (rsSceneDefaults): geometric facts about the
// key light, the ground plane, the camera and the checker size.
#include "rsSceneDefaults.h"

#include <cmath>
#include <cstdio>

namespace
{
int failures = 0;

void Check(bool ok, const char* what)
{
  std::printf("%s %s\n", ok ? "ok  " : "FAIL", what);
  failures += ok ? 0 : 1;
}

bool Near(double a, double b, double tol = 1e-9)
{
  return std::abs(a - b) <= tol * std::max(1.0, std::abs(b));
}
}

int TestRSSceneDefaults(int, char*[])
{
  const rs::Bounds bounds{ glm::dvec3(-1.0, 2.0, 0.0), glm::dvec3(3.0, 4.0, 10.0) };
  const glm::dvec3 center = bounds.center();
  const double R = bounds.radius();

  // Key light: aimed at the center, from the fixed direction, outside the sphere.
  for (const rs::Light::Type type :
    { rs::Light::Type::Directional, rs::Light::Type::Point, rs::Light::Type::Spot })
  {
    rs::Light key;
    key.type = type;
    key.intensity = 3.0;
    rs::AutoKeyLight(key, bounds);
    const glm::dvec3 d = glm::normalize(key.position - key.focalPoint);
    Check(key.focalPoint == center, "key light aims at the center");
    Check(glm::length(d - rs::AutoKeyLightDirection()) < 1e-12 && d.z > 0.0,
      "key light comes from above along the automatic direction");
    Check(glm::length(key.position - center) > R, "key light is outside the bounding sphere");
    Check(key.intensity == 3.0 && key.type == type, "key light keeps its type and intensity");
    if (type == rs::Light::Type::Spot)
    {
      const double half = glm::degrees(std::asin(R / glm::length(key.position - center)));
      Check(key.coneAngle > half, "the spot's cone covers the bounding sphere");
    }
  }

  // Ground plane: touches the grown box from below, the box on the normal's side.
  const glm::dvec3 margin(0.5, 0.25, 1.0);
  for (const glm::dvec3 normal : { glm::dvec3(0, 0, 1), glm::dvec3(0, 1, 0), glm::dvec3(1, 1, 2) })
  {
    rs::GroundPlane plane;
    plane.normal = normal;
    plane.origin = glm::dvec3(100.0, -50.0, 7.0);
    Check(rs::GroundPlaneClearance(plane, bounds, margin) != 0.0, "a far plane has clearance");
    rs::AutoGroundPlane(plane, bounds, margin);
    Check(Near(rs::GroundPlaneClearance(plane, bounds, margin), 0.0, 1e-12),
      "the automatic plane touches the grown bounds");
    Check(glm::dot(center - plane.origin, plane.unitNormal()) > 0.0,
      "the bounds lie on the side the normal points to");
    Check(glm::length(glm::cross(center - plane.origin, plane.unitNormal())) < 1e-9,
      "the plane's origin is the center's projection");
    Check(plane.normal == normal, "the normal is kept");
  }
  {
    rs::GroundPlane plane;
    plane.origin = center; // cuts the box
    Check(rs::GroundPlaneClearance(plane, bounds, margin) < 0.0, "a cutting plane is detected");
  }

  // Camera: the bounding sphere fits the view, direction kept.
  {
    rs::Camera cam;
    cam.position = glm::dvec3(5.0, 0.0, 0.0);
    cam.focalPoint = glm::dvec3(0.0);
    cam.viewAngle = 30.0;
    rs::AutoCamera(cam, bounds);
    const double dist = glm::length(cam.position - cam.focalPoint);
    Check(cam.focalPoint == center, "camera looks at the center");
    Check(Near(glm::normalize(cam.position - cam.focalPoint).x, 1.0),
      "camera keeps its viewing direction");
    Check(Near(std::asin(R / dist), glm::radians(0.5 * cam.viewAngle)),
      "the bounding sphere just fills the view angle");
    bool inside = true;
    for (int c = 0; c < 8; ++c)
    {
      const glm::dvec3 corner((c & 1) ? bounds.upper.x : bounds.lower.x,
        (c & 2) ? bounds.upper.y : bounds.lower.y, (c & 4) ? bounds.upper.z : bounds.lower.z);
      const glm::dvec3 v = corner - cam.position;
      const double angle =
        std::acos(glm::dot(glm::normalize(v), glm::normalize(center - cam.position)));
      inside = inside && angle <= glm::radians(0.5 * cam.viewAngle) + 1e-12;
    }
    Check(inside, "every corner of the bounds is in the view cone");
    Check(Near(cam.parallelScale, R), "parallel scale is the sphere's radius");
    rs::Camera same;
    same.position = same.focalPoint;
    rs::AutoCamera(same, bounds);
    Check(same.position.z > center.z && Near(same.position.x, center.x),
      "a degenerate direction falls back to +z");
  }

  // Checker size: follows the bounds; explicit sizes are kept.
  Check(Near(rs::AutoCheckerSize(bounds), 10.0 / 8.0), "checker size is 1/8 of the largest extent");
  const rs::Bounds mri{ glm::dvec3(0.0), glm::dvec3(196.0, 232.0, 188.0) };
  Check(Near(rs::ResolveCheckerSize(0.0, mri), 232.0 / 8.0), "CheckerSize 0 follows a 1 mm MRI");
  Check(rs::ResolveCheckerSize(0.75, mri) == 0.75, "an explicit checker size is kept");
  Check(rs::AutoCheckerSize(rs::Bounds{}) == 1.0, "empty bounds give a checker size of 1");
  return failures == 0 ? 0 : 1;
}
