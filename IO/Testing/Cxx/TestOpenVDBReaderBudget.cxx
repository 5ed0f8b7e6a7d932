// The voxel budget: two active voxels 10^5 voxels apart on every axis span
// 10^15 voxels. The reader must not densify them: by default it coarsens by
// an integer stride (box-filter averages, so the total density is kept) to at
// most MaxVoxels points; with CoarsenToBudget off, or with explicit Dimensions
// above the budget, it reports an error and an empty output. The peak memory
// of the process stays small.
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkRSOpenVDBReader.h"

#include "rsOpenVDBTestUtilities.h"

#include <openvdb/tools/LevelSetSphere.h>
#include <openvdb/tools/LevelSetUtil.h>

#include <chrono>
#include <sys/resource.h>

namespace
{
double Sum(vtkImageData* image, const char* name)
{
  vtkDataArray* a = image->GetPointData()->GetArray(name);
  double s = 0.0;
  for (vtkIdType p = 0; a && p < a->GetNumberOfTuples(); ++p)
  {
    s += a->GetComponent(p, 0);
  }
  return s;
}

long PeakRSSMiB()
{
  rusage usage;
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024;
}
} // namespace

int TestOpenVDBReaderBudget(int argc, char* argv[])
{
  rsvdbtest::Checker check;
  openvdb::initialize();
  auto sparse = openvdb::FloatGrid::create(0.0f);
  sparse->setName("density");
  sparse->tree().setValue(openvdb::Coord(0, 0, 0), 1.0f);
  sparse->tree().setValue(openvdb::Coord(100000, 100000, 100000), 2.0f);
  const std::string path = rsvdbtest::TempPath(argc, argv, "sparse.vdb");
  rsvdbtest::WriteGrids(path, { sparse });

  vtkNew<vtkRSOpenVDBReader> reader;
  vtkNew<rsvdbtest::MessageObserver> messages;
  messages->Watch(reader);
  reader->SetFileName(path.c_str());
  const auto t0 = std::chrono::steady_clock::now();
  reader->Update();
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  vtkImageData* image = reader->GetOutput();
  const int s = reader->GetStride();
  int dims[3];
  image->GetDimensions(dims);
  check.Check(messages->Errors == 0, "coarsened: unexpected error " + messages->LastError);
  check.Check(
    image->GetNumberOfPoints() > 0 && image->GetNumberOfPoints() <= reader->GetMaxVoxels(),
    "coarsened: point count above the budget");
  const double cell = static_cast<double>(s) * s * s;
  const double mass = Sum(image, "density") * cell;
  check.Check(std::abs(mass - 3.0) < 1e-3 * 3.0,
    "coarsened: total density " + std::to_string(mass) + ", expected 3");
  double spacing[3];
  image->GetSpacing(spacing);
  check.Check(spacing[0] == s && spacing[1] == s && spacing[2] == s, "coarsened: spacing = stride");
  std::printf("two voxels 1e5 apart (1e15-voxel box): stride %d, %d x %d x %d points (budget "
              "%lld), sum x stride^3 = %.6g (expected 3), %.2f s\n",
    s, dims[0], dims[1], dims[2], static_cast<long long>(reader->GetMaxVoxels()), mass, seconds);

  // Coarsening off: an error, an empty output.
  reader->CoarsenToBudgetOff();
  messages->Reset();
  reader->Update();
  check.Check(messages->Errors == 1 && reader->GetOutput()->GetNumberOfPoints() == 0,
    "no coarsening: expected one error and an empty output");
  std::printf("no coarsening: error '%s'\n", messages->LastError.c_str());
  // Explicit dimensions above the budget: an error.
  reader->CoarsenToBudgetOn();
  reader->SetDimensions(1000, 1000, 1000);
  messages->Reset();
  reader->Update();
  check.Check(messages->Errors == 1 && reader->GetOutput()->GetNumberOfPoints() == 0,
    "Dimensions above the budget: expected an error");
  // Explicit dimensions within it: trilinear samples over the active box.
  reader->SetDimensions(11, 11, 11);
  messages->Reset();
  reader->Update();
  image = reader->GetOutput();
  check.Check(messages->Errors == 0 && image->GetNumberOfPoints() == 1331 && reader->GetResampled(),
    "Dimensions 11^3: resampled");
  vtkDataArray* d = image->GetPointData()->GetArray("density");
  check.Check(d && d->GetComponent(0, 0) == 1.0 && d->GetComponent(1330, 0) == 2.0,
    "Dimensions 11^3: corner samples hit the two voxels");

  // A dense fog sphere under a small budget: box-filter averages keep the sum.
  auto sphere =
    openvdb::tools::createLevelSetSphere<openvdb::FloatGrid>(1.0f, openvdb::Vec3f(0.0f), 0.02f);
  openvdb::tools::sdfToFogVolume(*sphere);
  sphere->setName("density");
  double fineSum = 0.0;
  for (auto it = sphere->cbeginValueOn(); it; ++it)
  {
    fineSum += static_cast<double>(*it) * static_cast<double>(it.getVoxelCount());
  }
  const std::string spherePath = rsvdbtest::TempPath(argc, argv, "budget-sphere.vdb");
  rsvdbtest::WriteGrids(spherePath, { sphere });
  vtkNew<vtkRSOpenVDBReader> small;
  small->SetFileName(spherePath.c_str());
  small->SetMaxVoxels(20000);
  small->Update();
  image = small->GetOutput();
  const int s2 = small->GetStride();
  const double coarseSum = Sum(image, "density") * s2 * s2 * s2;
  image->GetDimensions(dims);
  check.Check(image->GetNumberOfPoints() <= 20000 && s2 > 1, "sphere: budget respected");
  check.Check(std::abs(coarseSum - fineSum) < 1e-4 * fineSum,
    "sphere: coarse sum " + std::to_string(coarseSum) + " vs fine " + std::to_string(fineSum));
  // The coarse lattice points are the centres of their cells.
  const openvdb::CoordBBox box = sphere->evalActiveVoxelBoundingBox();
  double origin[3];
  image->GetOrigin(origin);
  const double expectedOrigin = (box.min()[0] + 0.5 * (s2 - 1)) * sphere->voxelSize()[0];
  check.Check(std::abs(origin[0] - expectedOrigin) < 1e-12,
    "sphere: coarse origin " + std::to_string(origin[0]) + " expected " +
      std::to_string(expectedOrigin) + " (cell centre)");
  std::printf("fog sphere, %lld voxels active, budget 20000: stride %d, %d x %d x %d, sum %.6g vs "
              "%.6g (rel. %.2g)\n",
    static_cast<long long>(sphere->activeVoxelCount()), s2, dims[0], dims[1], dims[2], coarseSum,
    fineSum, std::abs(coarseSum - fineSum) / fineSum);

  const long rss = PeakRSSMiB();
  check.Check(rss < 1024, "peak memory " + std::to_string(rss) + " MiB");
  std::printf("peak resident memory of the test: %ld MiB\n", rss);
  return check.Failures == 0 ? 0 : 1;
}
