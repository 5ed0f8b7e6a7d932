// Occupancy of vtkVoxelizeMaterialsFilter against an independent reference:
// for a sphere, a torus and a rotated cube, every voxel's occupancy is
// compared with the fraction of the voxel (its dual cell) inside the analytic
// shape, found by 32^3 midpoint samples with the shape's own inside test
// (signed distance). With the default 4^3 samples the mean absolute error
// must be under 0.02 (over all voxels and over the voxels the surface cuts)
// and no voxel off by more than 0.1, and the total volume within 0.5% of the
// analytic volume. Plain centre sampling (the voxel is in when its centre
// is) must fail these bounds, and so must the filter's single line per voxel
// (SamplesPerAxis 1), or the test could not tell supersampling apart.
#include "vtkCubeSource.h"
#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkParametricFunctionSource.h"
#include "vtkParametricTorus.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkTransform.h"
#include "vtkTransformPolyDataFilter.h"
#include "vtkVoxelizeMaterialsFilter.h"

#include "rsSceneTestUtilities.h"

#include <cmath>
#include <cstdio>
#include <functional>
#include <vector>

namespace
{
struct Errors
{
  double CentreMeanPartial = 0.0; // plain centre sampling, over the cut voxels
  double CentreMax = 0.0;
  double MeanAll = 0.0;     // over all voxels
  double MeanPartial = 0.0; // over the voxels the reference cuts (0 < ref < 1)
  double Max = 0.0;
  double Volume = 0.0; // sum of occupancy x voxel volume
  int Partial = 0;
};

Errors Compare(vtkPolyData* mesh, int samples,
  const std::function<double(double, double, double)>& sdf, std::vector<double>& reference)
{
  vtkNew<vtkVoxelizeMaterialsFilter> vox;
  vox->SetInputData(mesh);
  vox->SetDimensions(40, 40, 40);
  vox->SetBounds(-0.5, 0.5, -0.5, 0.5, -0.5, 0.5);
  vox->SetSamplesPerAxis(samples);
  vox->Update();
  vtkImageData* out = vox->GetOutput();
  Errors e;
  if (out->GetNumberOfPoints() != 40 * 40 * 40)
  {
    std::printf(
      "ERROR: the voxelizer gave %lld points\n", static_cast<long long>(out->GetNumberOfPoints()));
    e.Max = 1e9;
    return e;
  }
  double sumAll = 0.0, sumPartial = 0.0;
  for (int k = 0; k < 40; ++k)
  {
    for (int j = 0; j < 40; ++j)
    {
      for (int i = 0; i < 40; ++i)
      {
        const std::size_t v = static_cast<std::size_t>(i) + 40 * (j + 40 * k);
        if (reference.size() <= v)
        {
          reference.push_back(rsscene::ReferenceOccupancy(out, i, j, k, sdf, 32));
        }
        const double ref = reference[v];
        double lo[3], hi[3];
        const int ijk[3] = { i, j, k };
        for (int a = 0; a < 3; ++a)
        {
          rsscene::VoxelInterval(out, a, ijk[a], lo[a], hi[a]);
        }
        const double centre =
          sdf(0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]), 0.5 * (lo[2] + hi[2])) < 0.0 ? 1.0
                                                                                         : 0.0;
        e.CentreMax = std::max(e.CentreMax, std::abs(centre - ref));
        const double occ = rsscene::Value(out, "occupancy", i, j, k);
        const double err = std::abs(occ - ref);
        sumAll += err;
        if (ref > 0.0 && ref < 1.0)
        {
          sumPartial += err;
          e.CentreMeanPartial += std::abs(centre - ref);
          ++e.Partial;
        }
        e.Max = std::max(e.Max, err);
        e.Volume += occ * rsscene::VoxelVolume(out, i, j, k);
      }
    }
  }
  e.MeanAll = sumAll / (40.0 * 40 * 40);
  e.MeanPartial = e.Partial ? sumPartial / e.Partial : 0.0;
  e.CentreMeanPartial = e.Partial ? e.CentreMeanPartial / e.Partial : 0.0;
  return e;
}

