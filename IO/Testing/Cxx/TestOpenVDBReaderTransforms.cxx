// Several grids and non-identity transforms: a non-uniform scale +
// translation (exact: VDB voxel centres are the VTK points), a grid with
// another voxel size in the same file (sampled trilinearly), a rotated
// transform (resampled onto an axis-aligned lattice) and a frustum transform
// (rejected with an error and an empty output).
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkRSOpenVDBReader.h"

#include "rsOpenVDBTestUtilities.h"

#include <openvdb/math/Maps.h>
#include <openvdb/tools/Interpolation.h>

#include <random>

namespace
{
template<typename GridT>
void Fill(GridT& grid, int seed, const openvdb::CoordBBox& box)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.1f, 1.0f);
  auto acc = grid.getAccessor();
  for (auto it = box.begin(); it; ++it)
  {
    if (rng() % 3 != 0)
    {
      using ValueT = typename GridT::ValueType;
      if constexpr (openvdb::VecTraits<ValueT>::IsVec)
      {
        acc.setValue(*it, ValueT(u(rng), u(rng), u(rng)));
      }
      else
      {
        acc.setValue(*it, static_cast<ValueT>(u(rng)));
      }
    }
  }
}

/** Max |VTK value - VDB trilinear sample at the point's world position| over points and components.
 */
template<typename GridT>
double MaxSampleError(vtkImageData* image, const char* name, const GridT& grid)
{
  vtkDataArray* a = image->GetPointData()->GetArray(name);
  if (!a)
  {
    return 1e30;
  }
  openvdb::tools::GridSampler<GridT, openvdb::tools::BoxSampler> sampler(grid);
  double maxError = 0.0;
  for (vtkIdType p = 0; p < image->GetNumberOfPoints(); ++p)
  {
    double x[3];
    image->GetPoint(p, x);
    const auto v = sampler.wsSample(openvdb::Vec3d(x[0], x[1], x[2]));
    for (int c = 0; c < a->GetNumberOfComponents(); ++c)
    {
      double expected;
      if constexpr (openvdb::VecTraits<typename GridT::ValueType>::IsVec)
      {
        expected = v[c];
      }
      else
      {
        expected = v;
      }
      maxError = std::max(maxError, std::abs(a->GetComponent(p, c) - expected));
    }
  }
  return maxError;
}
} // namespace

