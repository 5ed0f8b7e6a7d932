/**
 * @file rsDeviceTesting.h
 * @brief Test support for the device layer: direct pass access and fault injection.
 *
 * Not part of the production API: the VTK layer does not include it, and its
 * functions are in the library RefractiveScatteringDeviceTesting, which only
 * the tests link. Tests
 * march given rays and record their paths, run only the lattice from a given
 * source with test controls, and inject faults (a smaller device memory, extra
 * build options that can make the kernel build fail).
 */
#ifndef rsDeviceTesting_h
#define rsDeviceTesting_h

#include "rsLightTransport.h"

#include <cstdint>
#include <string>
#include <vector>

namespace rs
{
namespace testing
{

/** Lattice controls that only tests use. */
struct LatticeControls
{
  bool reflectingBoundary = false; //!< walls reflect instead of letting density escape
  bool reflectingSides = false;    //!< only the grid's walls across x and y reflect (a slab)
  int fixedSteps = 0;              //!< > 0: run exactly this many LBL steps (no convergence test)
};

/**
 * Marches the given rays (world origins and directions, normalised here) with
 * the light pass's kernels and returns the position after each ray-equation
 * step, in world units, for up to maxSteps steps. False: see LastError().
 */
bool TracePaths(LightTransport& transport, const MaterialVolume& material,
  const std::vector<glm::dvec3>& origins, const std::vector<glm::dvec3>& directions,
  const TransportSettings& settings, int maxSteps, std::vector<std::vector<glm::dvec3>>& paths);

/**
 * Runs only the lattice on `material` from the given scattered power per site
 * (3 floats per point, W) and fills scatteredIrradiance, latticeDensity, the
 * lattice budget and stats.
 */
bool RunLattice(LightTransport& transport, const MaterialVolume& material,
  const std::vector<float>& source, const TransportSettings& settings,
  const LatticeControls& controls, TransportResult& result);

/** Lattice controls for the following Run() calls of `transport`. */
void SetLatticeControls(LightTransport& transport, const LatticeControls& controls);

/** Pretends every device has at most `bytes` of memory, process-wide (0: off). */
void SetDeviceMemoryCap(std::uint64_t bytes);
/** Appends `options` to every kernel build, process-wide ("" : off). */
void SetExtraBuildOptions(const std::string& options);
/** Build options that make every kernel build fail. */
const char* FailingBuildOptions();

/** The private part of a LightTransport, for the functions above. */
struct Access
{
  static LightTransport::Internals& Of(LightTransport& transport) { return *transport.Impl; }
};

}
}

#endif
