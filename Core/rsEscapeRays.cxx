#include "rsEscapeRays.h"
#include "rsRandom.h"

#include <algorithm>
#include <cmath>

namespace rs
{
namespace
{
double SigmaT(const MaterialVolume& m, int x, int y, int z, const GridPlaneHeight* cut)
{
  const Grid& g = m.grid;
  if (x < 0 || y < 0 || z < 0 || x >= g.dims[0] || y >= g.dims[1] || z >= g.dims[2] ||
    (cut && cut->Behind(x, y, z)))
  {
    return 0.0;
  }
  const std::size_t i = static_cast<std::size_t>(x) +
    static_cast<std::size_t>(g.dims[0]) * (y + static_cast<std::size_t>(g.dims[1]) * z);
  double t = 0.0;
  for (int c = 0; c < 3; ++c)
  {
    t += static_cast<double>(m.sigma_s[3 * i + c]) + m.sigma_a[3 * i + c];
  }
  return t;
}
}

//------------------------------------------------------------------------------
double EddingtonCosine(double u)
{
  // CDF (mu^2 + mu^3) / 2 = u, increasing on [0, 1]: Newton from the
  // Lambertian guess, a few steps to double precision.
  double mu = std::sqrt(u);
  for (int i = 0; i < 8; ++i)
  {
    const double f = 0.5 * (mu * mu + mu * mu * mu) - u;
    const double df = mu + 1.5 * mu * mu;
    if (!(df > 0.0))
    {
      break;
    }
    mu = std::min(1.0, std::max(0.0, mu - f / df));
  }
  return mu;
}

namespace
{
/** Two unit vectors completing n to an orthonormal frame. */
void Frame(const glm::dvec3& n, glm::dvec3& t, glm::dvec3& b)
{
  const glm::dvec3 a = std::abs(n.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  t = glm::normalize(glm::cross(a, n));
  b = glm::cross(n, t);
}
}

//------------------------------------------------------------------------------
glm::dvec3 MediumNormal(const MaterialVolume& m, int x, int y, int z, const GridPlaneHeight* cut)
{
  glm::dvec3 grad(0.0), open(0.0);
  const double here = SigmaT(m, x, y, z, cut);
  for (int dz = -1; dz <= 1; ++dz)
  {
    for (int dy = -1; dy <= 1; ++dy)
    {
      for (int dx = -1; dx <= 1; ++dx)
      {
        const int d2 = dx * dx + dy * dy + dz * dz;
        if (d2 == 0)
        {
          continue;
        }
        const double s = SigmaT(m, x + dx, y + dy, z + dz, cut);
        const glm::dvec3 e(dx, dy, dz);
        grad += (s - here) * e / static_cast<double>(d2);
        if (d2 == 1 && s <= 0.0)
        {
          open += e;
        }
      }
    }
  }
  const glm::dvec3 spacing = m.grid.spacing;
  grad /= spacing; // per world unit along each axis
  if (glm::length(grad) > 0.0)
  {
    return -glm::normalize(grad);
  }
  return glm::length(open) > 0.0 ? glm::normalize(open) : glm::dvec3(0.0);
}

//------------------------------------------------------------------------------
glm::dvec3 TangentialFluxRatio(const MaterialVolume& m, const std::vector<double>& fluence, int x,
  int y, int z, int c, const glm::dvec3& n, const GridPlaneHeight* cut)
{
  const Grid& g = m.grid;
  const std::size_t i = static_cast<std::size_t>(x) +
    static_cast<std::size_t>(g.dims[0]) * (y + static_cast<std::size_t>(g.dims[1]) * z);
  const double phi = fluence[3 * i + c];
  const double sigmaT = static_cast<double>(m.sigma_s[3 * i + c]) + m.sigma_a[3 * i + c];
  if (!(phi > 0.0) || !(sigmaT > 0.0))
  {
    return glm::dvec3(0.0);
  }
  // The fluence gradient from the medium's points only: central where both
  // neighbours along an axis are medium, one-sided where one is, 0 where none.
  glm::dvec3 grad(0.0);
  const int p[3] = { x, y, z };
  for (int a = 0; a < 3; ++a)
  {
    double value[2] = { 0.0, 0.0 };
    bool inside[2] = { false, false };
    for (int side = 0; side < 2; ++side)
    {
      int q[3] = { p[0], p[1], p[2] };
      q[a] += side ? 1 : -1;
      if (SigmaT(m, q[0], q[1], q[2], cut) > 0.0)
      {
        const std::size_t j = static_cast<std::size_t>(q[0]) +
          static_cast<std::size_t>(g.dims[0]) * (q[1] + static_cast<std::size_t>(g.dims[1]) * q[2]);
        value[side] = fluence[3 * j + c];
        inside[side] = true;
      }
    }
    const double h = g.spacing[a];
    if (inside[0] && inside[1])
    {
      grad[a] = (value[1] - value[0]) / (2.0 * h);
    }
    else if (inside[1])
    {
      grad[a] = (value[1] - phi) / h;
    }
    else if (inside[0])
    {
      grad[a] = (phi - value[0]) / h;
    }
  }
  const glm::dvec3 tangential = grad - glm::dot(grad, n) * n;
  glm::dvec3 ratio = -2.0 * tangential / (3.0 * sigmaT * phi);
  const double length = glm::length(ratio);
  if (length > 2.0 / 3.0)
  {
    ratio *= (2.0 / 3.0) / length;
  }
  return ratio;
}

//------------------------------------------------------------------------------
RaySet GenerateEscapeRays(const MaterialVolume& m, const std::vector<double>& escaped,
  int raysPerSite, double haloSpacings, const Box& box, std::uint64_t seed,
  const GroundPlane* plane, const std::vector<double>* fluence)
{
  const GridPlaneHeight cut = plane ? GridPlaneHeight(*plane, m.grid) : GridPlaneHeight();
  const GridPlaneHeight* cutp = cut.enabled ? &cut : nullptr;
  const glm::dvec3 planeN = cutp ? glm::normalize(plane->normal) : glm::dvec3(0.0);
  RaySet rays;
  const Grid& g = m.grid;
  const int K = std::max(1, raysPerSite);
  // Strata: a ceil(sqrt K) x ceil(sqrt K) grid over the unit square, the first K cells.
  const int side = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(K))));
  Random rng(seed ^ 0xE5CA9Eull);
  const double step = std::min(g.spacing.x, std::min(g.spacing.y, g.spacing.z));
  const glm::dvec3 lo = box.lo + 1e-9 * (box.hi - box.lo), hi = box.hi - 1e-9 * (box.hi - box.lo);
  std::size_t i = 0;
  for (int z = 0; z < g.dims[2]; ++z)
  {
    for (int y = 0; y < g.dims[1]; ++y)
    {
      for (int x = 0; x < g.dims[0]; ++x, ++i)
      {
        const glm::dvec3 E(escaped[3 * i], escaped[3 * i + 1], escaped[3 * i + 2]);
        if (!(E.x > 0.0 || E.y > 0.0 || E.z > 0.0))
        {
          continue;
        }
        glm::dvec3 n = MediumNormal(m, x, y, z, cutp);
        if (glm::length(n) == 0.0)
        {
          n = glm::dvec3(0, 0, 1); // an isolated site: any direction
        }
        glm::dvec3 t, b;
        Frame(n, t, b);
        // One spacing out, past the trilinear rim (the coefficients fall to
        // 0 there): the lattice has already carried this light across the
        // medium's surface, half a spacing out, and the rim around it; a ray
        // started inside the rim would scatter part of it back into the same
        // medium a second time.
        // Out of a refracting medium also past the halo of the smoothed n,
        // whose gradient would bend the ray back in: the lattice's index
        // step has already refracted (and totally reflected) this light.
        const bool refracting = m.n && m.n[i] != 1.0f;
        const double out = (1.0 + (refracting ? haloSpacings : 0.0)) * step;
        glm::dvec3 o = glm::clamp((g.origin + glm::dvec3(x, y, z) * g.spacing) + out * n, lo, hi);
        if (cutp)
        {
          // Next to a plane that cuts the medium the start may fall behind
          // it: start just in front of the plane instead, so that the rays
          // towards it land on it at once.
          const double above = glm::dot(o - plane->origin, planeN), least = 1e-3 * step;
          if (above < least)
          {
            o += (least - above) * planeN;
          }
        }
        // The tangential flux tilts the exit law (see the header); not at
        // refracting sites, whose light the index step has already refracted.
        glm::dvec3 ratio[3];
        bool tilted = false;
        for (int c = 0; c < 3; ++c)
        {
          ratio[c] = fluence && !refracting ? TangentialFluxRatio(m, *fluence, x, y, z, c, n, cutp)
                                            : glm::dvec3(0.0);
          tilted |= glm::length(ratio[c]) > 0.0;
        }
        const std::size_t first = rays.size();
        glm::dvec3 weightSum(0.0);
        for (int k = 0; k < K; ++k)
        {
          const double u1 = ((k % side) + rng.uniform()) / side;
          const double u2 = ((k / side) + rng.uniform()) / side;
          const double cz = EddingtonCosine(u1), phi = 2.0 * 3.14159265358979323846 * u2;
          const double r = std::sqrt(std::max(0.0, 1.0 - cz * cz));
          const glm::dvec3 w =
            glm::normalize(r * std::cos(phi) * t + r * std::sin(phi) * b + cz * n);
          rays.origins.push_back(o);
          rays.directions.push_back(w);
          glm::dvec3 weight(1.0);
          if (tilted)
          {
            // L(w) ~ 2 + 3 mu + 3 rho . w against Eddington's 2 + 3 mu.
            for (int c = 0; c < 3; ++c)
            {
              weight[c] = std::max(0.0, 1.0 + 3.0 * glm::dot(ratio[c], w) / (2.0 + 3.0 * cz));
            }
          }
          weightSum += weight;
          rays.powers.push_back(weight);
        }
        // Each site's rays carry exactly its escaped power, channel by channel.
        for (std::size_t k = first; k < rays.size(); ++k)
        {
          for (int c = 0; c < 3; ++c)
          {
            rays.powers[k][c] = weightSum[c] > 0.0 ? E[c] * rays.powers[k][c] / weightSum[c] : 0.0;
          }
        }
      }
    }
  }
  return rays;
}

}
