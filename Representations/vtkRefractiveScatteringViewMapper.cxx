#include "vtkRefractiveScatteringViewMapper.h"

#include "vtkActor2D.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper2D.h"
#include "vtkRSMaterialArrays.h"
#include "vtkRSSceneRecord.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkStringArray.h"
#include "vtkTexture.h"
#include "vtkTexturedActor2D.h"
#include "vtkUnsignedCharArray.h"
#include "vtkViewport.h"
#include "vtk_glew.h"

#include "rsLightTransport.h"
#include "rsSceneDefaults.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

vtkStandardNewMacro(vtkRefractiveScatteringViewMapper);

namespace
{
/** The input a frame was read from: the same data object, unmodified. */
struct InputKey
{
  const void* Data = nullptr;
  vtkMTimeType MTime = 0;
  bool operator==(const InputKey& o) const
  {
    return this->Data == o.Data && this->MTime == o.MTime;
  }
};

/**
 * What a frame's image depends on besides the input (InputKey, which also
 * sets MaterialVersion): the camera as the view pass sees it (at the image
 * size), the viewport's size, the tone mapping and the plane's shading. A
 * different key reruns the view pass; a new input invalidates the frame.
 */
struct FrameKey
{
  rs::Camera Camera;
  int Viewport[2] = { 0, 0 };
  bool AutoExposure = true;
  double Exposure = 1.0;
  glm::dvec3 Albedo{ 0.0 };
  bool Checkerboard = false;
  double CheckerSize = 0.0;
  std::uint64_t MaterialVersion = 0;

  bool operator==(const FrameKey& o) const
  {
    auto values = [](const FrameKey& k)
    {
      const rs::Camera& c = k.Camera;
      return std::tie(c.position, c.focalPoint, c.viewUp, c.viewAngle, c.parallelProjection,
        c.parallelScale, c.width, c.height, c.samplesPerPixel, k.Viewport[0], k.Viewport[1],
        k.AutoExposure, k.Exposure, k.Albedo, k.Checkerboard, k.CheckerSize, k.MaterialVersion);
    };
    return values(*this) == values(o);
  }
};

/**
 * The view pass's camera of the renderer's active camera, for an image of
 * `scale` times the viewport's `size`.
 */
rs::Camera LiveCamera(vtkRenderer* renderer, vtkRenderWindow* window, const int* size, double scale,
  int samplesPerPixel)
{
  rs::Camera cam;
  cam.width = std::max(1, static_cast<int>(std::lround(scale * size[0])));
  cam.height = std::max(1, static_cast<int>(std::lround(scale * size[1])));
  cam.samplesPerPixel = samplesPerPixel;
  vtkCamera* camera = renderer->GetActiveCamera();
  const double* p = camera->GetPosition();
  const double* f = camera->GetFocalPoint();
  const double* u = camera->GetViewUp();
  cam.position = glm::dvec3(p[0], p[1], p[2]);
  cam.focalPoint = glm::dvec3(f[0], f[1], f[2]);
  cam.viewUp = glm::dvec3(u[0], u[1], u[2]);
  cam.viewAngle = camera->GetViewAngle();
  if (camera->GetUseHorizontalViewAngle())
  {
    const double aspect = static_cast<double>(size[0]) / size[1];
    cam.viewAngle =
      2.0 * glm::degrees(std::atan(std::tan(0.5 * glm::radians(cam.viewAngle)) / aspect));
  }
  cam.parallelProjection = camera->GetParallelProjection() != 0;
  cam.parallelScale = camera->GetParallelScale();
  // Tiled rendering (vtkWindowToImageFilter with a scale, for screenshots
  // larger than the window): the viewport's size is then the magnified one,
  // and each tile's camera is narrowed by the tile's share of the viewport
  // (and shifted by the window center). Undo that so that every tile asks
  // for the same magnified image of the original camera, rendered once; the
  // quad spans the magnified viewport and each tile shows its part of it.
  int tiles[2] = { 1, 1 };
  if (window)
  {
    window->GetTileScale(tiles);
  }
  if (tiles[1] > 1)
  {
    const double mag = 1.0 / tiles[1];
    cam.viewAngle =
      2.0 * glm::degrees(std::atan(std::tan(0.5 * glm::radians(cam.viewAngle)) / mag));
    cam.parallelScale /= mag;
  }
  return cam;
}
}

