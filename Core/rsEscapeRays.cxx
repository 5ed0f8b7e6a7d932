#include "rsEscapeRays.h"
#include "rsRandom.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <thread>

namespace rs
{
namespace
{
const double Pi = 3.14159265358979323846;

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
glm::dvec3 ExitRadiance(const MaterialVolume& m, const std::vector<double>& fluence,
  const glm::dvec3& o, const glm::dvec3& w, const GridPlaneHeight* cut, int maxSteps)
{
  const Grid& g = m.grid;
  const double step = std::min(g.spacing.x, std::min(g.spacing.y, g.spacing.z));
  const int steps = std::min(maxSteps, 4 * std::max(g.dims[0], std::max(g.dims[1], g.dims[2])));
  glm::dvec3 tau(0.0), L(0.0);
  for (int k = 0; k < steps; ++k)
  {
    // Midpoint rule on segments of one spacing, back from o along -w.
    const glm::dvec3 u = (o - (k + 0.5) * step * w - g.origin) / g.spacing;
    if (!(u.x >= 0.0 && u.y >= 0.0 && u.z >= 0.0 && u.x <= g.dims[0] - 1 && u.y <= g.dims[1] - 1 &&
          u.z <= g.dims[2] - 1))
    {
      break;
    }
    int i0[3];
    double f[3];
    for (int a = 0; a < 3; ++a)
    {
      i0[a] = std::min(std::max(g.dims[a] - 2, 0), static_cast<int>(u[a]));
      f[a] = g.dims[a] > 1 ? u[a] - i0[a] : 0.0;
    }
    glm::dvec3 sigmaS(0.0), sigmaT(0.0), phi(0.0);
    for (int corner = 0; corner < 8; ++corner)
    {
      const int d[3] = { corner & 1, (corner >> 1) & 1, (corner >> 2) & 1 };
      const int x = std::min(i0[0] + d[0], g.dims[0] - 1);
      const int y = std::min(i0[1] + d[1], g.dims[1] - 1);
      const int z = std::min(i0[2] + d[2], g.dims[2] - 1);
      if (cut && cut->Behind(x, y, z))
      {
        continue;
      }
      const double weight =
        (d[0] ? f[0] : 1.0 - f[0]) * (d[1] ? f[1] : 1.0 - f[1]) * (d[2] ? f[2] : 1.0 - f[2]);
      const std::size_t i = static_cast<std::size_t>(x) +
        static_cast<std::size_t>(g.dims[0]) * (y + static_cast<std::size_t>(g.dims[1]) * z);
      for (int c = 0; c < 3; ++c)
      {
        sigmaS[c] += weight * m.sigma_s[3 * i + c];
        sigmaT[c] += weight * (static_cast<double>(m.sigma_s[3 * i + c]) + m.sigma_a[3 * i + c]);
        phi[c] += weight * fluence[3 * i + c];
      }
    }
    for (int c = 0; c < 3; ++c)
    {
      L[c] += sigmaS[c] * phi[c] / (4.0 * Pi) * std::exp(-(tau[c] + 0.5 * sigmaT[c] * step)) * step;
      tau[c] += sigmaT[c] * step;
    }
    if (std::min(tau.x, std::min(tau.y, tau.z)) > 10.0)
    {
      break;
    }
  }
  return L;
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
  // The sites whose rays take the exit law from the fluence: their first ray, normal, power.
  struct Site
  {
    std::size_t first;
    glm::dvec3 n;
    glm::dvec3 E;
  };
  std::vector<Site> sites;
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
        const std::size_t first = rays.size();
        for (int k = 0; k < K; ++k)
        {
          const double u1 = ((k % side) + rng.uniform()) / side;
          const double u2 = ((k / side) + rng.uniform()) / side;
          const double cz = EddingtonCosine(u1), phi = 2.0 * Pi * u2;
          const double r = std::sqrt(std::max(0.0, 1.0 - cz * cz));
          rays.origins.push_back(o);
          rays.directions.push_back(
            glm::normalize(r * std::cos(phi) * t + r * std::sin(phi) * b + cz * n));
          rays.powers.push_back(E / static_cast<double>(K));
        }
        if (fluence && !refracting)
        {
          sites.push_back({ first, n, E });
        }
      }
    }
  }
  if (!fluence || sites.empty())
  {
    return rays;
  }
  // The exit law from the fluence (see the header): each ray's power in
  // proportion to ExitRadiance / (2 + 3 mu), its Eddington pdf's radiance, the
  // site's powers normalised to its escaped power per channel (Eddington's
  // equal shares where the fluence gives nothing). The sites are independent:
  // shared among threads, the result does not depend on their number.
  const unsigned threads = std::max(1u, std::min(8u, std::thread::hardware_concurrency()));
  std::atomic<std::size_t> next(0);
  auto work = [&]()
  {
    for (std::size_t s = next++; s < sites.size(); s = next++)
    {
      const Site& site = sites[s];
      std::vector<glm::dvec3> weight(static_cast<std::size_t>(K));
      glm::dvec3 sum(0.0);
      for (int k = 0; k < K; ++k)
      {
        const std::size_t j = site.first + k;
        const double mu = glm::dot(rays.directions[j], site.n);
        weight[k] =
          ExitRadiance(m, *fluence, rays.origins[j], rays.directions[j], cutp, ExitRadianceSteps) /
          (2.0 + 3.0 * mu);
        sum += weight[k];
      }
      for (int k = 0; k < K; ++k)
      {
        for (int c = 0; c < 3; ++c)
        {
          rays.powers[site.first + k][c] =
            sum[c] > 0.0 ? site.E[c] * weight[k][c] / sum[c] : site.E[c] / K;
        }
      }
    }
  };
  std::vector<std::thread> pool;
  for (unsigned k = 1; k < threads; ++k)
  {
    pool.emplace_back(work);
  }
  work();
  for (auto& th : pool)
  {
    th.join();
  }
  return rays;
}

}
