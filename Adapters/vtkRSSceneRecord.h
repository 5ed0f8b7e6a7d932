/**
 * @class   vtkRSSceneRecord
 * @brief   The scene that vtkRefractiveScatteringFilter hands to the render-view representation.
 *
 * What a renderer needs to redo the view pass from the filter's port 0
 * alone: the lights (the environment's lights included), the ground plane
 * (origin, normal) and its deposit map, the names of the material arrays
 * (as pairs of the field's key in rs::MaterialFields and the array's name, so
 * that a field added later leaves older records readable: a key the record
 * lacks means no array),
 * the ray-equation settings (StepSize, GradientSmoothing) and the
 * environment map's source. Write() stores it in a field data as ONE array,
 * GetArrayName() ("RefractiveScatteringScene"): unsigned chars holding a tag,
 * GetVersion() and the fields in a fixed order. Read() takes it back, or
 * refuses with a message (GetLastError()) when the array is missing, is not
 * a scene record, was written by another version of this layout, or is
 * truncated; a data set with only the loose arrays that older versions wrote
 * (Lights, GroundPlaneMap, ...) is refused as such, never read by position.
 *
 * The environment map is recorded by reference: its file name, the
 * FNV-1a 64-bit hash of the file's bytes, and EnvironmentScale/Up/Right. The
 * image itself is not copied: a saved .vti would otherwise carry a copy of
 * a (possibly large, HDR) panorama in every time step and every file, while
 * the file it came from is already on disk next to the state. The reader
 * re-reads the file and compares the hash (VerifyEnvironmentFile()), and
 * refuses with a clear message when the file is gone or its content changed,
 * rather than drawing a background that does not match the lighting baked
 * into the irradiance. An environment given on the filter's second input (a
 * pipeline image, no file) is recorded as such: the representation then
 * draws a black background.
 *
 * @sa vtkRSMaterialArrays, vtkRefractiveScatteringFilter,
 * vtkRefractiveScatteringViewMapper
 */
#ifndef vtkRSSceneRecord_h
#define vtkRSSceneRecord_h

#include "vtkObject.h"
#include "vtkRefractiveScatteringAdaptersModule.h" // for export macro
#include "vtkSmartPointer.h"                       // for ReadImageFile()

#include "rsScene.h" // for rs::Light
#include "rsView.h"  // for rs::GroundPlane, rs::PlaneIrradiance, rs::EnvironmentMap

#include <cstdint> // for std::uint64_t
#include <string>  // for std::string
#include <vector>  // for std::vector

class vtkFieldData;
class vtkImageData;

class VTKREFRACTIVESCATTERINGADAPTERS_EXPORT vtkRSSceneRecord : public vtkObject
{
public:
  static vtkRSSceneRecord* New();
  vtkTypeMacro(vtkRSSceneRecord, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** Where the environment map came from. */
  enum EnvironmentSource
  {
    NO_ENVIRONMENT = 0,      //!< black background
    ENVIRONMENT_FILE = 1,    //!< EnvironmentFileName, checked with EnvironmentHash
    ENVIRONMENT_PIPELINE = 2 //!< the filter's second input: not available to a reader
  };

  /** The scene's fields. */
  struct Scene
  {
    std::vector<rs::Light> Lights;
    bool HavePlane = false;
    rs::GroundPlane Plane;        // origin and normal; the shading is the renderer's
    rs::PlaneIrradiance PlaneMap; // the deposits on the plane
    // The array read per material field (rs::MaterialFields); empty: none (n = 1).
    rs::MaterialArrayNames MaterialArrays{ { "sigma_s", "sigma_a", "" } };
    double StepSize = 0.5;
    double GradientSmoothing = 0.0;
    int Environment = NO_ENVIRONMENT;
    std::string EnvironmentFileName;
    std::uint64_t EnvironmentHash = 0;
    double EnvironmentScale = 1.0;
    glm::dvec3 EnvironmentUp{ 0.0, 1.0, 0.0 };
    glm::dvec3 EnvironmentRight{ 1.0, 0.0, 0.0 };
  };

  /** The name of the field-data array holding the record. */
  static const char* GetArrayName();

  /** The layout version written by Write() and the only one Read() accepts. */
  static int GetVersion();

  ///@{
  /** The scene written or read. */
  Scene& GetScene() { return this->Data; }
  const Scene& GetScene() const { return this->Data; }
  ///@}

  /** Adds (or replaces) the record array in `fd`. */
  void Write(vtkFieldData* fd) const;

  /**
   * Reads the record from `fd`. Returns false with GetLastError() set, and
   * the scene reset, when there is no valid record of this version.
   */
  bool Read(vtkFieldData* fd);

  /** Why the last Read() failed; empty after a success. */
  const std::string& GetLastError() const { return this->LastError; }

  /** The FNV-1a 64-bit hash of a file's bytes; false when it cannot be read. */
  static bool HashFile(const std::string& fileName, std::uint64_t& hash);

  /**
   * Reads the environment recorded as ENVIRONMENT_FILE into `env` (radiance scaled by
   * EnvironmentScale, axes Up and Right) after checking that the file still
   * hashes to EnvironmentHash. Returns false with `error` set otherwise.
   */
  bool ReadEnvironment(rs::EnvironmentMap& env, std::string& error) const;

  /**
   * Converts an equirectangular image (point scalars with 1, 3 or 4
   * components) to radiance: float pixels are radiance, integer pixels are
   * sRGB decoded to [0, 1]; both are multiplied by `scale`.
   */
  static bool EnvironmentFromImage(
    vtkImageData* image, double scale, rs::EnvironmentMap& env, std::string& error);

  /** Reads an image file with VTK's image readers; null with `error` set on failure. */
  static vtkSmartPointer<vtkImageData> ReadImageFile(
    const std::string& fileName, std::string& error);

protected:
  vtkRSSceneRecord();
  ~vtkRSSceneRecord() override;

  Scene Data;            // the scene written or read
  std::string LastError; // why the last Read() failed

private:
  vtkRSSceneRecord(const vtkRSSceneRecord&) = delete;
  void operator=(const vtkRSSceneRecord&) = delete;
};

#endif
