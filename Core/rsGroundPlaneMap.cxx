#include "rsGroundPlaneMap.h"
#include "rsRandom.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rs
{

//------------------------------------------------------------------------------
GridPlaneHeight::GridPlaneHeight(const GroundPlane& plane, const Grid& grid)
{
  const double len = glm::length(plane.normal);
  if (!plane.enabled || !(len > 0.0) || !std::isfinite(len))
  {
    return;
  }
  const glm::dvec3 N = plane.normal / len;
  this->enabled = true;
  this->perIndex = grid.spacing * N;
  this->atOrigin = glm::dot(grid.origin - plane.origin, N);
}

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

//------------------------------------------------------------------------------
glm::dvec3 UnobstructedIrradiance(
  const GroundPlane& plane, const std::vector<Light>& lights, const Box& box, const glm::dvec3& p)
{
  const glm::dvec3 n = plane.unitNormal();
  glm::dvec3 E(0.0);
  double t0, t1;
  for (const Light& l : lights)
  {
    if (l.type == Light::Type::Directional)
    {
      const glm::dvec3 d = glm::normalize(l.focalPoint - l.position);
      const double c = -glm::dot(d, n);
      if (c > 0.0 && !(box.intersect(p, -d, t0, t1) && t1 > 0.0))
      {
        E += l.strength() * c;
      }
      continue;
    }
    const glm::dvec3 w = l.position - p;
    const double r = glm::length(w);
    const glm::dvec3 wl = w / r;
    const double c = glm::dot(wl, n);
    if (c <= 0.0)
    {
      continue;
    }
    if (l.type == Light::Type::Spot &&
      glm::dot(-wl, glm::normalize(l.focalPoint - l.position)) <
        std::cos(l.coneAngle * 3.14159265358979323846 / 180.0))
    {
      continue;
    }
    if (box.intersect(p, wl, t0, t1) && t1 > 0.0 && t0 < r)
    {
      continue;
    }
    E += l.strength() * c / (r * r);
  }
  return E;
}

//------------------------------------------------------------------------------
RaySet GenerateFloorRays(const GroundPlane& plane, const PlaneIrradiance& map,
  const std::vector<double>& irradiance, const Box& box, int raysPerTexel, std::uint64_t seed)
{
  RaySet rays;
  const glm::dvec3 N = plane.unitNormal(), U = plane.axisU(), V = plane.axisV();
  const int K = std::max(1, raysPerTexel);
  const int side = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(K))));
  Random rng(seed);
  auto uniform = [&rng]() { return rng.uniform(); };

  const double area = map.texel * map.texel;
  for (int b = 0; b < map.nv; ++b)
  {
    for (int a = 0; a < map.nu; ++a)
    {
      const std::size_t t = static_cast<std::size_t>(a) + static_cast<std::size_t>(map.nu) * b;
      const glm::dvec3 P = plane.albedo *
        glm::dvec3(irradiance[3 * t], irradiance[3 * t + 1], irradiance[3 * t + 2]) * area /
        static_cast<double>(K);
      if (!(P.x > 0.0 || P.y > 0.0 || P.z > 0.0))
      {
        continue;
      }
      for (int k = 0; k < K; ++k)
      {
        const glm::dvec3 o =
          map.origin + (a + uniform()) * map.texel * U + (b + uniform()) * map.texel * V + 1e-9 * N;
        const double u1 = ((k % side) + uniform()) / side;
        const double u2 = ((k / side) + uniform()) / side;
        const double r = std::sqrt(u1), phi = 2.0 * 3.14159265358979323846 * u2;
        const glm::dvec3 d = glm::normalize(
          r * std::cos(phi) * U + r * std::sin(phi) * V + std::sqrt(std::max(0.0, 1.0 - u1)) * N);
        double t0, t1;
        if (!(box.intersect(o, d, t0, t1) && t1 > 0.0))
        {
          continue; // to the sky
        }
        rays.origins.push_back(o + std::max(t0, 0.0) * d);
        rays.directions.push_back(d);
        rays.powers.push_back(P);
      }
    }
  }
  return rays;
}

//------------------------------------------------------------------------------
RaySet GenerateOuterFloorRays(const GroundPlane& plane, const std::vector<Light>& lights,
  const Box& box, const PlaneIrradiance& map, int raysPerTexel, std::uint64_t seed)
{
  const glm::dvec3 U = plane.axisU(), V = plane.axisV();
  const double margin = 3.0 * glm::length(box.hi - box.lo);
  PlaneIrradiance outer;
  outer.texel = 4.0 * map.texel;
  const double w = map.nu * map.texel, h = map.nv * map.texel;
  outer.nu = static_cast<int>(std::ceil((w + 2.0 * margin) / outer.texel));
  outer.nv = static_cast<int>(std::ceil((h + 2.0 * margin) / outer.texel));
  outer.origin = map.origin - (0.5 * (outer.nu * outer.texel - w)) * U -
    (0.5 * (outer.nv * outer.texel - h)) * V;
  std::vector<double> E(3 * static_cast<std::size_t>(outer.nu) * outer.nv, 0.0);
  for (int b = 0; b < outer.nv; ++b)
  {
    for (int a = 0; a < outer.nu; ++a)
    {
      const glm::dvec3 p = outer.origin + (a + 0.5) * outer.texel * U + (b + 0.5) * outer.texel * V;
      const double u = glm::dot(p - map.origin, U), v = glm::dot(p - map.origin, V);
      if (u >= 0.0 && v >= 0.0 && u < w && v < h)
      {
        continue; // the map's own texels
      }
      const glm::dvec3 e = UnobstructedIrradiance(plane, lights, box, p);
      const std::size_t t = static_cast<std::size_t>(a) + static_cast<std::size_t>(outer.nu) * b;
      E[3 * t] = e.x;
      E[3 * t + 1] = e.y;
      E[3 * t + 2] = e.z;
    }
  }
  return GenerateFloorRays(plane, outer, E, box, raysPerTexel, seed);
}

}
