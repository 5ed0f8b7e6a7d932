/**
 * @file rsLightTransportInternals.h
 * @brief What a LightTransport holds (device layer, internal; for the facade and the testing code).
 */
#ifndef rsLightTransportInternals_h
#define rsLightTransportInternals_h

#include "rsCLContext.h"
#include "rsDeviceTesting.h"
#include "rsInitPass.h"
#include "rsLightTransport.h"
#include "rsViewPass.h"

#include <memory>
#include <string>

namespace rs
{

struct LightTransport::Internals
{
  std::string Error;
  device::CLContext Context;
  // The volume prepared by the last Run() or Render(), reused by Render()
  // when TransportSettings::materialVersion and the signature match.
  std::unique_ptr<device::PreparedVolume> Cached;
  std::string CachedSignature;
  device::ViewBuffers View;          // the view pass's buffers, kept between renders
  testing::LatticeControls Controls; // tests only (rsDeviceTesting.h)

  /** Checks the settings and the material; throws a Failure. */
  void Check(const TransportSettings& settings, const MaterialVolume& material);
};

}

#endif