//------------------------------------------------------------------------------
struct vtkRefractiveScatteringViewMapper::vtkInternals
{
  rs::LightTransport Transport; // keeps the device and the prepared volume

  // What was read from the input, and the input it was read from.
  InputKey Input;
  std::string InputError;
  std::uint64_t MaterialVersion = 0;
  vtkNew<vtkRSMaterialArrays> Arrays;
  std::vector<float> Irradiance;
  rs::MaterialVolume Material;
  vtkNew<vtkRSSceneRecord> Record; // lights, plane and its deposits, settings
  rs::EnvironmentMap Environment;  // empty: black background

  // The last frame.
  std::optional<FrameKey> Frame; // empty: no valid frame
  bool LastInteractive = false;  // the frame was an interactive one
  std::vector<float> Radiance;   // its radiance, for a change of the tone mapping alone
  std::string RenderError;
  bool Valid = false;
  vtkNew<vtkImageData> Image;
  vtkNew<vtkTexture> Texture;
  vtkNew<vtkPolyData> Quad;
  vtkNew<vtkPolyDataMapper2D> QuadMapper;
  vtkNew<vtkTexturedActor2D> QuadActor;
};

//------------------------------------------------------------------------------
vtkRefractiveScatteringViewMapper::vtkRefractiveScatteringViewMapper()
  : Internals(new vtkInternals)
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(0);
  this->SetDevice("auto");

  vtkInternals& I = *this->Internals;
  vtkNew<vtkPoints> points;
  points->SetNumberOfPoints(4);
  vtkNew<vtkFloatArray> tcoords;
  tcoords->SetNumberOfComponents(2);
  const float tc[8] = { 0, 0, 1, 0, 1, 1, 0, 1 };
  for (int i = 0; i < 4; ++i)
  {
    points->SetPoint(i, 0.0, 0.0, 0.0);
    tcoords->InsertNextTuple(tc + 2 * i);
  }
  vtkNew<vtkCellArray> quads;
  const vtkIdType ids[4] = { 0, 1, 2, 3 };
  quads->InsertNextCell(4, ids);
  I.Quad->SetPoints(points);
  I.Quad->SetPolys(quads);
  I.Quad->GetPointData()->SetTCoords(tcoords);
  I.QuadMapper->SetInputData(I.Quad);
  I.QuadActor->SetMapper(I.QuadMapper);
  I.Texture->SetInputData(I.Image);
  I.Texture->EdgeClampOn();
  I.Texture->RepeatOff();
  I.QuadActor->SetTexture(I.Texture);
}

//------------------------------------------------------------------------------
vtkRefractiveScatteringViewMapper::~vtkRefractiveScatteringViewMapper()
{
  this->SetDevice(nullptr);
}

//------------------------------------------------------------------------------
int vtkRefractiveScatteringViewMapper::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

//------------------------------------------------------------------------------
vtkImageData* vtkRefractiveScatteringViewMapper::GetImage()
{
  return this->Internals->Valid ? this->Internals->Image.Get() : nullptr;
}

