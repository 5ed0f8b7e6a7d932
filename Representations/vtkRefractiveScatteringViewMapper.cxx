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
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkStringArray.h"
#include "vtkTexture.h"
#include "vtkTexturedActor2D.h"
#include "vtkUnsignedCharArray.h"
#include "vtkViewport.h"
#include "vtk_glew.h"

#include "rsLightTransport.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkRefractiveScatteringViewMapper);

//------------------------------------------------------------------------------
struct vtkRefractiveScatteringViewMapper::vtkInternals
{
  rs::LightTransport Transport; // keeps the device and the prepared volume

  // What was read from the input, and the input it was read from.
  std::string InputKey;
  std::string InputError;
  std::uint64_t MaterialVersion = 0;
  std::vector<float> SigmaS, SigmaA, Index, Irradiance;
  bool HaveIndex = false;
  rs::MaterialVolume Material;
  std::vector<rs::Light> Lights;
  bool HavePlane = false;
  rs::GroundPlane Plane;
  rs::PlaneIrradiance PlaneMap;
  double StepSize = 0.5;
  double GradientSmoothing = 1.0;

  // The last frame.
  std::vector<double> FrameKey;
  std::string RenderError;
  bool Valid = false;
  vtkNew<vtkImageData> Image;
  vtkNew<vtkTexture> Texture;
  vtkNew<vtkPolyData> Quad;
  vtkNew<vtkPolyDataMapper2D> QuadMapper;
  vtkNew<vtkTexturedActor2D> QuadActor;
};

