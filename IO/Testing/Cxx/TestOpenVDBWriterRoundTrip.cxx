// Writer round trip: an image with the irradiance and material arrays is
// written as .vdb (non-uniform spacing: scale map; uniform: uniform scale map;
// a non-zero extent start) and read back with vtkRSOpenVDBReader; every point
// keeps its world position and its values. Values within Tolerance of 0 stay
// inactive. Bad input gives an error and no file.
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkRSOpenVDBReader.h"
#include "vtkRSOpenVDBWriter.h"

#include "rsOpenVDBTestUtilities.h"

#include <cstdio>
#include <random>

namespace
{
vtkNew<vtkFloatArray> MakeArray(
  const char* name, int nc, vtkIdType n, std::mt19937& rng, double zeroFraction)
{
  vtkNew<vtkFloatArray> a;
  a->SetName(name);
  a->SetNumberOfComponents(nc);
  a->SetNumberOfTuples(n);
  std::uniform_real_distribution<float> u(0.01f, 5.0f);
  std::uniform_real_distribution<double> z(0.0, 1.0);
  for (vtkIdType p = 0; p < n; ++p)
  {
    const bool zero = z(rng) < zeroFraction;
    for (int c = 0; c < nc; ++c)
    {
      a->SetComponent(p, c, zero ? 0.0f : u(rng));
    }
  }
  return a;
}

/** Max difference between the input's points and the reader's point at the same world position. */
double CompareByWorldPosition(rsvdbtest::Checker& check, vtkImageData* in, vtkImageData* out,
  const char* name, const std::string& label)
{
  vtkDataArray* a = in->GetPointData()->GetArray(name);
  vtkDataArray* b = out->GetPointData()->GetArray(name);
  if (!check.Check(a && b && a->GetNumberOfComponents() == b->GetNumberOfComponents(),
        label + ": array " + name + " missing or of another width"))
  {
    return 1e30;
  }
  double maxError = 0.0;
  int misplaced = 0;
  for (vtkIdType p = 0; p < in->GetNumberOfPoints(); ++p)
  {
    double x[3];
    in->GetPoint(p, x);
    int ijk[3];
    double pc[3];
    if (!out->ComputeStructuredCoordinates(x, ijk, pc))
    {
      // Outside the read-back lattice: only allowed where the value is 0 (inactive).
      for (int c = 0; c < a->GetNumberOfComponents(); ++c)
      {
        maxError = std::max(maxError, std::abs(a->GetComponent(p, c)));
      }
      continue;
    }
    for (int k = 0; k < 3; ++k)
    {
      if (pc[k] > 0.5)
      {
        ++ijk[k];
        pc[k] -= 1.0;
      }
    }
    const vtkIdType q = out->ComputePointId(ijk);
    double y[3];
    out->GetPoint(q, y);
    if (std::abs(x[0] - y[0]) > 1e-9 || std::abs(x[1] - y[1]) > 1e-9 ||
      std::abs(x[2] - y[2]) > 1e-9)
    {
      ++misplaced;
    }
    for (int c = 0; c < a->GetNumberOfComponents(); ++c)
    {
      maxError = std::max(maxError, std::abs(a->GetComponent(p, c) - b->GetComponent(q, c)));
    }
  }
  check.Check(misplaced == 0, label + ": " + std::to_string(misplaced) + " points moved");
  return maxError;
}
} // namespace

