/**
 * @file rsSceneDefaults.h
 * @brief The automatic scene placement: key light, ground plane, camera and checker size.
 *
 * Part of the pure C++ core (no VTK, no OpenCL types). Each function places
 * one scene element from the bounds [lower, upper] of the material's points,
 * so that the filter and the render-view representation derive the same
 * scene from the same volume.
 */
#ifndef rsSceneDefaults_h
#define rsSceneDefaults_h

#include "rsScene.h"
#include "rsView.h"

#include <glm/glm.hpp>

namespace rs
{

/** The axis-aligned bounds of a material's points. */
struct Bounds
{
  glm::dvec3 lower{ 0.0 };
  glm::dvec3 upper{ 0.0 };

  static Bounds Of(const Grid& grid) { return { grid.lower(), grid.upper() }; }
  glm::dvec3 center() const { return 0.5 * (this->lower + this->upper); }
  double diagonal() const { return glm::length(this->upper - this->lower); }
  /** The radius of the bounding sphere about center(). */
  double radius() const { return 0.5 * this->diagonal(); }
  /** The largest edge of the box. */
  double largestExtent() const;
};

/** The unit direction from the bounds' center towards the automatic key light. */
glm::dvec3 AutoKeyLightDirection();

/**
 * Aims `key` (its type, color and intensity kept) at the center of `bounds`
 * from AutoKeyLightDirection(): a directional light from 2 diagonals away;
 * a point or spot light from 1.5 diagonals away, the spot's cone covering the
 * bounding sphere with one degree to spare.
 */
void AutoKeyLight(Light& key, const Bounds& bounds);

/**
 * The smallest signed distance along the plane's unit normal from the plane
 * to the corners of `bounds` grown by `margin` on each side: negative when
 * the plane cuts the grown box.
 */
double GroundPlaneClearance(
  const GroundPlane& plane, const Bounds& bounds, const glm::dvec3& margin);

/**
 * Moves the plane's origin (its normal kept) so that the plane touches the
 * box `bounds` grown by `margin` from below: the box lies on the side the
 * normal points to, its lowest corner on the plane. The origin is the
 * center's projection onto the plane.
 */
void AutoGroundPlane(GroundPlane& plane, const Bounds& bounds, const glm::dvec3& margin);

/**
 * Frames `bounds` with `camera`: the focal point at the center, the position
 * along the camera's current viewing direction (from the focal point to the
 * position; +z when they coincide) at the distance where the bounding sphere
 * fills the vertical view angle, and the parallel scale the sphere's radius.
 */
void AutoCamera(Camera& camera, const Bounds& bounds);

/** The checker size that CheckerSize 0 selects: 1/8 of the largest extent of `bounds`. */
double AutoCheckerSize(const Bounds& bounds);

/** `size` when it is positive; else AutoCheckerSize(bounds) (1 for empty bounds). */
double ResolveCheckerSize(double size, const Bounds& bounds);

}

#endif
