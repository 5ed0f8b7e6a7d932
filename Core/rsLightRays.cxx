#include "rsLightRays.h"
#include "rsRandom.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rs
{

void RaySet::append(const RaySet& other)
{
  this->origins.insert(this->origins.end(), other.origins.begin(), other.origins.end());
  this->directions.insert(this->directions.end(), other.directions.begin(), other.directions.end());
  this->powers.insert(this->powers.end(), other.powers.begin(), other.powers.end());
}

bool Box::contains(const glm::dvec3& p) const
{
  return p.x >= this->lo.x && p.y >= this->lo.y && p.z >= this->lo.z && p.x <= this->hi.x &&
    p.y <= this->hi.y && p.z <= this->hi.z;
}

bool Box::intersect(const glm::dvec3& o, const glm::dvec3& d, double& t0, double& t1) const
{
  t0 = -std::numeric_limits<double>::infinity();
  t1 = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a)
  {
    if (d[a] == 0.0)
    {
      if (o[a] < this->lo[a] || o[a] > this->hi[a])
      {
        return false;
      }
      continue;
    }
    double ta = (this->lo[a] - o[a]) / d[a];
    double tb = (this->hi[a] - o[a]) / d[a];
    if (ta > tb)
    {
      std::swap(ta, tb);
    }
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  return t0 < t1;
}

double CubeFaceSolidAngle(double s0, double t0, double s1, double t1)
{
  // Integral of (1 + s^2 + t^2)^(-3/2) ds dt; its antiderivative is
  // atan(s t / sqrt(1 + s^2 + t^2)).
  auto A = [](double s, double t) { return std::atan2(s * t, std::sqrt(1.0 + s * s + t * t)); };
  return A(s1, t1) - A(s0, t1) - A(s1, t0) + A(s0, t0);
}

namespace
{

std::array<glm::dvec3, 8> Corners(const Box& b)
{
  std::array<glm::dvec3, 8> c;
  for (int i = 0; i < 8; ++i)
  {
    c[i] =
      glm::dvec3((i & 1) ? b.hi.x : b.lo.x, (i & 2) ? b.hi.y : b.lo.y, (i & 4) ? b.hi.z : b.lo.z);
  }
  return c;
}

void AddRay(RaySet& rays, const Box& box, const glm::dvec3& o, const glm::dvec3& d,
  const glm::dvec3& power, bool startAtOrigin)
{
  double t0, t1;
  if (!box.intersect(o, d, t0, t1) || (startAtOrigin && t1 <= 0.0))
  {
    return; // misses the box, or the box lies behind a point light
  }
  const double t = startAtOrigin ? std::max(t0, 0.0) : t0;
  rays.origins.push_back(o + t * d);
  rays.directions.push_back(d);
  rays.powers.push_back(power);
}

/** The rays of a directional light; with `count` set, only counts the lattice cells. */
RaySet DirectionalRays(
  const Light& light, const Box& box, double h, double rpv, Random& rng, double* count = nullptr)
{
  RaySet rays;
  const glm::dvec3 d = glm::normalize(light.focalPoint - light.position);
  // Basis across the beam, axis-aligned when d is.
  int least = 0;
  for (int a = 1; a < 3; ++a)
  {
    if (std::abs(d[a]) < std::abs(d[least]))
    {
      least = a;
    }
  }
  glm::dvec3 axis(0.0);
  axis[least] = 1.0;
  const glm::dvec3 e1 = glm::normalize(glm::cross(d, axis));
  const glm::dvec3 e2 = glm::cross(d, e1);

  const double c = h / std::sqrt(rpv); // lattice cell edge
  const glm::dvec3 center = 0.5 * (box.lo + box.hi);
  double lo1 = std::numeric_limits<double>::max(), hi1 = -lo1, lo2 = lo1, hi2 = -lo1;
  for (const auto& q : Corners(box))
  {
    lo1 = std::min(lo1, glm::dot(q, e1));
    hi1 = std::max(hi1, glm::dot(q, e1));
    lo2 = std::min(lo2, glm::dot(q, e2));
    hi2 = std::max(hi2, glm::dot(q, e2));
  }
  // Lattice offset on the voxel faces (dual-cell faces at origin + h/2 + m h).
  const double o1 = glm::dot(box.lo, e1) + 0.5 * h;
  const double o2 = glm::dot(box.lo, e2) + 0.5 * h;
  const double f0 = std::floor((lo1 - o1) / c), f1 = std::ceil((hi1 - o1) / c);
  const double g0 = std::floor((lo2 - o2) / c), g1 = std::ceil((hi2 - o2) / c);
  if (count)
  {
    // From the extents, not from f1 - f0: with a tiny cell the floors lose
    // all precision while the true count is astronomic.
    *count = ((hi1 - lo1) / c + 2.0) * ((hi2 - lo2) / c + 2.0);
    if (!(*count >= 0.0))
    {
      *count = std::numeric_limits<double>::infinity(); // c underflowed: beyond any budget
    }
    return rays;
  }
  if (!(std::abs(f0) < 1e15 && std::abs(f1) < 1e15 && std::abs(g0) < 1e15 && std::abs(g1) < 1e15))
  {
    return rays; // beyond any ray budget; EstimateLightRays reports it
  }
  const long i0 = static_cast<long>(f0), i1 = static_cast<long>(f1);
  const long k0 = static_cast<long>(g0), k1 = static_cast<long>(g1);
  const glm::dvec3 power = light.strength() * (c * c);
  const glm::dvec3 along = glm::dot(center, d) * d;
  for (long k = k0; k < k1; ++k)
  {
    for (long i = i0; i < i1; ++i)
    {
      const double u = o1 + (static_cast<double>(i) + rng.uniform()) * c;
      const double w = o2 + (static_cast<double>(k) + rng.uniform()) * c;
      AddRay(rays, box, u * e1 + w * e2 + along, d, power, false);
    }
  }
  return rays;
}

/** The rays of a point or spot light; with `count` set, only counts the texels. */
RaySet PointRays(
  const Light& light, const Box& box, double h, double rpv, Random& rng, double* count = nullptr)
{
  RaySet rays;
  const glm::dvec3 L = light.position;
  const bool inside = box.contains(L);
  double far = 0.0;
  const auto corners = Corners(box);
  for (const auto& q : corners)
  {
    far = std::max(far, glm::length(q - L));
  }
  // A texel at a face centre spans 2/M rad: keep the spacing 2 far / M <= h / sqrt(rpv).
  const double m = std::ceil(2.0 * far * std::sqrt(rpv) / h);
  const long M = static_cast<long>(std::min(std::max(m, 8.0), 65536.0));
  const double delta = 2.0 / static_cast<double>(M);

  const bool spot = light.type == Light::Type::Spot;
  glm::dvec3 spotAxis(0.0, 0.0, -1.0);
  double cosCone = -1.0;
  if (spot)
  {
    spotAxis = glm::normalize(light.focalPoint - light.position);
    cosCone = std::cos(glm::radians(std::min(light.coneAngle, 180.0)));
  }
  const glm::dvec3 I = light.strength();

  for (int face = 0; face < 6; ++face)
  {
    const int a = face / 2;
    const double sg = (face % 2) ? -1.0 : 1.0;
    const int ua = (a + 1) % 3, va = (a + 2) % 3;
    double smin = -1.0, smax = 1.0, tmin = -1.0, tmax = 1.0;
    if (!inside)
    {
      bool straddles = false;
      double s0 = std::numeric_limits<double>::max(), s1 = -s0, t0 = s0, t1 = -s0;
      for (const auto& c : corners)
      {
        const glm::dvec3 q = c - L;
        const double depth = sg * q[a];
        if (depth <= 0.0)
        {
          straddles = true;
          break;
        }
        s0 = std::min(s0, q[ua] / depth);
        s1 = std::max(s1, q[ua] / depth);
        t0 = std::min(t0, q[va] / depth);
        t1 = std::max(t1, q[va] / depth);
      }
      if (!straddles)
      {
        smin = std::max(smin, s0);
        smax = std::min(smax, s1);
        tmin = std::max(tmin, t0);
        tmax = std::min(tmax, t1);
        if (!(smin < smax && tmin < tmax))
        {
          continue; // (also when the projection is not finite)
        }
      }
    }
    const long i0 = std::max(0L, static_cast<long>(std::floor((smin + 1.0) / delta)));
    const long i1 = std::min(M, static_cast<long>(std::ceil((smax + 1.0) / delta)));
    const long k0 = std::max(0L, static_cast<long>(std::floor((tmin + 1.0) / delta)));
    const long k1 = std::min(M, static_cast<long>(std::ceil((tmax + 1.0) / delta)));
    if (count)
    {
      *count += static_cast<double>(std::max(0L, i1 - i0)) * std::max(0L, k1 - k0);
      continue;
    }
    for (long k = k0; k < k1; ++k)
    {
      for (long i = i0; i < i1; ++i)
      {
        const double s = -1.0 + (static_cast<double>(i) + rng.uniform()) * delta;
        const double t = -1.0 + (static_cast<double>(k) + rng.uniform()) * delta;
        glm::dvec3 dir(0.0);
        dir[a] = sg;
        dir[ua] = s;
        dir[va] = t;
        const double r2 = 1.0 + s * s + t * t;
        dir /= std::sqrt(r2);
        if (spot && glm::dot(dir, spotAxis) < cosCone)
        {
          continue;
        }
        // Solid-angle density of the cube map times the texel area.
        const double dOmega = delta * delta / (r2 * std::sqrt(r2));
        AddRay(rays, box, L, dir, I * dOmega, true);
      }
    }
  }
  return rays;
}
}

double EstimateLightRays(const Light& light, const Box& box, double h, double raysPerVoxel)
{
  Random rng(0);
  double count = 0.0;
  if (light.type == Light::Type::Directional)
  {
    DirectionalRays(light, box, h, raysPerVoxel, rng, &count);
  }
  else
  {
    PointRays(light, box, h, raysPerVoxel, rng, &count);
  }
  return count;
}

RaySet GenerateLightRays(
  const Light& light, const Box& box, double h, double raysPerVoxel, std::uint64_t seed)
{
  Random rng(seed);
  if (light.type == Light::Type::Directional)
  {
    return DirectionalRays(light, box, h, raysPerVoxel, rng);
  }
  return PointRays(light, box, h, raysPerVoxel, rng);
}

}