bool CheckShape(const char* name, vtkPolyData* mesh, double volume,
  const std::function<double(double, double, double)>& sdf)
{
  bool ok = true;
  std::vector<double> reference; // filled by the first comparison
  const Errors e = Compare(mesh, 4, sdf, reference);
  const double volumeError = (e.Volume - volume) / volume;
  std::printf(
    "%s, 4^3 = 64 lines per voxel: %d cut voxels, mean |error| %.5f (all voxels), %.5f (cut "
    "voxels), max %.4f, volume %.6f vs analytic %.6f (%+.3f%%)\n",
    name, e.Partial, e.MeanAll, e.MeanPartial, e.Max, e.Volume, volume, 100.0 * volumeError);
  if (!(e.MeanAll < 0.02) || !(e.MeanPartial < 0.02))
  {
    std::printf("ERROR: %s: mean absolute occupancy error %.5f / %.5f (all / cut voxels) is not "
                "under 0.02\n",
      name, e.MeanAll, e.MeanPartial);
    ok = false;
  }
  if (!(e.Max <= 0.1))
  {
    std::printf("ERROR: %s: a voxel's occupancy is off by %.4f > 0.1\n", name, e.Max);
    ok = false;
  }
  if (!(std::abs(volumeError) < 0.005))
  {
    std::printf("ERROR: %s: total volume off by %.3f%% (limit 0.5%%)\n", name, 100.0 * volumeError);
    ok = false;
  }
  if (e.Partial < 500)
  {
    std::printf(
      "ERROR: %s: only %d voxels cut by the surface; the test is too coarse\n", name, e.Partial);
    ok = false;
  }
  // Plain centre sampling gives a binary occupancy, which these bounds rule out.
  std::printf("%s, plain centre sampling: mean |error| %.5f (cut voxels), max %.4f\n", name,
    e.CentreMeanPartial, e.CentreMax);
  if (!(e.CentreMax > 0.1) || !(e.CentreMeanPartial > 0.02))
  {
    std::printf("ERROR: %s: plain centre sampling passes the bounds (max %.4f, mean %.5f): the "
                "test cannot tell supersampling from it\n",
      name, e.CentreMax, e.CentreMeanPartial);
    ok = false;
  }
  // The filter with one line per voxel: exact along x only.
  const Errors c = Compare(mesh, 1, sdf, reference);
  std::printf("%s, 1 line per voxel: mean |error| %.5f (all), %.5f (cut), max %.4f, volume "
              "%+.3f%%\n",
    name, c.MeanAll, c.MeanPartial, c.Max, 100.0 * (c.Volume - volume) / volume);
  if (!(c.Max > 0.1) || !(c.MeanPartial > 0.02))
  {
    std::printf("ERROR: %s: one line per voxel passes the bounds (max %.4f, mean %.5f)\n", name,
      c.Max, c.MeanPartial);
    ok = false;
  }
  return ok;
}
}

int TestVoxelizeMaterialsOccupancy(int, char*[])
{
  bool ok = true;
  const double pi = 3.14159265358979323846;

  // Sphere, off the grid's symmetry.
  {
    const double r = 0.3, c[3] = { 0.013, -0.021, 0.007 };
    auto mesh = rsscene::Sphere(r, c[0], c[1], c[2], 128);
    ok &= CheckShape("sphere", mesh, 4.0 / 3.0 * pi * r * r * r,
      [&](double x, double y, double z)
      {
        return std::sqrt(
                 (x - c[0]) * (x - c[0]) + (y - c[1]) * (y - c[1]) + (z - c[2]) * (z - c[2])) -
          r;
      });
  }

  // Torus (vtkParametricTorus: ring in the xy plane), shifted; its parametric
  // mesh repeats the seam points, which the filter merges.
  {
    const double R = 0.28, r = 0.1, c[3] = { 0.011, 0.017, -0.013 };
    vtkNew<vtkParametricTorus> torus;
    torus->SetRingRadius(R);
    torus->SetCrossSectionRadius(r);
    vtkNew<vtkParametricFunctionSource> source;
    source->SetParametricFunction(torus);
    source->SetUResolution(256);
    source->SetVResolution(96);
    source->GenerateTextureCoordinatesOff();
    vtkNew<vtkTransform> shift;
    shift->Translate(c);
    vtkNew<vtkTransformPolyDataFilter> move;
    move->SetInputConnection(source->GetOutputPort());
    move->SetTransform(shift);
    move->Update();
    ok &= CheckShape("torus", move->GetOutput(), 2.0 * pi * pi * R * r * r,
      [&](double x, double y, double z)
      {
        x -= c[0];
        y -= c[1];
        z -= c[2];
        const double q = std::sqrt(x * x + y * y) - R;
        return std::sqrt(q * q + z * z) - r;
      });
  }

  // Cube of side 0.5 rotated about two axes; vtkCubeSource gives each face its
  // own points, which the filter merges.
  {
    const double a = 0.5;
    vtkNew<vtkCubeSource> cube;
    cube->SetXLength(a);
    cube->SetYLength(a);
    cube->SetZLength(a);
    vtkNew<vtkTransform> rotation;
    rotation->Translate(0.01, -0.015, 0.02);
    rotation->RotateWXYZ(33.0, 1.0, 1.0, 0.0);
    rotation->RotateZ(21.0);
    vtkNew<vtkTransformPolyDataFilter> rotate;
    rotate->SetInputConnection(cube->GetOutputPort());
    rotate->SetTransform(rotation);
    rotate->Update();
    vtkNew<vtkTransform> inverse;
    inverse->DeepCopy(rotation);
    inverse->Inverse();
    double m[3][4];
    for (int r = 0; r < 3; ++r)
    {
      for (int col = 0; col < 4; ++col)
      {
        m[r][col] = inverse->GetMatrix()->GetElement(r, col);
      }
    }
    ok &= CheckShape("rotated cube", rotate->GetOutput(), a * a * a,
      [&](double x, double y, double z)
      {
        double l[3];
        for (int r = 0; r < 3; ++r)
        {
          l[r] = m[r][0] * x + m[r][1] * y + m[r][2] * z + m[r][3];
        }
        // Box signed distance in the cube's frame.
        double outside = 0.0, inside = -1e300;
        for (double v : l)
        {
          const double d = std::abs(v) - 0.5 * a;
          outside += std::max(d, 0.0) * std::max(d, 0.0);
          inside = std::max(inside, d);
        }
        return outside > 0.0 ? std::sqrt(outside) : inside;
      });
  }
  return !ok;
}