int TestOpenVDBWriterRoundTrip(int argc, char* argv[])
{
  rsvdbtest::Checker check;
  std::mt19937 rng(7);
  const double spacings[2][3] = { { 0.1, 0.2, 0.25 }, { 0.125, 0.125, 0.125 } };
  const char* maps[2] = { "ScaleTranslateMap", "UniformScaleTranslateMap" };
  for (int run = 0; run < 2; ++run)
  {
    const std::string label = run == 0 ? "non-uniform spacing" : "uniform spacing";
    vtkNew<vtkImageData> image;
    image->SetExtent(2, 13, -3, 6, 1, 8);
    image->SetOrigin(0.5, -1.0, 2.0);
    image->SetSpacing(spacings[run][0], spacings[run][1], spacings[run][2]);
    const vtkIdType n = image->GetNumberOfPoints();
    vtkPointData* pd = image->GetPointData();
    pd->AddArray(MakeArray("Irradiance", 3, n, rng, 0.0));
    pd->AddArray(MakeArray("sigma_s", 3, n, rng, 0.0));
    pd->AddArray(MakeArray("sigma_a", 3, n, rng, 0.0));
    pd->AddArray(MakeArray("n", 1, n, rng, 0.0));
    pd->AddArray(MakeArray("density", 1, n, rng, 0.6));
    const vtkMTimeType inputTime = image->GetMTime();

    const std::string path =
      rsvdbtest::TempPath(argc, argv, run == 0 ? "roundtrip-scale.vdb" : "roundtrip-uniform.vdb");
    vtkNew<vtkRSOpenVDBWriter> writer;
    vtkNew<rsvdbtest::MessageObserver> messages;
    messages->Watch(writer);
    writer->SetInputData(image);
    writer->SetFileName(path.c_str());
    writer->Write();
    check.Check(writer->GetSucceeded() && messages->Errors == 0,
      label + ": write failed " + messages->LastError);
    check.Check(image->GetMTime() == inputTime, label + ": input modified");

    // The file as OpenVDB sees it: grid types and the transform.
    openvdb::io::File file(path);
    file.open(false);
    auto grids = file.getGrids();
    file.close();
    check.Check(grids->size() == 5, label + ": 5 grids written");
    for (const auto& g : *grids)
    {
      const bool vec = g->getName() != "n" && g->getName() != "density";
      check.Check(g->valueType() == (vec ? "vec3s" : "float"), label + ": type of " + g->getName());
      check.Check(
        g->transform().mapType() == maps[run], label + ": map " + g->transform().mapType());
      const openvdb::Vec3d w = g->transform().indexToWorld(openvdb::Coord(2, -3, 1));
      check.Check(std::abs(w[0] - 0.5 - 2 * spacings[run][0]) < 1e-12 &&
          std::abs(w[1] + 1.0 + 3 * spacings[run][1]) < 1e-12 &&
          std::abs(w[2] - 2.0 - spacings[run][2]) < 1e-12,
        label + ": VDB index = extent index");
      if (g->getName() == "density")
      {
        vtkDataArray* d = pd->GetArray("density");
        vtkIdType nonZero = 0;
        for (vtkIdType p = 0; p < n; ++p)
        {
          nonZero += d->GetComponent(p, 0) != 0.0 ? 1 : 0;
        }
        check.Check(static_cast<vtkIdType>(g->activeVoxelCount()) == nonZero,
          label + ": zeros stay inactive");
        std::printf("%s: density %lld of %lld voxels active\n", label.c_str(),
          static_cast<long long>(g->activeVoxelCount()), static_cast<long long>(n));
      }
    }

    vtkNew<vtkRSOpenVDBReader> reader;
    messages->Reset();
    messages->Watch(reader);
    reader->SetFileName(path.c_str());
    reader->Update();
    check.Check(messages->Errors == 0, label + ": read failed " + messages->LastError);
    vtkImageData* out = reader->GetOutput();
    double worst = 0.0;
    for (const char* name : { "Irradiance", "sigma_s", "sigma_a", "n", "density" })
    {
      worst = std::max(worst, CompareByWorldPosition(check, image, out, name, label));
    }
    check.Check(worst == 0.0, label + ": values changed by " + std::to_string(worst));
    std::printf("%s: round trip of 5 arrays, %lld points, max difference %g\n", label.c_str(),
      static_cast<long long>(n), worst);
  }

  // Tolerance: values below it stay inactive.
  {
    vtkNew<vtkImageData> image;
    image->SetDimensions(10, 10, 10);
    vtkNew<vtkFloatArray> a;
    a->SetName("density");
    a->SetNumberOfTuples(1000);
    for (vtkIdType p = 0; p < 1000; ++p)
    {
      a->SetValue(p, static_cast<float>(p % 10) * 0.1f);
    }
    image->GetPointData()->AddArray(a);
    const std::string path = rsvdbtest::TempPath(argc, argv, "tolerance.vdb");
    vtkNew<vtkRSOpenVDBWriter> writer;
    writer->SetInputData(image);
    writer->SetFileName(path.c_str());
    writer->SetTolerance(0.45);
    writer->Write();
    openvdb::io::File file(path);
    file.open(false);
    auto grid = file.readGrid("density");
    file.close();
    check.Check(grid->activeVoxelCount() == 500,
      "tolerance 0.45: " + std::to_string(grid->activeVoxelCount()) +
        " active voxels, expected 500");
  }

  // Bad input: no file name, no array, a non-identity direction.
  {
    vtkNew<vtkImageData> image;
    image->SetDimensions(4, 4, 4);
    vtkNew<vtkRSOpenVDBWriter> writer;
    vtkNew<rsvdbtest::MessageObserver> messages;
    messages->Watch(writer);
    writer->SetInputData(image);
    writer->Write();
    check.Check(messages->Errors == 1 && !writer->GetSucceeded(), "no FileName: error");
    const std::string path = rsvdbtest::TempPath(argc, argv, "no-arrays.vdb");
    std::remove(path.c_str());
    writer->SetFileName(path.c_str());
    messages->Reset();
    writer->Write();
    check.Check(messages->Errors == 1 && !writer->GetSucceeded(), "no arrays: error");
    check.Check(std::fopen(path.c_str(), "rb") == nullptr, "no arrays: no file");
    image->GetPointData()->AddArray(MakeArray("density", 1, 64, rng, 0.0));
    image->SetDirectionMatrix(0, 1, 0, 1, 0, 0, 0, 0, 1);
    messages->Reset();
    writer->Write();
    check.Check(messages->Errors == 1 && !writer->GetSucceeded(), "rotated image: error");
  }
  return check.Failures == 0 ? 0 : 1;
}
