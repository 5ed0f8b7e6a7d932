#include "rsReferenceRenderer.h"

#include "rsLightRays.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <thread>

namespace rs
{

namespace
{
constexpr double Pi = 3.14159265358979323846;
constexpr double Inf = std::numeric_limits<double>::infinity();

/** splitmix64 stream: small, portable, deterministic. */
struct Random
{
  std::uint64_t state;
  explicit Random(std::uint64_t seed)
    : state(seed)
  {
  }
  std::uint64_t next()
  {
    std::uint64_t z = (this->state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  /** Uniform in [0, 1). */
  double uniform() { return (this->next() >> 11) * (1.0 / 9007199254740992.0); }
};

std::uint64_t Mix(std::uint64_t a, std::uint64_t b)
{
  Random r(a * 0x9E3779B97F4A7C15ull + b);
  r.next();
  return r.next();
}

glm::dvec3 IsotropicDirection(Random& rng)
{
  const double z = 1.0 - 2.0 * rng.uniform();
  const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
  const double phi = 2.0 * Pi * rng.uniform();
  return glm::dvec3(r * std::cos(phi), r * std::sin(phi), z);
}

/** An orthonormal basis (u, w) perpendicular to unit a. */
void Basis(const glm::dvec3& a, glm::dvec3& u, glm::dvec3& w)
{
  const glm::dvec3 e = std::abs(a.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  u = glm::normalize(glm::cross(a, e));
  w = glm::cross(a, u);
}

/** Uniform direction in the cone of axis a (unit) and cosine cosMax. */
glm::dvec3 ConeDirection(const glm::dvec3& a, double cosMax, Random& rng)
{
  glm::dvec3 u, w;
  Basis(a, u, w);
  const double c = 1.0 - rng.uniform() * (1.0 - cosMax);
  const double s = std::sqrt(std::max(0.0, 1.0 - c * c));
  const double phi = 2.0 * Pi * rng.uniform();
  return c * a + s * (std::cos(phi) * u + std::sin(phi) * w);
}

/** The material with trilinear lookups, majorants and the ray equation. */
class Medium
{
public:
  explicit Medium(const MaterialVolume& m)
    : M(m)
  {
    const Grid& g = m.grid;
    this->box.lo = g.lower();
    this->box.hi = g.upper();
    this->h = g.voxelSize();
    const std::size_t n = g.numberOfPoints();
    for (std::size_t i = 0; i < n; ++i)
    {
      for (int c = 0; c < 3; ++c)
      {
        const double st = double(m.sigma_s[3 * i + c]) + m.sigma_a[3 * i + c];
        this->majorant[c] = std::max(this->majorant[c], st);
      }
      if (m.sigma_s[3 * i] != m.sigma_s[3 * i + 1] || m.sigma_s[3 * i] != m.sigma_s[3 * i + 2] ||
        m.sigma_a[3 * i] != m.sigma_a[3 * i + 1] || m.sigma_a[3 * i] != m.sigma_a[3 * i + 2])
      {
        this->grey = false;
      }
      if (m.n)
      {
        if (m.n[i] != 1.0f)
        {
          this->refracting = true;
        }
        if (m.n[i] != m.n[0])
        {
          this->graded = true;
        }
      }
    }
    // A little headroom: the trilinear field is bounded by its corners, but
    // floating-point interpolation may overshoot by an ulp.
    this->majorant *= 1.0 + 1e-9;
  }

  /** Cell and weights of p; false outside the points' bounds. */
  bool Locate(const glm::dvec3& p, std::size_t& base, glm::dvec3& f, int* cell = nullptr) const
  {
    const Grid& g = this->M.grid;
    const glm::dvec3 u = (p - g.origin) / g.spacing;
    int ijk[3];
    for (int a = 0; a < 3; ++a)
    {
      if (!(u[a] >= -1e-9 && u[a] <= g.dims[a] - 1 + 1e-9))
      {
        return false;
      }
      const int top = std::max(g.dims[a] - 2, 0);
      ijk[a] = std::clamp(static_cast<int>(std::floor(u[a])), 0, top);
      f[a] = g.dims[a] > 1 ? std::clamp(u[a] - ijk[a], 0.0, 1.0) : 0.0;
      if (cell)
      {
        cell[a] = ijk[a];
      }
    }
    base = ijk[0] + static_cast<std::size_t>(g.dims[0]) * (ijk[1] + g.dims[1] * ijk[2]);
    return true;
  }

  /** Offsets of the 8 corners of the cell at base (dims of 1 reuse the same point). */
  void Corners(std::size_t off[8]) const
  {
    const Grid& g = this->M.grid;
    const std::size_t dx = g.dims[0] > 1 ? 1 : 0;
    const std::size_t dy = g.dims[1] > 1 ? g.dims[0] : 0;
    const std::size_t dz = g.dims[2] > 1 ? static_cast<std::size_t>(g.dims[0]) * g.dims[1] : 0;
    for (int k = 0; k < 8; ++k)
    {
      off[k] = ((k & 1) ? dx : 0) + ((k & 2) ? dy : 0) + ((k & 4) ? dz : 0);
    }
  }

  static double Weight(int k, const glm::dvec3& f)
  {
    return ((k & 1) ? f.x : 1.0 - f.x) * ((k & 2) ? f.y : 1.0 - f.y) * ((k & 4) ? f.z : 1.0 - f.z);
  }

  /** Trilinear sigma_s and sigma_a of channel c; 0 outside. */
  void Coefficients(const glm::dvec3& p, int c, double& ss, double& sa) const
  {
    std::size_t base;
    glm::dvec3 f;
    ss = sa = 0.0;
    if (!this->Locate(p, base, f))
    {
      return;
    }
    std::size_t off[8];
    this->Corners(off);
    for (int k = 0; k < 8; ++k)
    {
      const double w = Weight(k, f);
      ss += w * this->M.sigma_s[3 * (base + off[k]) + c];
      sa += w * this->M.sigma_a[3 * (base + off[k]) + c];
    }
  }

  double Extinction(const glm::dvec3& p, int c) const
  {
    double ss, sa;
    this->Coefficients(p, c, ss, sa);
    return ss + sa;
  }

  /** Trilinear n and its gradient (analytic within the cell); 1 and 0 outside. */
  double Index(const glm::dvec3& p, glm::dvec3* grad) const
  {
    if (grad)
    {
      *grad = glm::dvec3(0.0);
    }
    std::size_t base;
    glm::dvec3 f;
    if (!this->M.n || !this->Locate(p, base, f))
    {
      return 1.0;
    }
    std::size_t off[8];
    this->Corners(off);
    double n = 0.0;
    glm::dvec3 d(0.0);
    for (int k = 0; k < 8; ++k)
    {
      const double v = this->M.n[base + off[k]];
      n += Weight(k, f) * v;
      if (grad)
      {
        const double wx = (k & 1) ? 1.0 : -1.0, wy = (k & 2) ? 1.0 : -1.0,
                     wz = (k & 4) ? 1.0 : -1.0;
        d.x += wx * ((k & 2) ? f.y : 1.0 - f.y) * ((k & 4) ? f.z : 1.0 - f.z) * v;
        d.y += wy * ((k & 1) ? f.x : 1.0 - f.x) * ((k & 4) ? f.z : 1.0 - f.z) * v;
        d.z += wz * ((k & 1) ? f.x : 1.0 - f.x) * ((k & 2) ? f.y : 1.0 - f.y) * v;
      }
    }
    if (grad)
    {
      const Grid& g = this->M.grid;
      for (int a = 0; a < 3; ++a)
      {
        (*grad)[a] = g.dims[a] > 1 ? d[a] / g.spacing[a] : 0.0;
      }
    }
    return n;
  }

  /**
   * Refraction by Snell's law across a face of normal `normal` (unit, any
   * sign) into index n2: keeps the tangential part of v = n dir. Returns
   * false (and reflects v) on total internal reflection.
   */
  static bool Refract(glm::dvec3& v, const glm::dvec3& normal, double n2)
  {
    const double vn = glm::dot(v, normal);
    const glm::dvec3 vt = v - vn * normal;
    const double t2 = glm::dot(vt, vt);
    if (t2 >= n2 * n2)
    {
      v = v - 2.0 * vn * normal;
      return false;
    }
    v = vt + (vn >= 0.0 ? 1.0 : -1.0) * std::sqrt(n2 * n2 - t2) * normal;
    return true;
  }

  /** One RK4 step of length ds of dx/ds = v / n, dv/ds = grad n. */
  void Step(glm::dvec3& x, glm::dvec3& v, double ds) const
  {
    auto deriv = [this](const glm::dvec3& px, const glm::dvec3& pv, glm::dvec3& dx, glm::dvec3& dv)
    {
      const double n = this->Index(px, &dv);
      dx = pv / n;
    };
    glm::dvec3 k1x, k1v, k2x, k2v, k3x, k3v, k4x, k4v;
    deriv(x, v, k1x, k1v);
    deriv(x + 0.5 * ds * k1x, v + 0.5 * ds * k1v, k2x, k2v);
    deriv(x + 0.5 * ds * k2x, v + 0.5 * ds * k2v, k3x, k3v);
    deriv(x + ds * k3x, v + ds * k3v, k4x, k4v);
    x += ds / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
    v += ds / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
    const double n = this->Index(x, nullptr);
    const double len = glm::length(v);
    if (len > 0.0)
    {
      v *= n / len;
    }
  }

  /** The outward normal of the box face nearest to p. */
  glm::dvec3 FaceNormal(const glm::dvec3& p) const
  {
    int best = 0;
    double sign = 1.0, dist = Inf;
    for (int a = 0; a < 3; ++a)
    {
      const double dl = std::abs(p[a] - this->box.lo[a]), dh = std::abs(p[a] - this->box.hi[a]);
      if (dl < dist)
      {
        dist = dl;
        best = a;
        sign = -1.0;
      }
      if (dh < dist)
      {
        dist = dh;
        best = a;
        sign = 1.0;
      }
    }
    glm::dvec3 nrm(0.0);
    nrm[best] = sign;
    return nrm;
  }

  const MaterialVolume& M;
  Box box;
  double h = 1.0;
  glm::dvec3 majorant{ 0.0 };
  bool grey = true;
  bool refracting = false; //!< some n != 1
  bool graded = false;     //!< n varies
};

/**
 * A ray inside the medium: position x, v = n dir, and the path it follows
 * (straight where n is uniform, RK4 otherwise).
 */
struct Tracer
{
  const Medium& med;
  double step; //!< world units

  /**
   * Enters the box from vacuum along unit d from o. On success x is the
   * entry point and v the refracted v. False if it misses.
   */
  bool Enter(
    const glm::dvec3& o, const glm::dvec3& d, bool fromOrigin, glm::dvec3& x, glm::dvec3& v) const
  {
    if (this->med.box.contains(o) && fromOrigin)
    {
      x = o;
      v = d * this->med.Index(o, nullptr);
      return true;
    }
    double t0, t1;
    if (!this->med.box.intersect(o, d, t0, t1) || t1 <= 0.0 || (fromOrigin && t0 < 0.0))
    {
      return false;
    }
    x = o + t0 * d;
    v = d;
    const double n = this->med.Index(x, nullptr);
    if (n != 1.0)
    {
      Medium::Refract(v, this->med.FaceNormal(x), n);
    }
    return true;
  }

  /**
   * Advances along the path by up to `length` (arc length), calling
   * segment(a, b, ds) for each chord. Returns the length travelled; sets
   * `left` when the ray reached the bounds and refracted out (v then is the
   * unit direction in vacuum). A reflection at the bounds keeps it inside.
   */
  template<typename Segment>
  double Advance(glm::dvec3& x, glm::dvec3& v, double length, double maxStep, bool& left,
    Segment&& segment) const
  {
    left = false;
    double travelled = 0.0;
    const bool curved = this->med.graded;
    int guard = 0;
    while (travelled < length)
    {
      const double n = glm::length(v);
      const glm::dvec3 dir = v / n;
      double t0, t1;
      if (!this->med.box.intersect(x, dir, t0, t1))
      {
        t1 = 0.0;
      }
      const double exitDist = std::max(t1, 0.0);
      const double ds = std::min(length - travelled, curved ? this->step : maxStep);
      if (ds < exitDist)
      {
        const glm::dvec3 a = x;
        if (curved)
        {
          this->med.Step(x, v, ds);
        }
        else
        {
          x += ds * dir;
        }
        if (this->med.box.contains(x))
        {
          segment(a, x, ds);
          travelled += ds;
          continue;
        }
        // The curve left the box inside the step: end the step on the chord's exit.
        x = a;
        v = n * dir;
      }
      // Reaches the bounds within this step: go straight to the exit point.
      const glm::dvec3 a = x;
      x = x + exitDist * dir;
      segment(a, x, exitDist);
      travelled += exitDist;
      const glm::dvec3 nrm = this->med.FaceNormal(x);
      glm::dvec3 vout = v;
      if (Medium::Refract(vout, nrm, 1.0))
      {
        v = glm::normalize(vout);
        left = true;
        return travelled;
      }
      v = vout; // total internal reflection
      if (++guard > 1000000)
      {
        left = true;
        return travelled;
      }
    }
    return travelled;
  }
};

/** Track-length tally of a chord into the dual cells of the grid points. */
struct Tally
{
  const Grid* grid = nullptr;
  std::vector<double>* sum = nullptr; //!< 3 per point

  void Add(const glm::dvec3& a, const glm::dvec3& b, double ds, const glm::dvec3& w) const
  {
    if (ds <= 0.0)
    {
      return;
    }
    const Grid& g = *this->grid;
    // Dual cells are the unit cells of u + 1/2 (u the index coordinates).
    const glm::dvec3 ua = (a - g.origin) / g.spacing + 0.5;
    const glm::dvec3 ub = (b - g.origin) / g.spacing + 0.5;
    const glm::dvec3 du = ub - ua;
    int cell[3], stepDir[3];
    double tNext[3], tDelta[3];
    for (int k = 0; k < 3; ++k)
    {
      cell[k] = std::clamp(static_cast<int>(std::floor(ua[k])), 0, g.dims[k] - 1);
      if (du[k] > 0.0)
      {
        stepDir[k] = 1;
        tNext[k] = (cell[k] + 1 - ua[k]) / du[k];
        tDelta[k] = 1.0 / du[k];
      }
      else if (du[k] < 0.0)
      {
        stepDir[k] = -1;
        tNext[k] = (cell[k] - ua[k]) / du[k];
        tDelta[k] = -1.0 / du[k];
      }
      else
      {
        stepDir[k] = 0;
        tNext[k] = Inf;
        tDelta[k] = Inf;
      }
    }
    double t = 0.0;
    while (t < 1.0)
    {
      int k = 0;
      if (tNext[1] < tNext[k])
      {
        k = 1;
      }
      if (tNext[2] < tNext[k])
      {
        k = 2;
      }
      const double tEnd = std::min(tNext[k], 1.0);
      const std::size_t j =
        cell[0] + static_cast<std::size_t>(g.dims[0]) * (cell[1] + g.dims[1] * cell[2]);
      const double len = (tEnd - t) * ds;
      (*this->sum)[3 * j] += w.x * len;
      (*this->sum)[3 * j + 1] += w.y * len;
      (*this->sum)[3 * j + 2] += w.z * len;
      t = tEnd;
      if (t >= 1.0)
      {
        break;
      }
      cell[k] = std::clamp(cell[k] + stepDir[k], 0, g.dims[k] - 1);
      tNext[k] += tDelta[k];
    }
  }
};

int ThreadCount(const ReferenceSettings& s)
{
  int t = s.threads > 0 ? s.threads : static_cast<int>(std::thread::hardware_concurrency());
  return std::max(1, t);
}

template<typename Work>
void Parallel(int threads, Work&& work)
{
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t)
  {
    pool.emplace_back([&work, t]() { work(t); });
  }
  for (auto& th : pool)
  {
    th.join();
  }
}

std::string Validate(const MaterialVolume& m, const std::vector<Light>& lights)
{
  const Grid& g = m.grid;
  if (g.dims[0] < 1 || g.dims[1] < 1 || g.dims[2] < 1 || !m.sigma_s || !m.sigma_a)
  {
    return "empty material";
  }
  if (!(g.spacing.x > 0.0 && g.spacing.y > 0.0 && g.spacing.z > 0.0))
  {
    return "spacing must be positive";
  }
  for (std::size_t i = 0; i < 3 * g.numberOfPoints(); ++i)
  {
    if (!(m.sigma_s[i] >= 0.0f && m.sigma_a[i] >= 0.0f) || !std::isfinite(m.sigma_s[i]) ||
      !std::isfinite(m.sigma_a[i]))
    {
      return "coefficients must be finite and non-negative";
    }
  }
  if (m.n)
  {
    for (std::size_t i = 0; i < g.numberOfPoints(); ++i)
    {
      if (!(m.n[i] >= 1.0f && m.n[i] <= 10.0f))
      {
        return "n must be in [1, 10]";
      }
    }
  }
  for (const Light& l : lights)
  {
    if (l.type == Light::Type::Directional && glm::length(l.focalPoint - l.position) <= 0.0)
    {
      return "directional light without direction";
    }
  }
  return std::string();
}

/** Contribution of the light at x as seen along a straight shadow ray: direction and radiance. */
bool LightSample(
  const Light& l, const glm::dvec3& x, glm::dvec3& toLight, double& dist, glm::dvec3& incident)
{
  if (l.type == Light::Type::Directional)
  {
    toLight = -glm::normalize(l.focalPoint - l.position);
    dist = Inf;
    incident = l.strength(); // irradiance across the beam
    return true;
  }
  const glm::dvec3 d = l.position - x;
  dist = glm::length(d);
  if (dist <= 0.0)
  {
    return false;
  }
  toLight = d / dist;
  if (l.type == Light::Type::Spot)
  {
    const glm::dvec3 axis = glm::normalize(l.focalPoint - l.position);
    const double cosCone = std::cos(glm::radians(std::min(l.coneAngle, 180.0)));
    if (glm::dot(-toLight, axis) < cosCone)
    {
      return false;
    }
  }
  incident = l.strength() / (dist * dist);
  return true;
}

/** Distance along (x, d) to the front side of the ground plane, or Inf (none, or not towards it).
 */
double FloorHit(const GroundPlane* floor, const glm::dvec3& x, const glm::dvec3& d)
{
  if (!floor)
  {
    return Inf;
  }
  const glm::dvec3 N = floor->unitNormal();
  const double height = glm::dot(x - floor->origin, N), dn = glm::dot(d, N);
  return height > 0.0 && dn < 0.0 ? -height / dn : Inf;
}

/** A direction about the unit normal N with pdf cos(theta) / pi. */
glm::dvec3 CosineDirection(const glm::dvec3& N, Random& rng)
{
  glm::dvec3 u, w;
  Basis(N, u, w);
  const double r2 = rng.uniform(), phi = 2.0 * Pi * rng.uniform();
  const double r = std::sqrt(r2);
  return glm::normalize(r * std::cos(phi) * u + r * std::sin(phi) * w + std::sqrt(1.0 - r2) * N);
}

/** Ratio-tracking transmittance of channel c along a straight segment from x. */
double RatioTrack(
  const Medium& med, const glm::dvec3& x, const glm::dvec3& d, double dist, int c, Random& rng)
{
  double t0, t1;
  if (!med.box.intersect(x, d, t0, t1))
  {
    return 1.0;
  }
  t0 = std::max(t0, 0.0);
  t1 = std::min(t1, dist);
  const double maj = med.majorant[c];
  if (!(maj > 0.0) || t1 <= t0)
  {
    return 1.0;
  }
  double T = 1.0, t = t0;
  while (true)
  {
    t -= std::log(1.0 - rng.uniform()) / maj;
    if (t >= t1)
    {
      return T;
    }
    T *= 1.0 - med.Extinction(x + t * d, c) / maj;
    if (T <= 0.0)
    {
      return 0.0;
    }
  }
}

/** One camera path of channel c (or RGB when grey): path tracing with NEE. */
glm::dvec3 TracePath(const Medium& med, const std::vector<Light>& lights, const EnvironmentMap* env,
  const GroundPlane* floor, const ReferenceSettings& s, glm::dvec3 o, glm::dvec3 d, int c,
  glm::dvec3 mask, Random& rng)
{
  glm::dvec3 L(0.0);
  double t0, t1;
  if ((!med.box.intersect(o, d, t0, t1) || t1 <= 0.0) && FloorHit(floor, o, d) == Inf)
  {
    if (env)
    {
      L += mask * EnvironmentRadiance(*env, d);
    }
    return L;
  }
  glm::dvec3 x = o;
  const double maj = med.majorant[c];
  double beta = 1.0;
  int order = 0;
  while (true)
  {
    // Delta tracking to the next real collision, the floor or the exit.
    const bool box = med.box.intersect(x, d, t0, t1) && t1 > 0.0;
    const double tFloor = FloorHit(floor, x, d);
    double t = box ? std::max(t0, 0.0) : 0.0;
    const double tEnd = box ? std::min(t1, tFloor) : 0.0;
    bool collided = false;
    if (box && maj > 0.0)
    {
      while (true)
      {
        t -= std::log(1.0 - rng.uniform()) / maj;
        if (t >= tEnd)
        {
          break;
        }
        if (rng.uniform() * maj < med.Extinction(x + t * d, c))
        {
          collided = true;
          break;
        }
      }
    }
    if (!collided && tFloor < Inf)
    {
      // The floor: Lambertian, radiance albedo / pi times its irradiance.
      x += tFloor * d;
      const glm::dvec3 N = floor->unitNormal();
      mask *= floor->albedo;
      ++order;
      for (const Light& l : lights)
      {
        glm::dvec3 wl, incident;
        double dist;
        const double cosine = LightSample(l, x, wl, dist, incident) ? glm::dot(wl, N) : 0.0;
        if (cosine > 0.0)
        {
          L += beta * RatioTrack(med, x, wl, dist, c, rng) * cosine / Pi * mask * incident;
        }
      }
      // No roulette here: a path returns to the floor only after scattering
      // in the medium, where the roulette acts.
      if (s.maxScatteringOrder >= 0 && order >= s.maxScatteringOrder)
      {
        return L;
      }
      d = CosineDirection(N, rng);
      continue;
    }
    if (!collided)
    {
      if (order == 0 && env)
      {
        L += beta * mask * EnvironmentRadiance(*env, d);
      }
      return L;
    }
    x += t * d;
    double ss, sa;
    med.Coefficients(x, c, ss, sa);
    beta *= ss / (ss + sa);
    ++order;
    if (beta <= 0.0 || s.maxScatteringOrder == 0)
    {
      return L;
    }
    for (const Light& l : lights)
    {
      glm::dvec3 wl, incident;
      double dist;
      if (!LightSample(l, x, wl, dist, incident) || FloorHit(floor, x, wl) < dist)
      {
        continue;
      }
      const double T = RatioTrack(med, x, wl, dist, c, rng);
      L += beta * T / (4.0 * Pi) * mask * incident;
    }
    if (s.maxScatteringOrder >= 0 && order >= s.maxScatteringOrder)
    {
      return L;
    }
    if (order >= s.rouletteOrder)
    {
      const double q = std::min(1.0, beta);
      if (rng.uniform() >= q)
      {
        return L;
      }
      beta /= q;
    }
    d = IsotropicDirection(rng);
  }
}

/**
 * One camera path of channel c (or RGB when grey) lit by the environment
 * alone: curved free flights by delta tracking (as the photons'), albedo
 * weighting at real collisions, isotropic re-emission, Russian roulette; the
 * path scores the environment's radiance where it leaves the bounds. Nothing
 * is connected to a light and nothing is tallied. The walk carries the basic
 * radiance L / n^2, which the curved flights conserve; camera and sky are both
 * in vacuum.
 */
glm::dvec3 TraceSkyPath(const Medium& med, const Tracer& tracer, const EnvironmentMap& env,
  const ReferenceSettings& s, const glm::dvec3& o, const glm::dvec3& d, int c,
  const glm::dvec3& mask, Random& rng)
{
  glm::dvec3 x, v;
  if (!tracer.Enter(o, d, true, x, v))
  {
    return mask * EnvironmentRadiance(env, d);
  }
  const double maj = med.majorant[c];
  double beta = 1.0;
  int order = 0;
  auto none = [](const glm::dvec3&, const glm::dvec3&, double) {};
  while (true)
  {
    const double t = maj > 0.0 ? -std::log(1.0 - rng.uniform()) / maj : Inf;
    bool left = false;
    tracer.Advance(x, v, t, Inf, left, none);
    if (left)
    {
      return beta * mask * EnvironmentRadiance(env, v);
    }
    double ss, sa;
    med.Coefficients(x, c, ss, sa);
    if (!(rng.uniform() * maj < ss + sa))
    {
      continue; // null collision
    }
    beta *= ss / (ss + sa);
    ++order;
    if (!(beta > 0.0) || (s.maxScatteringOrder >= 0 && order > s.maxScatteringOrder))
    {
      return glm::dvec3(0.0);
    }
    if (order >= s.rouletteOrder)
    {
      const double q = std::min(1.0, beta);
      if (rng.uniform() >= q)
      {
        return glm::dvec3(0.0);
      }
      beta /= q;
    }
    v = med.Index(x, nullptr) * IsotropicDirection(rng);
  }
}

/** The box's bounding sphere. */
void BoundingSphere(const Medium& med, glm::dvec3& center, double& radius)
{
  center = 0.5 * (med.box.lo + med.box.hi);
  radius = 0.5 * glm::length(med.box.hi - med.box.lo) * (1.0 + 1e-9) + 1e-12;
}

/** Emission of one photon of the light: origin, direction, power (per unit photon). */
struct Emitter
{
  Light light;
  glm::dvec3 center{ 0.0 };
  double radius = 0.0;
  // Derived:
  glm::dvec3 axis{ 0.0 }, u{ 0.0 }, w{ 0.0 };
  double cosMax = -1.0;
  double solidAngle = 4.0 * Pi;
  bool rejectOutsideSpot = false;
  double cosSpot = -1.0;
  glm::dvec3 spotAxis{ 0.0 };

  void Setup()
  {
    const Light& l = this->light;
    if (l.type == Light::Type::Directional)
    {
      this->axis = glm::normalize(l.focalPoint - l.position);
      Basis(this->axis, this->u, this->w);
      return;
    }
    const glm::dvec3 toCenter = this->center - l.position;
    const double D = glm::length(toCenter);
    double cosBound = -1.0;
    glm::dvec3 boundAxis(0.0, 0.0, 1.0);
    if (D > this->radius)
    {
      cosBound = std::sqrt(1.0 - (this->radius / D) * (this->radius / D));
      boundAxis = toCenter / D;
    }
    this->axis = boundAxis;
    this->cosMax = cosBound;
    if (l.type == Light::Type::Spot)
    {
      this->spotAxis = glm::normalize(l.focalPoint - l.position);
      this->cosSpot = std::cos(glm::radians(std::min(l.coneAngle, 180.0)));
      if (1.0 - this->cosSpot < 1.0 - cosBound)
      {
        this->axis = this->spotAxis; // sample the (smaller) spot cone
        this->cosMax = this->cosSpot;
      }
      else
      {
        this->rejectOutsideSpot = true;
      }
    }
    this->solidAngle = 2.0 * Pi * (1.0 - this->cosMax);
  }

  /** Samples a photon; weight is the power per photon times the count (W), per channel. */
  bool Sample(Random& rng, glm::dvec3& o, glm::dvec3& d, glm::dvec3& power) const
  {
    const Light& l = this->light;
    if (l.type == Light::Type::Directional)
    {
      const double r = this->radius * std::sqrt(rng.uniform());
      const double phi = 2.0 * Pi * rng.uniform();
      o = this->center - 2.0 * this->radius * this->axis +
        r * (std::cos(phi) * this->u + std::sin(phi) * this->w);
      d = this->axis;
      power = l.strength() * (Pi * this->radius * this->radius);
      return true;
    }
    o = l.position;
    d =
      this->cosMax <= -1.0 ? IsotropicDirection(rng) : ConeDirection(this->axis, this->cosMax, rng);
    if (this->rejectOutsideSpot && glm::dot(d, this->spotAxis) < this->cosSpot)
    {
      return false;
    }
    power = l.strength() * this->solidAngle;
    return true;
  }
};

struct PhotonBudget
{
  glm::dvec3 entered{ 0.0 }, absorbed{ 0.0 }, escaped{ 0.0 }, roulette{ 0.0 }, cut{ 0.0 };
  glm::dvec3 escapedUnscattered{ 0.0 };
};

/** The random walk of one photon of channel c (or RGB when grey) with power P. */
void WalkPhoton(const Medium& med, const Tracer& tracer, const Tally& tally,
  const ReferenceSettings& s, const glm::dvec3& o, const glm::dvec3& d, glm::dvec3 P, int c,
  Random& rng, PhotonBudget& budget)
{
  glm::dvec3 x, v;
  if (!tracer.Enter(o, d, true, x, v))
  {
    return;
  }
  budget.entered += P;
  const double maj = med.majorant[c];
  const glm::dvec3 P0 = P;
  int order = 0;
  auto segment = [&](const glm::dvec3& a, const glm::dvec3& b, double ds)
  { tally.Add(a, b, ds, P); };
  while (true)
  {
    const double t = maj > 0.0 ? -std::log(1.0 - rng.uniform()) / maj : Inf;
    bool left = false;
    tracer.Advance(x, v, t, Inf, left, segment);
    if (left)
    {
      budget.escaped += P;
      if (order == 0)
      {
        budget.escapedUnscattered += P;
      }
      return;
    }
    double ss, sa;
    med.Coefficients(x, c, ss, sa);
    if (!(rng.uniform() * maj < ss + sa))
    {
      continue; // null collision
    }
    budget.absorbed += P * (sa / (ss + sa));
    P *= ss / (ss + sa);
    ++order;
    if (s.maxScatteringOrder >= 0 && order >= s.maxScatteringOrder)
    {
      budget.cut += P;
      return;
    }
    const double ratio = P0[c] > 0.0 ? P[c] / P0[c] : 0.0;
    if (order >= s.rouletteOrder && ratio < 0.25)
    {
      const double q = ratio / 0.25;
      if (rng.uniform() >= q)
      {
        budget.roulette -= P;
        return;
      }
      budget.roulette += P * (1.0 / q - 1.0);
      P /= q;
    }
    if (!(P[c] > 0.0))
    {
      return;
    }
    v = med.Index(x, nullptr) * IsotropicDirection(rng);
  }
}

/** The photon pass: fills result.fluence and the budget. */
void PhotonPass(const Medium& med, const std::vector<Light>& lights, const ReferenceSettings& s,
  ReferenceResult& result)
{
  const Grid& g = med.M.grid;
  const std::size_t np = g.numberOfPoints();
  const int threads = ThreadCount(s);
  const Tracer tracer{ med, s.stepSize * med.h };
  glm::dvec3 center;
  double radius;
  BoundingSphere(med, center, radius);
  std::vector<Emitter> emitters;
  for (const Light& l : lights)
  {
    Emitter e;
    e.light = l;
    e.center = center;
    e.radius = radius;
    e.Setup();
    emitters.push_back(e);
  }
  const std::uint64_t chunk = 4096;
  const std::uint64_t N = std::max<std::uint64_t>(1, s.photonsPerLight);
  const std::uint64_t chunks = (N + chunk - 1) / chunk;
  const int channels = med.grey ? 1 : 3;
  const std::uint64_t jobs = emitters.size() * channels * chunks;
  std::vector<std::vector<double>> sums(threads);
  std::vector<PhotonBudget> budgets(threads);
  Parallel(threads,
    [&](int t)
    {
      sums[t].assign(3 * np, 0.0);
      Tally tally{ &g, &sums[t] };
      for (std::uint64_t job = t; job < jobs; job += threads)
      {
        const std::uint64_t k = job % chunks;
        const int c = static_cast<int>((job / chunks) % channels);
        const std::size_t li = job / (chunks * channels);
        glm::dvec3 mask(0.0);
        if (med.grey)
        {
          mask = glm::dvec3(1.0);
        }
        else
        {
          mask[c] = 1.0;
        }
        Random rng(Mix(s.seed, job));
        const std::uint64_t end = std::min(N, (k + 1) * chunk);
        for (std::uint64_t p = k * chunk; p < end; ++p)
        {
          glm::dvec3 o, d, power;
          if (!emitters[li].Sample(rng, o, d, power))
          {
            continue;
          }
          WalkPhoton(med, tracer, tally, s, o, d, mask * power / double(N), c, rng, budgets[t]);
        }
      }
    });
  result.fluence.assign(3 * np, 0.0f);
  std::vector<double> total(3 * np, 0.0);
  for (int t = 0; t < threads; ++t)
  {
    for (std::size_t i = 0; i < 3 * np; ++i)
    {
      total[i] += sums[t][i];
    }
    result.powerEntered += budgets[t].entered;
    result.powerAbsorbed += budgets[t].absorbed;
    result.powerEscaped += budgets[t].escaped;
    result.powerRouletteNet += budgets[t].roulette;
    result.powerCut += budgets[t].cut;
    result.powerEscapedUnscattered += budgets[t].escapedUnscattered;
  }
  for (int z = 0; z < g.dims[2]; ++z)
  {
    for (int y = 0; y < g.dims[1]; ++y)
    {
      for (int x = 0; x < g.dims[0]; ++x)
      {
        auto half = [](int i, int n) { return (n > 1 && (i == 0 || i == n - 1)) ? 0.5 : 1.0; };
        const double vol = g.spacing.x * half(x, g.dims[0]) * g.spacing.y * half(y, g.dims[1]) *
          g.spacing.z * half(z, g.dims[2]);
        const std::size_t j = x + static_cast<std::size_t>(g.dims[0]) * (y + g.dims[1] * z);
        for (int c = 0; c < 3; ++c)
        {
          result.fluence[3 * j + c] = static_cast<float>(total[3 * j + c] / vol);
        }
      }
    }
  }
  result.photons = N * emitters.size() * channels;
}

/** Trilinear fluence (channel c) at p. */
double FluenceAt(const Medium& med, const std::vector<float>& phi, const glm::dvec3& p, int c)
{
  std::size_t base;
  glm::dvec3 f;
  if (!med.Locate(p, base, f))
  {
    return 0.0;
  }
  std::size_t off[8];
  med.Corners(off);
  double v = 0.0;
  for (int k = 0; k < 8; ++k)
  {
    v += Medium::Weight(k, f) * phi[3 * (base + off[k]) + c];
  }
  return v;
}

/** A camera ray marched through the medium with the fluence as source (all channels). */
glm::dvec3 MarchRay(const Medium& med, const Tracer& tracer, const std::vector<float>& phi,
  const EnvironmentMap* env, const glm::dvec3& o, const glm::dvec3& d)
{
  glm::dvec3 x, v;
  if (!tracer.Enter(o, d, true, x, v))
  {
    return env ? EnvironmentRadiance(*env, d) : glm::dvec3(0.0);
  }
  glm::dvec3 Lb(0.0), T(1.0);
  const Grid& g = med.M.grid;
  // One piece inside a single grid cell: sigma_t is a cubic along it (exact
  // with Simpson's rule); the source is taken at the piece's midpoint.
  auto piece = [&](const glm::dvec3& a, const glm::dvec3& b, double ds)
  {
    const glm::dvec3 m = 0.5 * (a + b);
    const double n = med.Index(m, nullptr);
    for (int c = 0; c < 3; ++c)
    {
      double ss, sa;
      med.Coefficients(m, c, ss, sa);
      const double tau = ds * (med.Extinction(a, c) + 4.0 * (ss + sa) + med.Extinction(b, c)) / 6.0;
      const double S = ss > 0.0 ? ss * FluenceAt(med, phi, m, c) / (4.0 * Pi * n * n) : 0.0;
      const double e = std::exp(-tau);
      // Integral of S exp(-tau s' / ds) over the piece: S ds (1 - e^-tau) / tau.
      const double w = tau > 1e-8 ? ds * (1.0 - e) / tau : ds;
      Lb[c] += T[c] * S * w;
      T[c] *= e;
    }
  };
  auto segment = [&](const glm::dvec3& a, const glm::dvec3& b, double ds)
  {
    if (ds <= 0.0)
    {
      return;
    }
    // Split the chord where it crosses the grid's cell planes.
    const glm::dvec3 ua = (a - g.origin) / g.spacing, ub = (b - g.origin) / g.spacing;
    double cuts[64];
    int count = 0;
    for (int k = 0; k < 3; ++k)
    {
      const double lo = std::min(ua[k], ub[k]), hi = std::max(ua[k], ub[k]);
      for (double q = std::floor(lo) + 1.0; q < hi && count < 60; q += 1.0)
      {
        cuts[count++] = (q - ua[k]) / (ub[k] - ua[k]);
      }
    }
    std::sort(cuts, cuts + count);
    double t = 0.0;
    for (int k = 0; k <= count; ++k)
    {
      const double tEnd = k < count ? cuts[k] : 1.0;
      if (tEnd > t)
      {
        piece(a + t * (b - a), a + tEnd * (b - a), (tEnd - t) * ds);
      }
      t = tEnd;
    }
  };
  bool left = false;
  // The march ends where the ray leaves the bounds (a generous length limit).
  const double limit = 64.0 * glm::length(med.box.hi - med.box.lo) + 1.0;
  double travelled = 0.0;
  while (!left && travelled < limit)
  {
    travelled += tracer.Advance(x, v, limit - travelled, tracer.step, left, segment);
  }
  if (left && env)
  {
    Lb += T * EnvironmentRadiance(*env, v);
  }
  return Lb;
}
}

//------------------------------------------------------------------------------
std::vector<glm::dvec3> ReferenceRayPath(const MaterialVolume& material, const glm::dvec3& origin,
  const glm::dvec3& direction, double step, int steps)
{
  const Medium med(material);
  std::vector<glm::dvec3> path{ origin };
  glm::dvec3 x = origin;
  glm::dvec3 v = glm::normalize(direction) * med.Index(origin, nullptr);
  for (int k = 0; k < steps; ++k)
  {
    med.Step(x, v, step);
    if (!med.box.contains(x))
    {
      break;
    }
    path.push_back(x);
  }
  return path;
}

//------------------------------------------------------------------------------
ReferenceResult ReferenceFluence(
  const MaterialVolume& material, const std::vector<Light>& lights, const ReferenceSettings& s)
{
  const auto start = std::chrono::steady_clock::now();
  ReferenceResult result;
  result.error = Validate(material, lights);
  if (!result.error.empty())
  {
    return result;
  }
  const Medium med(material);
  PhotonPass(med, lights, s, result);
  result.ok = true;
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

//------------------------------------------------------------------------------
ReferenceResult RenderReference(const MaterialVolume& material, const std::vector<Light>& lights,
  const Camera& camera, const EnvironmentMap* environment, const ReferenceSettings& s)
{
  const auto start = std::chrono::steady_clock::now();
  ReferenceResult result;
  result.error = Validate(material, lights);
  if (result.error.empty() && (camera.width < 1 || camera.height < 1 || camera.samplesPerPixel < 1))
  {
    result.error = "camera needs a positive size and samplesPerPixel";
  }
  const bool tracing = s.method == ReferenceSettings::Method::PathTracing;
  const bool sky = s.method == ReferenceSettings::Method::SkyTracing;
  const bool marching = s.method == ReferenceSettings::Method::FluenceMarching;
  const EnvironmentMap* env = (environment && !environment->empty()) ? environment : nullptr;
  if (result.error.empty() && sky && (!lights.empty() || !env || s.plane.enabled))
  {
    result.error = "SkyTracing is lit by the environment alone: it needs an environment, no "
                   "lights and no ground plane";
  }
  if (result.error.empty() && s.maxScatteringOrder == 0 && marching)
  {
    result.error =
      "FluenceMarching renders scattering orders from 1: maxScatteringOrder -1 or >= 1";
  }
  if (!result.error.empty())
  {
    return result;
  }
  const Medium med(material);
  if (tracing && med.refracting)
  {
    result.error = "PathTracing needs n = 1 everywhere (use FluenceMarching)";
    return result;
  }
  if (s.plane.enabled && (!tracing || s.plane.checkerboard))
  {
    result.error = "the reference's ground plane needs PathTracing and no checkerboard";
    return result;
  }
  const GroundPlane* floor = s.plane.enabled ? &s.plane : nullptr;
  if (marching && s.fluence)
  {
    if (s.fluence->size() != 3 * material.grid.numberOfPoints())
    {
      result.error = "the given fluence does not match the grid";
      return result;
    }
    result.fluence = *s.fluence;
  }
  else if (marching)
  {
    PhotonPass(med, lights, s, result);
  }
  const Tracer tracer{ med, s.stepSize * med.h };
  const int W = camera.width, H = camera.height, spp = camera.samplesPerPixel;
  result.width = W;
  result.height = H;
  result.radiance.assign(3 * static_cast<std::size_t>(W) * H, 0.0f);
  result.standardError.assign(3 * static_cast<std::size_t>(W) * H, 0.0f);
  const double aspect = double(W) / H;
  std::atomic<int> nextRow{ 0 };
  Parallel(ThreadCount(s),
    [&](int)
    {
      for (int j = nextRow++; j < H; j = nextRow++)
      {
        for (int i = 0; i < W; ++i)
        {
          const std::size_t pix = i + static_cast<std::size_t>(W) * j;
          Random rng(Mix(s.seed ^ 0xC0FFEEull, pix));
          glm::dvec3 sum(0.0), sum2(0.0);
          for (int k = 0; k < spp; ++k)
          {
            const double jx = s.pixelJitter ? rng.uniform() : 0.5;
            const double jy = s.pixelJitter ? rng.uniform() : 0.5;
            const double sx = (2.0 * (i + jx) / W - 1.0) * aspect;
            const double sy = 2.0 * (j + jy) / H - 1.0;
            glm::dvec3 o, d;
            CameraRay(camera, sx, sy, o, d);
            glm::dvec3 L(0.0);
            if (marching)
            {
              L = MarchRay(med, tracer, result.fluence, env, o, d);
            }
            else if (sky && med.grey)
            {
              L = TraceSkyPath(med, tracer, *env, s, o, d, 0, glm::dvec3(1.0), rng);
            }
            else if (sky)
            {
              for (int c = 0; c < 3; ++c)
              {
                glm::dvec3 mask(0.0);
                mask[c] = 1.0;
                L += TraceSkyPath(med, tracer, *env, s, o, d, c, mask, rng);
              }
            }
            else if (med.grey)
            {
              L = TracePath(med, lights, env, floor, s, o, d, 0, glm::dvec3(1.0), rng);
            }
            else
            {
              for (int c = 0; c < 3; ++c)
              {
                glm::dvec3 mask(0.0);
                mask[c] = 1.0;
                L += TracePath(med, lights, env, floor, s, o, d, c, mask, rng);
              }
            }
            sum += L;
            sum2 += L * L;
          }
          for (int c = 0; c < 3; ++c)
          {
            const double mean = sum[c] / spp;
            const double var =
              spp > 1 ? std::max(0.0, (sum2[c] / spp - mean * mean)) / (spp - 1) : 0.0;
            result.radiance[3 * pix + c] = static_cast<float>(mean);
            result.standardError[3 * pix + c] = static_cast<float>(std::sqrt(var));
          }
        }
      }
    });
  result.ok = true;
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}
