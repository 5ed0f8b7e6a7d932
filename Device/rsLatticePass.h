/**
 * @file rsLatticePass.h
 * @brief The lattice-Boltzmann diffusion of the scattered power (device layer, internal).
 *
 * Holds the lattice's buffers (rsLattice.cl), injects scattered power from a
 * fixed-point source buffer (the marching's two alternating stage buffers, or
 * any other source of the same layout), runs launches of stepsPerLaunch steps
 * on the diffusion queue, monitors convergence and reads the fluence back.
 * Every buffer's size comes from one Layout, which Bytes() sums.
 */
#ifndef rsLatticePass_h
#define rsLatticePass_h

#include "rsGroundPlaneMap.h"
#include "rsInitPass.h"
#include "rsResults.h"

#include <array>
#include <vector>

namespace rs
{
namespace testing
{
struct LatticeControls;
}

namespace device
{

class LatticePass
{
public:
  explicit LatticePass(CLContext& context)
    : Context(context)
  {
  }

  /** Device memory of the lattice on the grid g. */
  static std::uint64_t Bytes(const Grid& g, int blockSize, bool global, bool active);

  /**
   * Allocates the stage buffers and, with multiple scattering, the lattice;
   * `controls` (tests only) make the walls reflect or fix the step count.
   */
  void Setup(const PreparedVolume& vol, const MaterialVolume& m, const TransportSettings& settings,
    const testing::LatticeControls* controls = nullptr);

  bool Active() const { return this->active; }
  /** The events of the lattice's commands so far (profiled). */
  const std::vector<cl::Event>& Events() const { return this->events; }

  /** The stage buffer the transfer of `chunk` writes, and what it must wait for. */
  CLBuffer<cl_ulong>& StageFor(std::uint64_t chunk, std::vector<cl::Event>& waits);
  /** After the transfer of `chunk`: diffuse its stage while the next chunk marches. */
  void AfterTransfer(std::uint64_t chunk, const cl::Event& transferDone);
  /** Injects what the stage buffer `p` (0 or 1) holds and clears it. */
  void InjectStage(int p, std::vector<cl::Event> waits = {});
  /**
   * Injects `source` (3 fixed-point channels per point, 1/FixedScale units of
   * normalised power), then clears it; returns the event of the clear.
   */
  cl::Event Inject(CLBuffer<cl_ulong>& source, std::vector<cl::Event> waits);

  /**
   * Runs launches until the estimated remaining fluence falls under the
   * threshold (geometric tail from the ratio of successive increments), or
   * maxIterations, or exactly the test's fixedSteps.
   */
  void Converge(const TransportSettings& settings, const glm::dvec3& expected, LatticeStats& stats,
    const ProgressCallback& progress);
  /** Reads back the fluence and the budget. */
  void Finish(const Grid& g, double powerNorm, TransportResult& result);
  /**
   * The power that escaped from each site through the medium's boundary since
   * the last call (W per channel, 3 per point; powerNorm scales the lattice's
   * normalised units): what GenerateEscapeRays re-emits.
   */
  std::vector<double> TakeEscaped(double powerNorm);
  /**
   * The multiply scattered fluence gained since the last call (3 per point,
   * in the lattice's normalised units per unit area): the shape of the light
   * that TakeEscaped hands on, for its exit law.
   */
  std::vector<double> TakeFluence(const Grid& g);

private:
  /** Element counts of every buffer, for Bytes() and Setup(). */
  struct Layout
  {
    std::size_t stage = 0;    // each of the two stages, ulong (3 per point)
    std::size_t perPoint = 0; // each of P0-P2, phi, phiC, dphi, escaped, escapedC, injected, spill
    std::size_t f = 0;        // f and, for the global lattice, its double buffer; float4
    std::size_t fBuffers = 0;
    std::size_t iface = 0; // each of the two interface halves, float4
    std::uint64_t Bytes(bool active) const;
  };
  static Layout MakeLayout(const Grid& g, int blockSize, bool global);

