// Fog volumes read back: a fog sphere (createLevelSetSphere + sdfToFogVolume)
// and a level-set cube converted to fog next to its signed distance field.
// Origin and spacing must be exact, every point must hold the grid's value at
// its world position, and the density -> extinction mapping must follow the
// properties.
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkRSOpenVDBReader.h"

#include "rsOpenVDBTestUtilities.h"

#include <openvdb/tools/LevelSetPlatonic.h>
#include <openvdb/tools/LevelSetSphere.h>
#include <openvdb/tools/LevelSetUtil.h>

namespace
{
/** Compares every point with the grid at the same world position (exact voxel lookup). */
int CompareWithGrid(rsvdbtest::Checker& check, vtkImageData* image, const char* array,
  const openvdb::FloatGrid& grid, const std::string& label)
{
  vtkFloatArray* values = vtkFloatArray::SafeDownCast(image->GetPointData()->GetArray(array));
  if (!check.Check(values != nullptr, label + ": no array " + array))
  {
    return 0;
  }
  auto acc = grid.getConstAccessor();
  int bad = 0;
  double maxError = 0.0;
  for (vtkIdType p = 0; p < image->GetNumberOfPoints(); ++p)
  {
    double x[3];
    image->GetPoint(p, x);
    const openvdb::Vec3d ijk = grid.transform().worldToIndex(openvdb::Vec3d(x[0], x[1], x[2]));
    const openvdb::Coord c(static_cast<int>(std::lround(ijk[0])),
      static_cast<int>(std::lround(ijk[1])), static_cast<int>(std::lround(ijk[2])));
    const bool onVoxel = (ijk - c.asVec3d()).length() < 1e-6;
    const double e = std::abs(values->GetValue(p) - acc.getValue(c));
    maxError = std::max(maxError, e);
    if (!onVoxel || e > 1e-6)
    {
      ++bad;
    }
  }
  check.Check(bad == 0, label + ": " + std::to_string(bad) + " points off their voxel or value");
  std::printf("%s: %lld points, max |vtk - vdb| = %g\n", label.c_str(),
    static_cast<long long>(image->GetNumberOfPoints()), maxError);
  return bad;
}

void CheckLattice(rsvdbtest::Checker& check, vtkImageData* image, const openvdb::FloatGrid& grid,
  const std::string& label)
{
  const openvdb::CoordBBox box = grid.evalActiveVoxelBoundingBox();
  const openvdb::Vec3d o = grid.transform().indexToWorld(box.min());
  const openvdb::Vec3d h = grid.voxelSize();
  int dims[3];
  double origin[3], spacing[3];
  image->GetDimensions(dims);
  image->GetOrigin(origin);
  image->GetSpacing(spacing);
  for (int a = 0; a < 3; ++a)
  {
    check.Check(dims[a] == box.dim()[a], label + ": dimensions");
    check.Check(origin[a] == o[a], label + ": origin not exact");
    check.Check(spacing[a] == h[a], label + ": spacing not exact");
  }
  std::printf("%s: dims %d %d %d origin %.9g %.9g %.9g spacing %.9g\n", label.c_str(), dims[0],
    dims[1], dims[2], origin[0], origin[1], origin[2], spacing[0]);
}
} // namespace

