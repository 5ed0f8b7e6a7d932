// The view pass (rs::LightTransport::Render) against closed-form optics:
//  1. Beer-Lambert: a camera looking through a homogeneous absorbing slab at a
//     uniform environment sees L_env exp(-sigma_a d) per channel (1%).
//  2. Gradient-index refraction: in a slab whose index varies along y,
//     n = n0 + g y, parallel to its faces, a camera ray entering along the
//     face normal at height y0 keeps Snell's invariant across grad n
//     (v_z = n(y0)) and follows n(y(z)) = n(y0) cosh(g z / n(y0)); it leaves
//     through the far face (where only v_z changes) at
//       sin(theta_out) = sqrt(n(y1)^2 - n(y0)^2) = n(y0) sinh(g D / n(y0)).
//     The exit angle must match within 0.05 degree (measured 0.022 with the
//     leapfrog step, 0.079 with the explicit Euler step); without bending it
//     is 0. Run with GradientSmoothing 1: the closed form's faces are sharp.
//     D is the thickness the index field has: its point samples, trilinear
//     between the last material point and the vacuum point next to it (and
//     then smoothed, which keeps the integral), put the index step half a
//     voxel outside the outermost points, so D = (points - 1) h + h.
//  3. Ground plane, unshadowed: radiance (albedo / pi) E cos(theta) (1%),
//     also across the edge of the launch box's shadow, where the light rays'
//     deposits meet the unobstructed light (3%: the deposits' noise).
//  4. Shadow of a purely absorbing sphere of radius R: at the shadow's centre
//     the plane's radiance is (albedo / pi) E exp(-2 sigma_a R) (3%, the
//     deposit estimate of the light rays). R = 12.5 voxels: the voxelised
//     sphere's central columns then hold 25 points whose trilinear extinction
//     integrates to exactly 2 R sigma_a.
//  5. A gradient-index ball lens (parabolic profile) focuses parallel light
//     with spherical aberration: on a plane beyond the paraxial focus the
//     light rays' deposits form a caustic ring. Its radius must match the
//     turning point of the landing height of rays traced independently (RK4
//     on the ray equation with the analytic index) within 1 voxel.
//  6. The environment sampled into directional lights keeps its power and
//     directions (see TestEnvironmentLights).
//  7. Progressive rendering: four renders of one sample each (firstSample
//     0..3 of totalSamples 4), averaged, equal one render of four samples
//     (within float rounding, 1e-6 of the peak), while one sample alone
//     differs from it; a sample range outside the image's samples is refused.
#include "rsLatticeTestUtilities.h"
#include "rsLightTransport.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace
{
constexpr double Pi = 3.14159265358979323846;

bool Check(bool ok, const char* what)
{
  if (!ok)
  {
    std::printf("ERROR: %s\n", what);
  }
  return ok;
}

rs::EnvironmentMap UniformEnvironment(const glm::dvec3& L)
{
  rs::EnvironmentMap env;
  env.width = 16;
  env.height = 8;
  for (int i = 0; i < env.width * env.height; ++i)
  {
    env.radiance.push_back(static_cast<float>(L.x));
    env.radiance.push_back(static_cast<float>(L.y));
    env.radiance.push_back(static_cast<float>(L.z));
  }
  return env;
}

/** Parallel camera looking along -z at the centre of the grid, covering `half` world units. */
rs::Camera TopCamera(const rs::Grid& g, double half, int pixels)
{
  rs::Camera c;
  const glm::dvec3 mid = 0.5 * (g.lower() + g.upper());
  c.position = mid + glm::dvec3(0, 0, 10.0 * (g.upper().z - g.lower().z) + 10.0);
  c.focalPoint = mid;
  c.viewUp = glm::dvec3(0, 1, 0);
  c.parallelProjection = true;
  c.parallelScale = half;
  c.width = c.height = pixels;
  return c;
}

bool TestBeerLambert(rs::LightTransport& t)
{
  const glm::dvec3 sa(0.02, 0.05, 0.1); // per world unit
  // 24 x 24 x 41 points of spacing 0.5: thickness d = 20 along z.
  rslt::Medium m = rslt::MakeMedium(24, 24, 41, [](int, int, int, float&, float&, float&) {});
  m.grid.spacing = glm::dvec3(0.5);
  m.grid.origin = glm::dvec3(3.0, -2.0, 1.0);
  for (std::size_t i = 0; i < m.grid.numberOfPoints(); ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      m.sa[3 * i + c] = static_cast<float>(sa[c]);
    }
  }
  const double d = 20.0;
  const glm::dvec3 Lenv(1.0, 2.0, 3.0);
  const rs::EnvironmentMap env = UniformEnvironment(Lenv);
  rs::ViewSettings view;
  view.camera = TopCamera(m.grid, 4.0, 16);
  view.environment = &env;
  rs::TransportSettings settings;
  std::vector<float> phi(3 * m.grid.numberOfPoints(), 0.0f);
  rs::ViewResult r;
  if (!t.Render(m.volume(), phi, {}, rs::PlaneIrradiance(), settings, view, r))
  {
    std::printf("ERROR: Render failed: %s\n", t.LastError().c_str());
    return false;
  }
  double worst = 0.0;
  for (std::size_t p = 0; p < r.radiance.size() / 3; ++p)
  {
    for (int c = 0; c < 3; ++c)
    {
      const double expected = Lenv[c] * std::exp(-sa[c] * d);
      worst = std::max(worst, std::abs(r.radiance[3 * p + c] / expected - 1.0));
      worst = std::max(worst, std::abs(r.transmittance[3 * p + c] / std::exp(-sa[c] * d) - 1.0));
    }
  }
  std::printf("Beer-Lambert through d = %g: worst relative error %.2e (%zu pixels)\n", d, worst,
    r.radiance.size() / 3);
  return Check(worst < 0.01, "slab transmittance off by more than 1%");
}