//------------------------------------------------------------------------------
bool vtkRefractiveScatteringViewMapper::UpdateImage(vtkViewport* viewport)
{
  vtkInternals& I = *this->Internals;
  vtkRenderer* renderer = vtkRenderer::SafeDownCast(viewport);
  if (!renderer || this->GetNumberOfInputConnections(0) < 1)
  {
    return false;
  }
  this->GetInputAlgorithm()->Update();
  vtkImageData* input = vtkImageData::SafeDownCast(this->GetInputDataObject(0, 0));
  if (!input || input->GetNumberOfPoints() == 0)
  {
    I.Valid = false;
    return false;
  }

  // The input: read again only when it changed.
  const InputKey key{ input, input->GetMTime() };
  if (!(key == I.Input))
  {
    I.Input = key;
    I.Valid = false;
    I.Frame.reset();
    ++I.MaterialVersion;
    I.InputError = this->ReadInput(input);
    if (!I.InputError.empty())
    {
      vtkErrorMacro("Cannot render the Refractive Scattering view: " << I.InputError << ".");
    }
  }
  if (!I.InputError.empty())
  {
    return false;
  }

  // This frame: the live camera and the viewport size at the chosen scale.
  const int* size = viewport->GetSize();
  if (size[0] < 1 || size[1] < 1)
  {
    return false;
  }
  vtkRenderWindow* window = vtkRenderWindow::SafeDownCast(viewport->GetVTKWindow());
  const bool interactive =
    this->Interacting || (window && window->GetDesiredUpdateRate() >= this->InteractiveUpdateRate);
  const double scale = interactive ? this->InteractiveImageScale : this->ImageScale;
  I.LastInteractive = interactive;
  rs::ViewSettings view;
  view.camera = LiveCamera(renderer, window, size, scale, this->SamplesPerPixel);
  const rs::Camera& cam = view.camera;
  const vtkRSSceneRecord::Scene& scene = I.Record->GetScene();
  view.plane = scene.Plane;
  view.plane.enabled = scene.HavePlane;
  view.plane.albedo =
    glm::dvec3(this->GroundPlaneAlbedo[0], this->GroundPlaneAlbedo[1], this->GroundPlaneAlbedo[2]);
  view.plane.checkerboard = this->Checkerboard;
  view.plane.checkerSize =
    rs::ResolveCheckerSize(this->CheckerSize, rs::Bounds::Of(I.Material.grid));
  view.environment = I.Environment.empty() ? nullptr : &I.Environment;

  const FrameKey frame{ cam, { size[0], size[1] }, this->AutoExposure, this->Exposure,
    view.plane.albedo, this->Checkerboard, this->CheckerSize, I.MaterialVersion };
  const bool sameFrame = I.Valid && I.Frame && *I.Frame == frame;
  if (sameFrame &&
    (this->ProgressiveSamples == 0 || this->AccumulatedSamples >= cam.samplesPerPixel))
  {
    return true;
  }
  // Only the exposure changed: tone-map the last frame's radiance again.
  FrameKey sameTone = frame;
  if (I.Valid && I.Frame)
  {
    sameTone.AutoExposure = I.Frame->AutoExposure;
    sameTone.Exposure = I.Frame->Exposure;
  }
  if (!sameFrame && I.Valid && I.Frame && *I.Frame == sameTone)
  {
    this->LastExposure = this->AutoExposure ? rs::AutoExposure(I.Radiance) : this->Exposure;
    vtkUnsignedCharArray* color =
      vtkUnsignedCharArray::SafeDownCast(I.Image->GetPointData()->GetScalars());
    rs::ToneMap(I.Radiance, this->LastExposure, color->GetPointer(0));
    color->Modified();
    I.Image->Modified();
    ++this->NumberOfToneMaps;
    I.Frame = frame;
    return true;
  }

  rs::TransportSettings settings;
  settings.stepSize = scene.StepSize;
  settings.gradientSmoothing = scene.GradientSmoothing;
  settings.device = this->Device ? this->Device : "auto";
  settings.plane = view.plane;
  settings.materialVersion = I.MaterialVersion;
  // Progressive: the same frame adds samples to those shown, a new one starts again.
  const int total = cam.samplesPerPixel;
  const int first = sameFrame ? this->AccumulatedSamples : 0;
  const int count =
    this->ProgressiveSamples > 0 ? std::min(this->ProgressiveSamples, total - first) : total;
  view.firstSample = first;
  view.totalSamples = total;
  view.irradianceVersion = I.MaterialVersion; // the irradiance is read with the input
  view.camera.samplesPerPixel = count;
  rs::ViewResult result;
  if (!I.Transport.Render(
        I.Material, I.Irradiance, scene.Lights, scene.PlaneMap, settings, view, result))
  {
    I.Valid = false;
    I.Frame.reset();
    if (I.Transport.LastError() != I.RenderError)
    {
      I.RenderError = I.Transport.LastError();
      vtkErrorMacro("The view pass failed: " << I.RenderError);
    }
    return false;
  }
  I.RenderError.clear();
  ++this->NumberOfViewPasses;
  if (first > 0)
  {
    // The running mean over the samples so far.
    const double a = static_cast<double>(first) / (first + count), b = 1.0 - a;
    for (std::size_t i = 0; i < result.radiance.size(); ++i)
    {
      result.radiance[i] = static_cast<float>(a * I.Radiance[i] + b * result.radiance[i]);
    }
  }
  this->AccumulatedSamples = first + count;
  this->LastViewSeconds = result.seconds;
  this->LastTotalSeconds = result.totalSeconds;

  double exposure = this->Exposure;
  if (this->AutoExposure)
  {
    exposure = rs::AutoExposure(result.radiance);
  }
  this->LastExposure = exposure;

  this->StoreImage(result, exposure, cam.width, cam.height, size);
  I.Radiance = std::move(result.radiance);
  I.Frame = frame;
  I.Valid = true;
  return true;
}

