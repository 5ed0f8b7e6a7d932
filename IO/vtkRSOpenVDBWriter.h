/**
 * @class   vtkRSOpenVDBWriter
 * @brief   Writes the point arrays of a vtkImageData as grids of an OpenVDB (.vdb) file.
 *
 * vtkRSOpenVDBWriter saves every point array of a 3D image (or only
 * ArrayNames when set) as one grid named after the array: 1-component arrays
 * (sigma_s of grey materials, n, density, ...) as float grids, 3-component
 * arrays (Irradiance, DirectIrradiance, ScatteredIrradiance, sigma_s, sigma_a,
 * ...) as vec3s grids; any numeric type is converted to float. Arrays with
 * another number of components are skipped with a warning.
 *
 * Transform: VDB voxel (i,j,k) is the image point of structured index (i,j,k)
 * (the extent indices), so voxel centres are the points: a uniform spacing
 * gives a uniform scale map, a non-uniform one an axis-aligned scale map, plus
 * the translation that puts index (0,0,0) at the image's origin.
 * vtkRSOpenVDBReader reads such a file back onto the same points.
 *
 * Sparseness: values within Tolerance of 0 (every component, for vectors;
 * NaN also compares equal) are left inactive, with background 0; reading them
 * back gives 0. Tolerance 0 (the default) drops only exact zeros.
 *
 * Bad input (no input, not a 3D image, a non-identity direction matrix, no
 * array to write, no FileName) or an OpenVDB failure gives a vtkErrorMacro
 * message and no file. The input is never modified.
 *
 * @sa vtkRSOpenVDBReader
 */
#ifndef vtkRSOpenVDBWriter_h
#define vtkRSOpenVDBWriter_h

#include "vtkRefractiveScatteringIOOpenVDBModule.h" // for export macro
#include "vtkWriter.h"

#include <string> // for std::string
#include <vector> // for std::vector

class vtkImageData;

class VTKREFRACTIVESCATTERINGIOOPENVDB_EXPORT vtkRSOpenVDBWriter : public vtkWriter
{
public:
  static vtkRSOpenVDBWriter* New();
  vtkTypeMacro(vtkRSOpenVDBWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The .vdb file to write. Default: none.
   */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /**
   * Values within this tolerance of 0 stay inactive (background 0), >= 0.
   * Default: 0.
   */
  vtkSetClampMacro(Tolerance, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Tolerance, double);
  ///@}

  ///@{
  /**
   * The point arrays to write; none = every point array with 1 or 3
   * components. Default: none.
   */
  void AddArrayName(const char* name);
  void ClearArrayNames();
  ///@}

  /** The input image. */
  vtkImageData* GetInput();

  /** Whether the last Write() produced a file. */
  vtkGetMacro(Succeeded, bool);

protected:
  vtkRSOpenVDBWriter();
  ~vtkRSOpenVDBWriter() override;

  void WriteData() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;

  char* FileName = nullptr;            // the .vdb file
  double Tolerance = 0.0;              // inactive below this magnitude
  std::vector<std::string> ArrayNames; // arrays to write (empty = all)
  bool Succeeded = false;              // last Write() wrote a file

private:
  vtkRSOpenVDBWriter(const vtkRSOpenVDBWriter&) = delete;
  void operator=(const vtkRSOpenVDBWriter&) = delete;
};

#endif
