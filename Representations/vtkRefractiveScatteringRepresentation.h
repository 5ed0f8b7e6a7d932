/**
 * @class   vtkRefractiveScatteringRepresentation
 * @brief   Render-view representation that redoes the view pass with the view's camera.
 *
 * vtkRefractiveScatteringRepresentation shows output port 0 of the
 * Refractive Scattering filter (the irradiance volume with its material
 * arrays and its scene record, vtkRSSceneRecord) in ParaView's render
 * view as the picture the paper's view pass makes of it: in every render
 * the vtkRefractiveScatteringViewMapper marches camera rays with the view's
 * live camera at the viewport's size (scaled by ImageScale, or by
 * InteractiveImageScale while the user drags the camera: it follows the
 * view's interactor style's Start/EndInteractionEvent) and draws the
 * image over the viewport. Orbiting the camera reruns only the view pass;
 * the irradiance is computed upstream by the filter, which reruns only when
 * lights or material change.
 *
 * The plugin registers it for vtkImageData (the UniformGridRepresentation
 * proxy) as the representation type "Refractive Scattering". It reports the
 * volume's bounds so that Reset Camera frames it.
 *
 * @sa vtkRefractiveScatteringViewMapper vtkRefractiveScatteringFilter
 */
#ifndef vtkRefractiveScatteringRepresentation_h
#define vtkRefractiveScatteringRepresentation_h

#include "vtkPVDataRepresentation.h"
#include "vtkRefractiveScatteringRepresentationsModule.h" // for export macro

#include "vtkSmartPointer.h" // for vtkSmartPointer
#include "vtkWeakPointer.h"  // for vtkWeakPointer

class vtkActor2D;
class vtkImageData;
class vtkRefractiveScatteringViewMapper;

class VTKREFRACTIVESCATTERINGREPRESENTATIONS_EXPORT vtkRefractiveScatteringRepresentation
  : public vtkPVDataRepresentation
{
public:
  static vtkRefractiveScatteringRepresentation* New();
  vtkTypeMacro(vtkRefractiveScatteringRepresentation, vtkPVDataRepresentation);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  int ProcessViewRequest(vtkInformationRequestKey* request_type, vtkInformation* inInfo,
    vtkInformation* outInfo) override;

  void SetVisibility(bool val) override;

  ///@{
  /** Forwarded to the mapper (see vtkRefractiveScatteringViewMapper for the meaning and defaults).
   */
  void SetImageScale(double scale);
  void SetInteractiveImageScale(double scale);
  void SetSamplesPerPixel(int samples);
  void SetProgressiveSamples(int samples);
  void SetAutoExposure(bool on);
  void SetExposure(double exposure);
  void SetGroundPlaneAlbedo(double r, double g, double b);
  void SetCheckerboard(bool on);
  void SetCheckerSize(double size);
  void SetDevice(const char* device);
  ///@}

  ///@{
  /**
   * Diagnostics of the mapper (information-only properties in ParaView):
   * view passes run, frames that only tone-mapped the last image again, size
   * of the last image, its view-kernel seconds, the samples per pixel of the
   * image shown and whether a further render would add samples (progressive).
   */
  int GetNumberOfViewPasses();
  int GetNumberOfToneMaps();
  int GetAccumulatedSamples();
  int GetProgressivePending();
  int* GetLastImageSize() VTK_SIZEHINT(2);
  double GetLastViewSeconds();
  ///@}

  /** The mapper that runs the view pass. */
  vtkRefractiveScatteringViewMapper* GetMapper();

protected:
  vtkRefractiveScatteringRepresentation();
  ~vtkRefractiveScatteringRepresentation() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  bool AddToView(vtkView* view) override;
  bool RemoveFromView(vtkView* view) override;

  vtkSmartPointer<vtkImageData> Cache;                       // the data delivered to the view
  vtkSmartPointer<vtkRefractiveScatteringViewMapper> Mapper; // runs the view pass
  vtkSmartPointer<vtkActor2D> Actor;                         // draws its image
  vtkWeakPointer<vtkObject> Style;                           // the view's interactor style observed
  unsigned long StyleObservers[2] = { 0, 0 };                // its Start/EndInteractionEvent tags
  double DataBounds[6];                                      // for Reset Camera

private:
  /** Follows the view's current interactor style's camera drags. */
  void WatchInteraction(vtkView* view);
  void UnwatchInteraction();

  vtkRefractiveScatteringRepresentation(const vtkRefractiveScatteringRepresentation&) = delete;
  void operator=(const vtkRefractiveScatteringRepresentation&) = delete;
};

#endif
