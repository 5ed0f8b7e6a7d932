/**
 * @file rsEscapeRays.h
 * @brief Rays that carry the diffuse light leaving the medium onwards (pure C++).
 *
 * The lattice carries multiply scattered light inside the medium; what leaves
 * it through the boundary would otherwise be lost. Each medium site that lost
 * power re-emits it from the medium's surface as rays about the surface's
 * outward normal with the angular distribution of diffuse light leaving a
 * scattering half-space in the diffusion (P1) limit: at the surface the
 * radiance is (phi + 3 mu J) / 4 pi with Marshak's J = phi / 2, so
 * L(mu) ~ 1 + 3 mu / 2 (Eddington's law; Chandrasekhar's exact H(mu) of a
 * conservative half-space lies within 8% of it after normalisation), and
 * the power per unit mu ~ mu (1 + 3 mu / 2). Where the diffuse light also
 * flows along the surface (J_t, e.g. down a wall from a lit top face), the
 * same P1 radiance leans that way: L(w) ~ 2 + 3 mu + 3 rho . w with
 * rho = J_t / J_n = -2 grad_t phi / (3 sigma_t phi) (Fick's J = -grad phi /
 * (3 sigma_t)), |rho| <= 2/3 so that L >= 0 at grazing exit; the odd term
 * leaves the escaped power unchanged. Marched like light rays, they
 * reach the ground plane, other objects and concave parts of the same object.
 */
#ifndef rsEscapeRays_h
#define rsEscapeRays_h

#include "rsGroundPlaneMap.h"
#include "rsLightRays.h"
#include "rsScene.h"

#include <cstdint>
#include <vector>

namespace rs
{

/**
 * Outward unit normal of the medium at point (x, y, z): minus the central
 * difference gradient of sigma_t (summed over channels) over the 26
 * neighbours, weighted by 1 / distance^2 (a smoothed occupancy gradient;
 * points behind `cut`, when given, count as vacuum);
 * where that vanishes, the sum of the axis directions towards the vacuum
 * neighbours; zero if neither exists (an interior site).
 */
glm::dvec3 MediumNormal(
  const MaterialVolume& m, int x, int y, int z, const GridPlaneHeight* cut = nullptr);

/**
 * The direction cosine mu in [0, 1] of the exit law, pdf(mu) = mu + 3 mu^2 / 2
 * (normalised: its CDF is (mu^2 + mu^3) / 2), for a uniform u in [0, 1].
 */
double EddingtonCosine(double u);

/**
 * Rays re-emitting `escaped` (W per channel, 3 per grid point; sites with 0
 * emit nothing): `raysPerSite` rays per emitting site, stratified over the
 * hemisphere about MediumNormal() with the exit law (EddingtonCosine), each with 1 / raysPerSite
 * of the site's power, starting one spacing out along the normal (past the
 * trilinear rim, which the lattice has already crossed), from a site with
 * n != 1 `haloSpacings` further (past the smoothed index's halo), kept
 * inside `box`. With a ground plane (`plane`, enabled) the points behind it
 * are vacuum (GridPlaneHeight) and a start behind or on it moves just in front
 * of it along its normal. With `fluence` (3 per point: the multiply scattered
 * fluence of the light that escaped) the rays' powers of a site with n = 1
 * follow the tilted law (TangentialFluxRatio). Deterministic for a given
 * seed; each site's powers sum exactly to its escaped power.
 */
RaySet GenerateEscapeRays(const MaterialVolume& m, const std::vector<double>& escaped,
  int raysPerSite, double haloSpacings, const Box& box, std::uint64_t seed,
  const GroundPlane* plane = nullptr, const std::vector<double>* fluence = nullptr);

/**
 * rho = J_t / J_n of channel c at the surface point (x, y, z) with outward
 * normal n (see the file comment): minus 2 / (3 sigma_t phi) times the part
 * of the fluence gradient across n, the gradient taken from the medium's
 * points only (central differences where both neighbours along an axis are
 * medium, one-sided where one is), its length clamped to 2/3; 0 where phi or
 * sigma_t is 0. `fluence` holds 3 values per grid point (any units).
 */
glm::dvec3 TangentialFluxRatio(const MaterialVolume& m, const std::vector<double>& fluence, int x,
  int y, int z, int c, const glm::dvec3& n, const GridPlaneHeight* cut = nullptr);

}

#endif