bool TestGradientIndex(rs::LightTransport& t)
{
  // n = n0 + g y over 64 voxels in y, thickness D = 40 voxels along z.
  const double n0 = 1.1, g = 0.01;
  const int nz = 41;
  rslt::Medium m = rslt::MakeMedium(24, 64, nz,
    [&](int, int y, int, float&, float&, float& n) { n = static_cast<float>(n0 + g * y); });
  const double D = nz; // (nz - 1) h + h, see the file comment
  rs::ViewSettings view;
  rs::Camera& c = view.camera;
  // A column of pixels at x = 12 looking along -z, y from 8 to 40.
  c.position = glm::dvec3(12.0, 24.0, 200.0);
  c.focalPoint = glm::dvec3(12.0, 24.0, 0.0);
  c.viewUp = glm::dvec3(0, 1, 0);
  c.parallelProjection = true;
  c.parallelScale = 16.0;
  c.width = 1;
  c.height = 9;
  view.exitDirections = true;
  rs::TransportSettings settings;
  settings.stepSize = 0.25;
  // The closed form has sharp faces half a spacing past the outer points; the
  // smoothed n (1 voxel) resolves them (0.022 degree). With the point samples
  // (GradientSmoothing 0, the default) n jumps within one cell there and the
  // exit angle depends on where the steps fall in it: up to 0.070 degree.
  settings.gradientSmoothing = 1.0;
  std::vector<float> phi(3 * m.grid.numberOfPoints(), 0.0f);
  rs::ViewResult r;
  if (!t.Render(m.volume(), phi, {}, rs::PlaneIrradiance(), settings, view, r))
  {
    std::printf("ERROR: Render failed: %s\n", t.LastError().c_str());
    return false;
  }
  bool ok = true;
  double worst = 0.0, largest = 0.0;
  for (int j = 0; j < c.height; ++j)
  {
    const double y0 = 24.0 + 16.0 * (2.0 * (j + 0.5) / c.height - 1.0);
    const double alpha = n0 + g * y0;
    const double expected = std::asin(std::min(1.0, alpha * std::sinh(g * D / alpha))) * 180.0 / Pi;
    const glm::dvec3 d(
      r.exitDirection[3 * j], r.exitDirection[3 * j + 1], r.exitDirection[3 * j + 2]);
    const double measured = std::asin(glm::normalize(d).y) * 180.0 / Pi;
    std::printf("  y0 = %5.1f: exit angle %.3f deg, analytic %.3f deg\n", y0, measured, expected);
    worst = std::max(worst, std::abs(measured - expected));
    largest = std::max(largest, expected);
  }
  std::printf("Gradient-index slab: worst exit-angle error %.3f deg (largest angle %.2f deg)\n",
    worst, largest);
  ok &= Check(largest > 10.0, "the test slab does not deflect enough to be meaningful");
  ok &= Check(worst < 0.05, "exit angle off by more than 0.05 degree");
  return ok;
}

