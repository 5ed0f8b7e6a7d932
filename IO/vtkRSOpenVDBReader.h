/**
 * @class   vtkRSOpenVDBReader
 * @brief   Reads float and vec3 grids of an OpenVDB (.vdb) file into a dense vtkImageData.
 *
 * vtkRSOpenVDBReader lists the grids of a .vdb file (GetNumberOfGridArrays,
 * GetGridArrayName; float, double, vec3s and vec3d grids are supported, other
 * types are listed by the scan but skipped) and converts the enabled ones into
 * point arrays of one dense image (float, 1 or 3 components, named after the
 * grids).
 *
 * The lattice: the first enabled grid (in file order) is the reference. If its
 * transform is a positive axis-aligned scale plus translation, VDB voxel
 * centres are the VTK points: the image covers the union of the enabled grids'
 * active voxel bounding boxes, Origin = world position of its first voxel and
 * Spacing = the voxel size; grids with the same voxel size and an integer index
 * offset are copied exactly, others are sampled trilinearly at the points'
 * world positions. Rotated, sheared or mirrored (any other affine) transforms
 * are resampled trilinearly onto an axis-aligned lattice covering the world
 * bounding box of the active region, with the smallest voxel edge as spacing.
 * Frustum (non-linear) transforms are rejected with an error. Dimensions
 * (points per axis) and Bounds (with UseBounds) request another lattice,
 * sampled trilinearly. Inactive voxels read the grid's background value.
 *
 * Voxel budget: the image never has more than MaxVoxels points. When the
 * native lattice of a sparse file is larger, it is coarsened by the smallest
 * integer stride s that fits (CoarsenToBudget, on by default): each point then
 * holds the average of the s^3 voxels of its cell (a box filter computed from
 * the active voxels and tiles only, so total density is preserved and no dense
 * array of the fine lattice is ever allocated); with CoarsenToBudget off it is
 * an error. Explicit Dimensions above the budget are an error.
 *
 * Material (GenerateMaterial, on by default): the arrays sigma_s, sigma_a (RGB)
 * and n that vtkRefractiveScatteringFilter reads. When UseMaterialGrids is on
 * and the file has grids named sigma_s and sigma_a (float or vec3), they are
 * read as they are (and n where a grid of that name exists, else n = 1).
 * Otherwise the grid named DensityGrid is mapped: sigma_t = ExtinctionScale x
 * max(density, 0), sigma_s = Albedo x sigma_t, sigma_a = (1 - Albedo) x sigma_t
 * and n = 1 + (RefractiveIndex - 1) x clamp(density, 0, 1). Without such a grid
 * no material arrays are made (a warning).
 *
 * Robustness: the file structure (magic number, format version 220 to 224,
 * header, metadata and every grid's offsets against the file size) is checked
 * before libopenvdb reads anything; OpenVDB exceptions, std::bad_alloc and
 * other exceptions become errors. Any error gives a vtkErrorMacro message and
 * an empty output. Files written as a stream (without grid offsets) are not
 * supported.
 *
 * @sa vtkRSOpenVDBWriter vtkRefractiveScatteringFilter
 */
#ifndef vtkRSOpenVDBReader_h
#define vtkRSOpenVDBReader_h

#include "vtkImageAlgorithm.h"
#include "vtkRefractiveScatteringIOOpenVDBModule.h" // for export macro

#include <memory> // for std::unique_ptr

class vtkDataArraySelection;

