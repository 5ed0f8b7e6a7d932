/**
 * @file rsSettings.h
 * @brief Settings of a light-transport run and the checks of its inputs.
 *
 * Pure C++ (no VTK, no OpenCL): the VTK layer fills TransportSettings, the
 * device layer (Device/) runs it. The checks return an empty string when the
 * input is valid, else a reason a user can act on.
 */
#ifndef rsSettings_h
#define rsSettings_h

#include "rsScene.h"
#include "rsView.h"

#include <cstdint>
#include <string>

namespace rs
{

/** Settings of a run; the defaults are those of the filter. */
struct TransportSettings
{
  int rayHistoryLength = 16;      //!< k: voxel visits per ray per marching chunk
  double stepSize = 0.5;          //!< delta, in voxels (of the smallest spacing)
  double gradientSmoothing = 0.0; //!< std. dev. of the Gaussian on n, in voxels (0: none)
  double raysPerVoxel = 4.0;      //!< rays per voxel face area across the beam
  std::string device = "auto";    //!< see SelectDevice(); RS_OPENCL_DEVICE overrides it
  std::uint64_t seed = 0;         //!< jitter and roulette seed

  // Multiple scattering (lattice-Boltzmann lighting, Documentation/lattice-boltzmann.md).
  enum class LatticeMode
  {
    Blocked,  //!< b^3 blocks in local memory with interface buffers (the paper's)
    Global,   //!< one unblocked lattice over the volume (the reference)
    Automatic //!< Global on CPU devices, Blocked elsewhere (ResolveAutomatic)
  };
  enum class Schedule
  {
    Concurrent, //!< diffuse each marching chunk while the next one marches
    Sequential, //!< all marching, then all diffusion
    Automatic   //!< Sequential on CPU devices, Concurrent elsewhere (ResolveAutomatic)
  };
  bool multipleScattering = true;
  LatticeMode lattice = LatticeMode::Automatic;
  Schedule schedule = Schedule::Automatic;
  int blockSize = 4;                  //!< b
  int stepsPerLaunch = 8;             //!< LBL steps per launch
  double convergenceThreshold = 1e-3; //!< estimated remaining / accumulated fluence
  int maxIterations = 10000;          //!< LBL steps at most
  /**
   * At convergence, the lattice's remaining content is handed on as the
   * extrapolated tail of the iteration (LatticePass::ExtrapolateTail)
   * instead of being left undeposited.
   */
  bool latticeExtrapolation = true;
  /**
   * Diffuse light that leaves the medium (the lattice's escaped power) is
   * re-emitted from the surface as cosine-distributed rays and marched like
   * light rays, to the ground plane, other objects and back into concave
   * parts; what they scatter is diffused again, and its escape re-emitted, up
   * to this many times (0: it is lost). It stops earlier once a bounce puts
   * back into the medium less than convergenceThreshold of the light's power.
   */
  int diffuseBounces = 4;

  /**
   * Ground plane (geometry only: enabled, origin, normal): light rays leaving
   * the medium continue straight to it and deposit their power into
   * TransportResult::plane (the view pass shades it).
   */
  GroundPlane plane;
  /**
   * Identifies the material's contents for Render(): the same non-zero value
   * as in the previous Run() or Render() on the same arrays reuses the
   * prepared volume on the device (the Init pass is skipped). 0: no reuse.
   */
  std::uint64_t materialVersion = 0;
};

/**
 * Points of vacuum the Init pass adds around the grid on each side for the
 * smoothing of n: the light rays are launched into, and the view pass
 * marches through, the grid's bounds grown by this many spacings.
 */
int SmoothingPadding(double gradientSmoothing);

/**
 * `settings` with an Automatic lattice mode and schedule resolved for the
 * device that runs them: on a CPU device the global lattice (a barrier-free
 * kernel, where the blocked one's work-group barriers are slow, and without
 * the blocks' interface delay, so it needs about half the steps) and the
 * sequential schedule (faster on CPU devices, where the marching and the
 * lattice share the same cores); elsewhere the paper's blocked lattice, run
 * concurrently with the marching. The modes converge to the same fluence.
 */
TransportSettings ResolveAutomatic(const TransportSettings& settings, bool cpuDevice);

/** "Blocked", "Global" or "Automatic". */
const char* LatticeModeName(TransportSettings::LatticeMode mode);
/** "Concurrent", "Sequential" or "Automatic". */
const char* ScheduleName(TransportSettings::Schedule schedule);

/** Checks the settings' ranges (those of the filter's clamps). */
std::string ValidateSettings(const TransportSettings& settings);
/** Checks a material volume; returns an empty string when valid, else the reason. */
std::string ValidateMaterial(const MaterialVolume& material);
/** Checks a light; returns an empty string when valid, else the reason. */
std::string ValidateLight(const Light& light);

}

#endif
