#include "rsSettings.h"

#include <cmath>
#include <sstream>

namespace rs
{

namespace
{
// Refractive indices above this are rejected (the fixed-step integration of
// the ray equation is not meant for them).
constexpr double MaxIndex = 10.0;
// World coordinates and light strengths beyond this are rejected: the
// arithmetic on bounds, directions and powers would overflow (found by fuzzing).
constexpr double MaxMagnitude = 1e30;
// The smallest grid spacing: a voxel size below it underflows the ray lattice
// cell (voxel size / sqrt(rays per voxel)) and every count derived from it.
constexpr double MinSpacing = 1e-30;
}

//------------------------------------------------------------------------------
int SmoothingPadding(double gradientSmoothing)
{
  return static_cast<int>(std::ceil(3.0 * gradientSmoothing)) + 2;
}

//------------------------------------------------------------------------------
TransportSettings ResolveAutomatic(const TransportSettings& settings, bool cpuDevice)
{
  TransportSettings s = settings;
  if (s.lattice == TransportSettings::LatticeMode::Automatic)
  {
    s.lattice =
      cpuDevice ? TransportSettings::LatticeMode::Global : TransportSettings::LatticeMode::Blocked;
  }
  if (s.schedule == TransportSettings::Schedule::Automatic)
  {
    s.schedule =
      cpuDevice ? TransportSettings::Schedule::Sequential : TransportSettings::Schedule::Concurrent;
  }
  return s;
}

//------------------------------------------------------------------------------
const char* LatticeModeName(TransportSettings::LatticeMode mode)
{
  switch (mode)
  {
    case TransportSettings::LatticeMode::Blocked:
      return "Blocked";
    case TransportSettings::LatticeMode::Global:
      return "Global";
    default:
      return "Automatic";
  }
}

//------------------------------------------------------------------------------
const char* ScheduleName(TransportSettings::Schedule schedule)
{
  switch (schedule)
  {
    case TransportSettings::Schedule::Concurrent:
      return "Concurrent";
    case TransportSettings::Schedule::Sequential:
      return "Sequential";
    default:
      return "Automatic";
  }
}

//------------------------------------------------------------------------------
std::string ValidateSettings(const TransportSettings& s)
{
  if (s.rayHistoryLength < 1 || s.rayHistoryLength > 4096)
  {
    return "RayHistoryLength must lie in [1, 4096]";
  }
  if (!(s.stepSize >= 0.01 && s.stepSize <= 4.0))
  {
    return "StepSize must lie in [0.01, 4] voxels";
  }
  if (!(s.gradientSmoothing >= 0.0 && s.gradientSmoothing <= 16.0))
  {
    return "GradientSmoothing must lie in [0, 16] voxels";
  }
  if (!(s.raysPerVoxel >= 0.01 && s.raysPerVoxel <= 4096.0))
  {
    return "RaysPerVoxel must lie in [0.01, 4096]";
  }
  if (s.blockSize < 2 || s.blockSize > 16)
  {
    return "BlockSize must lie in [2, 16]";
  }
  if (s.stepsPerLaunch < 1 || s.stepsPerLaunch > 1024)
  {
    return "StepsPerLaunch must lie in [1, 1024]";
  }
  if (!(s.convergenceThreshold >= 0.0 && s.convergenceThreshold <= 1.0))
  {
    return "ConvergenceThreshold must lie in [0, 1]";
  }
  if (s.maxIterations < 1)
  {
    return "MaxIterations must be at least 1";
  }
  if (s.diffuseBounces < 0 || s.diffuseBounces > 64)
  {
    return "DiffuseBounces must lie in [0, 64]";
  }
  return std::string();
}

//------------------------------------------------------------------------------
std::string ValidateMaterial(const MaterialVolume& m)
{
  const Grid& g = m.grid;
  for (int a = 0; a < 3; ++a)
  {
    if (g.dims[a] < 2)
    {
      return "the material grid must be 3D with at least 2 points along each axis (dimensions " +
        std::to_string(g.dims[0]) + " x " + std::to_string(g.dims[1]) + " x " +
        std::to_string(g.dims[2]) + ")";
    }
    if (!(g.spacing[a] > 0.0) || !std::isfinite(g.spacing[a]))
    {
      return "the grid spacing must be positive and finite (axis " + std::to_string(a) + ": " +
        std::to_string(g.spacing[a]) + ")";
    }
    if (!(g.spacing[a] >= MinSpacing))
    {
      std::ostringstream os;
      os << "the grid spacing must be at least 1e-30 world units (axis " << a << ": "
         << g.spacing[a] << ")";
      return os.str();
    }
    if (!std::isfinite(g.origin[a]))
    {
      return "the grid origin must be finite";
    }
    if (!(std::abs(g.lower()[a]) <= MaxMagnitude && std::abs(g.upper()[a]) <= MaxMagnitude))
    {
      return "the grid's bounds must lie within +-1e30 world units";
    }
  }
  if (!m.sigma_s || !m.sigma_a)
  {
    return "the scattering and absorption coefficients are missing";
  }
  const std::size_t n = g.numberOfPoints();
  auto checkSigma = [n](const float* s, const char* what) -> std::string
  {
    for (std::size_t i = 0; i < 3 * n; ++i)
    {
      if (!std::isfinite(s[i]) || s[i] < 0.0f)
      {
        std::ostringstream os;
        os << what << " must be finite and non-negative: point " << i / 3 << " channel " << i % 3
           << " holds " << s[i];
        return os.str();
      }
    }
    return std::string();
  };
  std::string err = checkSigma(m.sigma_s, "the scattering coefficient sigma_s");
  if (err.empty())
  {
    err = checkSigma(m.sigma_a, "the absorption coefficient sigma_a");
  }
  if (err.empty() && m.n)
  {
    for (std::size_t i = 0; i < n; ++i)
    {
      if (!std::isfinite(m.n[i]) || m.n[i] < 1.0f || m.n[i] > MaxIndex)
      {
        std::ostringstream os;
        os << "the refractive index n must lie in [1, " << MaxIndex << "]: point " << i << " holds "
           << m.n[i];
        return os.str();
      }
    }
  }
  return err;
}

//------------------------------------------------------------------------------
std::string ValidateLight(const Light& l)
{
  auto finite3 = [](const glm::dvec3& v)
  { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); };
  if (!finite3(l.position) || !finite3(l.focalPoint) || !finite3(l.color) ||
    !std::isfinite(l.intensity) || !std::isfinite(l.coneAngle))
  {
    return "light parameters must be finite";
  }
  if (l.intensity < 0.0 || l.color.x < 0.0 || l.color.y < 0.0 || l.color.z < 0.0)
  {
    return "light color and intensity must be non-negative";
  }
  auto big = [](const glm::dvec3& v)
  {
    return !(std::abs(v.x) <= MaxMagnitude && std::abs(v.y) <= MaxMagnitude &&
      std::abs(v.z) <= MaxMagnitude);
  };
  if (big(l.position) || big(l.focalPoint))
  {
    return "light position and focal point must lie within +-1e30 world units";
  }
  if (big(l.strength()))
  {
    return "light color x intensity must not exceed 1e30";
  }
  if (l.type != Light::Type::Point && glm::length(l.focalPoint - l.position) <= 0.0)
  {
    return "the light's position and focal point coincide, so it has no direction";
  }
  if (l.type == Light::Type::Spot && !(l.coneAngle > 0.0))
  {
    return "a spot light needs a cone angle above 0 degrees";
  }
  return std::string();
}

}
