// Materials of nested and overlapping meshes in vtkVoxelizeMaterialsFilter:
//  - a small sphere B inside a big sphere A: voxels inside B carry B's
//    material, voxels in the shell A's, and the integrated coefficients
//    match sigma_A (V_A - V_B) + sigma_B V_B; where only A is involved,
//    sigma = occupancy sigma_A and n = 1 + occupancy (n_A - 1);
//  - two overlapping spheres: the smaller wins in the intersection whatever
//    the input order, and swapping the inputs gives the same volume;
//  - two identical meshes: the later input wins.
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkVoxelizeMaterialsFilter.h"

#include "rsSceneTestUtilities.h"

#include <cmath>
#include <cstdio>
#include <vector>

namespace
{
const double SsA[3] = { 1.0, 2.0, 3.0 }, SaA[3] = { 0.1, 0.2, 0.3 }, NA = 1.2;
const double SsB[3] = { 5.0, 4.0, 0.5 }, SaB[3] = { 0.5, 0.0, 1.0 }, NB = 1.5;

vtkSmartPointer<vtkImageData> Voxelize(const std::vector<vtkPolyData*>& meshes, int n = 41)
{
  vtkNew<vtkVoxelizeMaterialsFilter> vox;
  for (vtkPolyData* m : meshes)
  {
    vox->AddInputData(m);
  }
  vox->SetDimensions(n, n, n);
  vox->SetBounds(-0.5, 0.5, -0.5, 0.5, -0.5, 0.5);
  vox->Update();
  return vox->GetOutput();
}

bool Near(double a, double b, double tol)
{
  return std::abs(a - b) <= tol;
}

/** Checks the material at the voxel nearest (x, y, z). */
bool CheckAt(vtkImageData* image, double x, double y, double z, const double ss[3],
  const double sa[3], double n, double occupancy, const char* what)
{
  int p[3];
  rsscene::NearestPoint(image, x, y, z, p);
  bool ok = Near(rsscene::Value(image, "occupancy", p[0], p[1], p[2]), occupancy, 1e-6) &&
    Near(rsscene::Value(image, "n", p[0], p[1], p[2]), n, 1e-5);
  for (int c = 0; c < 3; ++c)
  {
    ok = ok && Near(rsscene::Value(image, "sigma_s", p[0], p[1], p[2], c), ss[c], 1e-5) &&
      Near(rsscene::Value(image, "sigma_a", p[0], p[1], p[2], c), sa[c], 1e-5);
  }
  if (!ok)
  {
    std::printf("ERROR: %s at (%g, %g, %g): occupancy %g, sigma_s (%g, %g, %g), sigma_a (%g, %g, "
                "%g), n %g; expected occupancy %g, sigma_s (%g, %g, %g), sigma_a (%g, %g, %g), n "
                "%g\n",
      what, x, y, z, rsscene::Value(image, "occupancy", p[0], p[1], p[2]),
      rsscene::Value(image, "sigma_s", p[0], p[1], p[2], 0),
      rsscene::Value(image, "sigma_s", p[0], p[1], p[2], 1),
      rsscene::Value(image, "sigma_s", p[0], p[1], p[2], 2),
      rsscene::Value(image, "sigma_a", p[0], p[1], p[2], 0),
      rsscene::Value(image, "sigma_a", p[0], p[1], p[2], 1),
      rsscene::Value(image, "sigma_a", p[0], p[1], p[2], 2),
      rsscene::Value(image, "n", p[0], p[1], p[2]), occupancy, ss[0], ss[1], ss[2], sa[0], sa[1],
      sa[2], n);
  }
  return ok;
}
}

