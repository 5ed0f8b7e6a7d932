// Launching rays: the power the rays carry into a box equals the light's
// strength times what the box intercepts: E times the box's projected area for
// a directional light, I times the solid angle for point and spot lights.
#include "rsAnalytic.h"
#include "rsLightRays.h"

#include <cmath>
#include <cstdio>

namespace
{
double TotalPower(const rs::RaySet& rays)
{
  double p = 0.0;
  for (const auto& q : rays.powers)
  {
    p += q.x;
  }
  return p;
}

bool Check(const char* what, double measured, double expected, double tolerance)
{
  const double rel = std::abs(measured / expected - 1.0);
  std::printf("%-48s measured %.6g expected %.6g rel. error %.2e (tol %.0e)\n", what, measured,
    expected, rel, tolerance);
  if (!(rel <= tolerance))
  {
    std::printf("ERROR: %s off by %.3g\n", what, rel);
    return false;
  }
  return true;
}
}

int TestLightRays(int, char*[])
{
  bool ok = true;
  const double pi = 3.14159265358979323846;
  rs::Box box{ glm::dvec3(-10, -15, -20), glm::dvec3(10, 15, 20) };
  const double h = 1.0;

  // Directional, oblique: projected area of a box = 1/2 sum |d . n_f| A_f.
  {
    rs::Light l;
    l.type = rs::Light::Type::Directional;
    l.position = glm::dvec3(3, 2, 5);
    l.focalPoint = glm::dvec3(0.0);
    l.intensity = 2.5;
    const glm::dvec3 d = glm::normalize(l.focalPoint - l.position);
    const glm::dvec3 e = box.hi - box.lo;
    const double area =
      std::abs(d.x) * e.y * e.z + std::abs(d.y) * e.x * e.z + std::abs(d.z) * e.x * e.y;
    const auto rays = rs::GenerateLightRays(l, box, h, 4.0, 1);
    ok &= Check("directional power into box", TotalPower(rays), l.intensity * area, 2e-3);
    bool inside = true;
    for (std::size_t i = 0; i < rays.size(); ++i)
    {
      const glm::dvec3 p = rays.origins[i];
      inside &= glm::all(glm::greaterThanEqual(p, box.lo - 1e-9)) &&
        glm::all(glm::lessThanEqual(p, box.hi + 1e-9));
    }
    if (!inside)
    {
      std::printf("ERROR: a directional ray does not start on the box\n");
      ok = false;
    }
  }

  // Point light on the axis of the z = -20 face: only that face is visible.
  {
    rs::Light l;
    l.type = rs::Light::Type::Point;
    l.position = glm::dvec3(0, 0, -50);
    l.intensity = 3.0;
    const auto rays = rs::GenerateLightRays(l, box, h, 4.0, 2);
    const double omega = rs::analytic::RectangleSolidAngle(10, 15, 30);
    ok &= Check("point light power into box", TotalPower(rays), l.intensity * omega, 2e-3);
  }

  // Point light inside the box: the whole sphere.
  {
    rs::Light l;
    l.type = rs::Light::Type::Point;
    l.position = glm::dvec3(1, 2, 3);
    const auto rays = rs::GenerateLightRays(l, box, h, 1.0, 3);
    ok &= Check("point light inside the box", TotalPower(rays), 4.0 * pi, 1e-3);
  }

  // Spot light whose cone lies inside the box: I times the cone's solid angle.
  {
    rs::Light l;
    l.type = rs::Light::Type::Spot;
    l.position = glm::dvec3(0, 0, -40);
    l.focalPoint = glm::dvec3(0, 0, 0);
    l.coneAngle = 10.0;
    const auto rays = rs::GenerateLightRays(l, box, h, 4.0, 4);
    const double omega = 2.0 * pi * (1.0 - std::cos(glm::radians(l.coneAngle)));
    ok &= Check("spot light power", TotalPower(rays), omega, 1e-2);
    double widest = 0.0;
    for (const auto& d : rays.directions)
    {
      widest = std::max(widest, std::acos(glm::clamp(d.z, -1.0, 1.0)));
    }
    std::printf("widest spot ray: %.4f deg (cone %.1f)\n", glm::degrees(widest), l.coneAngle);
    if (glm::degrees(widest) > l.coneAngle)
    {
      std::printf("ERROR: a spot ray leaves the cone\n");
      ok = false;
    }
  }

  // Exact cube-face solid angle: a whole face is 4 pi / 6.
  ok &= Check("cube face solid angle", rs::CubeFaceSolidAngle(-1, -1, 1, 1), 4.0 * pi / 6.0, 1e-12);
  return ok ? 0 : 1;
}