int TestOpenVDBReaderTransforms(int argc, char* argv[])
{
  rsvdbtest::Checker check;
  openvdb::initialize();
  using openvdb::math::Transform;
  const openvdb::Vec3d scale(0.1, 0.2, 0.3), shift(1.0, -2.0, 3.0);
  auto xform = Transform::Ptr(
    new Transform(openvdb::math::MapBase::Ptr(new openvdb::math::ScaleTranslateMap(scale, shift))));

  // 1. Several grids with a scale + translation map; a bool grid (not supported).
  auto density = openvdb::FloatGrid::create(0.0f);
  auto color = openvdb::Vec3SGrid::create(openvdb::Vec3s(0.0f));
  auto temperature = openvdb::DoubleGrid::create(0.0);
  auto flags = openvdb::BoolGrid::create(false);
  density->setName("density");
  color->setName("color");
  temperature->setName("temperature");
  flags->setName("flags");
  Fill(*density, 1, openvdb::CoordBBox(openvdb::Coord(-4, 2, 7), openvdb::Coord(9, 11, 15)));
  Fill(*color, 2, openvdb::CoordBBox(openvdb::Coord(-6, 3, 8), openvdb::Coord(5, 9, 12)));
  Fill(*temperature, 3, openvdb::CoordBBox(openvdb::Coord(0, 0, 5), openvdb::Coord(7, 7, 9)));
  flags->tree().setValue(openvdb::Coord(0, 0, 0), true);
  for (auto g : { openvdb::GridBase::Ptr(density), openvdb::GridBase::Ptr(color),
         openvdb::GridBase::Ptr(temperature), openvdb::GridBase::Ptr(flags) })
  {
    g->setTransform(xform->copy());
  }
  // A finer grid (voxel 0.05, another origin) in the same file.
  auto fine = openvdb::FloatGrid::create(0.0f);
  fine->setName("fine");
  fine->setTransform(Transform::createLinearTransform(0.05));
  fine->transform().postTranslate(openvdb::Vec3d(0.013, -1.5, 4.0));
  Fill(*fine, 4, openvdb::CoordBBox(openvdb::Coord(-10, -10, -10), openvdb::Coord(10, 10, 10)));
  const std::string path = rsvdbtest::TempPath(argc, argv, "several-grids.vdb");
  rsvdbtest::WriteGrids(path, { density, color, temperature, flags, fine });

  vtkNew<vtkRSOpenVDBReader> reader;
  vtkNew<rsvdbtest::MessageObserver> messages;
  messages->Watch(reader);
  reader->SetFileName(path.c_str());
  reader->UpdateInformation();
  std::string listed;
  for (int i = 0; i < reader->GetNumberOfGridArrays(); ++i)
  {
    listed += std::string(i ? " " : "") + reader->GetGridArrayName(i);
  }
  check.Check(listed == "density color temperature fine", "grid listing: " + listed);
  std::printf("grids listed: %s\n", listed.c_str());
  reader->SetGridArrayStatus("fine", 0);
  reader->Update();
  check.Check(messages->Errors == 0, "several grids: unexpected error " + messages->LastError);
  vtkImageData* image = reader->GetOutput();
  openvdb::CoordBBox u = density->evalActiveVoxelBoundingBox();
  u.expand(color->evalActiveVoxelBoundingBox());
  u.expand(temperature->evalActiveVoxelBoundingBox());
  int dims[3];
  double origin[3], spacing[3];
  image->GetDimensions(dims);
  image->GetOrigin(origin);
  image->GetSpacing(spacing);
  const openvdb::Vec3d o = xform->indexToWorld(u.min());
  for (int a = 0; a < 3; ++a)
  {
    check.Check(dims[a] == u.dim()[a], "several grids: dimensions");
    check.Check(origin[a] == o[a], "several grids: origin not exact");
    check.Check(spacing[a] == density->voxelSize()[a], "several grids: spacing not exact");
  }
  std::printf("scale+translate: dims %d %d %d origin %.17g %.17g %.17g spacing %g %g %g\n", dims[0],
    dims[1], dims[2], origin[0], origin[1], origin[2], spacing[0], spacing[1], spacing[2]);
  const double e1 = MaxSampleError(image, "density", *density);
  const double e2 = MaxSampleError(image, "color", *color);
  const double e3 = MaxSampleError(image, "temperature", *temperature);
  check.Check(e1 < 1e-6 && e2 < 1e-6 && e3 < 1e-6, "several grids: values at world positions");
  check.Check(!image->GetPointData()->GetArray("flags"), "bool grid skipped");
  std::printf("scale+translate: max error density %g color %g temperature %g\n", e1, e2, e3);

  // The finer grid with density as reference: sampled trilinearly.
  reader->SetGridArrayStatus("fine", 1);
  reader->Update();
  const double e4 = MaxSampleError(reader->GetOutput(), "fine", *fine);
  check.Check(e4 < 1e-5, "fine grid on the density lattice: error " + std::to_string(e4));
  std::printf("other voxel size, trilinear: max error %g\n", e4);

  // 2. A rotated transform: resampled onto an axis-aligned lattice.
  openvdb::Mat4d m = openvdb::Mat4d::identity();
  m.preScale(openvdb::Vec3d(0.1));
  m.postRotate(openvdb::math::Z_AXIS, 0.5);
  m.postTranslate(openvdb::Vec3d(0.5, 0.25, -1.0));
  auto rotated = openvdb::FloatGrid::create(0.0f);
  rotated->setName("density");
  rotated->setTransform(
    Transform::Ptr(new Transform(openvdb::math::MapBase::Ptr(new openvdb::math::AffineMap(m)))));
  Fill(*rotated, 5, openvdb::CoordBBox(openvdb::Coord(0, 0, 0), openvdb::Coord(15, 7, 5)));
  const std::string rotatedPath = rsvdbtest::TempPath(argc, argv, "rotated.vdb");
  rsvdbtest::WriteGrids(rotatedPath, { rotated });
  vtkNew<vtkRSOpenVDBReader> rotatedReader;
  messages->Reset();
  messages->Watch(rotatedReader);
  rotatedReader->SetFileName(rotatedPath.c_str());
  rotatedReader->Update();
  vtkImageData* r = rotatedReader->GetOutput();
  check.Check(messages->Errors == 0, "rotated: unexpected error " + messages->LastError);
  check.Check(rotatedReader->GetResampled(), "rotated: not flagged as resampled");
  const double e5 = MaxSampleError(r, "density", *rotated);
  check.Check(r->GetNumberOfPoints() > 100 && e5 < 1e-5, "rotated: values at world positions");
  // The lattice covers the active voxels' centres.
  double bounds[6];
  r->GetBounds(bounds);
  bool covered = true;
  for (auto it = rotated->cbeginValueOn(); it; ++it)
  {
    const openvdb::Vec3d w = rotated->indexToWorld(it.getCoord());
    for (int a = 0; a < 3; ++a)
    {
      covered = covered && w[a] >= bounds[2 * a] - 1e-9 && w[a] <= bounds[2 * a + 1] + 1e-9;
    }
  }
  check.Check(covered, "rotated: active voxels outside the lattice");
  r->GetSpacing(spacing);
  r->GetDimensions(dims);
  std::printf("rotated 0.5 rad: resampled %d x %d x %d, spacing %g, max trilinear error %g\n",
    dims[0], dims[1], dims[2], spacing[0], e5);

  // 3. A frustum transform: rejected.
  auto frustum = openvdb::FloatGrid::create(0.0f);
  frustum->setName("density");
  frustum->setTransform(Transform::createFrustumTransform(
    openvdb::BBoxd(openvdb::Vec3d(0), openvdb::Vec3d(10)), 0.5, 2.0, 0.1));
  frustum->tree().setValue(openvdb::Coord(1, 1, 1), 1.0f);
  const std::string frustumPath = rsvdbtest::TempPath(argc, argv, "frustum.vdb");
  rsvdbtest::WriteGrids(frustumPath, { frustum });
  vtkNew<vtkRSOpenVDBReader> frustumReader;
  messages->Reset();
  messages->Watch(frustumReader);
  frustumReader->SetFileName(frustumPath.c_str());
  frustumReader->Update();
  check.Check(messages->Errors == 1 && messages->LastError.find("frustum") != std::string::npos,
    "frustum: expected an error naming the frustum map, got '" + messages->LastError + "'");
  check.Check(frustumReader->GetOutput()->GetNumberOfPoints() == 0, "frustum: output not empty");
  std::printf("frustum: error '%s'\n", messages->LastError.c_str());
  return check.Failures == 0 ? 0 : 1;
}