  /** The kernels' scalar arguments. */
  rs_lattice_params Params() const;
  /** walls: 0 vacuum, 1 every grid wall reflects, 2 those across x and y (tests only). */
  void Build(const TransportSettings& settings, int walls);
  void SetupMonitor(const MaterialVolume& m);
  void Launch();
  void Monitor(glm::dvec3& total, glm::dvec3& increment);
  //! the most sums per work-item a reduction kernel writes (RS_TAIL_MOMENTS)
  static constexpr int MaxGroupSlots = 6;
  using GroupTotals = std::array<glm::dvec3, MaxGroupSlots>;
  /**
   * Runs a reduction kernel (its arguments set) over the monitor's
   * work-items and adds each of its `slots` sums per item over the items,
   * in double precision.
   */
  GroupTotals SumGroups(cl::Kernel& kernel, int slots);
  /** The lattice's content (density still in it, debts subtracted), per channel. */
  glm::dvec3 Content();
  /**
   * The tail's fit after the newest launch (Documentation/lattice-boltzmann.md,
   * "Convergence"): per channel the weights of the last launches' increments,
   * the tail's norm relative to the fluence's and the loss it hands on.
   * valid is false until enough launches without injection have run, or
   * where the fitted recurrence does not decay.
   */
  struct TailFit
  {
    bool valid = false;
    double w[3][2] = {}; // [channel][age of the increment]
    glm::dvec3 tail{ 0.0 }, loss{ 0.0 };
    //! |(phi + tail) - (the same after the launch before)| / |phi|, -1 where unknown
    glm::dvec3 change{ -1.0 };
    int order[3] = { 0, 0, 0 }; //!< the recurrence's order per channel (1 or 2)
  };
  /** Sums the newest launch's moments (rs_lbl_tail_moments) into the history. */
  void Moments();
  TailFit Fit();
  /**
   * The part of the tail the fit misplaces, relative to the fluence, per
   * channel: the fitted tail hands on fit.loss where the lattice holds
   * `content`, so |content / loss - 1| of the tail is not where the fit puts
   * it (infinite where the fit carries none of the content).
   */
  static glm::dvec3 TailMismatch(const TailFit& fit, const glm::dvec3& content);
  /** Adds the fitted tail scaled to the lattice's content and empties the lattice. */
  bool ExtrapolateTail(const TailFit& fit, const glm::dvec3& content);
  /** The fluence increment of the launch `age` launches before the newest. */
  CLBuffer<cl_float4>& Dphi(int age) { return this->dphiRing[(this->tracked + 3 - age) % 3]; }
  /** The escaped tally before the launch `age` launches before the newest. */
  CLBuffer<cl_float4>& Snapshot(int age) { return this->snapshot[(this->tracked + 2 - age) % 2]; }
  /** Starts a launch whose increment joins the fit's history. */
  void BeginTrackedLaunch();

  CLContext& Context;
  std::vector<double> escapedTaken; // escaped per site and channel handed on so far (normalised)
  std::vector<double> phiTaken;     // path tally per site and channel handed on so far
  bool active = false;              // false: only the stage buffers (multiple scattering off)
  bool blocked = true;
  bool concurrent = true;
  int fixedSteps = 0;
  int dims[3] = { 0, 0, 0 };
  std::size_t count = 0;
  GridPlaneHeight planeHeight; // sites on or behind the ground plane are vacuum
  cl_float4 planeKernel{};     // the same, as rs_lattice_params::plane
  int blockEdge = 4;           // b
  int nb[3] = { 0, 0, 0 };
  std::size_t nBlocks = 0;
  int stepsPerLaunch = 8;
  int parity = 0; // interface half that the next launch reads
  std::uint64_t steps = 0;
  CLBuffer<cl_ulong> stage[2];
  CLBuffer<cl_float4> P0, P1, P2, f, fAlt, iface[2], debt, phi, phiC, escaped, escapedC, injected,
    spill, fields, sums; // fields: the material fields (PreparedVolume)
  // The fluence increments of the last 3 launches and the escaped tally
  // before each of the last 2, for the tail's fit; tracked: the launches
  // that started with BeginTrackedLaunch (the rings' slots rotate with it).
  CLBuffer<cl_float4> dphiRing[3], snapshot[2];
  std::uint64_t tracked = 0;
  struct LaunchMoments
  {
    glm::dvec3 g[3]; // the launch's increment against its own and the 2 before
    glm::dvec3 absorbed{ 0.0 }, escaped{ 0.0 }, phi2{ 0.0 };
    TailFit fit; // the fit after this launch
  };
  std::vector<LaunchMoments> history;             // the newest tracked launches, oldest first
  static constexpr std::size_t HistoryLength = 3; //!< launches the fit reads
  //! the fit's order: the increment of a launch from the M before it
  static constexpr int TailOrder = 2;
  //! the factor on the fit's estimated error: the changes' ratio grows as the
  //! faster of the modes beyond the fit die out, so the geometric estimate
  //! falls short (by up to 1.8x measured: TestLatticeConvergence, albedo 0.99)
  static constexpr double TailErrorMargin = 3.0;
  //! the second order needs the two increments before to be independent:
  //! 1 - cos^2 of their angle above this (the float Gram sums' precision
  //! is near 1e-7)
  static constexpr double TailIndependence = 1e-5;
  CLBuffer<cl_int> sites;
  cl::Kernel kParams, kSpill, kInject, kClear, kBlock, kGlobal, kMonitor, kMoments, kContent,
    kTailApply, kChange;
  cl::Event injectDone[2];
  std::vector<cl::Event> events; // for the device time
  int nSites = 0;
  std::uint64_t mediumSites = 0; // sites the kernels update (sigma_t > 0, in front of the plane)
  static constexpr int MonitorGroups = 16;
  static constexpr int MonitorLocal = 64;
  static constexpr int MonitorItems = MonitorGroups * MonitorLocal; // partial sums per reduction
};

}
}

#endif
