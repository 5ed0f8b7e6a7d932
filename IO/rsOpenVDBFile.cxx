#include "rsOpenVDBFile.h"

#include <openvdb/io/File.h>
#include <openvdb/openvdb.h>
#include <openvdb/tools/Dense.h>
#include <openvdb/tools/Interpolation.h>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <mutex>
#include <new>
#include <set>
#include <sstream>

namespace rs
{
namespace vdb
{
namespace
{
// Structural limits of the scan (far above anything real; they bound loops).
constexpr std::uint32_t MinFileVersion = openvdb::OPENVDB_FILE_VERSION_SELECTIVE_COMPRESSION;
constexpr std::int32_t MaxMetadataEntries = 1 << 16;
constexpr std::int32_t MaxGrids = 1 << 16;
// Separator OpenVDB puts between a grid name and its duplicate counter.
const char UniqueNameSeparator = '\x1e';

/**
 * The grids held by every live File. A process that calls exit() with a
 * reader still alive (pvpython after sys.exit: ParaView's session, which owns
 * the reader, is then destroyed among the static objects) would free its
 * trees after libtbb's runtime is gone, and OpenVDB frees trees with
 * tbb::parallel_for ("pure virtual method called", SIGABRT). The exit handler
 * that InitializeOpenVDB registers frees them while libtbb is still alive;
 * the File objects then stay valid, with no grids loaded. Never destroyed,
 * so that it outlives every File.
 */
struct LoadedGrids
{
  std::mutex Mutex;
  std::set<std::vector<openvdb::GridBase::Ptr>*> Lists;

  static LoadedGrids& Get()
  {
    static LoadedGrids* registry = new LoadedGrids;
    return *registry;
  }

