/**
 * @file rsResults.h
 * @brief What a light-transport run produces: irradiance, budget, statistics.
 *
 * Pure C++ (no VTK, no OpenCL).
 */
#ifndef rsResults_h
#define rsResults_h

#include "rsSettings.h"
#include "rsView.h"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace rs
{

/** Power bookkeeping of a run, per RGB channel, in W. */
struct EnergyBudget
{
  glm::dvec3 entered{ 0.0 };         //!< carried by the rays into the medium's bounds
  glm::dvec3 scattered{ 0.0 };       //!< removed from the rays by scattering (the diffusion source)
  glm::dvec3 absorbed{ 0.0 };        //!< absorbed along the light rays
  glm::dvec3 escaped{ 0.0 };         //!< carried out of the volume by the rays
  glm::dvec3 inFlight{ 0.0 };        //!< still carried by rays that hit the step limit
  glm::dvec3 rouletteNet{ 0.0 };     //!< gained (+) or lost (-) by Russian roulette
  glm::dvec3 latticeInjected{ 0.0 }; //!< scattered power handed to the lattice
  glm::dvec3 latticeAbsorbed{ 0.0 }; //!< absorbed in the lattice
  glm::dvec3 latticeEscaped{ 0.0 };  //!< escaped from the lattice through the boundary
  glm::dvec3 latticeRemaining{ 0.0 }; //!< still in the lattice and its interface buffers
  // The diffuse light carried on (TransportSettings::diffuseBounces): escape
  // rays re-emit part of latticeEscaped, floor rays what the ground plane
  // reflects; both add to scattered, escaped, inFlight and rouletteNet, and
  // the rays' budget reads entered + reemitted + floorReflected + rouletteNet
  // = absorbed + diffuseAbsorbed + scattered + escaped + inFlight.
  glm::dvec3 reemitted{ 0.0 };       //!< of latticeEscaped, carried on by escape rays
  glm::dvec3 floorReflected{ 0.0 };  //!< reflected by the ground plane into the medium's bounds
  glm::dvec3 diffuseAbsorbed{ 0.0 }; //!< absorbed along the escape and floor rays
};

/** Convergence record of the lattice. */
struct LatticeStats
{
  std::uint64_t iterations = 0;   //!< LBL steps run
  std::uint64_t launches = 0;     //!< convergence checks (one per launch of stepsPerLaunch steps)
  std::uint64_t sites = 0;        //!< sites each step updates (the medium's, in front of the plane)
  double remainingFraction = 0.0; //!< estimated fluence still to come / accumulated (at the stop)
  //! estimated relative error of the lattice's fluence: remainingFraction, or with the tail's
  //! extrapolation (TransportSettings::latticeExtrapolation) that of the extrapolated result
  double errorEstimate = 0.0;
  bool extrapolated = false;      //!< the remaining content was handed on as the extrapolated tail
  bool converged = false;         //!< reached convergenceThreshold before maxIterations
  double seconds = 0.0;           //!< lattice kernels (device time)
  std::vector<double> history;    //!< remainingFraction after each check (after marching)
  std::vector<double> increments; //!< monitored fluence added by each launch (all channels)
  double minDensity = 0.0;        //!< smallest directional density in the lattice at the end (>= 0)
  int bounces = 0;                //!< re-emissions of the escaped diffuse light (diffuseBounces)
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
  //! device time during which the light rays' marching and the lattice ran at
  //! once (the Concurrent schedule's overlap, from the profiling events)
  double concurrentSeconds = 0.0;
  std::string deviceName;
  std::string platformName; //!< the OpenCL platform (driver) of the device
  //! the lattice mode and schedule that ran (TransportSettings' Automatic resolved)
  TransportSettings::LatticeMode latticeMode = TransportSettings::LatticeMode::Blocked;
  TransportSettings::Schedule schedule = TransportSettings::Schedule::Concurrent;
};

/** Progress in [0, 1]; return false to abort the run. */
using ProgressCallback = std::function<bool(double)>;
/** Called after the transfer of each marching chunk (index from 0). */
using ChunkCallback = std::function<void(std::uint64_t)>;

}

#endif
