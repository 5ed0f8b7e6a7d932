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
 * the power per unit mu ~ mu (1 + 3 mu / 2): the directions' law. Where the
 * fluence varies along the surface (down a wall from a lit top face, around
 * a sphere from its lit side) the light leaves leaning that way, at grazing
 * angles by more than P1's linear tilt 3 J_t . w can follow; so the rays'
 * powers take the radiance the view pass would see leaving along each one,
 * L(w) = int sigma_s phi / 4 pi exp(-tau) ds over the path back into the
 * medium (ExitRadiance, with the fluence of the light that escaped), over
 * its Eddington pdf, each site's powers normalised to its escaped power: the
 * lattice says how much leaves where, the fluence which way. For the
 * diffusion limit's phi ~ 1 + 3 sigma_t d / 2 (d the depth) that radiance is
 * Eddington's law itself. Marched like light rays, they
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
 * fluence of the light that escaped) the powers of a site with n = 1 follow
 * ExitRadiance (see the file comment; a refracting site's light has been
 * refracted by the lattice's index step and keeps equal shares).
 * Deterministic for a given seed, whatever the number of threads; each site's
 * powers sum exactly to its escaped power.
 */
RaySet GenerateEscapeRays(const MaterialVolume& m, const std::vector<double>& escaped,
  int raysPerSite, double haloSpacings, const Box& box, std::uint64_t seed,
  const GroundPlane* plane = nullptr, const std::vector<double>* fluence = nullptr);

/**
 * The radiance (per channel) leaving towards w from the point o outside the
 * medium, as the view pass estimates it from a fluence: L = int sigma_s phi /
 * 4 pi exp(-tau) ds along the ray from o back along -w, sigma_s, sigma_t and
 * phi interpolated trilinearly (points behind `cut` count as vacuum), by the
 * midpoint rule on steps of the smallest spacing, until the ray leaves the
 * grid, tau > 10 in every channel or after `maxSteps` steps. `fluence` holds
 * 3 values per grid point; L is in its units times sigma_s per steradian.
 */
glm::dvec3 ExitRadiance(const MaterialVolume& m, const std::vector<double>& fluence,
  const glm::dvec3& o, const glm::dvec3& w, const GridPlaneHeight* cut = nullptr,
  int maxSteps = 1 << 30);

/**
 * The steps of ExitRadiance for the escape rays' powers: 16 spacings, tau = 8
 * at sigma_t h = 0.5 (e^-8 of the integral left out). In thinner media the
 * powers follow the 16 spacings nearest the surface; the lattice's escaped
 * power per site is kept either way. Uncapped, the 64^3 cloud_spot image
 * took 1.8 times as long.
 */
constexpr int ExitRadianceSteps = 16;

}

#endif
