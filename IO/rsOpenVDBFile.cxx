#include "rsOpenVDBFile.h"
#include "rsOpenVDBSampling.h"

#include <openvdb/io/File.h>
#include <openvdb/openvdb.h>
#include <openvdb/tools/Dense.h>
#include <openvdb/tools/Interpolation.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <mutex>
#include <new>
#include <set>

namespace rs
{
namespace vdb
{
namespace
{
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
} // namespace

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
