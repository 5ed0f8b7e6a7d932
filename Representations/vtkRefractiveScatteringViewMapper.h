/**
 * @class   vtkRefractiveScatteringViewMapper
 * @brief   Draws the view pass of an irradiance volume with the renderer's live camera.
 *
 * vtkRefractiveScatteringViewMapper is a 2D mapper for a vtkActor2D. Its
 * input is output port 0 of vtkRefractiveScatteringFilter: a vtkImageData
 * with the material arrays (sigma_s, sigma_a and optionally n; point data,
 * or cell data averaged to the points as the filter does), the Irradiance
 * point array and the filter's scene record (vtkRSSceneRecord, the field
 * array RefractiveScatteringScene): the lights, the ground plane and its
 * deposit map, the names of the material arrays, the ray-equation settings
 * the irradiance was computed with and the environment map's file.
 *
 * In each overlay render it takes the renderer's active camera and the
 * viewport's size in pixels, and when any of them (or the input, or a
 * setting below) changed since the last frame it reruns only the view pass
 * (rs::LightTransport::Render, paper Sec. III-D): camera rays march through
 * the medium with the eikonal ray equation and integrate the in-scattered
 * irradiance. The irradiance volume is never recomputed here; the volume
 * prepared on the OpenCL device (smoothed n, its gradient, occupancy) is
 * reused as long as the input's material is the same. The RGB image, tone
 * mapped as the filter's Color array, is drawn as a textured quad filling
 * the viewport in the opaque pass, without depth: props drawn after it
 * (vtkRefractiveScatteringRepresentation puts its actor first) cover it.
 *
 * The image is computed at ImageScale times the viewport size, or at
 * InteractiveImageScale while Interacting is set (ParaView's camera drags)
 * or the render window asks for an interactive frame rate (its
 * DesiredUpdateRate at or above InteractiveUpdateRate, as VTK's
 * vtkInteractorStyle sets it during camera interaction), and magnified with
 * linear interpolation when smaller than the viewport. In tiled rendering
 * (vtkWindowToImageFilter's scale, e.g. a ParaView screenshot larger than the
 * view) the tiles' narrowed cameras are undone and one pass at the magnified
 * size serves every tile; other off-axis cameras (WindowCenter) are not
 * supported.
 *
 * @warning Needs an OpenCL device (see vtkRefractiveScatteringFilter). Bad
 * input (no Irradiance or material arrays, no scene record or one of another
 * version, an environment file that is gone or changed) gives an error once
 * per input change and draws nothing. An environment given to the filter as
 * a pipeline image is not carried by the input: escaping rays see black.
 *
 * @sa vtkRefractiveScatteringFilter vtkRefractiveScatteringRepresentation
 */
#ifndef vtkRefractiveScatteringViewMapper_h
#define vtkRefractiveScatteringViewMapper_h

#include "vtkMapper2D.h"
#include "vtkRefractiveScatteringRepresentationsModule.h" // for export macro

#include <memory> // for std::unique_ptr
#include <string> // for std::string

class vtkImageData;
namespace rs
{
struct ViewResult;
}