int TestVoxelizeMaterialsNesting(int, char*[])
{
  bool ok = true;
  const double pi = 3.14159265358979323846;
  const double zero[3] = { 0.0, 0.0, 0.0 };

  // Nested: B (r = 0.15 at (0.1, 0, 0)) inside A (r = 0.4 at the origin).
  {
    const double rA = 0.4, rB = 0.15, cB = 0.1;
    auto a = rsscene::WithMaterial(rsscene::Sphere(rA, 0, 0, 0), SsA, SaA, NA);
    auto b = rsscene::WithMaterial(rsscene::Sphere(rB, cB, 0, 0), SsB, SaB, NB);
    // A first: B is still innermost (smaller volume), not merely later.
    auto image = Voxelize({ b, a });
    ok &= CheckAt(image, cB, 0, 0, SsB, SaB, NB, 1.0, "centre of the nested sphere");
    ok &= CheckAt(image, -0.25, 0, 0, SsA, SaA, NA, 1.0, "shell of the outer sphere");
    ok &= CheckAt(image, 0, 0.3, 0, SsA, SaA, NA, 1.0, "shell of the outer sphere");
    ok &= CheckAt(image, 0.47, 0.47, 0, zero, zero, 1.0, 0.0, "outside");

    // Integrals against the analytic volumes.
    int dims[3];
    image->GetDimensions(dims);
    double integral[3] = { 0, 0, 0 }, occupied = 0.0, worstShell = 0.0;
    for (int k = 0; k < dims[2]; ++k)
    {
      for (int j = 0; j < dims[1]; ++j)
      {
        for (int i = 0; i < dims[0]; ++i)
        {
          const double vv = rsscene::VoxelVolume(image, i, j, k);
          const double occ = rsscene::Value(image, "occupancy", i, j, k);
          occupied += occ * vv;
          for (int c = 0; c < 3; ++c)
          {
            integral[c] += rsscene::Value(image, "sigma_s", i, j, k, c) * vv;
          }
          // Voxels far from B (only A and vacuum in them): the weighting rule.
          double x[3];
          image->GetPoint(i + dims[0] * (j + dims[1] * k), x);
          if (std::sqrt((x[0] - cB) * (x[0] - cB) + x[1] * x[1] + x[2] * x[2]) > rB + 0.05)
          {
            worstShell = std::max(
              worstShell, std::abs(rsscene::Value(image, "n", i, j, k) - (1.0 + occ * (NA - 1.0))));
            for (int c = 0; c < 3; ++c)
            {
              worstShell = std::max(worstShell,
                std::abs(rsscene::Value(image, "sigma_s", i, j, k, c) - occ * SsA[c]) / SsA[c]);
              worstShell = std::max(worstShell,
                std::abs(rsscene::Value(image, "sigma_a", i, j, k, c) - occ * SaA[c]) / SaA[c]);
            }
          }
        }
      }
    }
    const double vA = 4.0 / 3.0 * pi * rA * rA * rA, vB = 4.0 / 3.0 * pi * rB * rB * rB;
    std::printf("nested: occupied volume %.6f (analytic %.6f, %+.3f%%); largest deviation from "
                "sigma = occupancy sigma_A, n = 1 + occupancy (n_A - 1) away from B: %.2e\n",
      occupied, vA, 100.0 * (occupied - vA) / vA, worstShell);
    for (int c = 0; c < 3; ++c)
    {
      const double expected = SsA[c] * (vA - vB) + SsB[c] * vB;
      std::printf("  integral of sigma_s[%d]: %.6f, analytic %.6f (%+.3f%%)\n", c, integral[c],
        expected, 100.0 * (integral[c] - expected) / expected);
      if (!(std::abs(integral[c] - expected) < 0.005 * expected))
      {
        std::printf("ERROR: nested: the integral of sigma_s[%d] is off by more than 0.5%%\n", c);
        ok = false;
      }
    }
    if (!(worstShell < 1e-5))
    {
      std::printf(
        "ERROR: nested: sigma or n do not follow the occupancy weighting (%.3g)\n", worstShell);
      ok = false;
    }
  }

  // Overlapping: A (r = 0.3 at (-0.1, 0, 0)) and the smaller B (r = 0.2 at
  // (0.15, 0, 0)); (0.1, 0, 0) is inside both and must be B, in either order.
  {
    auto a = rsscene::WithMaterial(rsscene::Sphere(0.3, -0.1, 0, 0), SsA, SaA, NA);
    auto b = rsscene::WithMaterial(rsscene::Sphere(0.2, 0.15, 0, 0), SsB, SaB, NB);
    auto ab = Voxelize({ a, b });
    auto ba = Voxelize({ b, a });
    for (vtkImageData* image : { ab.GetPointer(), ba.GetPointer() })
    {
      ok &= CheckAt(image, 0.1, 0, 0, SsB, SaB, NB, 1.0, "intersection of overlapping spheres");
      ok &= CheckAt(image, -0.25, 0, 0, SsA, SaA, NA, 1.0, "bigger overlapping sphere only");
      ok &= CheckAt(image, 0.3, 0, 0, SsB, SaB, NB, 1.0, "smaller overlapping sphere only");
    }
    double worst = 0.0;
    for (const char* name : { "occupancy", "sigma_s", "sigma_a", "n" })
    {
      vtkDataArray* x = ab->GetPointData()->GetArray(name);
      vtkDataArray* y = ba->GetPointData()->GetArray(name);
      for (vtkIdType t = 0; t < x->GetNumberOfTuples(); ++t)
      {
        for (int c = 0; c < x->GetNumberOfComponents(); ++c)
        {
          worst = std::max(worst, std::abs(x->GetComponent(t, c) - y->GetComponent(t, c)));
        }
      }
    }
    std::printf("overlap: largest difference between the two input orders: %.3g\n", worst);
    if (worst != 0.0)
    {
      std::printf("ERROR: overlap: the result depends on the input order (%.3g)\n", worst);
      ok = false;
    }
  }

  // Identical meshes: the later input wins.
  {
    auto mesh = rsscene::Sphere(0.3, 0, 0, 0);
    auto a = rsscene::WithMaterial(mesh, SsA, SaA, NA);
    auto b = rsscene::WithMaterial(mesh, SsB, SaB, NB);
    ok &= CheckAt(Voxelize({ a, b }), 0, 0, 0, SsB, SaB, NB, 1.0, "identical meshes, B later");
    ok &= CheckAt(Voxelize({ b, a }), 0, 0, 0, SsA, SaA, NA, 1.0, "identical meshes, A later");
  }
  return !ok;
}
