/**
 * @file rsAnalytic.h
 * @brief Closed-form results used as test oracles (Beer-Lambert, spheres, solid angles, rays).
 *
 * Pure C++. Every function states the physics it encodes.
 */
#ifndef rsAnalytic_h
#define rsAnalytic_h

#include <cmath>

namespace rs
{
namespace analytic
{

/**
 * Voxel average of the fluence of a collimated beam of irradiance E in a
 * homogeneous half-space z > 0 of extinction sigma_t, entering at angle theta
 * from the normal. Along the ray the path to depth z is z / cos(theta), so the
 * fluence is E exp(-sigma_t z / cos(theta)); averaged over a voxel [z - h/2,
 * z + h/2] that is
 *   E cos(theta) (exp(-sigma_t (z - h/2) / cos) - exp(-sigma_t (z + h/2) / cos)) / (sigma_t h).
 * At normal incidence (theta = 0) that is
 *   E (exp(-sigma_t (z - h/2)) - exp(-sigma_t (z + h/2))) / (sigma_t h).
 */
inline double SlabVoxelFluence(double E, double sigma_t, double z, double h, double theta)
{
  const double c = std::cos(theta);
  return E * c * (std::exp(-sigma_t * (z - 0.5 * h) / c) - std::exp(-sigma_t * (z + 0.5 * h) / c)) /
    (sigma_t * h);
}

/**
 * Power removed from a collimated beam of irradiance E by a homogeneous sphere
 * of radius R: the beam's cross-section integral of 1 - exp(-sigma_t chord),
 *   P = pi R^2 E [1 - (1 - (1 + 2 sigma_t R) exp(-2 sigma_t R)) / (2 sigma_t^2 R^2)].
 */
inline double SphereRemovedPower(double E, double sigma_t, double R)
{
  const double pi = 3.14159265358979323846;
  const double t = sigma_t * R;
  return pi * R * R * E * (1.0 - (1.0 - (1.0 + 2.0 * t) * std::exp(-2.0 * t)) / (2.0 * t * t));
}

/**
 * Solid angle of a 2a x 2b rectangle seen from distance d on its axis:
 *   Omega = 4 asin(a b / sqrt((a^2 + d^2)(b^2 + d^2))).
 */
inline double RectangleSolidAngle(double a, double b, double d)
{
  return 4.0 * std::asin(a * b / std::sqrt((a * a + d * d) * (b * b + d * d)));
}

/**
 * Ray in the layered medium n(y) = n0 + g y, launched along +x at height y0:
 * Snell's invariant n cos(theta) = n(y0) = alpha gives the catenary
 *   n(y(x)) = alpha cosh(g x / alpha),  so  y(x) = (alpha cosh(g x / alpha) - n0) / g.
 */
inline double CatenaryHeight(double n0, double g, double y0, double x)
{
  const double alpha = n0 + g * y0;
  return (alpha * std::cosh(g * x / alpha) - n0) / g;
}

}
}

#endif
