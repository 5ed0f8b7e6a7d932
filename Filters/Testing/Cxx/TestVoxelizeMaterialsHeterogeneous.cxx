// Heterogeneous densities in vtkVoxelizeMaterialsFilter:
//  - fractal noise: inside a sphere the density factor sigma / sigma_0 of
//    full voxels stays in [0, 1 + A], varies (standard deviation > 0.1 at
//    A = 1), averages about 1 (the noise's mean is about 0), is the same for
//    the same seed and differs for another seed; occupancy is unchanged;
//  - volumetric texture: a texture linear in x (v = 1 + x) multiplies the
//    density; a full voxel's sigma is sigma_0 times the texture at its centre
//    (the lines' samples are symmetric about it), and a mesh without
//    UseTexture ignores it.
#include "vtkAssignMaterialFilter.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkVoxelizeMaterialsFilter.h"

#include "rsSceneTestUtilities.h"

#include <cmath>
#include <cstdio>

namespace
{
vtkSmartPointer<vtkImageData> Run(
  vtkPolyData* mesh, double amplitude, int seed, bool texture, vtkImageData* tex = nullptr)
{
  vtkNew<vtkAssignMaterialFilter> assign;
  assign->SetInputData(mesh);
  assign->SetScattering(2.0, 2.0, 2.0);
  assign->SetAbsorption(0.5, 0.5, 0.5);
  assign->SetNoiseAmplitude(amplitude);
  assign->SetNoiseScale(0.15);
  assign->SetNoiseOctaves(4);
  assign->SetNoiseSeed(seed);
  assign->SetUseTexture(texture);
  vtkNew<vtkVoxelizeMaterialsFilter> vox;
  vox->SetInputConnection(assign->GetOutputPort());
  if (tex)
  {
    vox->SetInputData(1, tex);
  }
  vox->SetDimensions(33, 33, 33);
  vox->SetBounds(-0.5, 0.5, -0.5, 0.5, -0.5, 0.5);
  vox->Update();
  return vox->GetOutput();
}
}

int TestVoxelizeMaterialsHeterogeneous(int, char*[])
{
  bool ok = true;
  auto sphere = rsscene::Sphere(0.4, 0, 0, 0);
  auto plain = Run(sphere, 0.0, 0, false);
  auto noisy = Run(sphere, 1.0, 7, false);
  auto same = Run(sphere, 1.0, 7, false);
  auto other = Run(sphere, 1.0, 8, false);
  if (plain->GetNumberOfPoints() != 33 * 33 * 33 || noisy->GetNumberOfPoints() != 33 * 33 * 33)
  {
    std::printf("ERROR: the voxelizer failed\n");
    return 1;
  }
  int full = 0;
  double sum = 0.0, sum2 = 0.0, lo = 1e300, hi = -1e300, seedDiff = 0.0, repeatDiff = 0.0,
         occDiff = 0.0, ratioDiff = 0.0;
  for (vtkIdType p = 0; p < plain->GetNumberOfPoints(); ++p)
  {
    const double occ = plain->GetPointData()->GetArray("occupancy")->GetComponent(p, 0);
    occDiff = std::max(
      occDiff, std::abs(occ - noisy->GetPointData()->GetArray("occupancy")->GetComponent(p, 0)));
    const double s = noisy->GetPointData()->GetArray("sigma_s")->GetComponent(p, 0);
    const double a = noisy->GetPointData()->GetArray("sigma_a")->GetComponent(p, 1);
    repeatDiff = std::max(
      repeatDiff, std::abs(s - same->GetPointData()->GetArray("sigma_s")->GetComponent(p, 0)));
    seedDiff = std::max(
      seedDiff, std::abs(s - other->GetPointData()->GetArray("sigma_s")->GetComponent(p, 0)));
    if (occ == 1.0)
    {
      const double factor = s / 2.0;
      ratioDiff = std::max(ratioDiff, std::abs(a / 0.5 - factor));
      ++full;
      sum += factor;
      sum2 += factor * factor;
      lo = std::min(lo, factor);
      hi = std::max(hi, factor);
    }
  }
  const double mean = sum / full, sd = std::sqrt(std::max(0.0, sum2 / full - mean * mean));
  std::printf("noise A = 1: %d full voxels, density factor mean %.4f, std %.4f, range [%.4f, "
              "%.4f]; same seed max diff %.3g, other seed max diff %.3g, occupancy change %.3g, "
              "sigma_s/sigma_a factor mismatch %.3g\n",
    full, mean, sd, lo, hi, repeatDiff, seedDiff, occDiff, ratioDiff);
  if (full < 1000 || !(lo >= 0.0) || !(hi <= 2.0 + 1e-6) || !(sd > 0.1) ||
    !(std::abs(mean - 1.0) < 0.1))
  {
    std::printf("ERROR: the noise's density factor is not in [0, 2] with mean about 1 and a "
                "visible variation\n");
    ok = false;
  }
  if (repeatDiff != 0.0 || !(seedDiff > 0.1) || occDiff != 0.0 || !(ratioDiff < 1e-5))
  {
    std::printf("ERROR: the noise is not repeatable per seed, does not change with the seed, "
                "or changed the occupancy or the albedo\n");
    ok = false;
  }

  // Texture v = 1 + x on a grid covering the scene.
  vtkNew<vtkImageData> tex;
  tex->SetDimensions(11, 3, 3);
  tex->SetOrigin(-0.5, -0.5, -0.5);
  tex->SetSpacing(0.1, 0.5, 0.5);
  vtkNew<vtkFloatArray> v;
  v->SetName("density");
  v->SetNumberOfTuples(tex->GetNumberOfPoints());
  for (vtkIdType p = 0; p < tex->GetNumberOfPoints(); ++p)
  {
    double x[3];
    tex->GetPoint(p, x);
    v->SetValue(p, static_cast<float>(1.0 + x[0]));
  }
  tex->GetPointData()->SetScalars(v);
  auto textured = Run(sphere, 0.0, 0, true, tex);
  auto ignored = Run(sphere, 0.0, 0, false, tex);
  double texErr = 0.0, ignoreErr = 0.0;
  int texFull = 0;
  for (vtkIdType p = 0; p < textured->GetNumberOfPoints(); ++p)
  {
    const double occ = textured->GetPointData()->GetArray("occupancy")->GetComponent(p, 0);
    double x[3];
    textured->GetPoint(p, x);
    const double s = textured->GetPointData()->GetArray("sigma_s")->GetComponent(p, 2);
    ignoreErr = std::max(ignoreErr,
      std::abs(ignored->GetPointData()->GetArray("sigma_s")->GetComponent(p, 2) -
        plain->GetPointData()->GetArray("sigma_s")->GetComponent(p, 2)));
    if (occ == 1.0)
    {
      ++texFull;
      texErr = std::max(texErr, std::abs(s - 2.0 * (1.0 + x[0])));
    }
  }
  std::printf("texture v = 1 + x: %d full voxels, max |sigma_s - 2 (1 + x)| = %.3g; without "
              "UseTexture max change %.3g\n",
    texFull, texErr, ignoreErr);
  if (texFull < 1000 || !(texErr < 1e-4) || ignoreErr != 0.0)
  {
    std::printf("ERROR: the texture does not multiply the density as sampled at the voxel, or "
                "a mesh without UseTexture depends on it\n");
    ok = false;
  }
  return !ok;
}