int TestOpenVDBReaderFog(int argc, char* argv[])
{
  rsvdbtest::Checker check;
  openvdb::initialize();

  // 1. A fog sphere: radius 1, centre (0.3, -0.2, 0.5), voxel 0.05.
  auto sphere = openvdb::tools::createLevelSetSphere<openvdb::FloatGrid>(
    1.0f, openvdb::Vec3f(0.3f, -0.2f, 0.5f), 0.05f);
  openvdb::tools::sdfToFogVolume(*sphere);
  sphere->setName("density");
  const std::string spherePath = rsvdbtest::TempPath(argc, argv, "fog-sphere.vdb");
  rsvdbtest::WriteGrids(spherePath, { sphere });

  vtkNew<vtkRSOpenVDBReader> reader;
  vtkNew<rsvdbtest::MessageObserver> messages;
  messages->Watch(reader);
  reader->SetFileName(spherePath.c_str());
  reader->SetExtinctionScale(20.0);
  reader->SetAlbedo(0.5, 0.7, 0.9);
  reader->SetRefractiveIndex(1.33);
  reader->Update();
  check.Check(messages->Errors == 0, "sphere: unexpected error " + messages->LastError);
  check.Check(
    reader->GetNumberOfGridArrays() == 1 && std::string(reader->GetGridArrayName(0)) == "density",
    "sphere: grid listing");
  vtkImageData* image = reader->GetOutput();
  CheckLattice(check, image, *sphere, "fog sphere");
  CompareWithGrid(check, image, "density", *sphere, "fog sphere");

  // Density -> extinction.
  vtkDataArray* d = image->GetPointData()->GetArray("density");
  vtkDataArray* ss = image->GetPointData()->GetArray("sigma_s");
  vtkDataArray* sa = image->GetPointData()->GetArray("sigma_a");
  vtkDataArray* n = image->GetPointData()->GetArray("n");
  if (check.Check(d && ss && sa && n, "sphere: material arrays missing") &&
    check.Check(ss->GetNumberOfComponents() == 3 && sa->GetNumberOfComponents() == 3 &&
        n->GetNumberOfComponents() == 1,
      "sphere: material components"))
  {
    const double albedo[3] = { 0.5, 0.7, 0.9 };
    double maxError = 0.0, maxSigmaT = 0.0;
    for (vtkIdType p = 0; p < image->GetNumberOfPoints(); ++p)
    {
      const double density = d->GetComponent(p, 0);
      const double sigmaT = 20.0 * std::max(density, 0.0);
      maxSigmaT = std::max(maxSigmaT, sigmaT);
      for (int c = 0; c < 3; ++c)
      {
        maxError = std::max(maxError, std::abs(ss->GetComponent(p, c) - albedo[c] * sigmaT));
        maxError =
          std::max(maxError, std::abs(sa->GetComponent(p, c) - (1.0 - albedo[c]) * sigmaT));
      }
      const double expectedN = 1.0 + 0.33 * std::min(std::max(density, 0.0), 1.0);
      maxError = std::max(maxError, std::abs(n->GetComponent(p, 0) - expectedN));
    }
    check.Check(
      maxError < 1e-5, "sphere: density -> extinction mapping off by " + std::to_string(maxError));
    check.Check(std::abs(maxSigmaT - 20.0) < 1e-4, "sphere: the fog interior has density 1");
    std::printf("fog sphere: material mapping max error %g, max sigma_t %g\n", maxError, maxSigmaT);
  }

  // 2. A level-set cube (edge 1.2, voxel 0.04) as fog, with its SDF as a second grid.
  auto sdf = openvdb::tools::createLevelSetCube<openvdb::FloatGrid>(
    1.2f, openvdb::Vec3f(-0.5f, 0.25f, 1.0f), 0.04f);
  sdf->setName("sdf");
  auto fog = sdf->deepCopy();
  openvdb::tools::sdfToFogVolume(*fog);
  fog->setName("density");
  const std::string cubePath = rsvdbtest::TempPath(argc, argv, "fog-cube.vdb");
  rsvdbtest::WriteGrids(cubePath, { fog, sdf });
  vtkNew<vtkRSOpenVDBReader> cubeReader;
  messages->Reset();
  messages->Watch(cubeReader);
  cubeReader->SetFileName(cubePath.c_str());
  cubeReader->UpdateInformation();
  check.Check(cubeReader->GetNumberOfGridArrays() == 2, "cube: two grids listed");
  cubeReader->SetGridArrayStatus("sdf", 0);
  cubeReader->Update();
  check.Check(messages->Errors == 0, "cube: unexpected error " + messages->LastError);
  CheckLattice(check, cubeReader->GetOutput(), *fog, "fog cube");
  CompareWithGrid(check, cubeReader->GetOutput(), "density", *fog, "fog cube");
  check.Check(!cubeReader->GetOutput()->GetPointData()->GetArray("sdf"), "cube: sdf disabled");

  // Both grids: the lattice is the union of their active boxes (the SDF's
  // narrow band reaches outside the fog), each grid exact on its voxels.
  cubeReader->SetGridArrayStatus("sdf", 1);
  cubeReader->Update();
  vtkImageData* both = cubeReader->GetOutput();
  openvdb::CoordBBox u = fog->evalActiveVoxelBoundingBox();
  u.expand(sdf->evalActiveVoxelBoundingBox());
  int dims[3];
  both->GetDimensions(dims);
  check.Check(dims[0] == u.dim()[0] && dims[1] == u.dim()[1] && dims[2] == u.dim()[2],
    "cube: union of the active boxes");
  CompareWithGrid(check, both, "density", *fog, "fog cube + sdf (density)");
  CompareWithGrid(check, both, "sdf", *sdf, "fog cube + sdf (sdf)");
  return check.Failures == 0 ? 0 : 1;
}
