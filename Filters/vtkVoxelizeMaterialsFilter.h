/**
 * @class   vtkVoxelizeMaterialsFilter
 * @brief   Voxelizes closed surface meshes and their materials into a material volume.
 *
 * vtkVoxelizeMaterialsFilter takes one or more closed vtkPolyData meshes
 * (repeatable input port 0), each with its material in field data as set by
 * vtkAssignMaterialFilter ("sigma_s", "sigma_a" 3 or 1 components, "n",
 * "density_noise", "density_texture"; missing arrays take that filter's
 * defaults: sigma_s = 1, sigma_a = 0.1, n = 1, no noise, no texture), and
 * produces a vtkImageData of Dimensions points over Bounds (the union of the
 * inputs' bounds grown by Margin on each side when Bounds is empty, i.e.
 * min > max on any axis, the default) with float point arrays:
 *  - "occupancy": the fraction of the point's voxel (its dual cell clipped to
 *    the bounds) inside the meshes, from SamplesPerAxis^3 sample lines per
 *    voxel parallel to x, each intersected exactly with the meshes (a rank-1
 *    lattice across the voxel, see rsVoxelize.h);
 *  - "sigma_s", "sigma_a" (RGB): the average over the voxel's line length of
 *    the material's coefficients times its density factor (0 outside), i.e.
 *    already weighted by the occupancy, as vtkRefractiveScatteringFilter
 *    reads them;
 *  - "n": 1 + the average over the line length of (n - 1): the occupancy-weighted
 *    mix of the materials' indices and vacuum.
 *
 * Nesting and overlap: a sample inside several meshes takes the material of
 * the one with the smallest enclosed volume (ties: the later input), so an
 * object inside another keeps its own material and the smaller of two
 * overlapping meshes wins in their intersection.
 *
 * Heterogeneous density: per mesh, fractal noise (density_noise) and/or the
 * volumetric texture, a vtkImageData on the optional input port 1 whose point
 * array TextureArrayName (default: its active scalars, else its first point
 * array; 1 component, or the first) is sampled trilinearly in world
 * coordinates (clamped to its edge values outside its bounds).
 *
 * Meshes are cleaned (coincident points merged within 1e-6 of the input's
 * diagonal, degenerate cells dropped) and triangulated first; lines and
 * vertices are ignored.
 *
 * @warning A mesh that is not a closed, consistently oriented 2-manifold
 * (open edges, edges shared by more than two triangles), a missing texture,
 * invalid material values or bounds give an error and an empty output. The
 * inputs are never modified.
 *
 * @sa vtkAssignMaterialFilter vtkRefractiveScatteringFilter
 */
#ifndef vtkVoxelizeMaterialsFilter_h
#define vtkVoxelizeMaterialsFilter_h

#include "vtkImageAlgorithm.h"
#include "vtkRefractiveScatteringFiltersModule.h" // for export macro

class VTKREFRACTIVESCATTERINGFILTERS_EXPORT vtkVoxelizeMaterialsFilter : public vtkImageAlgorithm
{
public:
  static vtkVoxelizeMaterialsFilter* New();
  vtkTypeMacro(vtkVoxelizeMaterialsFilter, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** Points of the output grid along x, y, z (each in [2, 2048]). Default: 64, 64, 64. */
  vtkSetVector3Macro(Dimensions, int);
  vtkGetVector3Macro(Dimensions, int);
  ///@}

  ///@{
  /**
   * Bounds (xmin, xmax, ymin, ymax, zmin, zmax) of the output's points.
   * Default: (0, -1, 0, -1, 0, -1), empty, meaning the union of the inputs'
   * bounds grown by Margin.
   */
  vtkSetVector6Macro(Bounds, double);
  vtkGetVector6Macro(Bounds, double);
  ///@}

  ///@{
  /**
   * With automatic bounds, each side is moved out by Margin times the
   * largest extent of the inputs' bounds. Default: 0.05.
   */
  vtkSetClampMacro(Margin, double, 0.0, 10.0);
  vtkGetMacro(Margin, double);
  ///@}

  ///@{
  /**
   * Supersampling S: S^3 sample lines parallel to x per voxel, each
   * intersected exactly with the meshes. Default: 4 (64 lines). 1 samples
   * the line through each voxel's centre only (exact along x, binary across).
   */
  vtkSetClampMacro(SamplesPerAxis, int, 1, 16);
  vtkGetMacro(SamplesPerAxis, int);
  ///@}

  ///@{
  /**
   * Point array of the texture (input port 1) that multiplies the density.
   * Default: empty (the texture's active scalars, else its first point array).
   */
  vtkSetStringMacro(TextureArrayName);
  vtkGetStringMacro(TextureArrayName);
  ///@}

  /** Connects the volumetric texture (port 1). */
  void SetTextureConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }

protected:
  vtkVoxelizeMaterialsFilter();
  ~vtkVoxelizeMaterialsFilter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Dimensions[3];      // output points per axis
  double Bounds[6];       // output bounds; empty = automatic
  double Margin;          // automatic bounds' margin
  int SamplesPerAxis;     // S
  char* TextureArrayName; // texture array

private:
  vtkVoxelizeMaterialsFilter(const vtkVoxelizeMaterialsFilter&) = delete;
  void operator=(const vtkVoxelizeMaterialsFilter&) = delete;
};

#endif
