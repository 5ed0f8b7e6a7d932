/**
 * @class   vtkRSMaterialArrays
 * @brief   Reads the material arrays of a vtkImageData into the core's rs::MaterialVolume.
 *
 * The one reader of material arrays for every filter and mapper of the
 * plugin (as vtkmlib's converters are for the vtkm filters). Read() takes the
 * names of the scattering (sigma_s), absorption (sigma_a) and optional
 * refractive-index (n) arrays and copies them into float vectors owned by
 * this object: sigma_s and sigma_a as 3 floats per point (RGB; a
 * 1-component array fills all three channels), n as 1 float per point.
 * Arrays of any numeric type are accepted; point data is preferred, and a
 * cell array is averaged to the points (each point the mean of the cells
 * that share it, rs::CellsToPoints). GetMaterial() returns the volume: the
 * grid (the image's first point, spacing and dimensions) and pointers into
 * this object's vectors, valid until the next Read().
 *
 * A refractive-index array that is named but absent means n = 1 everywhere
 * (GetHasIndex() is false); a missing scattering or absorption array, a
 * non-numeric array, a wrong number of components or tuples is an error:
 * Read() returns false and GetLastError() says what is wrong and which
 * arrays the image holds. Read() never modifies the image.
 *
 * ReadPointArray() is the same reader for one array (the representation
 * reads the Irradiance with it).
 *
 * @warning The values are not validated here (finite, non-negative, n >= 1):
 * rs::ValidateMaterial does that on the volume.
 *
 * @sa vtkRSSceneRecord
 */
#ifndef vtkRSMaterialArrays_h
#define vtkRSMaterialArrays_h

#include "vtkObject.h"
#include "vtkRefractiveScatteringAdaptersModule.h" // for export macro

#include "rsScene.h" // for rs::MaterialVolume, rs::Grid

#include <string> // for std::string
#include <vector> // for std::vector

class vtkImageData;

class VTKREFRACTIVESCATTERINGADAPTERS_EXPORT vtkRSMaterialArrays : public vtkObject
{
public:
  static vtkRSMaterialArrays* New();
  vtkTypeMacro(vtkRSMaterialArrays, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Reads the arrays `scattering` and `absorption` (required) and `index`
   * (null or empty: none; absent from the image: n = 1) from `image`.
   * Returns false, with GetLastError() set and the material cleared, when
   * the image is not a 3D grid or an array is missing or unsuitable.
   */
  bool Read(vtkImageData* image, const char* scattering, const char* absorption, const char* index);

  /** Why the last Read() failed; empty after a success. */
  const std::string& GetLastError() const { return this->LastError; }

  /** Whether the last Read() found the refractive-index array. */
  bool GetHasIndex() const { return this->HasIndex; }

  /** The volume read last: its grid and pointers into this object's vectors. */
  rs::MaterialVolume GetMaterial() const;

  ///@{
  /** The vectors read last (3, 3 and 1 floats per point; Index empty without n). */
  const std::vector<float>& GetScattering() const { return this->SigmaS; }
  const std::vector<float>& GetAbsorption() const { return this->SigmaA; }
  const std::vector<float>& GetIndex() const { return this->Index; }
  ///@}

  /**
   * Reads the array `name` of `image` (point data, else cell data averaged to
   * the points) as `comps` floats per point (comps 3: 3 or 1 components;
   * comps 1: 1 component). `role` names the array in error messages (e.g.
   * "Scattering (sigma_s)"). Returns false with `error` set when the array is
   * missing or unsuitable; `missing`, when given, tells whether it is absent.
   */
  static bool ReadPointArray(vtkImageData* image, const char* name, const char* role, int comps,
    std::vector<float>& out, std::string& error, bool* missing = nullptr);

  /** The grid of `image`'s points: first point of the extent, spacing, dimensions. */
  static rs::Grid GridOf(vtkImageData* image);

  /** The names of the point and cell arrays of `image`, quoted, for error messages. */
  static std::string ArrayNames(vtkImageData* image);

protected:
  vtkRSMaterialArrays();
  ~vtkRSMaterialArrays() override;

  rs::Grid Grid;             // grid of the last Read()
  std::vector<float> SigmaS; // 3 floats per point
  std::vector<float> SigmaA; // 3 floats per point
  std::vector<float> Index;  // 1 float per point, empty without n
  bool HasIndex = false;     // the index array was found
  std::string LastError;     // why the last Read() failed

private:
  vtkRSMaterialArrays(const vtkRSMaterialArrays&) = delete;
  void operator=(const vtkRSMaterialArrays&) = delete;
};

#endif
