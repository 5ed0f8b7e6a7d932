/**
 * @file rsReferenceRenderer.h
 * @brief A slow, simple CPU Monte Carlo reference renderer (validation truth).
 *
 * Pure C++ on the core's scene types (no VTK, no OpenCL), in the test-only
 * library RefractiveScatteringReference. It renders the image the view
 * pass renders (rsView.h: camera, radiance units, row 0 at the bottom,
 * environment lookups), from the same inputs: a MaterialVolume (point samples,
 * trilinear, vacuum outside the points' bounds, coefficients per world unit)
 * and Lights in physical units (directional: irradiance E across the beam,
 * travelling from position towards focalPoint, infinitely wide; point:
 * intensity I in W/sr; spot: a point light inside a hard cone of half-angle
 * coneAngle). Scattering is isotropic. The environment is seen by camera rays
 * that leave the medium (attenuated by it); it lights the medium only in
 * SkyTracing, where it is the only light.
 * PathTracing may add a ground plane (ReferenceSettings::plane: the view
 * pass's GroundPlane, one-sided, infinite, Lambertian with its albedo, no
 * checkerboard): camera paths that reach its front side take the light of
 * every light above it (shadow rays through the medium) and continue in a
 * cosine-distributed direction, so it is lit by the medium's scattered light
 * and lights the medium in turn, to every order; it blocks the shadow rays and
 * paths that reach its front side.
 *
 * Two independent methods:
 *
 * - PathTracing (index-matched media only, n = 1 everywhere): camera paths,
 *   free flights by delta tracking against a per-channel majorant (the
 *   largest sigma_t of the grid points, which bounds the trilinear field),
 *   albedo weighting at real collisions, next-event estimation to every light
 *   with a straight shadow ray whose transmittance is estimated by ratio
 *   tracking, isotropic re-emission, Russian roulette. Straight shadow rays
 *   are exact only without refraction, hence the restriction.
 *
 * - FluenceMarching (any n in [1, 10]): (1) the fluence rate phi (W / unit^2)
 *   by analog random walks of photons from the lights: curved free flights
 *   along the ray equation d/ds(n dx/ds) = grad n, integrated with RK4 in the
 *   arc length s (state x and v = n dx/ds, |v| renormalised to n after each
 *   step) with the trilinear n and its analytic (cell-wise) gradient; delta
 *   tracking along the curve; albedo weighting and Russian roulette;
 *   track-length tallies of each step's chord into the dual cell of the
 *   nearest grid point ([j - 1/2, j + 1/2]^3 clipped to the bounds, as the
 *   filter's Irradiance), divided by the cell volume. (2) Camera rays march
 *   through the volume along the same curved paths, integrating the basic
 *   radiance
 *     d(L / n^2) / ds = -sigma_t L / n^2 + sigma_s phi / (4 pi n^2)
 *   (exact for an isotropic phase function given phi; phi trilinear between
 *   the points), each step with the step's midpoint coefficients and the
 *   exact exponential. At the faces of the points' bounds a jump of n
 *   refracts by Snell's law (the tangential part of v is kept; total internal
 *   reflection reflects), without Fresnel reflection. The step is
 *   `stepSize` voxels.
 *
 * - SkyTracing (any n in [1, 10]; the truth of refracting scenes that shares
 *   no estimator with the plugin): camera paths lit by the environment alone
 *   (no lights, no ground plane). Curved free flights as the photons' (RK4
 *   on the ray equation, delta tracking along the curve), albedo weighting at
 *   real collisions, isotropic re-emission, Russian roulette; a path scores
 *   the environment's radiance in the direction in which it leaves the
 *   bounds. No path is connected to a light, no fluence is tallied and no
 *   source term is integrated. Unbiased for the trilinear medium; its
 *   per-pixel standard error is returned.
 *
 * Channels: a grey medium (sigma_s and sigma_a equal in R, G and B at every
 * point) is walked once with RGB weights; otherwise each channel is walked on
 * its own with its own majorant.
 *
 * Noise and bias: PathTracing and SkyTracing are unbiased; their per-pixel standard error of
 * the mean over samplesPerPixel is returned. FluenceMarching has the photon
 * noise of phi (relative noise of a voxel ~ 1 / sqrt(photon track crossings of
 * it)) and an O(h^2) bias from taking the dual-cell average of phi as the
 * point value (a few percent where phi changes by a large factor per voxel,
 * e.g. the lit face of a sphere with sigma_t h ~ 0.5; below a percent at
 * sigma_t h ~ 0.2); its camera march is deterministic apart from the pixel
 * jitter. An absorbing medium without scattering is rendered by
 * FluenceMarching without any Monte Carlo noise (Beer-Lambert quadrature).
 *
 * Determinism: pixels use their own seeded random streams (independent of
 * the thread count); photons are split into fixed chunks with their own
 * streams, summed per thread, so results repeat bit for bit for a given seed
 * and thread count.
 */
