/**
 * @file rsPlaneFilter.h
 * @brief An energy-conserving adaptive filter of the ground plane's deposit map (pure C++).
 *
 * Texel t of the map holds the power of the light rays that landed on it,
 * p_t = sum_k w_k P_k (w_k the bilinear weights of the splat), and the sum of
 * the square roots of its hits' luminance, S_t = sum_k sqrt(w_k L_k). Its
 * effective number of hits n_t = S_t^2 / L_t (L_t = sum_k w_k L_k) is k for
 * k equal hits and near 1 where one hit dominates: the relative standard
 * error of such a sum is about 1 / sqrt(n_t). A texel lit by one ray that
 * crossed a thin path through a dense medium, among neighbours whose rays did
 * not, has n_t near 1: an isolated bright texel. Where n_t < minHits the
 * texel's power is spread uniformly over the smallest square of (2r + 1)^2
 * texels around it (r from 1 up to maxRadius, clipped to the map) whose
 * pooled hits (sum S)^2 / (sum L) reach minHits. The weights of every
 * texel's spread sum to 1, so the map's total power is unchanged, and texels
 * with enough hits (a caustic, an unobstructed floor) keep theirs.
 */
#ifndef rsPlaneFilter_h
#define rsPlaneFilter_h

#include <vector>

namespace rs
{

/** The effective hits below which a texel's power is spread (PlaneFilterDeposits). */
constexpr double PlaneFilterMinHits = 16.0;
/** The largest half-width of the square a texel's power is spread over, in texels. */
constexpr int PlaneFilterMaxRadius = 4;

/**
 * Filters `power` (3 per texel, texel (a, b) at 3 (a + nu b)) in place, with
 * `roots` (1 per texel) the sums S of the square roots of the hits'
 * luminance, in the units of sqrt(power) (see the file comment). Sizes that
 * do not match leave `power` unchanged.
 */
void PlaneFilterDeposits(std::vector<double>& power, const std::vector<double>& roots, int nu,
  int nv, double minHits = PlaneFilterMinHits, int maxRadius = PlaneFilterMaxRadius);

}

#endif