class VTKREFRACTIVESCATTERINGIOOPENVDB_EXPORT vtkRSOpenVDBReader : public vtkImageAlgorithm
{
public:
  static vtkRSOpenVDBReader* New();
  vtkTypeMacro(vtkRSOpenVDBReader, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The .vdb file to read. Default: none.
   */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  /**
   * 1 when the file exists and passes the structural check of its header,
   * metadata and grid offsets, else 0.
   */
  int CanReadFile(const char* fileName);

  ///@{
  /**
   * The grids of the file (supported types only, after RequestInformation) and
   * whether each is read. Default: all enabled.
   */
  vtkDataArraySelection* GetGridSelection() { return this->GridSelection; }
  int GetNumberOfGridArrays();
  const char* GetGridArrayName(int index);
  int GetGridArrayStatus(const char* name);
  void SetGridArrayStatus(const char* name, int status);
  ///@}

  ///@{
  /**
   * The most points the output image may have. Default: 16777216 (256^3).
   */
  vtkSetClampMacro(MaxVoxels, vtkIdType, 1, VTK_ID_MAX);
  vtkGetMacro(MaxVoxels, vtkIdType);
  ///@}

  ///@{
  /**
   * Whether a native lattice above MaxVoxels is coarsened by an integer stride
   * (box-filter averages) rather than rejected with an error. Default: on.
   */
  vtkSetMacro(CoarsenToBudget, bool);
  vtkGetMacro(CoarsenToBudget, bool);
  vtkBooleanMacro(CoarsenToBudget, bool);
  ///@}

  ///@{
  /**
   * Points per axis of a resampled lattice; 0 on any axis = the native
   * resolution. Default: 0 0 0.
   */
  vtkSetVector3Macro(Dimensions, int);
  vtkGetVector3Macro(Dimensions, int);
  ///@}

  ///@{
  /**
   * Sample the world box Bounds (xmin, xmax, ymin, ymax, zmin, zmax) instead of
   * the active region. Default: off, bounds 0 1 0 1 0 1.
   */
  vtkSetMacro(UseBounds, bool);
  vtkGetMacro(UseBounds, bool);
  vtkBooleanMacro(UseBounds, bool);
  vtkSetVector6Macro(Bounds, double);
  vtkGetVector6Macro(Bounds, double);
  ///@}

  ///@{
  /**
   * Whether to add the material arrays sigma_s, sigma_a and n. Default: on.
   */
  vtkSetMacro(GenerateMaterial, bool);
  vtkGetMacro(GenerateMaterial, bool);
  vtkBooleanMacro(GenerateMaterial, bool);
  ///@}

  ///@{
  /**
   * Whether grids named sigma_s, sigma_a (and n) are read as the material when
   * present, in place of the density mapping. Default: on.
   */
  vtkSetMacro(UseMaterialGrids, bool);
  vtkGetMacro(UseMaterialGrids, bool);
  vtkBooleanMacro(UseMaterialGrids, bool);
  ///@}

  ///@{
  /**
   * The grid mapped to extinction. Default: "density".
   */
  vtkSetStringMacro(DensityGrid);
  vtkGetStringMacro(DensityGrid);
  ///@}

  ///@{
  /**
   * Extinction coefficient per unit density, per world unit of length.
   * Default: 1.
   */
  vtkSetClampMacro(ExtinctionScale, double, 0.0, 1e30);
  vtkGetMacro(ExtinctionScale, double);
  ///@}

  ///@{
  /**
   * Single-scattering albedo per RGB channel, each in [0, 1]. Default: 0.9 0.9 0.9.
   */
  vtkSetVector3Macro(Albedo, double);
  vtkGetVector3Macro(Albedo, double);
  ///@}

  ///@{
  /**
   * Refractive index reached at density 1 (n grows linearly from 1 at density
   * 0), in [1, 10]. Default: 1.
   */
  vtkSetClampMacro(RefractiveIndex, double, 1.0, 10.0);
  vtkGetMacro(RefractiveIndex, double);
  ///@}

  ///@{
  /**
   * After an update: the coarsening stride used (1 = native resolution) and
   * whether the grids were resampled trilinearly.
   */
  vtkGetMacro(Stride, int);
  vtkGetMacro(Resampled, bool);
  ///@}

  vtkMTimeType GetMTime() override;

protected:
  vtkRSOpenVDBReader();
  ~vtkRSOpenVDBReader() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;                // the .vdb file
  vtkDataArraySelection* GridSelection;    // grids to read
  vtkIdType MaxVoxels = 256 * 256 * 256;   // point budget
  bool CoarsenToBudget = true;             // coarsen above the budget
  int Dimensions[3] = { 0, 0, 0 };         // requested points per axis
  bool UseBounds = false;                  // sample Bounds
  double Bounds[6] = { 0, 1, 0, 1, 0, 1 }; // requested world box
  bool GenerateMaterial = true;            // add sigma_s, sigma_a, n
  bool UseMaterialGrids = true;            // read sigma_s/sigma_a/n grids
  char* DensityGrid = nullptr;             // grid mapped to extinction
  double ExtinctionScale = 1.0;            // sigma_t per unit density
  double Albedo[3] = { 0.9, 0.9, 0.9 };    // sigma_s / sigma_t
  double RefractiveIndex = 1.0;            // n at density 1
  int Stride = 1;                          // last coarsening stride
  bool Resampled = false;                  // last update resampled

private:
  vtkRSOpenVDBReader(const vtkRSOpenVDBReader&) = delete;
  void operator=(const vtkRSOpenVDBReader&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Impl;
};

#endif
