/**
 * @file rsMarchPass.h
 * @brief The marching pass: light rays through the prepared volume (device layer, internal).
 *
 * Marches batches of rays chunk by chunk (rs_march, RayHistoryLength voxel
 * visits per ray per launch) and transfers each chunk's history into the
 * fixed-point fluence accumulator and the lattice's stage buffer
 * (rs_transfer); rays leaving the medium deposit their power on the ground
 * plane's map. Tallies are summed per batch in ray order (deterministic).
 */
#ifndef rsMarchPass_h
#define rsMarchPass_h

#include "rsInitPass.h"
#include "rsLightRays.h"
#include "rsResults.h"

#include <memory>
#include <vector>

namespace rs
{
namespace device
{

class LatticePass;

/** The ground plane's deposit map on the device (rs_plane_deposit). */
struct PlaneDeposits
{
  CLBuffer<cl_ulong> acc; // 4 fixed-point channels per texel: power (3), the hits' square roots
  rs_plane_map map;       // the map's geometry, as rs_march takes it

  /** The map `geometry` of `plane` in the kernel units of `vol`, zeroed. */
  PlaneDeposits(CLContext& context, const PreparedVolume& vol, const GroundPlane& plane,
    const PlaneIrradiance& geometry);
  /**
   * Reads the deposits into `out` (power / texel area, and the total
   * deposited), through the map's noise filter (PlaneFilterDeposits).
   */
  void Read(cl::CommandQueue& q, double powerNorm, PlaneIrradiance& out) const;
};

/** Where the marching puts what the rays carry; all optional. */
struct MarchTargets
{
  CLBuffer<cl_ulong>* fluence = nullptr; // path-length deposits, 3 fixed-point channels per point
  LatticePass* lattice = nullptr;        // the scattered power, staged for the diffusion
  const PlaneDeposits* plane = nullptr;  // deposits on the ground plane
  int pathMax = 0;                       // > 0: record up to this many positions per ray
  std::vector<std::vector<glm::dvec3>>* paths = nullptr; // the recorded positions (world)
  std::vector<cl::Event>* marchEvents = nullptr;         // the marching kernels' events, appended
};

class MarchPass
{
public:
  explicit MarchPass(CLContext& context)
    : Context(context)
  {
  }

  /** Device memory per ray with history capacity hcap and pathMax recorded positions. */
  static std::uint64_t RayBytes(int hcap, int pathMax);
  /** Rays per batch at least. */
  static constexpr std::uint64_t MinBatch = 256;
  /** History slots per ray: k visits plus the pieces of one step, and one. */
  static int HistoryCapacity(const TransportSettings& settings);
  /** The defines of the marching program; the view program (rsView.cl) is built with the same. */
  static Defines KernelDefines(const TransportSettings& settings);

  /**
   * Marches `rays` (world units, powers normalised by powerNorm) within
   * `memoryLeft` bytes of device memory.
   */
  void Run(const PreparedVolume& vol, const RaySet& rays, double powerNorm,
    const TransportSettings& settings, std::uint64_t memoryLeft, const MarchTargets& targets,
    TransportResult& result, const ProgressCallback& progress, const ChunkCallback& chunk);

private:
  struct Batch;
  void Upload(Batch& b, const PreparedVolume& vol, const RaySet& rays, std::size_t first,
    std::size_t count, double powerNorm, std::uint64_t seed, rs_march_params& params);
  void Chunks(Batch& b, const MarchTargets& targets, std::size_t batchIndex, std::size_t batches,
    TransportResult& result, const ProgressCallback& progress, const ChunkCallback& chunk);
  void Tally(Batch& b, const PreparedVolume& vol, std::size_t first, double powerNorm,
    const MarchTargets& targets, TransportResult& result);

  CLContext& Context;
};

}
}

#endif