/** A material grid of 33^3 points (spacing 1) above the plane z = -10. */
rs::GroundPlane Floor()
{
  rs::GroundPlane p;
  p.enabled = true;
  p.origin = glm::dvec3(0, 0, -10.0);
  p.normal = glm::dvec3(0, 0, 1);
  p.albedo = glm::dvec3(0.8, 0.5, 0.2);
  return p;
}

bool RunWithPlane(rs::LightTransport& t, const rslt::Medium& m, const rs::Light& light,
  const rs::GroundPlane& plane, const rs::Camera& camera, double raysPerVoxel, rs::ViewResult& view)
{
  rs::TransportSettings settings;
  settings.plane = plane;
  settings.raysPerVoxel = raysPerVoxel;
  settings.multipleScattering = false;
  rs::TransportResult tr;
  if (!t.Run(m.volume(), { light }, settings, tr))
  {
    std::printf("ERROR: Run failed: %s\n", t.LastError().c_str());
    return false;
  }
  std::printf("  plane map %d x %d texels of %g, deposited %.4g W (entered %.4g)\n", tr.plane.nu,
    tr.plane.nv, tr.plane.texel, tr.plane.deposited.x, tr.budget.entered.x);
  std::vector<float> phi(tr.directIrradiance);
  rs::ViewSettings vs;
  vs.camera = camera;
  vs.plane = plane;
  if (!t.Render(m.volume(), phi, { light }, tr.plane, settings, vs, view))
  {
    std::printf("ERROR: Render failed: %s\n", t.LastError().c_str());
    return false;
  }
  return true;
}

