/**
 * @file rsScene.h
 * @brief Plain scene description shared by the core: the material grid and the lights.
 *
 * Part of the pure C++ core (no VTK, no OpenCL types). World units are the
 * units of the grid's origin and spacing; coefficients are per world unit.
 */
#ifndef rsScene_h
#define rsScene_h

#include <glm/glm.hpp>

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace rs
{

/** A regular grid of point samples (VTK's vtkImageData without direction matrix). */
struct Grid
{
  std::array<int, 3> dims{ { 0, 0, 0 } };
  glm::dvec3 origin{ 0.0 };
  glm::dvec3 spacing{ 1.0 };

  std::size_t numberOfPoints() const
  {
    return static_cast<std::size_t>(this->dims[0]) * this->dims[1] * this->dims[2];
  }
  /** Lower and upper corners of the points' bounds: where the medium is. */
  glm::dvec3 lower() const { return this->origin; }
  glm::dvec3 upper() const
  {
    return this->origin +
      glm::dvec3(this->dims[0] - 1, this->dims[1] - 1, this->dims[2] - 1) * this->spacing;
  }
  /** The voxel length h: the smallest spacing. */
  double voxelSize() const
  {
    return glm::min(this->spacing.x, glm::min(this->spacing.y, this->spacing.z));
  }
};

/**
 * The material volume: per point sigma_s and sigma_a (3 floats, RGB, per world
 * unit) and the refractive index n (1 float; empty means n = 1 everywhere).
 * Point i is (x + dims[0] * (y + dims[1] * z)), as in VTK.
 */
struct MaterialVolume
{
  Grid grid;
  const float* sigma_s = nullptr;
  const float* sigma_a = nullptr;
  const float* n = nullptr;
};

/** A light in physical units. */
struct Light
{
  enum class Type
  {
    Directional, //!< irradiance E = color * intensity (W / world unit^2) across the beam
    Point,       //!< radiant intensity I = color * intensity (W / sr)
    Spot         //!< a point light restricted to a hard-edged cone
  };
  Type type = Type::Directional;
  glm::dvec3 position{ 0.0, 0.0, 1.0 };
  glm::dvec3 focalPoint{ 0.0 };
  glm::dvec3 color{ 1.0 };
  double intensity = 1.0;
  double coneAngle = 30.0; //!< half-angle in degrees, as vtkLight's ConeAngle (Spot only)

  /** Per-channel strength: color * intensity. */
  glm::dvec3 strength() const { return this->color * this->intensity; }
};

/** Light rays ready for marching, in world units. */
struct RaySet
{
  std::vector<glm::dvec3> origins;
  std::vector<glm::dvec3> directions; //!< unit vectors
  std::vector<glm::dvec3> powers;     //!< W per channel

  std::size_t size() const { return this->origins.size(); }
  void append(const RaySet& other);
};

}

#endif
