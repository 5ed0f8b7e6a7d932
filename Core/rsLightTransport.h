/**
 * @file rsLightTransport.h
 * @brief Host orchestration of the light-transport passes on an OpenCL device.
 *
 * Pure C++ (no VTK; OpenCL types stay in the .cxx). rs::LightTransport runs
 * the paper's Init pass (smoothing and gradient of n, occupancy) and the
 * Marching pass (rays from the lights with eikonal bending that deposit their
 * power-weighted path into a ray history, transferred into the irradiance
 * volume chunk by chunk). The device, its context and the built programs are
 * kept between runs.
 *
 * Chunks: the marching advances every ray by RayHistoryLength voxel visits per
 * launch and transfers the history after each launch; ChunkCallback is called
 * after every transfer, which is where a diffusion pass can be overlapped with
 * the next chunk.
 */
#ifndef rsLightTransport_h
#define rsLightTransport_h

#include "rsScene.h"
#include "rsView.h"

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace rs
{

/** Settings of a run; the defaults are those of the filter. */
struct TransportSettings
{
  int rayHistoryLength = 16;      //!< k: voxel visits per ray per marching chunk
  double stepSize = 0.5;          //!< delta, in voxels (of the smallest spacing)
  double gradientSmoothing = 1.0; //!< std. dev. of the Gaussian on n, in voxels
  double raysPerVoxel = 4.0;      //!< rays per voxel face area across the beam
  std::string device = "auto";    //!< see SelectDevice(); RS_OPENCL_DEVICE overrides it
  std::uint64_t seed = 0;         //!< jitter and roulette seed

  // Multiple scattering (lattice-Boltzmann lighting, Documentation/lattice-boltzmann.md).
  enum class LatticeMode
  {
    Blocked, //!< b^3 blocks in local memory with interface buffers (the paper's)
    Global   //!< one unblocked lattice over the volume (the reference)
  };
  enum class Schedule
  {
    Concurrent, //!< diffuse each marching chunk while the next one marches
    Sequential  //!< all marching, then all diffusion
  };
  bool multipleScattering = true;
  LatticeMode lattice = LatticeMode::Blocked;
  Schedule schedule = Schedule::Concurrent;
  int blockSize = 4;                  //!< b
  int stepsPerLaunch = 8;             //!< LBL steps per launch
  double convergenceThreshold = 1e-3; //!< estimated remaining / accumulated fluence
  int maxIterations = 10000;          //!< LBL steps at most
  // Test-only lattice controls:
  bool reflectingBoundary = false; //!< walls reflect instead of letting density escape
  int fixedSteps = 0;              //!< > 0: run exactly this many LBL steps (no convergence test)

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

  // Test-only fault injection (also from the environment, see the .cxx):
  std::uint64_t deviceMemoryCap = 0; //!< pretend the device has only this many bytes (0: off)
  std::string extraBuildOptions;     //!< appended to the kernels' build options
};

/** Power bookkeeping of a run, per RGB channel, in W. */
struct EnergyBudget
{
  glm::dvec3 entered{ 0.0 };         //!< carried by the rays into the medium's bounds
  glm::dvec3 scattered{ 0.0 };       //!< removed from the rays by scattering (the diffusion source)
  glm::dvec3 absorbed{ 0.0 };        //!< absorbed along the rays
  glm::dvec3 escaped{ 0.0 };         //!< carried out of the volume by the rays
  glm::dvec3 inFlight{ 0.0 };        //!< still carried by rays that hit the step limit
  glm::dvec3 rouletteNet{ 0.0 };     //!< gained (+) or lost (-) by Russian roulette
  glm::dvec3 latticeInjected{ 0.0 }; //!< scattered power handed to the lattice
  glm::dvec3 latticeAbsorbed{ 0.0 }; //!< absorbed in the lattice
  glm::dvec3 latticeEscaped{ 0.0 };  //!< escaped from the lattice through the boundary
  glm::dvec3 latticeRemaining{ 0.0 }; //!< still in the lattice and its interface buffers
};

/** Convergence record of the lattice. */
struct LatticeStats
{
  std::uint64_t iterations = 0;   //!< LBL steps run
  std::uint64_t launches = 0;     //!< convergence checks (one per launch of stepsPerLaunch steps)
  double remainingFraction = 0.0; //!< estimated fluence still to come / accumulated
  bool converged = false;         //!< reached convergenceThreshold before maxIterations
  double seconds = 0.0;           //!< lattice kernels (device time)
  std::vector<double> history;    //!< remainingFraction after each check (after marching)
  std::vector<double> increments; //!< monitored fluence added by each launch (all channels)
};

/** What a run produces. Arrays hold 3 floats (RGB) per material point. */
struct TransportResult
{
  std::vector<float> directIrradiance;    //!< fluence rate of unscattered light, W / unit^2
  std::vector<float> scatteredIrradiance; //!< fluence rate of multiply scattered light
  std::vector<float> latticeDensity;      //!< test support: final lattice density per site (W)
  EnergyBudget budget;
  LatticeStats lattice;
  PlaneIrradiance plane; //!< deposits on the ground plane (empty without one)
  std::uint64_t raysTraced = 0;
  std::uint64_t steps = 0;      //!< ray-equation steps of all rays
  std::uint64_t chunks = 0;     //!< marching launches
  double initSeconds = 0.0;     //!< Init pass (device time)
  double marchSeconds = 0.0;    //!< marching kernels (device time)
  double transferSeconds = 0.0; //!< transfer kernels (device time)
  double raySetupSeconds = 0.0; //!< launching the rays on the host
  double totalSeconds = 0.0;    //!< wall clock of the run
  std::string deviceName;
};

/** Progress in [0, 1]; return false to abort the run. */
using ProgressCallback = std::function<bool(double)>;
/** Called after the transfer of each marching chunk (index from 0). */
using ChunkCallback = std::function<void(std::uint64_t)>;

/** Human-readable list of the OpenCL devices found, one per line ("p:d name (type)"). */
std::string ListDevices();

/**
 * Points of vacuum the Init pass adds around the grid on each side for the
 * smoothing of n: the light rays are launched into, and the view pass
 * marches through, the grid's bounds grown by this many spacings.
 */
int SmoothingPadding(double gradientSmoothing);

/** Checks a material volume; returns an empty string when valid, else the reason. */
std::string ValidateMaterial(const MaterialVolume& material);
/** Checks a light; returns an empty string when valid, else the reason. */
std::string ValidateLight(const Light& light);

class LightTransport
{
public:
  LightTransport();
  ~LightTransport();
  LightTransport(const LightTransport&) = delete;
  LightTransport& operator=(const LightTransport&) = delete;

  /** Runs Init and Marching. On failure returns false and sets LastError(). */
  bool Run(const MaterialVolume& material, const std::vector<Light>& lights,
    const TransportSettings& settings, TransportResult& result,
    const ProgressCallback& progress = {}, const ChunkCallback& chunk = {});

  /**
   * Test support: marches the given rays (world origins and unit directions,
   * no deposits needed) with the same kernels and returns the position after
   * each ray-equation step, in world units, for up to maxSteps steps.
   */
  bool TracePaths(const MaterialVolume& material, const std::vector<glm::dvec3>& origins,
    const std::vector<glm::dvec3>& directions, const TransportSettings& settings, int maxSteps,
    std::vector<std::vector<glm::dvec3>>& paths);

  /**
   * Test support: runs only the lattice on `material` from the given
   * scattered power per site (3 floats per point, W) and fills
   * scatteredIrradiance, latticeDensity, the lattice budget and stats.
   */
  bool RunLattice(const MaterialVolume& material, const std::vector<float>& source,
    const TransportSettings& settings, TransportResult& result);

  /**
   * The view pass: renders the image of the material volume lit by `lights`
   * whose irradiance volume (3 floats per point, W / unit^2, e.g. direct +
   * scattered of a Run()) is given, with the ground plane's deposits `plane`
   * from the same Run() (see rsView.h for the conventions).
   */
  bool Render(const MaterialVolume& material, const std::vector<float>& irradiance,
    const std::vector<Light>& lights, const PlaneIrradiance& plane,
    const TransportSettings& settings, const ViewSettings& view, ViewResult& result,
    const ProgressCallback& progress = {});

  const std::string& LastError() const;

private:
  struct Internals;
  std::unique_ptr<Internals> Impl;
};

}

#endif