bool TestPlane(rs::LightTransport& t)
{
  bool ok = true;
  // A purely absorbing sphere of radius R = 12 in a 33^3 grid centred at 16.
  const double R = 12.5, sa = 0.06;
  rslt::Medium m = rslt::MakeMedium(33, 33, 33,
    [&](int x, int y, int z, float&, float& a, float&)
    {
      const double r =
        std::sqrt((x - 16.0) * (x - 16.0) + (y - 16.0) * (y - 16.0) + (z - 16.0) * (z - 16.0));
      a = r <= R ? static_cast<float>(sa) : 0.0f;
    });
  const rs::GroundPlane plane = Floor();
  // A directional light straight down, E = 2.
  rs::Light light;
  light.type = rs::Light::Type::Directional;
  light.position = glm::dvec3(16, 16, 100);
  light.focalPoint = glm::dvec3(16, 16, 0);
  light.intensity = 2.0;
  // Camera above, looking down at the plane; the sphere's shadow is right
  // below it, seen through the sphere: use an oblique view from the side so
  // the shadow centre is seen without crossing the sphere.
  rs::Camera cam;
  cam.position = glm::dvec3(16, -120, 40);
  cam.focalPoint = glm::dvec3(16, 16, -10);
  cam.viewUp = glm::dvec3(0, 0, 1);
  cam.viewAngle = 40.0;
  cam.width = 96;
  cam.height = 96;
  rs::ViewResult v;
  if (!RunWithPlane(t, m, light, plane, cam, 64.0, v))
  {
    return false;
  }
  // Pixel of a world point: project with the camera frame.
  auto pixelOf = [&](const glm::dvec3& p, int& i, int& j)
  {
    const glm::dvec3 f = glm::normalize(cam.focalPoint - cam.position);
    const glm::dvec3 r = glm::normalize(glm::cross(f, cam.viewUp));
    const glm::dvec3 u = glm::cross(r, f);
    const glm::dvec3 q = p - cam.position;
    const double tn = std::tan(0.5 * cam.viewAngle * Pi / 180.0);
    const double sx = glm::dot(q, r) / glm::dot(q, f) / tn,
                 sy = glm::dot(q, u) / glm::dot(q, f) / tn;
    i = static_cast<int>(std::floor((sx + 1.0) * 0.5 * cam.width));
    j = static_cast<int>(std::floor((sy + 1.0) * 0.5 * cam.height));
  };
  int i, j;
  // Unshadowed plane, far from the shadow: (albedo / pi) E cos(0).
  pixelOf(glm::dvec3(16 + 40, 16 - 20, -10), i, j);
  const std::size_t pu = 3 * (static_cast<std::size_t>(i) + cam.width * j);
  double worst = 0.0;
  for (int c = 0; c < 3; ++c)
  {
    const double expected = plane.albedo[c] / Pi * 2.0;
    worst = std::max(worst, std::abs(v.radiance[pu + c] / expected - 1.0));
  }
  std::printf("Unshadowed plane at pixel (%d, %d): worst relative error %.2e\n", i, j, worst);
  ok &= Check(worst < 0.01, "unshadowed plane radiance off by more than 1%");
  // Across the edge of the launch box's shadow (x = 32 + margin), outside the
  // sphere's shadow: deposits and unobstructed light join without a seam.
  double seam = 0.0;
  for (double x = 31.0; x <= 46.0; x += 0.5)
  {
    pixelOf(glm::dvec3(x, 16.0, -10), i, j);
    const double L = v.radiance[3 * (static_cast<std::size_t>(i) + cam.width * j)];
    seam = std::max(seam, std::abs(L / (plane.albedo.x / Pi * 2.0) - 1.0));
  }
  std::printf("Across the launch box's shadow edge: worst relative deviation %.2e\n", seam);
  ok &= Check(seam < 0.03, "the plane shows a seam where the launch box's shadow ends");
  // The shadow's centre, below the sphere's centre: transmittance exp(-2 sigma_a R).
  pixelOf(glm::dvec3(16, 16, -10), i, j);
  const std::size_t ps = 3 * (static_cast<std::size_t>(i) + cam.width * j);
  worst = 0.0;
  for (int c = 0; c < 3; ++c)
  {
    const double expected = plane.albedo[c] / Pi * 2.0 * std::exp(-2.0 * sa * R);
    std::printf(
      "  shadow centre channel %d: %.5f, analytic %.5f\n", c, v.radiance[ps + c], expected);
    worst = std::max(worst, std::abs(v.radiance[ps + c] / expected - 1.0));
  }
  std::printf("Shadow centre at pixel (%d, %d): worst relative error %.2e\n", i, j, worst);
  ok &= Check(worst < 0.03, "shadow centre radiance off by more than 3%");
  return ok;
}

/**
 * Where a ray entering the ball n = nc - (nc - 1) (r / R)^2 (centre at 0)
 * along -z at height y lands on the plane z = zp: RK4 on the ray equation
 * with the analytic index, then a straight line. Returns the signed height.
 */
double LandingHeight(double nc, double R, double y, double zp)
{
  // State (x, p) with p = n dx/ds: dx/ds = p / n, dp/ds = grad n.
  auto n = [&](const glm::dvec3& x)
  {
    const double r2 = glm::dot(x, x) / (R * R);
    return r2 < 1.0 ? nc - (nc - 1.0) * r2 : 1.0;
  };
  auto grad = [&](const glm::dvec3& x)
  { return glm::dot(x, x) < R * R ? -2.0 * (nc - 1.0) / (R * R) * x : glm::dvec3(0.0); };
  glm::dvec3 x(0.0, y, R + 1.0), p(0.0, 0.0, -1.0);
  const double ds = 0.01;
  while (x.z > -R - 1.0)
  {
    const glm::dvec3 k1x = p / n(x), k1p = grad(x);
    const glm::dvec3 x2 = x + 0.5 * ds * k1x, k2x = (p + 0.5 * ds * k1p) / n(x2), k2p = grad(x2);
    const glm::dvec3 x3 = x + 0.5 * ds * k2x, k3x = (p + 0.5 * ds * k2p) / n(x3), k3p = grad(x3);
    const glm::dvec3 x4 = x + ds * k3x, k4x = (p + ds * k3p) / n(x4), k4p = grad(x4);
    x += ds / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
    p += ds / 6.0 * (k1p + 2.0 * k2p + 2.0 * k3p + k4p);
  }
  const glm::dvec3 d = glm::normalize(p);
  return x.y + d.y * (zp - x.z) / d.z;
}