  static void ReleaseAll()
  {
    LoadedGrids& r = Get();
    std::lock_guard<std::mutex> lock(r.Mutex);
    for (std::vector<openvdb::GridBase::Ptr>* list : r.Lists)
    {
      list->clear();
    }
  }
};

void InitializeOpenVDB()
{
  static std::once_flag once;
  std::call_once(once,
    []
    {
      openvdb::initialize();
      // Registered after libtbb was loaded and initialized, so it runs first.
      std::atexit(&LoadedGrids::ReleaseAll);
    });
}

/** A bounds-checked little-endian reader over a byte range. */
class Cursor
{
public:
  Cursor(const unsigned char* data, std::size_t size)
    : Data(data)
    , Size(size)
  {
  }
  std::size_t Position() const { return this->Pos; }
  bool Seek(std::int64_t pos)
  {
    if (pos < 0 || static_cast<std::uint64_t>(pos) > this->Size)
    {
      return false;
    }
    this->Pos = static_cast<std::size_t>(pos);
    return true;
  }
  bool Bytes(void* out, std::size_t n)
  {
    if (n > this->Size - this->Pos)
    {
      return false;
    }
    std::memcpy(out, this->Data + this->Pos, n);
    this->Pos += n;
    return true;
  }
  bool Skip(std::size_t n)
  {
    if (n > this->Size - this->Pos)
    {
      return false;
    }
    this->Pos += n;
    return true;
  }
  template<typename T>
  bool Value(T& v)
  {
    return this->Bytes(&v, sizeof(T));
  }
  /** OpenVDB's string: a uint32 length, then the bytes. */
  bool String(std::string& s)
  {
    std::uint32_t n = 0;
    if (!this->Value(n) || n > this->Size - this->Pos)
    {
      return false;
    }
    s.assign(reinterpret_cast<const char*>(this->Data + this->Pos), n);
    this->Pos += n;
    return true;
  }

private:
  const unsigned char* Data;
  std::size_t Size;
  std::size_t Pos = 0;
};

/** A MetaMap: int32 count, then name, type name and (uint32 size, bytes) per entry. */
bool ScanMetaMap(Cursor& c, const char* where, std::string& error)
{
  std::int32_t count = 0;
  if (!c.Value(count) || count < 0 || count > MaxMetadataEntries)
  {
    error = std::string("corrupt metadata count in ") + where;
    return false;
  }
  for (std::int32_t i = 0; i < count; ++i)
  {
    std::string name, type;
    std::uint32_t bytes = 0;
    if (!c.String(name) || !c.String(type) || !c.Value(bytes) || !c.Skip(bytes))
    {
      error = std::string("truncated or corrupt metadata entry in ") + where;
      return false;
    }
  }
  return true;
}

std::string DisplayName(const std::string& unique)
{
  const std::size_t sep = unique.find(UniqueNameSeparator);
  if (sep == std::string::npos)
  {
    return unique;
  }
  return unique.substr(0, sep) + "[" + unique.substr(sep + 1) + "]";
}

std::string ValueTypeOfTree(const std::string& treeType)
{
  std::string t = treeType;
  const std::string half = "_HalfFloat";
  if (t.size() > half.size() && t.compare(t.size() - half.size(), half.size(), half) == 0)
  {
    t.resize(t.size() - half.size());
  }
  const std::string prefix = "Tree_";
  const std::string suffix = "_5_4_3";
  if (t.size() > prefix.size() + suffix.size() && t.compare(0, prefix.size(), prefix) == 0 &&
    t.compare(t.size() - suffix.size(), suffix.size(), suffix) == 0)
  {
    return t.substr(prefix.size(), t.size() - prefix.size() - suffix.size());
  }
  return t;
}

bool IsFinite3(const openvdb::Vec3d& v)
{
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

/** A linear map's 3x3 part and translation (OpenVDB: world = index * M, row vectors). */
struct AffineParts
{
  openvdb::Mat3d M;
  openvdb::Vec3d T;
  bool AxisAligned = false; ///< diagonal with positive entries
  openvdb::Vec3d VoxelSize; ///< lengths of the index axes in world units
};

bool GetAffine(const openvdb::math::Transform& xform, AffineParts& parts, std::string& error)
{
  if (!xform.isLinear())
  {
    error =
      "grid transform '" + xform.mapType() + "' is not affine (frustum maps are not supported)";
    return false;
  }
  const openvdb::Mat4d m = xform.baseMap()->getAffineMap()->getMat4();
  parts.M = m.getMat3();
  parts.T = m.getTranslation();
  bool finite = IsFinite3(parts.T);
  for (int r = 0; r < 3; ++r)
  {
    finite = finite && IsFinite3(parts.M.row(r));
    parts.VoxelSize[r] = parts.M.row(r).length();
  }
  // Scale maps: their own scale and translation, bit for bit (the affine
  // matrix of a scale map may differ from them in the last bits).
  const openvdb::math::MapBase& map = *xform.baseMap();
  if (map.isType<openvdb::math::ScaleTranslateMap>() ||
    map.isType<openvdb::math::UniformScaleTranslateMap>())
  {
    const auto& st = static_cast<const openvdb::math::ScaleTranslateMap&>(map);
    parts.M = openvdb::Mat3d::zero();
    for (int a = 0; a < 3; ++a)
    {
      parts.M(a, a) = st.getScale()[a];
    }
    parts.T = st.getTranslation();
  }
  else if (map.isType<openvdb::math::ScaleMap>() || map.isType<openvdb::math::UniformScaleMap>())
  {
    const auto& sm = static_cast<const openvdb::math::ScaleMap&>(map);
    parts.M = openvdb::Mat3d::zero();
    for (int a = 0; a < 3; ++a)
    {
      parts.M(a, a) = sm.getScale()[a];
    }
    parts.T = openvdb::Vec3d(0.0);
  }
  for (int r = 0; r < 3; ++r)
  {
    parts.VoxelSize[r] = parts.M.row(r).length();
  }
  const double det = parts.M.det();
  if (!finite || !std::isfinite(det) || std::abs(det) < 1e-300 || !IsFinite3(parts.VoxelSize))
  {
    error = "grid transform is singular or not finite";
    return false;
  }
  parts.AxisAligned = true;
  for (int r = 0; r < 3; ++r)
  {
    for (int col = 0; col < 3; ++col)
    {
      if (r != col && parts.M(r, col) != 0.0)
      {
        parts.AxisAligned = false;
      }
    }
    if (!(parts.M(r, r) > 0.0))
    {
      parts.AxisAligned = false;
    }
  }
  return true;
}

/** Integer index box of the active voxels (64-bit, min <= max), false when empty. */
struct IndexBox
{
  std::int64_t Min[3], Max[3];
};

bool ActiveBox(const openvdb::GridBase& grid, IndexBox& box)
{
  const openvdb::CoordBBox b = grid.evalActiveVoxelBoundingBox();
  if (b.empty())
  {
    return false;
  }
  for (int a = 0; a < 3; ++a)
  {
    box.Min[a] = b.min()[a];
    box.Max[a] = b.max()[a];
  }
  return true;
}

/** World positions of the 8 corner voxel centres of an index box, into a world AABB. */
void GrowWorldBox(const openvdb::math::Transform& xform, const IndexBox& box, double bounds[6])
{
  for (int c = 0; c < 8; ++c)
  {
    const openvdb::Vec3d ijk(static_cast<double>((c & 1) ? box.Max[0] : box.Min[0]),
      static_cast<double>((c & 2) ? box.Max[1] : box.Min[1]),
      static_cast<double>((c & 4) ? box.Max[2] : box.Min[2]));
    const openvdb::Vec3d w = xform.indexToWorld(ijk);
    for (int a = 0; a < 3; ++a)
    {
      bounds[2 * a] = std::min(bounds[2 * a], w[a]);
      bounds[2 * a + 1] = std::max(bounds[2 * a + 1], w[a]);
    }
  }
}

/** Whether the lattice with spacing h and origin o maps onto integer indices of the grid. */
bool AlignedOffset(const AffineParts& p, const double origin[3], const double spacing[3],
  double fineStride, double originShift, std::int64_t offset[3])
{
  if (!p.AxisAligned)
  {
    return false;
  }
  for (int a = 0; a < 3; ++a)
  {
    const double h = p.M(a, a);
    if (std::abs(spacing[a] - fineStride * h) > 1e-9 * std::abs(spacing[a]))
    {
      return false;
    }
    const double f = (origin[a] - p.T[a]) / h - originShift;
    const double r = std::round(f);
    if (!std::isfinite(f) || std::abs(f - r) > 1e-6 || std::abs(r) > 4e9)
    {
      return false;
    }
    offset[a] = static_cast<std::int64_t>(r);
  }
  return true;
}

template<typename ValueT>
void Store(const ValueT& v, float* out);
template<>
void Store(const float& v, float* out)
{
  out[0] = v;
}
template<>
void Store(const double& v, float* out)
{
  out[0] = static_cast<float>(v);
}
template<>
void Store(const openvdb::Vec3s& v, float* out)
{
  out[0] = v[0];
  out[1] = v[1];
  out[2] = v[2];
}
template<>
void Store(const openvdb::Vec3d& v, float* out)
{
  out[0] = static_cast<float>(v[0]);
  out[1] = static_cast<float>(v[1]);
  out[2] = static_cast<float>(v[2]);
}

template<typename ValueT>
void AddTo(const ValueT& v, double weight, double* acc);
template<>
void AddTo(const float& v, double w, double* acc)
{
  acc[0] += w * v;
}
template<>
void AddTo(const double& v, double w, double* acc)
{
  acc[0] += w * v;
}
template<>
void AddTo(const openvdb::Vec3s& v, double w, double* acc)
{
  acc[0] += w * v[0];
  acc[1] += w * v[1];
  acc[2] += w * v[2];
}
template<>
void AddTo(const openvdb::Vec3d& v, double w, double* acc)
{
  acc[0] += w * v[0];
  acc[1] += w * v[1];
  acc[2] += w * v[2];
}

template<typename GridT>
constexpr int ComponentsOf()
{
  return openvdb::VecTraits<typename GridT::ValueType>::Size;
}

/** Exact copy: lattice point (i,j,k) is the grid's voxel (i,j,k) + offset. */
template<typename GridT>
void CopyAligned(const GridT& grid, const Lattice& l, const std::int64_t offset[3], float* out)
{
  constexpr int nc = ComponentsOf<GridT>();
  const std::int64_t nx = l.Dimensions[0], ny = l.Dimensions[1];
  tbb::parallel_for(tbb::blocked_range<std::int64_t>(0, l.Dimensions[2]),
    [&](const tbb::blocked_range<std::int64_t>& r)
    {
      auto acc = grid.getConstAccessor();
      for (std::int64_t k = r.begin(); k != r.end(); ++k)
      {
        for (std::int64_t j = 0; j < ny; ++j)
        {
          float* row = out + nc * nx * (j + ny * k);
          for (std::int64_t i = 0; i < nx; ++i)
          {
            const openvdb::Coord ijk(static_cast<openvdb::Int32>(i + offset[0]),
              static_cast<openvdb::Int32>(j + offset[1]),
              static_cast<openvdb::Int32>(k + offset[2]));
            Store(acc.getValue(ijk), row + nc * i);
          }
        }
      }
    });
}

/**
 * Box filter: coarse point I averages the fine voxels first + s*I ... first + s*I + s - 1,
 * accumulated from the active voxels and tiles only; inactive voxels count as background.
 */
template<typename GridT>
void CoarsenAligned(
  const GridT& grid, const Lattice& l, const std::int64_t first[3], std::int64_t s, float* out)
{
  constexpr int nc = ComponentsOf<GridT>();
  const std::int64_t n = l.NumberOfPoints();
  std::vector<double> sum(static_cast<std::size_t>(n * nc), 0.0);
  std::vector<double> count(static_cast<std::size_t>(n), 0.0);
  std::int64_t fineMax[3];
  for (int a = 0; a < 3; ++a)
  {
    fineMax[a] = first[a] + s * l.Dimensions[a] - 1;
  }
  for (auto it = grid.cbeginValueOn(); it; ++it)
  {
    const openvdb::CoordBBox b = it.getBoundingBox();
    std::int64_t lo[3], hi[3];
    bool inside = true;
    for (int a = 0; a < 3; ++a)
    {
      lo[a] = std::max<std::int64_t>(b.min()[a], first[a]);
      hi[a] = std::min<std::int64_t>(b.max()[a], fineMax[a]);
      inside = inside && lo[a] <= hi[a];
    }
    if (!inside)
    {
      continue;
    }
    std::int64_t c0[3], c1[3];
    for (int a = 0; a < 3; ++a)
    {
      c0[a] = (lo[a] - first[a]) / s;
      c1[a] = (hi[a] - first[a]) / s;
    }
    const auto value = *it;
    for (std::int64_t K = c0[2]; K <= c1[2]; ++K)
    {
      const std::int64_t wz =
        std::min(hi[2], first[2] + s * K + s - 1) - std::max(lo[2], first[2] + s * K) + 1;
      for (std::int64_t J = c0[1]; J <= c1[1]; ++J)
      {
        const std::int64_t wy =
          std::min(hi[1], first[1] + s * J + s - 1) - std::max(lo[1], first[1] + s * J) + 1;
        for (std::int64_t I = c0[0]; I <= c1[0]; ++I)
        {
          const std::int64_t wx =
            std::min(hi[0], first[0] + s * I + s - 1) - std::max(lo[0], first[0] + s * I) + 1;
          const double w =
            static_cast<double>(wx) * static_cast<double>(wy) * static_cast<double>(wz);
          const std::int64_t p = I + l.Dimensions[0] * (J + l.Dimensions[1] * K);
          AddTo(value, w, &sum[static_cast<std::size_t>(p * nc)]);
          count[static_cast<std::size_t>(p)] += w;
        }
      }
    }
  }
  const double cell = static_cast<double>(s) * static_cast<double>(s) * static_cast<double>(s);
  double background[3] = { 0, 0, 0 };
  AddTo(grid.background(), 1.0, background);
  for (std::int64_t p = 0; p < n; ++p)
  {
    const double inactive = cell - count[static_cast<std::size_t>(p)];
    for (int c = 0; c < nc; ++c)
    {
      out[p * nc + c] = static_cast<float>(
        (sum[static_cast<std::size_t>(p * nc + c)] + inactive * background[c]) / cell);
    }
  }
}

/** Trilinear samples of the grid at the lattice points' world positions. */
template<typename GridT>
void SampleTrilinear(const GridT& grid, const Lattice& l, float* out)
{
  constexpr int nc = ComponentsOf<GridT>();
  const std::int64_t nx = l.Dimensions[0], ny = l.Dimensions[1];
  tbb::parallel_for(tbb::blocked_range<std::int64_t>(0, l.Dimensions[2]),
    [&](const tbb::blocked_range<std::int64_t>& r)
    {
      openvdb::tools::GridSampler<GridT, openvdb::tools::BoxSampler> sampler(grid);
      for (std::int64_t k = r.begin(); k != r.end(); ++k)
      {
        for (std::int64_t j = 0; j < ny; ++j)
        {
          float* row = out + nc * nx * (j + ny * k);
          for (std::int64_t i = 0; i < nx; ++i)
          {
            const openvdb::Vec3d w(l.Origin[0] + static_cast<double>(i) * l.Spacing[0],
              l.Origin[1] + static_cast<double>(j) * l.Spacing[1],
              l.Origin[2] + static_cast<double>(k) * l.Spacing[2]);
            Store(sampler.wsSample(w), row + nc * i);
          }
        }
      }
    });
}

template<typename GridT>
bool SampleGrid(
  const GridT& grid, const Lattice& l, const LatticeInfo& info, float* out, std::string& error)
{
  AffineParts parts;
  if (!GetAffine(grid.transform(), parts, error))
  {
    return false;
  }
  std::int64_t offset[3];
  if (!info.Resampled && info.Stride == 1 &&
    AlignedOffset(parts, l.Origin, l.Spacing, 1.0, 0.0, offset))
  {
    CopyAligned(grid, l, offset, out);
  }
  else if (!info.Resampled && info.Stride > 1 &&
    AlignedOffset(parts, l.Origin, l.Spacing, static_cast<double>(info.Stride),
      0.5 * static_cast<double>(info.Stride - 1), offset))
  {
    CoarsenAligned(grid, l, offset, info.Stride, out);
  }
  else
  {
    SampleTrilinear(grid, l, out);
  }
  return true;
}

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
} // namespace

//------------------------------------------------------------------------------
int ComponentsOfType(const std::string& valueType)
{
  if (valueType == "float" || valueType == "double")
  {
    return 1;
  }
  if (valueType == "vec3s" || valueType == "vec3d")
  {
    return 3;
  }
  return 0;
}

//------------------------------------------------------------------------------
bool ScanBuffer(const unsigned char* data, std::size_t size, ScanResult& result, std::string& error)
{
  result = ScanResult();
  Cursor c(data, size);
  std::int64_t magic = 0;
  if (!c.Value(magic) || magic != openvdb::OPENVDB_MAGIC)
  {
    error = "not an OpenVDB file (bad magic number)";
    return false;
  }
  if (!c.Value(result.FileVersion) || result.FileVersion < MinFileVersion ||
    result.FileVersion > openvdb::OPENVDB_FILE_VERSION)
  {
    error = "unsupported OpenVDB file format version " + std::to_string(result.FileVersion) +
      " (supported: " + std::to_string(MinFileVersion) + " to " +
      std::to_string(openvdb::OPENVDB_FILE_VERSION) + ")";
    return false;
  }
  char hasGridOffsets = 0;
  if (!c.Value(result.LibraryMajor) || !c.Value(result.LibraryMinor) || !c.Value(hasGridOffsets))
  {
    error = "truncated OpenVDB header";
    return false;
  }
  if (hasGridOffsets != 1)
  {
    error = "OpenVDB file without grid offsets (a stream-format file) is not supported";
    return false;
  }
  if (result.FileVersion < openvdb::OPENVDB_FILE_VERSION_NODE_MASK_COMPRESSION && !c.Skip(1))
  {
    error = "truncated OpenVDB header";
    return false;
  }
  char uuid[36];
  if (!c.Bytes(uuid, sizeof(uuid)))
  {
    error = "truncated OpenVDB header";
    return false;
  }
  for (char ch : uuid)
  {
    if (!(std::isxdigit(static_cast<unsigned char>(ch)) || ch == '-'))
    {
      error = "corrupt OpenVDB header (bad UUID)";
      return false;
    }
  }
  if (!ScanMetaMap(c, "the file header", error))
  {
    return false;
  }
  std::int32_t gridCount = 0;
  if (!c.Value(gridCount) || gridCount < 0 || gridCount > MaxGrids)
  {
    error = "corrupt or truncated grid count";
    return false;
  }
  std::int64_t previousEnd = static_cast<std::int64_t>(c.Position());
  for (std::int32_t g = 0; g < gridCount; ++g)
  {
    GridSummary s;
    std::string unique, treeType, parent;
    if (!c.String(unique) || !c.String(treeType) || !c.String(parent) || !c.Value(s.GridPos) ||
      !c.Value(s.BlockPos) || !c.Value(s.EndPos))
    {
      error = "truncated or corrupt descriptor of grid " + std::to_string(g);
      return false;
    }
    const std::int64_t here = static_cast<std::int64_t>(c.Position());
    if (!(s.GridPos >= here && s.GridPos >= previousEnd && s.BlockPos > s.GridPos &&
          s.EndPos >= s.BlockPos && static_cast<std::uint64_t>(s.EndPos) <= size))
    {
      error = "grid '" + DisplayName(unique) + "' lies outside the file (offsets " +
        std::to_string(s.GridPos) + ".." + std::to_string(s.EndPos) + ", file size " +
        std::to_string(size) + "): truncated or corrupt file";
      return false;
    }
    // The grid's own compression flags and metadata, before its transform.
    Cursor gc(data, static_cast<std::size_t>(s.BlockPos));
    gc.Seek(s.GridPos);
    std::uint32_t compression = 0;
    const bool hasCompression =
      result.FileVersion >= openvdb::OPENVDB_FILE_VERSION_NODE_MASK_COMPRESSION;
    if ((hasCompression && !gc.Value(compression)) || !ScanMetaMap(gc, "a grid", error))
    {
      if (error.empty())
      {
        error = "truncated grid '" + DisplayName(unique) + "'";
      }
      error += " (grid '" + DisplayName(unique) + "')";
      return false;
    }
    s.Name = DisplayName(unique);
    s.UniqueName = unique;
    s.ValueType = ValueTypeOfTree(treeType);
    s.Components = ComponentsOfType(s.ValueType);
    result.Grids.push_back(s);
    previousEnd = s.EndPos;
    if (!c.Seek(s.EndPos))
    {
      error = "truncated file";
      return false;
    }
  }
  return true;
}

//------------------------------------------------------------------------------
bool ScanFile(const std::string& path, ScanResult& result, std::string& error)
{
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in)
  {
    error = "cannot open '" + path + "'";
    return false;
  }
  const std::streamoff size = in.tellg();
  if (size <= 0)
  {
    error = "'" + path + "' is empty";
    return false;
  }
  // The scan reads only headers and metadata, but those are interleaved with
  // the grids' data, so the whole file is read (the grids are read anyway).
  std::vector<unsigned char> bytes;
  try
  {
    bytes.resize(static_cast<std::size_t>(size));
  }
  catch (const std::exception&)
  {
    error = "'" + path + "' is too large to read";
    return false;
  }
  in.seekg(0);
  if (!in.read(reinterpret_cast<char*>(bytes.data()), size))
  {
    error = "cannot read '" + path + "'";
    return false;
  }
  return ScanBuffer(bytes.data(), bytes.size(), result, error);
}

//------------------------------------------------------------------------------
struct File::Internals
{
  std::string Path;
  std::vector<GridSummary> Grids;
  std::vector<openvdb::GridBase::Ptr> Loaded; // the grids chosen by Load, in that order
  std::vector<int> LoadedIndex;               // their indices in Grids