#ifndef rsReferenceRenderer_h
#define rsReferenceRenderer_h

#include "rsScene.h"
#include "rsView.h"

#include <cstdint>
#include <string>
#include <vector>

namespace rs
{

/** Settings of the reference renderer. */
struct ReferenceSettings
{
  enum class Method
  {
    PathTracing,     //!< camera paths with next-event estimation (n = 1 only)
    FluenceMarching, //!< photon fluence, then curved camera marches (any n)
    SkyTracing       //!< curved camera paths lit by the environment alone (any n)
  };
  Method method = Method::PathTracing;
  std::uint64_t seed = 1;
  int threads = 0;        //!< 0: std::thread::hardware_concurrency()
  double stepSize = 0.25; //!< RK4 / march step, in voxels (the smallest spacing)
  /** Highest scattering order in the image (-1: all). 1 renders single scattering. */
  int maxScatteringOrder = -1;
  int rouletteOrder = 8;                   //!< Russian roulette from this scattering order on
  std::uint64_t photonsPerLight = 1 << 20; //!< FluenceMarching: photons per light (per channel)
  bool pixelJitter = true; //!< false: every sample through its pixel's centre (test support)
  /**
   * FluenceMarching: march with this fluence (3 floats per point, e.g.
   * ReferenceFluence's) instead of tracing photons, to render several views
   * of one photon pass. Not owned.
   */
  const std::vector<float>* fluence = nullptr;
  /** PathTracing: the ground plane when enabled (no checkerboard). */
  GroundPlane plane;
};

/** What the reference renderer produces. */
struct ReferenceResult
{
  bool ok = false;
  std::string error;
  int width = 0;
  int height = 0;
  std::vector<float> radiance;      //!< 3 floats per pixel, W / (unit^2 sr), row 0 at the bottom
  std::vector<float> standardError; //!< 3 floats per pixel (PathTracing; 0 for FluenceMarching)
  std::vector<float> fluence;       //!< 3 floats per point, W / unit^2 (FluenceMarching)
  glm::dvec3 powerEntered{ 0.0 };   //!< photon power entering the points' bounds, W
  glm::dvec3 powerAbsorbed{ 0.0 };  //!< W
  glm::dvec3 powerEscaped{ 0.0 };   //!< W
  glm::dvec3 powerEscapedUnscattered{ 0.0 }; //!< the part of powerEscaped that never scattered, W
  glm::dvec3 powerRouletteNet{ 0.0 };        //!< power gained (+) or lost (-) by roulette, W
  glm::dvec3 powerCut{ 0.0 };                //!< photon power stopped by maxScatteringOrder, W
  std::uint64_t photons = 0;
  double seconds = 0.0;
};

/**
 * The curved path of a ray in the material's refractive index: RK4 on the ray
 * equation with steps of `step` world units (as the renderer traces it), from
 * `origin` along `direction`, `steps` steps; returns the steps + 1 positions
 * (fewer if it leaves the points' bounds).
 */
std::vector<glm::dvec3> ReferenceRayPath(const MaterialVolume& material, const glm::dvec3& origin,
  const glm::dvec3& direction, double step, int steps);

/** Fluence rate of the lights in the material (the photon pass of FluenceMarching). */
ReferenceResult ReferenceFluence(const MaterialVolume& material, const std::vector<Light>& lights,
  const ReferenceSettings& settings);

/**
 * Renders the camera's image of the material under the lights. `environment`
 * may be null (black background).
 */
ReferenceResult RenderReference(const MaterialVolume& material, const std::vector<Light>& lights,
  const Camera& camera, const EnvironmentMap* environment, const ReferenceSettings& settings);

}

#endif