class VTKREFRACTIVESCATTERINGREPRESENTATIONS_EXPORT vtkRefractiveScatteringViewMapper
  : public vtkMapper2D
{
public:
  static vtkRefractiveScatteringViewMapper* New();
  vtkTypeMacro(vtkRefractiveScatteringViewMapper, vtkMapper2D);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Resolution of the view pass relative to the viewport, in [0.01, 1], for
   * still frames (default 1: one camera ray per pixel and sample) and for
   * interactive frames (default 0.25).
   */
  vtkSetClampMacro(ImageScale, double, 0.01, 1.0);
  vtkGetMacro(ImageScale, double);
  vtkSetClampMacro(InteractiveImageScale, double, 0.01, 1.0);
  vtkGetMacro(InteractiveImageScale, double);
  ///@}

  ///@{
  /**
   * A frame is interactive when the render window's DesiredUpdateRate is at
   * least this (frames per second). Default: 1.
   */
  vtkSetClampMacro(InteractiveUpdateRate, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(InteractiveUpdateRate, double);
  ///@}

  ///@{
  /**
   * Set while the user drags the camera (vtkRefractiveScatteringRepresentation
   * follows the render view's interactor style): frames are then interactive
   * whatever the window's DesiredUpdateRate. Default: off.
   */
  vtkSetMacro(Interacting, bool);
  vtkGetMacro(Interacting, bool);
  ///@}

  ///@{
  /** Camera rays per pixel, spread over the pixel (box filter), in [1, 256]. Default: 1. */
  vtkSetClampMacro(SamplesPerPixel, int, 1, 256);
  vtkGetMacro(SamplesPerPixel, int);
  ///@}

  ///@{
  /**
   * Progressive refinement: 0 (default) renders every frame with all
   * SamplesPerPixel samples. k > 0: a frame with a new camera, image or
   * scene renders k samples per pixel, and each following render of the same
   * frame adds k more (new sample positions) and shows the running mean,
   * until SamplesPerPixel are reached; any change restarts it. The mean of
   * the renders equals one render of all the samples. AccumulatedSamples is
   * the samples per pixel of the image shown; ProgressivePending whether a
   * further still render of the same frame would add samples (false after
   * an interactive frame: the still frame that follows starts again).
   */
  vtkSetClampMacro(ProgressiveSamples, int, 0, 256);
  vtkGetMacro(ProgressiveSamples, int);
  vtkGetMacro(AccumulatedSamples, int);
  bool GetProgressivePending();
  ///@}

  ///@{
  /**
   * Tone mapping, as the filter's Color array: 255 sRGB(1 - exp(-Exposure L))
   * per channel. AutoExposure (default on) picks Exposure = ln 10 / L_99.5 per
   * image; off, Exposure (default 1) is used.
   */
  vtkSetMacro(AutoExposure, bool);
  vtkGetMacro(AutoExposure, bool);
  vtkBooleanMacro(AutoExposure, bool);
  vtkSetClampMacro(Exposure, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Exposure, double);
  ///@}

  ///@{
  /**
   * Shading of the ground plane (when the input has one): albedo (RGB in
   * [0, 1], default 0.8 grey), checkerboard (default off) and its square size
   * in world units (default 0: automatic, 1/8 of the largest extent of the
   * volume's bounds; dark squares have a quarter of the albedo).
   */
  vtkSetVector3Macro(GroundPlaneAlbedo, double);
  vtkGetVector3Macro(GroundPlaneAlbedo, double);
  vtkSetMacro(Checkerboard, bool);
  vtkGetMacro(Checkerboard, bool);
  vtkBooleanMacro(Checkerboard, bool);
  vtkSetClampMacro(CheckerSize, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(CheckerSize, double);
  ///@}

  ///@{
  /** OpenCL device, as vtkRefractiveScatteringFilter's Device. Default: "auto". */
  vtkSetStringMacro(Device);
  vtkGetStringMacro(Device);
  ///@}

  ///@{
  /**
   * Diagnostics: the number of view passes run, the number of frames that
   * only tone-mapped the last image again (an Exposure or AutoExposure
   * change alone runs no view pass), the size of the last image,
   * its view-kernel and wall-clock seconds, the exposure used, and the last
   * image itself (point arrays Color, unsigned char RGB, and Radiance, float
   * RGB; null before the first successful pass).
   */
  vtkGetMacro(NumberOfViewPasses, int);
  vtkGetMacro(NumberOfToneMaps, int);
  vtkGetVector2Macro(LastImageSize, int);
  vtkGetMacro(LastViewSeconds, double);
  vtkGetMacro(LastTotalSeconds, double);
  vtkGetMacro(LastExposure, double);
  vtkImageData* GetImage();
  ///@}

  /**
   * Runs the view pass when needed and draws the image over the viewport,
   * without depth test or depth writes, in the opaque pass: as a background
   * that props drawn after it (other representations, 3D widgets) cover.
   */
  void RenderOpaqueGeometry(vtkViewport* viewport, vtkActor2D* actor) override;
  void ReleaseGraphicsResources(vtkWindow* window) override;

protected:
  vtkRefractiveScatteringViewMapper();
  ~vtkRefractiveScatteringViewMapper() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;

  double ImageScale = 1.0;             // still frames
  double InteractiveImageScale = 0.25; // interactive frames
  double InteractiveUpdateRate = 1.0;  // frames per second that mean "interactive"
  bool Interacting = false;            // the camera is being dragged
  int SamplesPerPixel = 1;             // camera rays per pixel
  int ProgressiveSamples = 0;          // samples each progressive render adds (0: off)
  int AccumulatedSamples = 0;          // samples per pixel of the image shown
  bool AutoExposure = true;            // exposure from the 99.5th percentile
  double Exposure = 1.0;               // used when AutoExposure is off
  double GroundPlaneAlbedo[3] = { 0.8, 0.8, 0.8 };
  bool Checkerboard = false;  // checkerboard on the ground plane
  double CheckerSize = 0.0;   // its square size (0: automatic)
  char* Device = nullptr;     // OpenCL device choice
  int NumberOfViewPasses = 0; // diagnostics
  int NumberOfToneMaps = 0;
  int LastImageSize[2] = { 0, 0 };
  double LastViewSeconds = 0.0;
  double LastTotalSeconds = 0.0;
  double LastExposure = 1.0;

private:
  vtkRefractiveScatteringViewMapper(const vtkRefractiveScatteringViewMapper&) = delete;
  void operator=(const vtkRefractiveScatteringViewMapper&) = delete;

  /** Runs the view pass when needed; false when nothing can be drawn. */
  bool UpdateImage(vtkViewport* viewport);

  /**
   * Tone maps the view pass's W x H radiance into the image and sizes the
   * quad to the viewport's `size`.
   */
  void StoreImage(const rs::ViewResult& result, double exposure, int W, int H, const int* size);

  /** Reads the scene record, the material and the irradiance; the error, else empty. */
  std::string ReadInput(vtkImageData* input);

  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
