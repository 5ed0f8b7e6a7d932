/**
 * @file rsOpenVDBSampling.h
 * @brief Internal to IO/rsOpenVDB*.cxx (not installed, no VTK): analysis of a
 * grid's index-to-world transform and conversion of loaded grids to dense
 * float arrays on a Lattice (exact copy, box-filter coarsening or trilinear
 * resampling).
 *
 * Separate from rsOpenVDBFile.cxx, which decides the lattice and owns the
 * loaded grids: this is the numeric part that works on one grid at a time.
 * SampleGrid is defined in rsOpenVDBSampling.cxx and explicitly instantiated
 * there for the grid types that Dispatch accepts; a type added to Dispatch
 * must be added to that list too (else the link fails).
 */
#ifndef rsOpenVDBSampling_h
#define rsOpenVDBSampling_h

#include "rsOpenVDBFile.h"

#include <openvdb/openvdb.h>

#include <cstdint>
#include <string>

namespace rs
{
namespace vdb
{

/** A linear map's 3x3 part and translation (OpenVDB: world = index * M, row vectors). */
struct AffineParts
{
  openvdb::Mat3d M;
  openvdb::Vec3d T;
  bool AxisAligned = false; ///< diagonal with positive entries
  openvdb::Vec3d VoxelSize; ///< lengths of the index axes in world units
};

bool GetAffine(const openvdb::math::Transform& xform, AffineParts& parts, std::string& error);

/** Integer index box of the active voxels (64-bit, min <= max), false when empty. */
struct IndexBox
{
  std::int64_t Min[3], Max[3];
};

bool ActiveBox(const openvdb::GridBase& grid, IndexBox& box);

/** World positions of the 8 corner voxel centres of an index box, into a world AABB. */
void GrowWorldBox(const openvdb::math::Transform& xform, const IndexBox& box, double bounds[6]);

/** Whether the lattice with spacing h and origin o maps onto integer indices of the grid. */
bool AlignedOffset(const AffineParts& p, const double origin[3], const double spacing[3],
  double fineStride, double originShift, std::int64_t offset[3]);

/** A grid value as 1 or 3 floats. */
template<typename ValueT>
void Store(const ValueT& v, float* out);
template<>
void Store(const float& v, float* out);
template<>
void Store(const double& v, float* out);
template<>
void Store(const openvdb::Vec3s& v, float* out);
template<>
void Store(const openvdb::Vec3d& v, float* out);

template<typename GridT>
constexpr int ComponentsOf()
{
  return openvdb::VecTraits<typename GridT::ValueType>::Size;
}

/** Fills `out` with the grid on the lattice (copy, coarsening or resampling, as `info` says). */
template<typename GridT>
bool SampleGrid(
  const GridT& grid, const Lattice& l, const LatticeInfo& info, float* out, std::string& error);

/** Calls f(typed grid) for the supported value types; false for others. */
template<typename F>
bool Dispatch(const openvdb::GridBase& grid, F&& f)
{
  if (const auto* g = dynamic_cast<const openvdb::FloatGrid*>(&grid))
  {
    return f(*g);
  }
  if (const auto* g = dynamic_cast<const openvdb::DoubleGrid*>(&grid))
  {
    return f(*g);
  }
  if (const auto* g = dynamic_cast<const openvdb::Vec3SGrid*>(&grid))
  {
    return f(*g);
  }
  if (const auto* g = dynamic_cast<const openvdb::Vec3DGrid*>(&grid))
  {
    return f(*g);
  }
  return false;
}

} // namespace vdb
} // namespace rs

#endif
