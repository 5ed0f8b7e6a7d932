/**
 * @file rsInitPass.h
 * @brief The Init pass: n smoothed on the padded grid, grad n, occupancy.
 *
 * Device layer (internal). Uploads the coefficients (per h, RGB in float4),
 * pads n with vacuum, smooths it with a separable Gaussian, takes its
 * gradient by central differences and flags the occupied points, cells and
 * bricks (rsInit.cl). The PreparedVolume it returns is what the marching,
 * the lattice and the view pass read; it is reused between runs on the same
 * material (Signature()).
 */
#ifndef rsInitPass_h
#define rsInitPass_h

#include "rsCLBuffer.h"
#include "rsDeviceTypes.h"
#include "rsScene.h"
#include "rsSettings.h"

#include <array>
#include <cstdint>
#include <string>

namespace rs
{
namespace device
{

/** The Init pass's output, in kernel units (h, from the padded origin). */
struct PreparedVolume
{
  int dims[3] = { 0, 0, 0 };
  int pad = 0;
  int pd[3] = { 0, 0, 0 }; // padded points
  int cd[3] = { 0, 0, 0 }; // padded cells
  int bd[3] = { 0, 0, 0 }; // bricks
  double h = 1.0;
  glm::dvec3 originPad{ 0.0 }; // world position of padded point (0,0,0)
  glm::dvec3 spacingK{ 1.0 };  // spacing / h
  // The material fields with a float4 upload (FieldUpload), one plane of
  // float4 per material point each, in the order of MaterialFieldPlane().
  CLBuffer<cl_float4> fields;
  CLBuffer<cl_float> nRaw;   // n at the material points (unsmoothed), for the lattice
  CLBuffer<cl_float4> gradN; // grad of the smoothed n at the padded points
  CLBuffer<cl_uchar> flag, cellOcc, brickOcc;

  cl_int4 Dims() const;
  cl_float4 Spacing() const;
  /** Ray-equation steps at most: 16 crossings of the padded grid. */
  int MaxSteps(double stepSize) const;
  /** The geometry as the kernels take it; max_steps 0 (the Init kernels march no rays). */
  rs_volume Geometry() const;
  /** The geometry with the step limit for `stepSize`. */
  rs_volume Geometry(double stepSize) const;
  /** World position to kernel units. */
  glm::dvec3 ToKernel(const glm::dvec3& p) const { return (p - this->originPad) / this->h; }
};

class InitPass
{
public:
  explicit InitPass(CLContext& context)
    : Context(context)
  {
  }

  /** Device memory the prepared volume and the marching's accumulators need. */
  static std::uint64_t Bytes(const Grid& g, int pad);

  /**
   * Runs the pass; fails when the volume with `reserveBytes` more does not
   * fit the device's memory. `seconds`: device time of the kernels.
   */
  PreparedVolume Run(const MaterialVolume& m, const TransportSettings& settings,
    std::uint64_t reserveBytes, double& seconds);

  /** What the prepared volume depends on (TransportSettings::materialVersion). */
  static std::string Signature(
    const MaterialVolume& m, const TransportSettings& s, const std::string& deviceKey);

private:
  /**
   * Dilation passes of the bending points (rs_bending_points) for a step of
   * `stepSize` voxels: the gradient sample at the step's midpoint, up to half
   * a step from the cell of its start, reads the corners of a cell up to
   * floor(stepSize / 2) + 1 points beyond that cell's corners.
   */
  static int BendingReach(double stepSize);

  void Launch(PreparedVolume& vol, const std::vector<float>& weights, int reach, double& seconds);

  CLContext& Context;
};

}
}

#endif
