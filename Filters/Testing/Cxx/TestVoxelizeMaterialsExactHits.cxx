// Sample lines that run exactly through mesh vertices, along edges and in
// face planes must not break the parity inside test: an axis-aligned cube
// whose faces lie on grid points, voxelized with one line per voxel through
// the points themselves (SamplesPerAxis 1), must give occupancy 0 outside
// the cube (no parity leak along a line beyond it), 1 strictly inside, only
// 0 or 1 on the boundary lines (a line is in or out as a whole), and the
// same result for the mesh with all its triangles reversed. With the default
// 64 lines the total volume must match the cube's within 0.1%.
#include "vtkCellArray.h"
#include "vtkCubeSource.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkReverseSense.h"
#include "vtkTriangleFilter.h"
#include "vtkVoxelizeMaterialsFilter.h"

#include "rsSceneTestUtilities.h"

#include <cmath>
#include <cstdio>

namespace
{
vtkSmartPointer<vtkImageData> Voxelize(vtkPolyData* mesh, int samples)
{
  vtkNew<vtkVoxelizeMaterialsFilter> vox;
  vox->SetInputData(mesh);
  vox->SetDimensions(9, 9, 9); // points every 0.125
  vox->SetBounds(-0.5, 0.5, -0.5, 0.5, -0.5, 0.5);
  vox->SetSamplesPerAxis(samples);
  vox->Update();
  return vox->GetOutput();
}
}

int TestVoxelizeMaterialsExactHits(int, char*[])
{
  bool ok = true;
  vtkNew<vtkCubeSource> cube; // [-0.25, 0.25]^3: faces on grid points
  cube->SetXLength(0.5);
  cube->SetYLength(0.5);
  cube->SetZLength(0.5);
  vtkNew<vtkTriangleFilter> tri;
  tri->SetInputConnection(cube->GetOutputPort());
  vtkNew<vtkReverseSense> reverse;
  reverse->SetInputConnection(tri->GetOutputPort());
  reverse->ReverseCellsOn();
  reverse->ReverseNormalsOn();
  reverse->Update();
  tri->Update();

  auto a = Voxelize(tri->GetOutput(), 1);
  auto b = Voxelize(reverse->GetOutput(), 1);
  if (a->GetNumberOfPoints() != 729 || b->GetNumberOfPoints() != 729)
  {
    std::printf("ERROR: the voxelizer failed on the cube\n");
    return 1;
  }
  int leaks = 0, holes = 0, fractional = 0, differ = 0;
  for (int k = 0; k < 9; ++k)
  {
    for (int j = 0; j < 9; ++j)
    {
      for (int i = 0; i < 9; ++i)
      {
        const double occ = rsscene::Value(a, "occupancy", i, j, k);
        const double rev = rsscene::Value(b, "occupancy", i, j, k);
        const int ijk[3] = { i, j, k };
        bool inside = true, outside = false;
        for (int c : ijk)
        {
          inside = inside && c > 2 && c < 6;
          outside = outside || c < 2 || c > 6; // the whole voxel is outside the cube
        }
        leaks += (outside && occ != 0.0) ? 1 : 0;
        const bool lineOutside = j < 2 || j > 6 || k < 2 || k > 6;
        holes += (inside && occ != 1.0) ? 1 : 0;
        // Lines in a face plane (j or k = 2 or 6) are in or out as a whole.
        if ((j == 2 || j == 6 || k == 2 || k == 6) && !lineOutside && i > 2 && i < 6)
        {
          fractional += (occ != 0.0 && occ != 1.0) ? 1 : 0;
        }
        differ += occ != rev ? 1 : 0;
      }
    }
  }
  std::printf("cube on the grid, 1 line per voxel: %d leaks outside, %d holes inside, %d "
              "fractional boundary lines, %d voxels differ for the reversed mesh\n",
    leaks, holes, fractional, differ);
  if (leaks || holes || fractional || differ)
  {
    std::printf("ERROR: exact vertex, edge or face hits broke the inside test\n");
    ok = false;
  }

  auto fine = Voxelize(tri->GetOutput(), 4);
  double volume = 0.0;
  for (int k = 0; k < 9; ++k)
  {
    for (int j = 0; j < 9; ++j)
    {
      for (int i = 0; i < 9; ++i)
      {
        volume += rsscene::Value(fine, "occupancy", i, j, k) * rsscene::VoxelVolume(fine, i, j, k);
      }
    }
  }
  std::printf("cube on the grid, 64 lines per voxel: volume %.6f (exact 0.125)\n", volume);
  if (!(std::abs(volume - 0.125) < 0.125e-3))
  {
    std::printf("ERROR: the cube's volume is off by more than 0.1%%\n");
    ok = false;
  }
  return !ok;
}
