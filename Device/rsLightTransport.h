/**
 * @file rsLightTransport.h
 * @brief The light-transport passes on an OpenCL device: the facade.
 *
 * Pure C++ header (no VTK; OpenCL types stay in Device/). rs::LightTransport
 * runs the paper's Init pass (smoothing and gradient of n, occupancy), the
 * Marching pass (rays from the lights with eikonal bending that deposit their
 * power-weighted path into a ray history, transferred into the irradiance
 * volume chunk by chunk), the lattice-Boltzmann diffusion of the scattered
 * power and the view pass. The device, its context and the built programs
 * are kept between runs.
 *
 * Chunks: the marching advances every ray by RayHistoryLength voxel visits per
 * launch and transfers the history after each launch; ChunkCallback is called
 * after every transfer, which is where a diffusion pass can be overlapped with
 * the next chunk.
 *
 * This header also gives the settings, the checks of the inputs (rsSettings.h)
 * and the results (rsResults.h) of the core.
 */
#ifndef rsLightTransport_h
#define rsLightTransport_h

#include "rsResults.h"
#include "rsScene.h"
#include "rsSettings.h"
#include "rsView.h"

#include <memory>
#include <string>
#include <vector>

namespace rs
{
namespace testing
{
struct Access;
}

/** Human-readable list of the OpenCL devices found, one per line ("p:d name (type)"). */
std::string ListDevices();

class LightTransport
{
public:
  LightTransport();
  ~LightTransport();
  LightTransport(const LightTransport&) = delete;
  LightTransport& operator=(const LightTransport&) = delete;

  /** Runs Init, Marching and the diffusion. On failure returns false and sets LastError(). */
  bool Run(const MaterialVolume& material, const std::vector<Light>& lights,
    const TransportSettings& settings, TransportResult& result,
    const ProgressCallback& progress = {}, const ChunkCallback& chunk = {});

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
  friend struct testing::Access; // rsDeviceTesting.h
  std::unique_ptr<Internals> Impl;
};

}

#endif
