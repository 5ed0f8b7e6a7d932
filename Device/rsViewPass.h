/**
 * @file rsViewPass.h
 * @brief The view pass: camera rays through the prepared volume (device layer, internal).
 *
 * One work item per pixel marches the camera ray with the light's ray
 * equation and integrates the basic radiance L/n^2 against the in-scattering
 * source sigma_s phi / (4 pi n^2) (rsView.h states the conventions); rays
 * leaving the volume see the ground plane, lit by the deposits of the light
 * pass plus the unobstructed light, or the environment.
 */
#ifndef rsViewPass_h
#define rsViewPass_h

#include "rsInitPass.h"
#include "rsResults.h"
#include "rsView.h"

#include <string>
#include <vector>

namespace rs
{
namespace device
{

/**
 * The device buffers the view pass keeps from one render to the next (a
 * LightTransport holds them): reallocated only when a size or the OpenCL
 * context changes, so that a camera-only frame allocates (and the driver
 * zeroes) nothing; the plane's map with the unobstructed light is rebuilt
 * only when its inputs change.
 */
struct ViewBuffers
{
  cl_context context = nullptr; // the context the buffers belong to
  CLBuffer<cl_float4> sigmaT, source, radiance, transmittance, exitDirection, planeE;
  CLBuffer<cl_float> irradiance;
  CLBuffer<cl_uint> steps;
  /** What sigmaT and source were built from (empty: nothing kept; ViewSettings::irradianceVersion).
   */
  std::string fieldsKey;
  std::uint64_t planeKey = 0; // hash of what planeE was built from (0: nothing yet)
};

class ViewPass
{
public:
  ViewPass(CLContext& context, ViewBuffers& buffers)
    : Context(context)
    , Buffers(buffers)
  {
  }

  /** Renders `view` of the prepared volume `vol` (see LightTransport::Render). */
  void Run(const PreparedVolume& vol, const MaterialVolume& material,
    const std::vector<float>& irradiance, const std::vector<Light>& lights,
    const PlaneIrradiance& plane, const TransportSettings& settings, const ViewSettings& view,
    ViewResult& result, const ProgressCallback& progress);

  /** Device memory of the view pass's own buffers (besides the prepared volume). */
  static std::uint64_t Bytes(
    std::size_t points, std::size_t pixels, std::size_t texels, bool exitDirections);

private:
  /** Camera, plane and environment in kernel units. */
  static rs_view_params ViewParams(
    const PreparedVolume& vol, const PlaneIrradiance& plane, const ViewSettings& view);
  /** The lights in kernel units. */
  static std::vector<rs_light> Lights(const PreparedVolume& vol, const std::vector<Light>& lights);
  void ReadImage(const ViewSettings& view, std::size_t pixels, ViewResult& result);

  CLContext& Context;
  ViewBuffers& Buffers;
};

}
}

#endif