bool TestCaustic(rs::LightTransport& t)
{
  const double R = 14.0, nc = 1.1;
  const glm::dvec3 c(16.0);
  rslt::Medium m = rslt::MakeMedium(33, 33, 33,
    [&](int x, int y, int z, float&, float&, float& n)
    {
      const double r2 = glm::dot(glm::dvec3(x, y, z) - c, glm::dvec3(x, y, z) - c) / (R * R);
      n = r2 < 1.0 ? static_cast<float>(nc - (nc - 1.0) * r2) : 1.0f;
    });
  // Paraxial rays cross the axis about 40 below the centre, marginal ones
  // (height 12) about 61 below: on a plane 65 below the centre the landing
  // height of the rays turns back at the caustic ring, where the irradiance
  // peaks (the map's texel is 1 voxel, hence the 1-voxel tolerance).
  const double zp = -65.0;
  double ring = 0.0;
  for (double y = 0.05; y < R; y += 0.05)
  {
    ring = std::max(ring, -LandingHeight(nc, R, y, zp));
  }
  std::printf(
    "Caustic: ring of radius %.2f on the plane %g below the ball's centre (RK4)\n", ring, -zp);
  rs::GroundPlane plane = Floor();
  plane.origin = c + glm::dvec3(0, 0, zp);
  rs::Light light;
  light.type = rs::Light::Type::Directional;
  light.position = c + glm::dvec3(0, 0, 100);
  light.focalPoint = c;
  light.intensity = 1.0;
  rs::TransportSettings settings;
  settings.plane = plane;
  settings.raysPerVoxel = 16.0;
  settings.multipleScattering = false;
  rs::TransportResult tr;
  if (!t.Run(m.volume(), { light }, settings, tr))
  {
    std::printf("ERROR: Run failed: %s\n", t.LastError().c_str());
    return false;
  }
  // Radial profile of the deposited irradiance around the axis, bins of 0.5.
  const int bins = 40;
  std::vector<double> sum(bins, 0.0), count(bins, 0.0);
  const glm::dvec3 U = plane.axisU(), V = plane.axisV();
  for (int b = 0; b < tr.plane.nv; ++b)
  {
    for (int a = 0; a < tr.plane.nu; ++a)
    {
      const glm::dvec3 p =
        tr.plane.origin + (a + 0.5) * tr.plane.texel * U + (b + 0.5) * tr.plane.texel * V;
      const int k = static_cast<int>(glm::length(glm::dvec3(p.x - c.x, p.y - c.y, 0.0)) / 0.5);
      if (k < bins)
      {
        sum[k] += tr.plane.irradiance[3 * (a + static_cast<std::size_t>(tr.plane.nu) * b)];
        count[k] += 1.0;
      }
    }
  }
  double peak = 0.0, at = 0.0, far = 0.0;
  for (int k = 4; k < bins; ++k) // outside the axial spike
  {
    const double E = count[k] > 0 ? sum[k] / count[k] : 0.0;
    if (E > peak)
    {
      peak = E;
      at = 0.5 * (k + 0.5);
    }
    if (k == bins - 1)
    {
      far = E;
    }
  }
  std::printf("  deposited ring: peak %.2f (beam 1) at radius %.2f; at radius %.1f: %.2f\n", peak,
    at, 0.5 * (bins - 0.5), far);
  bool ok =
    Check(std::abs(at - ring) < 1.0, "the caustic ring is not where the ray geometry puts it");
  ok &= Check(peak > 3.0, "the caustic ring is not brighter than 3x the beam");
  return ok;
}
}

