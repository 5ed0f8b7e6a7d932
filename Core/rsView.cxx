#include "rsView.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace rs
{

namespace
{
constexpr double Pi = 3.14159265358979323846;

bool Finite(const glm::dvec3& v)
{
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

}

//------------------------------------------------------------------------------
void CameraFrame(const Camera& c, glm::dvec3& forward, glm::dvec3& right, glm::dvec3& up)
{
  forward = glm::normalize(c.focalPoint - c.position);
  right = glm::normalize(glm::cross(forward, c.viewUp));
  up = glm::cross(right, forward);
}

void CameraRay(const Camera& c, double sx, double sy, glm::dvec3& origin, glm::dvec3& direction)
{
  glm::dvec3 f, r, u;
  CameraFrame(c, f, r, u);
  if (c.parallelProjection)
  {
    origin = c.position + c.parallelScale * (sx * r + sy * u);
    direction = f;
    return;
  }
  const double t = std::tan(0.5 * c.viewAngle * Pi / 180.0);
  origin = c.position;
  direction = glm::normalize(f + t * (sx * r + sy * u));
}

glm::dvec3 EnvironmentRadiance(const EnvironmentMap& env, const glm::dvec3& d)
{
  if (env.empty())
  {
    return glm::dvec3(0.0);
  }
  const glm::dvec3 up = glm::normalize(env.up);
  const glm::dvec3 right = glm::normalize(env.right - glm::dot(env.right, up) * up);
  const glm::dvec3 forward = glm::cross(up, right);
  const glm::dvec3 n = glm::normalize(d);
  const double u = 0.5 + std::atan2(glm::dot(n, right), glm::dot(n, forward)) / (2.0 * Pi);
  const double v = 0.5 + std::asin(std::clamp(glm::dot(n, up), -1.0, 1.0)) / Pi;
  // Pixel centres at (i + 0.5) / width: bilinear, wrapping in u, clamped in v.
  const double x = u * env.width - 0.5;
  const double y = std::clamp(v * env.height - 0.5, 0.0, env.height - 1.0);
  const int x0 = static_cast<int>(std::floor(x));
  const int y0 = std::min(static_cast<int>(std::floor(y)), std::max(env.height - 2, 0));
  const double tx = x - x0, ty = env.height > 1 ? y - y0 : 0.0;
  auto at = [&](int i, int j)
  {
    i = ((i % env.width) + env.width) % env.width;
    j = std::clamp(j, 0, env.height - 1);
    const float* p = &env.radiance[3 * (static_cast<std::size_t>(i) + env.width * j)];
    return glm::dvec3(p[0], p[1], p[2]);
  };
  return (1.0 - ty) * ((1.0 - tx) * at(x0, y0) + tx * at(x0 + 1, y0)) +
    ty * ((1.0 - tx) * at(x0, y0 + 1) + tx * at(x0 + 1, y0 + 1));
}

std::vector<Light> EnvironmentLights(const EnvironmentMap& env, int count,
  const glm::dvec3& sceneCenter, double radius, const GroundPlane* plane)
{
  std::vector<Light> lights;
  if (env.empty() || count <= 0)
  {
    return lights;
  }
  const glm::dvec3 up = glm::normalize(env.up);
  const glm::dvec3 right = glm::normalize(env.right - glm::dot(env.right, up) * up);
  const glm::dvec3 forward = glm::cross(up, right);
  // Fibonacci sphere: count directions of (nearly) equal Voronoi cells.
  std::vector<glm::dvec3> dirs(count);
  const double golden = Pi * (3.0 - std::sqrt(5.0));
  for (int k = 0; k < count; ++k)
  {
    const double z = 1.0 - (2.0 * k + 1.0) / count;
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    const double phi = golden * k;
    dirs[k] = glm::dvec3(r * std::cos(phi), r * std::sin(phi), z);
  }
  // Each pixel's power L dOmega goes to the nearest direction. A map with
  // fewer than 8 pixels per direction is split into sub-cells (each with its
  // pixel's radiance), so that every direction gathers its own part of it.
  std::vector<glm::dvec3> E(count, glm::dvec3(0.0));
  const int sub = std::max(
    1, static_cast<int>(std::ceil(std::sqrt(8.0 * count / (double(env.width) * env.height)))));
  const int w = env.width * sub, h = env.height * sub;
  const double du = 2.0 * Pi / w, dv = Pi / h;
  for (int j = 0; j < h; ++j)
  {
    const double lat0 = -0.5 * Pi + j * dv, lat1 = lat0 + dv;
    const double latc = 0.5 * (lat0 + lat1);
    const double dOmega = du * (std::sin(lat1) - std::sin(lat0)); // exact cell solid angle
    for (int i = 0; i < w; ++i)
    {
      const double lon = ((i + 0.5) / w - 0.5) * 2.0 * Pi;
      const glm::dvec3 d =
        std::cos(latc) * (std::sin(lon) * right + std::cos(lon) * forward) + std::sin(latc) * up;
      int best = 0;
      double bestDot = -2.0;
      for (int k = 0; k < count; ++k)
      {
        const double c = glm::dot(d, dirs[k]);
        if (c > bestDot)
        {
          bestDot = c;
          best = k;
        }
      }
      const float* p =
        &env.radiance[3 * (static_cast<std::size_t>(i / sub) + env.width * (j / sub))];
      E[best] += dOmega * glm::dvec3(p[0], p[1], p[2]);
    }
  }
  for (int k = 0; k < count; ++k)
  {
    const double m = std::max(E[k].x, std::max(E[k].y, E[k].z));
    if (!(m > 0.0))
    {
      continue;
    }
    if (plane && plane->enabled)
    {
      // The plane hides the directions on its far side from the scene.
      const glm::dvec3 n = plane->unitNormal();
      const double side = glm::dot(sceneCenter - plane->origin, n) >= 0.0 ? 1.0 : -1.0;
      if (side * glm::dot(dirs[k], n) < 0.0)
      {
        continue;
      }
    }
    Light l;
    l.type = Light::Type::Directional;
    // Light from direction d travels along -d.
    l.position = sceneCenter + 2.0 * radius * dirs[k];
    l.focalPoint = sceneCenter;
    l.color = E[k] / m;
    l.intensity = m;
    lights.push_back(l);
  }
  return lights;
}

std::string ValidateView(const ViewSettings& view)
{
  const Camera& c = view.camera;
  std::ostringstream os;
  if (!Finite(c.position) || !Finite(c.focalPoint) || !Finite(c.viewUp))
  {
    return "the camera's position, focal point and view-up must be finite";
  }
  if (!(glm::length(c.focalPoint - c.position) > 0.0))
  {
    return "the camera's position and focal point coincide";
  }
  const glm::dvec3 f = glm::normalize(c.focalPoint - c.position);
  if (!(glm::length(glm::cross(f, c.viewUp)) > 1e-9 * glm::length(c.viewUp)))
  {
    return "the camera's view-up is zero or parallel to the view direction";
  }
  if (!c.parallelProjection && !(c.viewAngle > 0.0 && c.viewAngle < 180.0))
  {
    return "the camera's view angle must lie in (0, 180) degrees";
  }
  if (c.parallelProjection && !(c.parallelScale > 0.0 && std::isfinite(c.parallelScale)))
  {
    return "the camera's parallel scale must be positive";
  }
  if (c.width < 1 || c.height < 1 || c.width > 16384 || c.height > 16384)
  {
    os << "the image size " << c.width << " x " << c.height << " must lie in [1, 16384]";
    return os.str();
  }
  if (c.samplesPerPixel < 1 || c.samplesPerPixel > 4096)
  {
    return "SamplesPerPixel must lie in [1, 4096]";
  }
  if (view.firstSample < 0 || view.totalSamples < 0 || view.totalSamples > 4096 ||
    (view.totalSamples > 0 && view.firstSample + c.samplesPerPixel > view.totalSamples))
  {
    os << "the samples [" << view.firstSample << ", " << view.firstSample + c.samplesPerPixel
       << ") do not lie within the image's " << view.totalSamples << " samples per pixel";
    return os.str();
  }
  const GroundPlane& p = view.plane;
  if (p.enabled)
  {
    if (!Finite(p.origin) || !Finite(p.normal) || !(glm::length(p.normal) > 0.0))
    {
      return "the ground plane needs a finite origin and a non-zero normal";
    }
    if (!Finite(p.albedo) || p.albedo.x < 0.0 || p.albedo.y < 0.0 || p.albedo.z < 0.0 ||
      p.albedo.x > 1.0 || p.albedo.y > 1.0 || p.albedo.z > 1.0)
    {
      return "the ground plane's albedo must lie in [0, 1]";
    }
    if (p.checkerboard && !(p.checkerSize > 0.0 && std::isfinite(p.checkerSize)))
    {
      return "the checkerboard's square size must be positive";
    }
  }
  if (view.environment && !view.environment->empty())
  {
    const EnvironmentMap& e = *view.environment;
    if (e.radiance.size() != 3 * static_cast<std::size_t>(e.width) * e.height)
    {
      return "the environment map's pixel array does not match its size";
    }
    for (float v : e.radiance)
    {
      if (!(v >= 0.0f && v <= 1e30f))
      {
        return "the environment map holds a negative or non-finite radiance";
      }
    }
    if (!(glm::length(glm::cross(e.up, e.right)) > 0.0))
    {
      return "the environment map's up and right directions must not be parallel";
    }
  }
  return std::string();
}

double AutoExposure(const std::vector<float>& radiance)
{
  std::vector<float> bright;
  for (std::size_t p = 0; p < radiance.size() / 3; ++p)
  {
    const float m = std::max(radiance[3 * p], std::max(radiance[3 * p + 1], radiance[3 * p + 2]));
    if (m > 0.0f)
    {
      bright.push_back(m);
    }
  }
  if (bright.empty())
  {
    return 1.0;
  }
  const std::size_t k = std::min(bright.size() - 1, bright.size() * 995 / 1000);
  std::nth_element(bright.begin(), bright.begin() + k, bright.end());
  return std::log(10.0) / bright[k];
}

void ToneMap(const std::vector<float>& radiance, double exposure, unsigned char* rgb)
{
  for (std::size_t i = 0; i < radiance.size(); ++i)
  {
    const double t =
      std::min(std::max(1.0 - std::exp(-exposure * static_cast<double>(radiance[i])), 0.0), 1.0);
    const double c = t <= 0.0031308 ? 12.92 * t : 1.055 * std::pow(t, 1.0 / 2.4) - 0.055; // sRGB
    rgb[i] = static_cast<unsigned char>(std::lround(255.0 * c));
  }
}
}