  Internals()
  {
    LoadedGrids& r = LoadedGrids::Get();
    std::lock_guard<std::mutex> lock(r.Mutex);
    r.Lists.insert(&this->Loaded);
  }
  ~Internals()
  {
    LoadedGrids& r = LoadedGrids::Get();
    std::lock_guard<std::mutex> lock(r.Mutex);
    r.Lists.erase(&this->Loaded);
  }
  Internals(const Internals&) = delete;
  Internals& operator=(const Internals&) = delete;
};

File::File()
  : Impl(new Internals)
{
}

File::~File() = default;

const std::vector<GridSummary>& File::GetGrids() const
{
  return this->Impl->Grids;
}

int File::FindGrid(const std::string& name) const
{
  for (std::size_t i = 0; i < this->Impl->Grids.size(); ++i)
  {
    if (this->Impl->Grids[i].Name == name)
    {
      return static_cast<int>(i);
    }
  }
  return -1;
}

//------------------------------------------------------------------------------
bool File::Open(const std::string& path, std::string& error)
{
  this->Impl.reset(new Internals);
  ScanResult scan;
  if (!ScanFile(path, scan, error))
  {
    return false;
  }
  this->Impl->Path = path;
  this->Impl->Grids = scan.Grids;
  return true;
}

//------------------------------------------------------------------------------
bool File::Load(const std::vector<int>& grids, std::string& error)
{
  this->Impl->Loaded.clear();
  this->Impl->LoadedIndex.clear();
  if (grids.empty())
  {
    return true;
  }
  InitializeOpenVDB();
  try
  {
    openvdb::io::File file(this->Impl->Path);
    // No delayed loading: that memory-maps the file, and reading a mapped
    // page past the end of a file truncated meanwhile raises SIGBUS.
    file.open(false);
    // libopenvdb lists its grids by name (a multimap), not in file order:
    // look each one up by the unique name the scan found.
    std::size_t count = 0;
    for (auto it = file.beginName(); it != file.endName(); ++it)
    {
      ++count;
    }
    if (count != this->Impl->Grids.size())
    {
      error = "the file changed since it was scanned";
      return false;
    }
    for (int g : grids)
    {
      if (g < 0 || g >= static_cast<int>(count) || this->Impl->Grids[g].Components == 0)
      {
        error = "grid index out of range or unsupported grid type";
        return false;
      }
      openvdb::GridBase::Ptr grid = file.readGrid(this->Impl->Grids[g].UniqueName);
      if (!grid)
      {
        error = "cannot read grid '" + this->Impl->Grids[g].Name + "'";
        return false;
      }
      const int components = this->Impl->Grids[g].Components;
      bool typed = Dispatch(*grid,
        [components](const auto& typedGrid)
        { return ComponentsOf<std::decay_t<decltype(typedGrid)>>() == components; });
      if (!typed)
      {
        error = "grid '" + this->Impl->Grids[g].Name + "' has an unexpected type";
        return false;
      }
      this->Impl->Loaded.push_back(grid);
      this->Impl->LoadedIndex.push_back(g);
    }
    file.close();
  }
  catch (const openvdb::Exception& e)
  {
    error = std::string("OpenVDB: ") + e.what();
  }
  catch (const std::bad_alloc&)
  {
    error = "out of memory while reading the grids (corrupt file?)";
  }
  catch (const std::exception& e)
  {
    error = std::string("error while reading the grids: ") + e.what();
  }
  if (!error.empty())
  {
    this->Impl->Loaded.clear();
    this->Impl->LoadedIndex.clear();
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool File::ComputeLattice(
  const LatticeRequest& request, Lattice& lattice, LatticeInfo& info, std::string& error) const
{
  lattice = Lattice();
  info = LatticeInfo();
  if (this->Impl->Loaded.empty())
  {
    error = "no grid loaded";
    return false;
  }
  const double maxVoxels = static_cast<double>(std::max<std::int64_t>(request.MaxVoxels, 1));
  try
  {
    const openvdb::GridBase& ref = *this->Impl->Loaded[0];
    AffineParts refParts;
    if (!GetAffine(ref.transform(), refParts, error))
    {
      return false;
    }
    for (const auto& g : this->Impl->Loaded)
    {
      AffineParts p;
      if (!GetAffine(g->transform(), p, error))
      {
        error = "grid '" + g->getName() + "': " + error;
        return false;
      }
    }
    // The union of the active regions: as an index box of the reference grid
    // where every grid is aligned with it, as a world box otherwise.
    const double inf = std::numeric_limits<double>::infinity();
    double world[6] = { inf, -inf, inf, -inf, inf, -inf };
    IndexBox refBox = { { 0, 0, 0 }, { -1, -1, -1 } };
    bool any = false;
    bool aligned = refParts.AxisAligned;
    for (const auto& g : this->Impl->Loaded)
    {
      IndexBox b;
      if (!ActiveBox(*g, b))
      {
        continue;
      }
      GrowWorldBox(g->transform(), b, world);
      AffineParts p;
      GetAffine(g->transform(), p, error);
      std::int64_t offset[3] = { 0, 0, 0 };
      const double refOrigin[3] = { refParts.T[0], refParts.T[1], refParts.T[2] };
      const double refSpacing[3] = { refParts.VoxelSize[0], refParts.VoxelSize[1],
        refParts.VoxelSize[2] };
      if (aligned && AlignedOffset(p, refOrigin, refSpacing, 1.0, 0.0, offset))
      {
        // ref index = grid index - offset
        for (int a = 0; a < 3; ++a)
        {
          const std::int64_t lo = b.Min[a] - offset[a], hi = b.Max[a] - offset[a];
          refBox.Min[a] = any ? std::min(refBox.Min[a], lo) : lo;
          refBox.Max[a] = any ? std::max(refBox.Max[a], hi) : hi;
        }
      }
      else
      {
        aligned = false;
      }
      any = true;
    }
    error.clear();
    const double minVoxel =
      std::min({ refParts.VoxelSize[0], refParts.VoxelSize[1], refParts.VoxelSize[2] });
    if (!any && !request.UseBounds)
    {
      info.Empty = true;
      const openvdb::Vec3d o = ref.transform().indexToWorld(openvdb::Vec3d(0.0));
      for (int a = 0; a < 3; ++a)
      {
        lattice.Origin[a] = o[a];
        lattice.Spacing[a] = refParts.VoxelSize[a];
        lattice.Dimensions[a] = 1;
      }
      info.NativeVoxels = 1;
      return true;
    }
    const bool explicitDims =
      request.Dimensions[0] > 0 && request.Dimensions[1] > 0 && request.Dimensions[2] > 0;
    if (request.UseBounds)
    {
      for (int a = 0; a < 3; ++a)
      {
        world[2 * a] = request.Bounds[2 * a];
        world[2 * a + 1] = request.Bounds[2 * a + 1];
        if (!std::isfinite(world[2 * a]) || !std::isfinite(world[2 * a + 1]) ||
          world[2 * a + 1] < world[2 * a])
        {
          error = "Bounds must be finite with min <= max";
          return false;
        }
      }
    }
    if (aligned && !request.UseBounds && !explicitDims)
    {
      // Native: VDB voxel centres are the lattice points.
      double n = 1.0;
      for (int a = 0; a < 3; ++a)
      {
        lattice.Dimensions[a] = refBox.Max[a] - refBox.Min[a] + 1;
        lattice.Spacing[a] = refParts.M(a, a);
        lattice.Origin[a] = refParts.T[a] + static_cast<double>(refBox.Min[a]) * refParts.M(a, a);
        n *= static_cast<double>(lattice.Dimensions[a]);
      }
      info.NativeVoxels =
        n > 9e18 ? std::numeric_limits<std::int64_t>::max() : static_cast<std::int64_t>(n);
      if (n > maxVoxels)
      {
        if (!request.CoarsenToBudget)
        {
          error = "the active region needs " + std::to_string(n) +
            " voxels, more than MaxVoxels = " + std::to_string(request.MaxVoxels) +
            " (enable CoarsenToBudget, or set Dimensions or Bounds)";
          return false;
        }
        std::int64_t s = static_cast<std::int64_t>(std::ceil(std::cbrt(n / maxVoxels)));
        s = std::max<std::int64_t>(s, 2);
        auto coarse = [&](std::int64_t stride)
        {
          double m = 1.0;
          for (int a = 0; a < 3; ++a)
          {
            m *=
              std::ceil(static_cast<double>(lattice.Dimensions[a]) / static_cast<double>(stride));
          }
          return m;
        };
        while (coarse(s) > maxVoxels)
        {
          ++s;
        }
        for (int a = 0; a < 3; ++a)
        {
          lattice.Dimensions[a] = (lattice.Dimensions[a] + s - 1) / s;
          lattice.Origin[a] += 0.5 * static_cast<double>(s - 1) * refParts.M(a, a);
          lattice.Spacing[a] *= static_cast<double>(s);
        }
        info.Stride = static_cast<int>(std::min<std::int64_t>(s, std::numeric_limits<int>::max()));
        if (info.Stride != s)
        {
          error = "coarsening stride too large";
          return false;
        }
      }
      return true;
    }
    // Resampling onto an axis-aligned lattice over the world box.
    info.Resampled = true;
    double n = 1.0;
    for (int a = 0; a < 3; ++a)
    {
      const double extent = world[2 * a + 1] - world[2 * a];
      lattice.Origin[a] = world[2 * a];
      if (explicitDims)
      {
        lattice.Dimensions[a] = request.Dimensions[a];
        lattice.Spacing[a] = lattice.Dimensions[a] > 1
          ? extent / static_cast<double>(lattice.Dimensions[a] - 1)
          : minVoxel;
        if (!(lattice.Spacing[a] > 0.0))
        {
          lattice.Spacing[a] = minVoxel;
        }
      }
      else
      {
        const double d = std::ceil(extent / minVoxel - 1e-6) + 1.0;
        lattice.Dimensions[a] =
          d > 9e15 ? static_cast<std::int64_t>(9e15) : static_cast<std::int64_t>(d);
        lattice.Spacing[a] = minVoxel;
      }
      n *= static_cast<double>(lattice.Dimensions[a]);
    }
    info.NativeVoxels =
      n > 9e18 ? std::numeric_limits<std::int64_t>::max() : static_cast<std::int64_t>(n);
    if (n > maxVoxels)
    {
      if (explicitDims || !request.CoarsenToBudget)
      {
        error = "the requested lattice has " + std::to_string(n) +
          " points, more than MaxVoxels = " + std::to_string(request.MaxVoxels);
        return false;
      }
      const double f = std::cbrt(n / maxVoxels);
      double m = 0.0;
      double scale = f;
      for (int iter = 0; iter < 64; ++iter, scale *= 1.05)
      {
        m = 1.0;
        for (int a = 0; a < 3; ++a)
        {
          m *= std::floor(static_cast<double>(lattice.Dimensions[a] - 1) / scale) + 1.0;
        }
        if (m <= maxVoxels)
        {
          break;
        }
      }
      if (m > maxVoxels)
      {
        error = "cannot fit the lattice into MaxVoxels";
        return false;
      }
      for (int a = 0; a < 3; ++a)
      {
        lattice.Dimensions[a] = static_cast<std::int64_t>(
          std::floor(static_cast<double>(lattice.Dimensions[a] - 1) / scale) + 1.0);
        lattice.Spacing[a] *= scale;
      }
      info.Stride = static_cast<int>(std::ceil(scale));
    }
    for (int a = 0; a < 3; ++a)
    {
      if (!std::isfinite(lattice.Origin[a]) || !std::isfinite(lattice.Spacing[a]) ||
        !(lattice.Spacing[a] > 0.0) || lattice.Dimensions[a] < 1)
      {
        error = "the grid transform gives a degenerate lattice";
        return false;
      }
    }
    return true;
  }
  catch (const std::exception& e)
  {
    error = std::string("cannot compute the lattice: ") + e.what();
    return false;
  }
}

//------------------------------------------------------------------------------
bool File::Sample(int grid, const Lattice& lattice, const LatticeInfo& info, float* out,
  int components, std::string& error) const
{
  if (grid < 0 || grid >= static_cast<int>(this->Impl->Loaded.size()) || !out)
  {
    error = "grid not loaded";
    return false;
  }
  if (components != this->Impl->Grids[this->Impl->LoadedIndex[grid]].Components)
  {
    error = "wrong number of components for this grid";
    return false;
  }
  try
  {
    return Dispatch(*this->Impl->Loaded[grid],
      [&](const auto& g) { return SampleGrid(g, lattice, info, out, error); });
  }
  catch (const std::bad_alloc&)
  {
    error = "out of memory while sampling a grid";
  }
  catch (const std::exception& e)
  {
    error = std::string("error while sampling a grid: ") + e.what();
  }
  return false;
}

//------------------------------------------------------------------------------
bool File::ValueAt(int grid, const double world[3], float value[3], std::string& error) const
{
  if (grid < 0 || grid >= static_cast<int>(this->Impl->Loaded.size()))
  {
    error = "grid not loaded";
    return false;
  }
  return Dispatch(*this->Impl->Loaded[grid],
    [&](const auto& g)
    {
      using GridT = std::decay_t<decltype(g)>;
      openvdb::tools::GridSampler<GridT, openvdb::tools::BoxSampler> sampler(g);
      Store(sampler.wsSample(openvdb::Vec3d(world[0], world[1], world[2])), value);
      return true;
    });
}

//------------------------------------------------------------------------------
bool WriteFile(const std::string& path, const Lattice& lattice, const int indexOffset[3],
  const std::vector<OutputGrid>& grids, double tolerance, std::string& error)
{
  InitializeOpenVDB();
  try
  {
    openvdb::math::Transform::Ptr xform;
    const openvdb::Vec3d origin(lattice.Origin[0], lattice.Origin[1], lattice.Origin[2]);
    const openvdb::Vec3d h(lattice.Spacing[0], lattice.Spacing[1], lattice.Spacing[2]);
    // VTK puts extent index e at origin + e * spacing, and the VDB index is e.
    const openvdb::Vec3d t = origin;
    if (h[0] == h[1] && h[1] == h[2])
    {
      xform = openvdb::math::Transform::createLinearTransform(h[0]);
      xform->postTranslate(t);
    }
    else
    {
      xform.reset(new openvdb::math::Transform(
        openvdb::math::MapBase::Ptr(new openvdb::math::ScaleTranslateMap(h, t))));
    }
    const openvdb::Coord lo(indexOffset[0], indexOffset[1], indexOffset[2]);
    const openvdb::Coord hi(static_cast<openvdb::Int32>(indexOffset[0] + lattice.Dimensions[0] - 1),
      static_cast<openvdb::Int32>(indexOffset[1] + lattice.Dimensions[1] - 1),
      static_cast<openvdb::Int32>(indexOffset[2] + lattice.Dimensions[2] - 1));
    const openvdb::CoordBBox box(lo, hi);
    openvdb::GridPtrVec out;
    for (const OutputGrid& g : grids)
    {
      if (g.Components == 1)
      {
        openvdb::tools::Dense<float, openvdb::tools::LayoutXYZ> dense(
          box, const_cast<float*>(g.Values));
        auto grid = openvdb::FloatGrid::create(0.0f);
        openvdb::tools::copyFromDense(dense, *grid, static_cast<float>(tolerance));
        grid->setName(g.Name);
        grid->setTransform(xform->copy());
        grid->setGridClass(g.Name == "density" ? openvdb::GRID_FOG_VOLUME : openvdb::GRID_UNKNOWN);
        out.push_back(grid);
      }
      else if (g.Components == 3)
      {
        static_assert(sizeof(openvdb::Vec3s) == 3 * sizeof(float), "Vec3s layout");
        openvdb::tools::Dense<openvdb::Vec3s, openvdb::tools::LayoutXYZ> dense(
          box, reinterpret_cast<openvdb::Vec3s*>(const_cast<float*>(g.Values)));
        auto grid = openvdb::Vec3SGrid::create(openvdb::Vec3s(0.0f));
        openvdb::tools::copyFromDense(dense, *grid, openvdb::Vec3s(static_cast<float>(tolerance)));
        grid->setName(g.Name);
        grid->setTransform(xform->copy());
        grid->setVectorType(openvdb::VEC_INVARIANT);
        out.push_back(grid);
      }
      else
      {
        error = "array '" + g.Name + "' must have 1 or 3 components";
        return false;
      }
    }
    openvdb::io::File file(path);
    file.write(out);
    file.close();
    return true;
  }
  catch (const openvdb::Exception& e)
  {
    error = std::string("OpenVDB: ") + e.what();
  }
  catch (const std::bad_alloc&)
  {
    error = "out of memory while writing";
  }
  catch (const std::exception& e)
  {
    error = std::string("error while writing: ") + e.what();
  }
  return false;
}

} // namespace vdb
} // namespace rs