//------------------------------------------------------------------------------
bool vtkRefractiveScatteringViewMapper::GetProgressivePending()
{
  const vtkInternals& I = *this->Internals;
  // Not after an interactive frame: the still frame that ends the
  // interaction starts the refinement.
  return I.Valid && I.Frame && !I.LastInteractive && this->ProgressiveSamples > 0 &&
    this->AccumulatedSamples < I.Frame->Camera.samplesPerPixel;
}

//------------------------------------------------------------------------------
void vtkRefractiveScatteringViewMapper::StoreImage(
  const rs::ViewResult& result, double exposure, int W, int H, const int* size)
{
  vtkInternals& I = *this->Internals;
  vtkNew<vtkImageData> image;
  image->SetExtent(0, W - 1, 0, H - 1, 0, 0);
  vtkNew<vtkUnsignedCharArray> color;
  color->SetName("Color");
  color->SetNumberOfComponents(3);
  color->SetNumberOfTuples(static_cast<vtkIdType>(W) * H);
  vtkNew<vtkFloatArray> radiance;
  radiance->SetName("Radiance");
  radiance->SetNumberOfComponents(3);
  radiance->SetNumberOfTuples(static_cast<vtkIdType>(W) * H);
  std::copy(result.radiance.begin(), result.radiance.end(), radiance->GetPointer(0));
  rs::ToneMap(result.radiance, exposure, color->GetPointer(0));
  image->GetPointData()->SetScalars(color);
  image->GetPointData()->AddArray(radiance);
  I.Image->ShallowCopy(image);
  I.Image->Modified();
  this->LastImageSize[0] = W;
  this->LastImageSize[1] = H;
  // Pixel-exact at full scale, smoothly magnified below it.
  I.Texture->SetInterpolate(W != size[0] || H != size[1]);

  vtkPoints* points = I.Quad->GetPoints();
  points->SetPoint(0, 0.0, 0.0, 0.0);
  points->SetPoint(1, size[0], 0.0, 0.0);
  points->SetPoint(2, size[0], size[1], 0.0);
  points->SetPoint(3, 0.0, size[1], 0.0);
  points->Modified();
  I.Quad->Modified();
}

