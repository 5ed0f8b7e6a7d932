/**
 * @file rsOpenVDBSampling.cxx
 * @brief Transform analysis and grid-to-dense conversion for the OpenVDB
 * reader's core (see rsOpenVDBSampling.h for why it is a file of its own).
 */
#include "rsOpenVDBSampling.h"

#include <openvdb/tools/Interpolation.h>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace rs
{
namespace vdb
{
namespace
{
bool IsFinite3(const openvdb::Vec3d& v)
{
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}
} // namespace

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

namespace
{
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
} // namespace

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

// The grid types of Dispatch (rsOpenVDBSampling.h).
template bool SampleGrid(
  const openvdb::FloatGrid&, const Lattice&, const LatticeInfo&, float*, std::string&);
template bool SampleGrid(
  const openvdb::DoubleGrid&, const Lattice&, const LatticeInfo&, float*, std::string&);
template bool SampleGrid(
  const openvdb::Vec3SGrid&, const Lattice&, const LatticeInfo&, float*, std::string&);
template bool SampleGrid(
  const openvdb::Vec3DGrid&, const Lattice&, const LatticeInfo&, float*, std::string&);

} // namespace vdb
} // namespace rs