namespace
{
/**
 * Reads the array `name` as `comps` floats per point (a 1-component array
 * fills every channel): a point array, else a cell array averaged to the
 * points (each point the mean of the cells sharing it), as the filter reads
 * its input. Returns an empty string, else the reason.
 */
std::string ReadPointArray(vtkImageData* image, const std::string& name, int comps,
  std::vector<float>& out, bool* missing = nullptr)
{
  vtkDataArray* array = image->GetPointData()->GetArray(name.c_str());
  const bool cells = !array && image->GetCellData()->GetArray(name.c_str()) != nullptr;
  if (cells)
  {
    array = image->GetCellData()->GetArray(name.c_str());
  }
  if (missing)
  {
    *missing = array == nullptr;
  }
  if (!array)
  {
    return "the input has no point or cell array '" + name + "'";
  }
  int dims[3];
  image->GetDimensions(dims);
  const vtkIdType np = image->GetNumberOfPoints();
  const vtkIdType nCells = static_cast<vtkIdType>(dims[0] - 1) * (dims[1] - 1) * (dims[2] - 1);
  const int nc = array->GetNumberOfComponents();
  if (!(nc == comps || nc == 1) || array->GetNumberOfTuples() != (cells ? nCells : np))
  {
    return "the array '" + name + "' has " + std::to_string(nc) + " components and " +
      std::to_string(array->GetNumberOfTuples()) + " tuples; it needs " + std::to_string(comps) +
      " (or 1) and one per " + (cells ? "cell" : "point");
  }
  out.assign(static_cast<std::size_t>(np) * comps, 0.0f);
  if (!cells)
  {
    for (vtkIdType i = 0; i < np; ++i)
    {
      for (int c = 0; c < comps; ++c)
      {
        out[i * comps + c] = static_cast<float>(array->GetComponent(i, nc == 1 ? 0 : c));
      }
    }
    return std::string();
  }
  rs::CellsToPoints(
    { { dims[0], dims[1], dims[2] } }, comps,
    [&](std::size_t id, int c)
    { return array->GetComponent(static_cast<vtkIdType>(id), nc == 1 ? 0 : c); },
    out);
  return std::string();
}

/** A one-tuple field-data value, or `fallback`. */
double FieldValue(vtkFieldData* fd, const char* name, double fallback)
{
  vtkDataArray* a = fd ? fd->GetArray(name) : nullptr;
  return a && a->GetNumberOfTuples() > 0 ? a->GetComponent(0, 0) : fallback;
}
}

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
  std::ostringstream key;
  key << static_cast<const void*>(input) << '|' << input->GetMTime();
  if (key.str() != I.InputKey)
  {
    I.InputKey = key.str();
    I.Valid = false;
    I.FrameKey.clear();
    ++I.MaterialVersion;
    std::string error;
    vtkFieldData* fd = input->GetFieldData();
    std::string names[3] = { "sigma_s", "sigma_a", "n" };
    vtkStringArray* named =
      fd ? vtkStringArray::SafeDownCast(fd->GetAbstractArray("MaterialArrays")) : nullptr;
    if (named && named->GetNumberOfValues() == 3)
    {
      for (int k = 0; k < 3; ++k)
      {
        names[k] = named->GetValue(k);
      }
    }
    int dims[3];
    input->GetDimensions(dims);
    if (dims[0] < 2 || dims[1] < 2 || dims[2] < 2)
    {
      error = "the input is not a 3D image";
    }
    if (error.empty())
    {
      error = ReadPointArray(input, names[0], 3, I.SigmaS);
    }
    if (error.empty())
    {
      error = ReadPointArray(input, names[1], 3, I.SigmaA);
    }
    if (error.empty())
    {
      bool missing = false;
      I.HaveIndex =
        !names[2].empty() && ReadPointArray(input, names[2], 1, I.Index, &missing).empty();
      if (!I.HaveIndex && !missing && !names[2].empty())
      {
        error = ReadPointArray(input, names[2], 1, I.Index);
      }
    }
    if (error.empty())
    {
      error = ReadPointArray(input, "Irradiance", 3, I.Irradiance);
    }
    I.Lights.clear();
    vtkDataArray* lights = fd ? fd->GetArray("Lights") : nullptr;
    if (error.empty() && (!lights || lights->GetNumberOfComponents() != 12))
    {
      error = "the input has no field data 'Lights' (12 components per light)";
    }
    for (vtkIdType l = 0; error.empty() && l < lights->GetNumberOfTuples(); ++l)
    {
      double v[12];
      lights->GetTuple(l, v);
      rs::Light light;
      light.type = v[0] == 1.0 ? rs::Light::Type::Point
        : v[0] == 2.0          ? rs::Light::Type::Spot
                               : rs::Light::Type::Directional;
      light.position = glm::dvec3(v[1], v[2], v[3]);
      light.focalPoint = glm::dvec3(v[4], v[5], v[6]);
      light.color = glm::dvec3(v[7], v[8], v[9]);
      light.intensity = v[10];
      light.coneAngle = v[11];
      I.Lights.push_back(light);
    }
    I.HavePlane = false;
    vtkDataArray* map = fd ? fd->GetArray("GroundPlaneMap") : nullptr;
    vtkDataArray* deposits = fd ? fd->GetArray("GroundPlaneIrradiance") : nullptr;
    if (error.empty() && map && map->GetNumberOfComponents() == 12 && map->GetNumberOfTuples() > 0)
    {
      double v[12];
      map->GetTuple(0, v);
      I.Plane = rs::GroundPlane();
      I.Plane.enabled = true;
      I.Plane.origin = glm::dvec3(v[0], v[1], v[2]);
      I.Plane.normal = glm::dvec3(v[3], v[4], v[5]);
      I.PlaneMap = rs::PlaneIrradiance();
      I.PlaneMap.origin = glm::dvec3(v[6], v[7], v[8]);
      I.PlaneMap.texel = v[9];
      I.PlaneMap.nu = static_cast<int>(v[10]);
      I.PlaneMap.nv = static_cast<int>(v[11]);
      const vtkIdType texels = static_cast<vtkIdType>(I.PlaneMap.nu) * I.PlaneMap.nv;
      if (!deposits || deposits->GetNumberOfComponents() != 3 ||
        deposits->GetNumberOfTuples() != texels)
      {
        error = "the field data 'GroundPlaneIrradiance' does not match 'GroundPlaneMap'";
      }
      else
      {
        I.PlaneMap.irradiance.resize(3 * static_cast<std::size_t>(texels));
        for (vtkIdType t = 0; t < 3 * texels; ++t)
        {
          I.PlaneMap.irradiance[t] = static_cast<float>(deposits->GetComponent(t / 3, t % 3));
        }
        I.HavePlane = true;
      }
    }
    I.StepSize = FieldValue(fd, "StepSize", 0.5);
    I.GradientSmoothing = FieldValue(fd, "GradientSmoothing", 1.0);

    double origin[3], spacing[3];
    int extent[6];
    input->GetOrigin(origin);
    input->GetSpacing(spacing);
    input->GetExtent(extent);
    for (int a = 0; a < 3; ++a)
    {
      I.Material.grid.dims[a] = dims[a];
      I.Material.grid.origin[a] = origin[a] + extent[2 * a] * spacing[a];
      I.Material.grid.spacing[a] = spacing[a];
    }
    I.Material.sigma_s = I.SigmaS.data();
    I.Material.sigma_a = I.SigmaA.data();
    I.Material.n = I.HaveIndex ? I.Index.data() : nullptr;
    I.InputError = error;
    if (!error.empty())
    {
      vtkErrorMacro("Cannot render the Refractive Scattering view: " << error << ".");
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
  rs::ViewSettings view;
  rs::Camera& cam = view.camera;
  cam.width = std::max(1, static_cast<int>(std::lround(scale * size[0])));
  cam.height = std::max(1, static_cast<int>(std::lround(scale * size[1])));
  cam.samplesPerPixel = this->SamplesPerPixel;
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
  view.plane = I.Plane;
  view.plane.enabled = I.HavePlane;
  view.plane.albedo =
    glm::dvec3(this->GroundPlaneAlbedo[0], this->GroundPlaneAlbedo[1], this->GroundPlaneAlbedo[2]);
  view.plane.checkerboard = this->Checkerboard;
  view.plane.checkerSize = this->CheckerSize;

  const std::vector<double> frame = { cam.position.x, cam.position.y, cam.position.z,
    cam.focalPoint.x, cam.focalPoint.y, cam.focalPoint.z, cam.viewUp.x, cam.viewUp.y, cam.viewUp.z,
    cam.viewAngle, cam.parallelProjection ? 1.0 : 0.0, cam.parallelScale,
    static_cast<double>(cam.width), static_cast<double>(cam.height),
    static_cast<double>(cam.samplesPerPixel), this->AutoExposure ? 1.0 : 0.0, this->Exposure,
    this->GroundPlaneAlbedo[0], this->GroundPlaneAlbedo[1], this->GroundPlaneAlbedo[2],
    this->Checkerboard ? 1.0 : 0.0, this->CheckerSize, static_cast<double>(size[0]),
    static_cast<double>(size[1]), static_cast<double>(I.MaterialVersion) };
  if (I.Valid && frame == I.FrameKey)
  {
    return true;
  }

  rs::TransportSettings settings;
  settings.stepSize = I.StepSize;
  settings.gradientSmoothing = I.GradientSmoothing;
  settings.device = this->Device ? this->Device : "auto";
  settings.plane = view.plane;
  settings.materialVersion = I.MaterialVersion;
  rs::ViewResult result;
  if (!I.Transport.Render(I.Material, I.Irradiance, I.Lights, I.PlaneMap, settings, view, result))
  {
    I.Valid = false;
    I.FrameKey.clear();
    if (I.Transport.LastError() != I.RenderError)
    {
      I.RenderError = I.Transport.LastError();
      vtkErrorMacro("The view pass failed: " << I.RenderError);
    }
    return false;
  }
  I.RenderError.clear();
  ++this->NumberOfViewPasses;
  this->LastViewSeconds = result.seconds;
  this->LastTotalSeconds = result.totalSeconds;

  double exposure = this->Exposure;
  if (this->AutoExposure)
  {
    exposure = rs::AutoExposure(result.radiance);
  }
  this->LastExposure = exposure;

  const int W = cam.width, H = cam.height;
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
  I.FrameKey = frame;
  I.Valid = true;
  return true;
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
  os << indent << "AutoExposure: " << (this->AutoExposure ? "On" : "Off") << "\n";
  os << indent << "Exposure: " << this->Exposure << "\n";
  os << indent << "GroundPlaneAlbedo: (" << this->GroundPlaneAlbedo[0] << ", "
     << this->GroundPlaneAlbedo[1] << ", " << this->GroundPlaneAlbedo[2] << ")\n";
  os << indent << "Checkerboard: " << (this->Checkerboard ? "On" : "Off") << "\n";
  os << indent << "CheckerSize: " << this->CheckerSize << "\n";
  os << indent << "Device: " << (this->Device ? this->Device : "(none)") << "\n";
  os << indent << "NumberOfViewPasses: " << this->NumberOfViewPasses << "\n";
  os << indent << "LastImageSize: " << this->LastImageSize[0] << " x " << this->LastImageSize[1]
     << "\n";
  os << indent << "LastViewSeconds: " << this->LastViewSeconds << "\n";
  os << indent << "LastTotalSeconds: " << this->LastTotalSeconds << "\n";
  os << indent << "LastExposure: " << this->LastExposure << "\n";
}
