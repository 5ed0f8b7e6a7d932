/**
 * @class   vtkRSFilterOutputs
 * @brief   Writes vtkRefractiveScatteringFilter's two outputs from the passes' results.
 *
 * WriteVolume() fills port 0: the input's geometry and arrays, the
 * irradiance arrays, the statistics in field data and the scene record.
 * WriteImage() fills port 1 from the view pass. Internal to the Filters
 * module (not wrapped).
 *
 * @sa vtkRefractiveScatteringFilter, vtkRSSceneRecord
 */
#ifndef vtkRSFilterOutputs_h
#define vtkRSFilterOutputs_h

#include "rsLightTransport.h" // for rs::TransportResult, rs::ViewResult

#include <vector> // for std::vector

class vtkImageData;
class vtkRSSceneRecord;

class vtkRSFilterOutputs
{
public:
  /**
   * Port 0: `input`'s structure and arrays plus Irradiance (`irradiance`,
   * direct + scattered), DirectIrradiance and ScatteredIrradiance of
   * `result`; the input's field data plus the light pass's statistics,
   * IrradianceReused (`reused`), ViewSeconds of `view`, the informational
   * Lights table and Device name, and `record`. The input's time step is
   * passed on.
   */
  static void WriteVolume(vtkImageData* input, const rs::TransportResult& result,
    const std::vector<float>& irradiance, bool reused, const rs::ViewResult& view,
    const vtkRSSceneRecord* record, vtkImageData* output);

  /**
   * Port 1: the view pass's `view` through `camera` as Radiance,
   * Transmittance and Color (tone mapped with `exposure`) point arrays and
   * the view's statistics in field data.
   */
  static void WriteImage(const rs::ViewResult& view, const rs::Camera& camera, double exposure,
    bool reused, vtkImageData* image);
};

#endif
