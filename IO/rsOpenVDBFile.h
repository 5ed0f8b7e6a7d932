/**
 * @file rsOpenVDBFile.h
 * @brief Pure C++ (no VTK) conversion between OpenVDB files and dense
 * axis-aligned lattices, used by vtkRSOpenVDBReader and vtkRSOpenVDBWriter.
 *
 * Reading has three steps, each of which reports failure through its return
 * value and an error message and never throws:
 *  1. rs::vdb::ScanFile checks the file structure without OpenVDB: the magic
 *     number, the format version, the header, the file metadata and every grid
 *     descriptor, with every length and offset bounded by the file size
 *     (libopenvdb trusts those numbers and can allocate gigabytes or crash on a
 *     truncated or corrupt file).
 *  2. rs::vdb::File::Load reads the chosen grids' trees with libopenvdb
 *     (io::File without delayed loading, so no memory-mapped reads past the end
 *     of a truncated file); openvdb::Exception, std::bad_alloc and any other
 *     std::exception become an error.
 *  3. rs::vdb::File::ComputeLattice chooses the dense output lattice and
 *     rs::vdb::File::Sample fills a caller-owned float buffer with a grid's
 *     values on it. The lattice never has more points than the voxel budget.
 *
 * Lattice rules (also in README.md, "OpenVDB files"): the reference grid is
 * the first chosen grid. Its index-to-world map must be affine (a frustum map
 * is rejected). If it is a positive axis-aligned scale plus translation, VDB
 * voxel centres are the lattice points: origin = world position of the first
 * active voxel of the union of the chosen grids' active bounding boxes,
 * spacing = voxel size. Otherwise (rotation, shear, negative scale) the grids
 * are resampled trilinearly onto an axis-aligned lattice covering the world
 * bounding box of the active region, spacing = the smallest voxel edge. A
 * native lattice above MaxVoxels points is coarsened by an integer stride s
 * (when CoarsenToBudget is on; an error otherwise): each coarse point holds the
 * average over the s^3 fine voxels of its cell (a box filter computed from the
 * active voxels and tiles only, never from a dense fine array). Explicit
 * Dimensions and Bounds sample trilinearly (openvdb::tools::BoxSampler).
 */
#ifndef rsOpenVDBFile_h
#define rsOpenVDBFile_h

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace rs
{
namespace vdb
{

/** One grid of a file, as listed by ScanFile and File::Open. */
struct GridSummary
{
  std::string Name;      ///< unique name (a duplicate name gets "[k]" appended, as OpenVDB does)
  std::string ValueType; ///< OpenVDB value type name: "float", "double", "vec3s", ...
  int Components = 0;    ///< 1 (float, double) or 3 (vec3s, vec3d); 0 = not supported
  std::int64_t GridPos = 0, BlockPos = 0, EndPos = 0; ///< byte offsets in the file
  std::string UniqueName; ///< the name as stored (duplicates carry a "\x1e" counter)
};

/** Result of the structural scan of a .vdb file. */
struct ScanResult
{
  std::uint32_t FileVersion = 0;
  std::uint32_t LibraryMajor = 0, LibraryMinor = 0;
  std::vector<GridSummary> Grids;
};

/**
 * Checks the structure of a .vdb file held in memory (see the file comment);
 * false with a message on any inconsistency.
 */
bool ScanBuffer(
  const unsigned char* data, std::size_t size, ScanResult& result, std::string& error);

/** Reads the file (at most MaxScanBytes of header are needed) and calls ScanBuffer. */
bool ScanFile(const std::string& path, ScanResult& result, std::string& error);

/** A dense axis-aligned lattice of points: point (i,j,k) is at Origin + (i,j,k) * Spacing. */
struct Lattice
{
  double Origin[3] = { 0, 0, 0 };
  double Spacing[3] = { 1, 1, 1 };
  std::int64_t Dimensions[3] = { 0, 0, 0 };
  std::int64_t NumberOfPoints() const { return Dimensions[0] * Dimensions[1] * Dimensions[2]; }
};

/** How the output lattice is chosen. */
struct LatticeRequest
{
  std::int64_t MaxVoxels = 256 * 256 * 256; ///< budget of lattice points
  bool CoarsenToBudget = true;              ///< coarsen above the budget (else an error)
  int Dimensions[3] = { 0, 0, 0 };          ///< > 0 on every axis: sample this many points
  bool UseBounds = false;                   ///< sample Bounds instead of the active region
  double Bounds[6] = { 0, 1, 0, 1, 0, 1 };  ///< world box xmin, xmax, ymin, ymax, zmin, zmax
};

/** What ComputeLattice decided, for messages and tests. */
struct LatticeInfo
{
  bool Empty = false;            ///< no active voxel in the chosen grids (the lattice is one point)
  bool Resampled = false;        ///< trilinear resampling (rotated map, Dimensions or Bounds)
  int Stride = 1;                ///< coarsening stride (box-filter average of Stride^3 voxels)
  std::int64_t NativeVoxels = 0; ///< points of the native (stride 1) lattice
};

/** An opened .vdb file with some grids loaded. Not copyable. */
class File
{
public:
  File();
  ~File();
  File(const File&) = delete;
  File& operator=(const File&) = delete;

  /** Scans the file and lists its grids (no tree is read). */
  bool Open(const std::string& path, std::string& error);
  const std::vector<GridSummary>& GetGrids() const;
  /** Index of the grid of that name in GetGrids(), or -1. */
  int FindGrid(const std::string& name) const;

  /** Reads the trees of these grids (indices into GetGrids(); supported types only). */
  bool Load(const std::vector<int>& grids, std::string& error);

  /** The output lattice for the loaded grids (the first one is the reference). */
  bool ComputeLattice(
    const LatticeRequest& request, Lattice& lattice, LatticeInfo& info, std::string& error) const;

  /**
   * Writes the loaded grid `grid` sampled on `lattice` into `out`, which holds
   * lattice.NumberOfPoints() x components floats (x fastest, then y, z);
   * components must be the grid's (else an error). `stride` is LatticeInfo::Stride and
   * `resampled` LatticeInfo::Resampled.
   */
  bool Sample(int grid, const Lattice& lattice, const LatticeInfo& info, float* out, int components,
    std::string& error) const;

  /** Grid's value at a world position (trilinear; for tests). */
  bool ValueAt(int grid, const double world[3], float value[3], std::string& error) const;

private:
  struct Internals;
  std::unique_ptr<Internals> Impl;
};

/** One array to write: Components (1 or 3) floats per lattice point, x fastest. */
struct OutputGrid
{
  std::string Name;
  int Components = 1;
  const float* Values = nullptr;
};

/**
 * Writes the arrays as float (1 component) or vec3s (3) grids with the
 * transform of `lattice` (index (i,j,k) = extent index, so the VDB voxel
 * centres are the lattice points: a uniform spacing gives a uniform scale map,
 * a non-uniform one a scale map, plus the translation `origin`); `indexOffset`
 * is added to the indices (the image's extent start). Values within
 * `tolerance` of 0 (every component, for vectors) stay inactive (background 0).
 */
bool WriteFile(const std::string& path, const Lattice& lattice, const int indexOffset[3],
  const std::vector<OutputGrid>& grids, double tolerance, std::string& error);

/** Components of a supported OpenVDB value type name (1 or 3), 0 if not supported. */
int ComponentsOfType(const std::string& valueType);

} // namespace vdb
} // namespace rs

#endif