/**
 * The environment as lights: the pixels' solid angles partition the sphere,
 * so a uniform radiance L gives lights whose irradiances sum to 4 pi L; a
 * single bright pixel becomes one light coming from that pixel's direction
 * (the image centre is forward = up x right = -Z: light travelling along +Z),
 * carrying L dOmega of that pixel; a 1 x 1 map, split into sub-cells, lights
 * every direction with about its share; with a ground plane the directions below
 * it are dropped, leaving about half.
 */
bool TestEnvironmentLights()
{
  bool ok = true;
  rs::EnvironmentMap env = UniformEnvironment(glm::dvec3(0.5, 1.0, 2.0));
  env.width = 64;
  env.height = 32;
  env.radiance.assign(3 * 64 * 32, 0.0f);
  for (int p = 0; p < 64 * 32; ++p)
  {
    env.radiance[3 * p] = 0.5f;
    env.radiance[3 * p + 1] = 1.0f;
    env.radiance[3 * p + 2] = 2.0f;
  }
  const std::vector<rs::Light> lights =
    rs::EnvironmentLights(env, 32, glm::dvec3(0.0), 1.0, nullptr);
  glm::dvec3 sum(0.0);
  for (const auto& l : lights)
  {
    sum += l.strength();
  }
  double worst = 0.0;
  for (int c = 0; c < 3; ++c)
  {
    worst = std::max(worst, std::abs(sum[c] / (4.0 * Pi * env.radiance[c]) - 1.0));
  }
  std::printf(
    "Environment lights: %zu lights, sum of E against 4 pi L: %.2e\n", lights.size(), worst);
  ok &= Check(
    lights.size() == 32 && worst < 1e-9, "a uniform environment's lights do not sum to 4 pi L");

  // A uniform 1 x 1 map (far fewer pixels than lights) is split into sub-cells:
  // every direction gets about its 4 pi / 32 share instead of one taking all.
  {
    const rs::EnvironmentMap tiny = UniformEnvironment(glm::dvec3(1.0));
    const std::vector<rs::Light> split =
      rs::EnvironmentLights(tiny, 32, glm::dvec3(0.0), 1.0, nullptr);
    double total = 0.0, lo = 1e30, hi = 0.0;
    for (const auto& l : split)
    {
      total += l.strength().y;
      lo = std::min(lo, l.strength().y);
      hi = std::max(hi, l.strength().y);
    }
    const double share = 4.0 * Pi / 32.0;
    std::printf("  1 x 1 map: %zu lights, sum against 4 pi L %.2e, E from %.3f to %.3f of "
                "4 pi L / 32\n",
      split.size(), std::abs(total / (4.0 * Pi) - 1.0), lo / share, hi / share);
    ok &= Check(split.size() == 32 && std::abs(total / (4.0 * Pi) - 1.0) < 1e-9 &&
        lo > 0.5 * share && hi < 1.5 * share,
      "a 1 x 1 environment is not shared among its lights");
  }

  // One bright pixel at the image centre (u = v = 1/2 lies between pixels
  // 31/32 and 15/16: light pixel (32, 16), whose centre is just off -Z).
  env.radiance.assign(3 * 64 * 32, 0.0f);
  const int i = 32, j = 16;
  env.radiance[3 * (i + 64 * j) + 1] = 100.0f;
  const std::vector<rs::Light> one = rs::EnvironmentLights(env, 256, glm::dvec3(0.0), 1.0, nullptr);
  const double lon = ((i + 0.5) / 64 - 0.5) * 2.0 * Pi, lat0 = -0.5 * Pi + j * Pi / 32;
  const double dOmega = 2.0 * Pi / 64 * (std::sin(lat0 + Pi / 32) - std::sin(lat0));
  const glm::dvec3 from(std::cos(lat0 + Pi / 64) * std::sin(lon), std::sin(lat0 + Pi / 64),
    -std::cos(lat0 + Pi / 64) * std::cos(lon));
  bool found = one.size() == 1;
  if (found)
  {
    const glm::dvec3 d = glm::normalize(one[0].position - one[0].focalPoint); // towards the light
    std::printf(
      "  one pixel: E %.5f (L dOmega %.5f), from (%.3f %.3f %.3f), pixel at (%.3f %.3f %.3f)\n",
      one[0].strength().y, 100.0 * dOmega, d.x, d.y, d.z, from.x, from.y, from.z);
    found = std::abs(one[0].strength().y / (100.0 * dOmega) - 1.0) < 1e-9 &&
      glm::dot(d, from) > std::cos(0.2); // within the Fibonacci cell of 256 directions
  }
  ok &= Check(found, "a single bright pixel does not become one light from its direction");

  // A ground plane z = -2 under the scene: the lower hemisphere is dropped.
  rs::GroundPlane plane;
  plane.enabled = true;
  plane.origin = glm::dvec3(0, 0, -2);
  env.radiance.assign(3 * 64 * 32, 1.0f);
  const std::vector<rs::Light> upper = rs::EnvironmentLights(env, 64, glm::dvec3(0.0), 1.0, &plane);
  bool above = true;
  for (const auto& l : upper)
  {
    above &= l.position.z >= 0.0;
  }
  std::printf("  with a ground plane: %zu of 64 lights kept\n", upper.size());
  ok &= Check(above && upper.size() >= 28 && upper.size() <= 36,
    "the ground plane does not hide the lower half of the environment");
  return ok;
}