//------------------------------------------------------------------------------
std::string vtkRefractiveScatteringViewMapper::ReadInput(vtkImageData* input)
{
  vtkInternals& I = *this->Internals;
  I.Environment = rs::EnvironmentMap();
  I.Irradiance.clear();
  if (!I.Record->Read(input->GetFieldData()))
  {
    return I.Record->GetLastError();
  }
  const vtkRSSceneRecord::Scene& scene = I.Record->GetScene();
  if (!I.Arrays->Read(input, scene.MaterialArrays))
  {
    return I.Arrays->GetLastError();
  }
  I.Material = I.Arrays->GetMaterial();
  std::string error;
  if (!vtkRSMaterialArrays::ReadPointArray(
        input, "Irradiance", "Irradiance", 3, I.Irradiance, error))
  {
    return error;
  }
  // The environment that lit the scene, re-read from its file (the record
  // holds its name and hash, not its pixels).
  if (scene.Environment == vtkRSSceneRecord::ENVIRONMENT_FILE &&
    !I.Record->ReadEnvironment(I.Environment, error))
  {
    return error;
  }
  return std::string();
}

//------------------------------------------------------------------------------
void vtkRefractiveScatteringViewMapper::RenderOpaqueGeometry(
  vtkViewport* viewport, vtkActor2D* actor)
{
  if (!this->UpdateImage(viewport))
  {
    return;
  }
  vtkInternals& I = *this->Internals;
  I.QuadActor->SetVisibility(actor ? actor->GetVisibility() : 1);
  // Drawn first among the opaque props (see the representation), without
  // depth: a background that any geometry drawn after it covers.
  vtkOpenGLRenderWindow* window = vtkOpenGLRenderWindow::SafeDownCast(viewport->GetVTKWindow());
  if (!window)
  {
    I.QuadActor->RenderOverlay(viewport);
    return;
  }
  vtkOpenGLState* state = window->GetState();
  vtkOpenGLState::ScopedglEnableDisable depthTest(state, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglDepthMask depthMask(state);
  state->vtkglDisable(GL_DEPTH_TEST);
  state->vtkglDepthMask(GL_FALSE);
  I.QuadActor->RenderOverlay(viewport);
}

//------------------------------------------------------------------------------
void vtkRefractiveScatteringViewMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Internals->QuadActor->ReleaseGraphicsResources(window);
  this->Internals->Texture->ReleaseGraphicsResources(window);
}

//------------------------------------------------------------------------------
void vtkRefractiveScatteringViewMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ImageScale: " << this->ImageScale << "\n";
  os << indent << "InteractiveImageScale: " << this->InteractiveImageScale << "\n";
  os << indent << "InteractiveUpdateRate: " << this->InteractiveUpdateRate << "\n";
  os << indent << "Interacting: " << (this->Interacting ? "On" : "Off") << "\n";
  os << indent << "SamplesPerPixel: " << this->SamplesPerPixel << "\n";
  os << indent << "ProgressiveSamples: " << this->ProgressiveSamples << "\n";
  os << indent << "AccumulatedSamples: " << this->AccumulatedSamples << "\n";
  os << indent << "AutoExposure: " << (this->AutoExposure ? "On" : "Off") << "\n";
  os << indent << "Exposure: " << this->Exposure << "\n";
  os << indent << "GroundPlaneAlbedo: (" << this->GroundPlaneAlbedo[0] << ", "
     << this->GroundPlaneAlbedo[1] << ", " << this->GroundPlaneAlbedo[2] << ")\n";
  os << indent << "Checkerboard: " << (this->Checkerboard ? "On" : "Off") << "\n";
  os << indent << "CheckerSize: " << this->CheckerSize << "\n";
  os << indent << "Device: " << (this->Device ? this->Device : "(none)") << "\n";
  os << indent << "NumberOfViewPasses: " << this->NumberOfViewPasses << "\n";
  os << indent << "NumberOfToneMaps: " << this->NumberOfToneMaps << "\n";
  os << indent << "LastImageSize: " << this->LastImageSize[0] << " x " << this->LastImageSize[1]
     << "\n";
  os << indent << "LastViewSeconds: " << this->LastViewSeconds << "\n";
  os << indent << "LastTotalSeconds: " << this->LastTotalSeconds << "\n";
  os << indent << "LastExposure: " << this->LastExposure << "\n";
}
