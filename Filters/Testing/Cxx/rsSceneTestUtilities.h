/**
 * @file rsSceneTestUtilities.h
 * @brief Shared helpers of the scene-input tests: meshes with materials, an
 * independent reference occupancy by fine sampling of analytic shapes, and
 * access to the voxelized arrays.
 */
#ifndef rsSceneTestUtilities_h
#define rsSceneTestUtilities_h

#include "vtkAlgorithm.h"
#include "vtkAssignMaterialFilter.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"

#include <algorithm>
#include <cmath>
#include <functional>

namespace rsscene
{

/** A sphere mesh of radius r at c, fine enough that its facets are far below a voxel. */
inline vtkSmartPointer<vtkPolyData> Sphere(double r, double cx, double cy, double cz, int res = 96)
{
  vtkNew<vtkSphereSource> s;
  s->SetRadius(r);
  s->SetCenter(cx, cy, cz);
  s->SetThetaResolution(2 * res);
  s->SetPhiResolution(res);
  s->Update();
  return s->GetOutput();
}

/** `mesh` with a material attached by vtkAssignMaterialFilter. */
inline vtkSmartPointer<vtkPolyData> WithMaterial(
  vtkPolyData* mesh, const double ss[3], const double sa[3], double n)
{
  vtkNew<vtkAssignMaterialFilter> assign;
  assign->SetInputData(mesh);
  assign->SetScattering(ss[0], ss[1], ss[2]);
  assign->SetAbsorption(sa[0], sa[1], sa[2]);
  assign->SetRefractiveIndex(n);
  assign->Update();
  return assign->GetOutput();
}

/** Clipped dual cell of point j along an axis of `image`. */
inline void VoxelInterval(vtkImageData* image, int axis, int j, double& lo, double& hi)
{
  int dims[3];
  image->GetDimensions(dims);
  const double o = image->GetOrigin()[axis], h = image->GetSpacing()[axis];
  lo = std::max(o, o + (j - 0.5) * h);
  hi = std::min(o + (dims[axis] - 1) * h, o + (j + 0.5) * h);
}

/**
 * Reference occupancy of voxel (i, j, k) of `image` for a shape given by its
 * signed distance (negative inside): 0 or 1 when the voxel's centre is
 * farther from the surface than the voxel's half-diagonal, else the fraction
 * of n^3 midpoint samples with sdf < 0.
 */
inline double ReferenceOccupancy(vtkImageData* image, int i, int j, int k,
  const std::function<double(double, double, double)>& sdf, int n)
{
  double lo[3], hi[3];
  const int ijk[3] = { i, j, k };
  double half = 0.0;
  for (int a = 0; a < 3; ++a)
  {
    VoxelInterval(image, a, ijk[a], lo[a], hi[a]);
    half += 0.25 * (hi[a] - lo[a]) * (hi[a] - lo[a]);
  }
  half = std::sqrt(half);
  const double d = sdf(0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]), 0.5 * (lo[2] + hi[2]));
  if (d > half * 1.001)
  {
    return 0.0;
  }
  if (d < -half * 1.001)
  {
    return 1.0;
  }
  int inside = 0;
  for (int c = 0; c < n; ++c)
  {
    const double z = lo[2] + (hi[2] - lo[2]) * (c + 0.5) / n;
    for (int b = 0; b < n; ++b)
    {
      const double y = lo[1] + (hi[1] - lo[1]) * (b + 0.5) / n;
      for (int a = 0; a < n; ++a)
      {
        const double x = lo[0] + (hi[0] - lo[0]) * (a + 0.5) / n;
        inside += sdf(x, y, z) < 0.0 ? 1 : 0;
      }
    }
  }
  return static_cast<double>(inside) / (static_cast<double>(n) * n * n);
}

/** Volume of the clipped dual cell of point (i, j, k). */
inline double VoxelVolume(vtkImageData* image, int i, int j, int k)
{
  double v = 1.0;
  const int ijk[3] = { i, j, k };
  for (int a = 0; a < 3; ++a)
  {
    double lo, hi;
    VoxelInterval(image, a, ijk[a], lo, hi);
    v *= hi - lo;
  }
  return v;
}

/** Component c of point array `name` at point (i, j, k), or NaN when missing. */
inline double Value(vtkImageData* image, const char* name, int i, int j, int k, int c = 0)
{
  vtkDataArray* a = image->GetPointData()->GetArray(name);
  if (!a)
  {
    return std::nan("");
  }
  int dims[3];
  image->GetDimensions(dims);
  return a->GetComponent(
    i + static_cast<vtkIdType>(dims[0]) * (j + static_cast<vtkIdType>(dims[1]) * k), c);
}

/** Index of the point nearest to (x, y, z) along each axis. */
inline void NearestPoint(vtkImageData* image, double x, double y, double z, int ijk[3])
{
  const double p[3] = { x, y, z };
  int dims[3];
  image->GetDimensions(dims);
  for (int a = 0; a < 3; ++a)
  {
    const double t = (p[a] - image->GetOrigin()[a]) / image->GetSpacing()[a];
    ijk[a] = std::clamp(static_cast<int>(std::lround(t)), 0, dims[a] - 1);
  }
}

}

#endif