bool TestProgressive(rs::LightTransport& t)
{
  bool ok = true;
  // A scattering sphere with a graded index over the floor, lit obliquely.
  rslt::Medium m = rslt::MakeMedium(24, 24, 24,
    [&](int x, int y, int z, float& s, float& a, float& n)
    {
      const double r =
        std::sqrt((x - 11.5) * (x - 11.5) + (y - 11.5) * (y - 11.5) + (z - 11.5) * (z - 11.5));
      if (r <= 10.0)
      {
        s = 0.15f;
        a = 0.02f;
        n = static_cast<float>(1.0 + 0.4 * (1.0 - r / 10.0));
      }
    });
  rs::Light light;
  light.position = glm::dvec3(40, 30, 80);
  light.focalPoint = glm::dvec3(11.5);
  rs::TransportSettings settings;
  settings.plane = Floor();
  settings.multipleScattering = false;
  settings.materialVersion = 11;
  rs::TransportResult tr;
  if (!t.Run(m.volume(), { light }, settings, tr))
  {
    std::printf("ERROR: Run failed: %s\n", t.LastError().c_str());
    return false;
  }
  rs::ViewSettings vs;
  vs.camera.position = glm::dvec3(11.5, -50, 35);
  vs.camera.focalPoint = glm::dvec3(11.5, 11.5, 5);
  vs.camera.viewUp = glm::dvec3(0, 0, 1);
  vs.camera.width = 40;
  vs.camera.height = 32;
  vs.camera.samplesPerPixel = 4;
  vs.plane = settings.plane;
  rs::ViewResult all;
  if (!t.Render(m.volume(), tr.directIrradiance, { light }, tr.plane, settings, vs, all))
  {
    std::printf("ERROR: Render failed: %s\n", t.LastError().c_str());
    return false;
  }
  std::vector<double> mean(all.radiance.size(), 0.0);
  std::vector<float> first;
  vs.camera.samplesPerPixel = 1;
  vs.totalSamples = 4;
  for (int k = 0; k < 4; ++k)
  {
    vs.firstSample = k;
    rs::ViewResult one;
    if (!t.Render(m.volume(), tr.directIrradiance, { light }, tr.plane, settings, vs, one))
    {
      std::printf("ERROR: Render of sample %d failed: %s\n", k, t.LastError().c_str());
      return false;
    }
    for (std::size_t i = 0; i < mean.size(); ++i)
    {
      mean[i] += 0.25 * one.radiance[i];
    }
    if (k == 0)
    {
      first = one.radiance;
    }
  }
  double peak = 0.0, split = 0.0, single = 0.0;
  for (std::size_t i = 0; i < mean.size(); ++i)
  {
    peak = std::max(peak, static_cast<double>(all.radiance[i]));
  }
  for (std::size_t i = 0; i < mean.size(); ++i)
  {
    split = std::max(split, std::abs(mean[i] - all.radiance[i]) / peak);
    single = std::max(single, std::abs(static_cast<double>(first[i]) - all.radiance[i]) / peak);
  }
  std::printf("Progressive: 4 renders of 1 sample against 1 of 4: largest difference %.2e of the "
              "peak; one sample alone %.2e\n",
    split, single);
  ok &= Check(split <= 1e-6, "four progressive samples differ from one render of four");
  ok &= Check(single > 1e-3, "one sample alone equals the four-sample image: the test is blind");
  vs.firstSample = 3;
  vs.camera.samplesPerPixel = 2;
  rs::ViewResult bad;
  const bool refused =
    !t.Render(m.volume(), tr.directIrradiance, { light }, tr.plane, settings, vs, bad);
  std::printf("  samples [3, 5) of 4: %s\n", refused ? t.LastError().c_str() : "accepted");
  ok &= Check(refused, "a sample range beyond totalSamples was accepted");
  return ok;
}

