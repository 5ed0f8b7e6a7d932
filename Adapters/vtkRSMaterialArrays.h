/**
 * @class   vtkRSMaterialArrays
 * @brief   Reads the material arrays of a vtkImageData into the core's rs::MaterialVolume.
 *
 * The one reader of material arrays for every filter and mapper of the
 * plugin (as vtkmlib's converters are for the vtkm filters). Read() takes an
 * array name per material field (rs::MaterialFields: sigma_s, sigma_a, n) and
 * copies each array into a float vector owned by this object, with the
 * field's number of floats per point (sigma_s and sigma_a 3, RGB, where a
 * 1-component array fills all three channels; n 1). Arrays of any numeric
 * type are accepted; point data is preferred, and a cell array is averaged to
 * the points (each point the mean of the cells that share it,
 * rs::CellsToPoints). GetMaterial() returns the volume: the grid (the image's
 * first point, spacing and dimensions) and pointers into this object's
 * vectors, valid until the next Read().
 *
 * An optional field (n) whose array is unnamed, or named but absent, leaves
 * its pointer null (n = 1; GetHasField() is false); a required field (sigma_s,
 * sigma_a) that is unnamed or absent, a non-numeric array, a wrong number of
 * components or tuples is an error: Read() returns false and GetLastError()
 * says what is wrong and which arrays the image holds. Read() never modifies
 * the image.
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

#include <array>  // for std::array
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
   * Reads the array names[f] of every material field f (rs::MaterialField)
   * from `image`. Returns false, with GetLastError() set and the material
   * cleared, when the image is not a 3D grid or a required array is unnamed,
   * missing or unsuitable (an optional one: when present and unsuitable).
   */
  bool Read(vtkImageData* image, const rs::MaterialArrayNames& names);

  /** Why the last Read() failed; empty after a success. */
  const std::string& GetLastError() const { return this->LastError; }

  /** Whether the last Read() found the array of field `f`. */
  bool GetHasField(rs::MaterialField f) const { return !this->Found[Slot(f)].empty(); }

  /** The names of the arrays the last Read() found; empty for a field without one. */
  const rs::MaterialArrayNames& GetFoundNames() const { return this->Found; }

  /** The volume read last: its grid and pointers into this object's vectors. */
  rs::MaterialVolume GetMaterial() const;

  /** The values of field `f` read last (its components per point; empty without it). */
  const std::vector<float>& GetValues(rs::MaterialField f) const { return this->Values[Slot(f)]; }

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

  static int Slot(rs::MaterialField f) { return static_cast<int>(f); }
  void Clear();

  rs::Grid Grid;                                                 // grid of the last Read()
  std::array<std::vector<float>, rs::MaterialFieldCount> Values; // per field, its floats per point
  rs::MaterialArrayNames Found; // the array read per field; empty: none
  std::string LastError;        // why the last Read() failed

private:
  vtkRSMaterialArrays(const vtkRSMaterialArrays&) = delete;
  void operator=(const vtkRSMaterialArrays&) = delete;
};

#endif