/**
 * The per-point fields kept between renders (ViewSettings::irradianceVersion):
 * a render with the version of the last one reuses them and gives the same
 * image; a new version with another irradiance gives that irradiance's image,
 * the one of a render that keeps nothing (version 0).
 */
bool TestKeptFields(rs::LightTransport& t)
{
  bool ok = true;
  rslt::Medium m = rslt::MakeMedium(20, 20, 20,
    [&](int x, int y, int z, float& s, float& a, float&)
    {
      const double r =
        std::sqrt((x - 9.5) * (x - 9.5) + (y - 9.5) * (y - 9.5) + (z - 9.5) * (z - 9.5));
      if (r <= 8.0)
      {
        s = 0.3f;
        a = 0.05f;
      }
    });
  const std::size_t n = m.volume().grid.numberOfPoints();
  std::vector<float> phiA(3 * n), phiB(3 * n);
  for (std::size_t i = 0; i < n; ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      phiA[3 * i + c] = 1.0f + 0.1f * c;
      phiB[3 * i + c] = 2.0f + 0.001f * static_cast<float>(i % 97); // another irradiance
    }
  }
  rs::TransportSettings settings;
  settings.materialVersion = 21;
  rs::ViewSettings vs;
  vs.camera.position = glm::dvec3(9.5, -40, 20);
  vs.camera.focalPoint = glm::dvec3(9.5);
  vs.camera.viewUp = glm::dvec3(0, 0, 1);
  vs.camera.width = 32;
  vs.camera.height = 24;
  auto render = [&](const std::vector<float>& phi, std::uint64_t version, rs::ViewResult& r)
  {
    vs.irradianceVersion = version;
    if (!t.Render(m.volume(), phi, {}, rs::PlaneIrradiance(), settings, vs, r))
    {
      std::printf("ERROR: Render failed: %s\n", t.LastError().c_str());
      return false;
    }
    return true;
  };
  rs::ViewResult a1, a2, b1, b0, a0;
  if (!render(phiA, 1, a1) || !render(phiA, 1, a2) || !render(phiB, 2, b1) ||
    !render(phiB, 0, b0) || !render(phiA, 0, a0))
  {
    return false;
  }
  std::printf("Kept fields: reused %d %d %d %d %d (versions 1, 1, 2, 0, 0)\n", a1.fieldsReused,
    a2.fieldsReused, b1.fieldsReused, b0.fieldsReused, a0.fieldsReused);
  ok &= Check(
    !a1.fieldsReused && a2.fieldsReused && !b1.fieldsReused && !b0.fieldsReused && !a0.fieldsReused,
    "the fields were kept or rebuilt against their versions");
  ok &= Check(a2.radiance == a1.radiance, "a render with kept fields differs from the first");
  ok &= Check(a1.radiance == a0.radiance, "the first render with a version differs from none");
  ok &= Check(b1.radiance == b0.radiance, "a new version does not render its irradiance");
  ok &= Check(b1.radiance != a1.radiance, "the two irradiances give one image: the test is blind");
  return ok;
}

int TestViewPass(int, char*[])
{
  rs::LightTransport t;
  bool ok = true;
  ok &= TestBeerLambert(t);
  ok &= TestGradientIndex(t);
  ok &= TestPlane(t);
  ok &= TestCaustic(t);
  ok &= TestEnvironmentLights();
  ok &= TestProgressive(t);
  ok &= TestKeptFields(t);
  return ok ? 0 : 1;
}
