// Bad input gives a clear error (through VTK's error mechanism) and an empty
// output, never a crash; valid variants (double, integer, grey, cell data)
// work; the input is never modified; after a failure (device not found,
// kernel build failure, out of device memory) the next execution works.
#include "rsDeviceTesting.h"
#include "rsTestUtilities.h"
#include "vtkRefractiveScatteringFilter.h"

#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkInformation.h"
#include "vtkIntArray.h"
#include "vtkMatrix3x3.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#include <cstdlib>
#include <cstring>
#include <functional>
#include <vector>

namespace
{
const int N = 12;

vtkSmartPointer<vtkImageData> Good()
{
  const double origin[3] = { 0, 0, 0 };
  return rstest::MakeVolume(N, N, N, 1.0, origin,
    [](int i, int, int, float* s, float* a, float& n)
    {
      for (int c = 0; c < 3; ++c)
      {
        s[c] = 0.2f;
        a[c] = 0.1f;
      }
      n = 1.0f + 0.02f * i;
    });
}

/** A checksum of every point- and cell-data array's bytes and the geometry. */
std::uint64_t Hash(vtkImageData* image)
{
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&h](const void* p, std::size_t n)
  {
    const unsigned char* b = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i)
    {
      h = (h ^ b[i]) * 1099511628211ull;
    }
  };
  for (vtkDataSetAttributes* d : { static_cast<vtkDataSetAttributes*>(image->GetPointData()),
         static_cast<vtkDataSetAttributes*>(image->GetCellData()) })
  {
    const int na = d->GetNumberOfArrays();
    mix(&na, sizeof(na));
    for (int i = 0; i < na; ++i)
    {
      vtkDataArray* a = d->GetArray(i);
      if (a)
      {
        mix(a->GetVoidPointer(0), a->GetNumberOfValues() * a->GetDataTypeSize());
      }
    }
  }
  mix(image->GetSpacing(), 3 * sizeof(double));
  mix(image->GetOrigin(), 3 * sizeof(double));
  return h;
}

struct Outcome
{
  bool failed;
  std::string errors;
  bool hasOutput;
};

Outcome Run(vtkDataObject* input, const std::function<void(vtkRefractiveScatteringFilter*)>& setup,
  vtkRefractiveScatteringFilter* reuse = nullptr)
{
  vtkSmartPointer<vtkRefractiveScatteringFilter> filter = reuse;
  if (!filter)
  {
    filter = vtkSmartPointer<vtkRefractiveScatteringFilter>::New();
    filter->RenderImageOff(); // the irradiance volume only
  }
  vtkNew<rstest::ErrorObserver> obs;
  filter->AddObserver(vtkCommand::ErrorEvent, obs);
  filter->AddObserver(vtkCommand::WarningEvent, obs);
  filter->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, obs);
  filter->SetInputData(input);
  if (setup)
  {
    setup(filter);
  }
  filter->Modified();
  filter->Update();
  vtkImageData* out = vtkImageData::SafeDownCast(filter->GetOutputDataObject(0));
  Outcome o;
  o.failed = obs->ErrorCount > 0;
  o.errors = obs->Errors;
  o.hasOutput = out && out->GetNumberOfPoints() > 0 && out->GetPointData()->GetArray("Irradiance");
  filter->RemoveObserver(obs);
  filter->GetExecutive()->RemoveObserver(obs);
  return o;
}

int passed = 0, failedCount = 0;

void ExpectError(const char* name, vtkDataObject* input,
  const std::function<void(vtkRefractiveScatteringFilter*)>& setup, const char* keyword)
{
  vtkImageData* image = vtkImageData::SafeDownCast(input);
  const std::uint64_t before = image ? Hash(image) : 0;
  const Outcome o = Run(input, setup);
  const bool unchanged = !image || Hash(image) == before;
  const bool ok =
    o.failed && !o.hasOutput && o.errors.find(keyword) != std::string::npos && unchanged;
  // The message follows "vtkClass (0x...): " on the line after VTK's header.
  std::string first = o.errors;
  const std::size_t at = first.find("): ");
  first = at != std::string::npos ? first.substr(at + 3) : first;
  first = first.substr(0, first.find('\n'));
  std::printf("%s bad input %-34s -> %s\n", ok ? "  ok " : "ERROR: ", name,
    o.failed ? first.substr(0, 150).c_str() : "(no error)");
  if (!ok)
  {
    std::printf("   expected keyword '%s', output %s, input %s\n", keyword,
      o.hasOutput ? "present" : "empty", unchanged ? "unchanged" : "MODIFIED");
  }
  (ok ? passed : failedCount)++;
}

void ExpectSuccess(const char* name, vtkImageData* input,
  const std::function<void(vtkRefractiveScatteringFilter*)>& setup)
{
  const std::uint64_t before = Hash(input);
  const Outcome o = Run(input, setup);
  const bool ok = !o.failed && o.hasOutput && Hash(input) == before;
  std::printf("%s valid input %-32s -> %s\n", ok ? "  ok " : "ERROR: ", name,
    ok ? "runs" : o.errors.substr(0, 200).c_str());
  (ok ? passed : failedCount)++;
}

vtkSmartPointer<vtkImageData> WithArray(vtkDataArray* a, bool cells = false)
{
  auto v = Good();
  if (cells)
  {
    v->GetPointData()->RemoveArray(a->GetName());
    v->GetCellData()->AddArray(a);
  }
  else
  {
    v->GetPointData()->AddArray(a); // replaces the array of that name
  }
  return v;
}

template<typename T>
vtkSmartPointer<T> Filled(const char* name, int comps, vtkIdType tuples, double value)
{
  auto a = vtkSmartPointer<T>::New();
  a->SetName(name);
  a->SetNumberOfComponents(comps);
  a->SetNumberOfTuples(tuples);
  for (vtkIdType i = 0; i < tuples * comps; ++i)
  {
    a->SetVariantValue(i, value);
  }
  return a;
}

vtkSmartPointer<vtkImageData> Poked(const char* name, int comp, double value)
{
  auto v = Good();
  vtkDataArray* a = v->GetPointData()->GetArray(name);
  a->SetComponent(N * N * N / 2, comp, value);
  return v;
}
}

int TestRefractiveScatteringBadInput(int, char*[])
{
  const vtkIdType np = N * N * N;
  const vtkIdType nc = (N - 1) * (N - 1) * (N - 1);
  const double nan = std::nan(""), inf = HUGE_VAL;
  auto none = [](vtkRefractiveScatteringFilter*) {};

  // Wrong data or grid.
  {
    vtkNew<vtkPolyData> poly;
    ExpectError("polydata", poly, none, "vtkImageData");
    const double o[3] = { 0, 0, 0 };
    auto flat = rstest::MakeVolume(
      8, 8, 1, 1.0, o, [](int, int, int, float* s, float*, float&) { s[0] = 1; });
    ExpectError("2D image", flat, none, "3D");
    auto one = rstest::MakeVolume(1, 1, 1, 1.0, o, [](int, int, int, float*, float*, float&) {});
    ExpectError("1-voxel grid", one, none, "3D");
    auto v = Good();
    v->SetSpacing(1.0, 0.0, 1.0);
    ExpectError("zero spacing", v, none, "spacing");
    auto w = Good();
    w->SetSpacing(1.0, -1.0, 1.0);
    ExpectError("negative spacing", w, none, "spacing");
    auto r = Good();
    r->SetDirectionMatrix(0, 1, 0, 1, 0, 0, 0, 0, 1);
    ExpectError("rotated direction matrix", r, none, "direction matrix");
  }
  // Arrays.
  {
    auto v = Good();
    v->GetPointData()->RemoveArray("sigma_s");
    v->GetPointData()->SetActiveScalars("sigma_a"); // must not be picked instead
    ExpectError("missing sigma_s", v, none, "'sigma_s'");
    auto w = Good();
    w->GetPointData()->RemoveArray("sigma_a");
    ExpectError("missing sigma_a", w, none, "'sigma_a'");
    ExpectError(
      "misnamed Scattering", Good(),
      [](vtkRefractiveScatteringFilter* f) { f->SetScatteringArrayName("density"); }, "'density'");
    ExpectError(
      "empty array name", Good(),
      [](vtkRefractiveScatteringFilter* f) { f->SetAbsorptionArrayName(""); }, "named");
    ExpectError("sigma_s with 2 components",
      WithArray(Filled<vtkFloatArray>("sigma_s", 2, np, 0.1)), none, "components");
    ExpectError("sigma_a with 4 components",
      WithArray(Filled<vtkFloatArray>("sigma_a", 4, np, 0.1)), none, "components");
    ExpectError(
      "n with 3 components", WithArray(Filled<vtkFloatArray>("n", 3, np, 1.2)), none, "components");
    auto s = vtkSmartPointer<vtkStringArray>::New();
    s->SetName("sigma_s");
    s->SetNumberOfValues(np);
    auto str = Good();
    str->GetPointData()->RemoveArray("sigma_s");
    str->GetPointData()->AddArray(s);
    ExpectError("string sigma_s", str, none, "not numeric");
    ExpectError(
      "short sigma_s", WithArray(Filled<vtkFloatArray>("sigma_s", 3, np / 2, 0.1)), none, "tuples");
  }
  // Values.
  ExpectError("NaN sigma_s", Poked("sigma_s", 1, nan), none, "finite");
  ExpectError("Inf sigma_a", Poked("sigma_a", 0, inf), none, "finite");
  ExpectError("negative sigma_s", Poked("sigma_s", 2, -0.5), none, "non-negative");
  ExpectError("negative sigma_a", Poked("sigma_a", 2, -1e-3), none, "non-negative");
  ExpectError("NaN n", Poked("n", 0, nan), none, "refractive index");
  ExpectError("n < 1", Poked("n", 0, 0.8), none, "refractive index");
  ExpectError("huge n", Poked("n", 0, 1e6), none, "refractive index");
  ExpectError("double sigma_s overflowing float",
    WithArray(Filled<vtkDoubleArray>("sigma_s", 3, np, 1e300)), none, "finite");
  ExpectError("negative integer sigma_a", WithArray(Filled<vtkIntArray>("sigma_a", 1, np, -2)),
    none, "non-negative");
  // Lights.
  ExpectError(
    "zero lights", Good(), [](vtkRefractiveScatteringFilter* f) { f->KeyLightOff(); }, "no lights");
  ExpectError(
    "zero intensity", Good(), [](vtkRefractiveScatteringFilter* f) { f->SetLightIntensity(0.0); },
    "no power");
  ExpectError(
    "black light", Good(), [](vtkRefractiveScatteringFilter* f) { f->SetLightColor(0, 0, 0); },
    "no power");
  ExpectError(
    "directional light without direction", Good(),
    [](vtkRefractiveScatteringFilter* f)
    {
      f->AutoLightOff();
      f->SetLightPosition(1, 1, 1);
      f->SetLightFocalPoint(1, 1, 1);
    },
    "no direction");
  ExpectError(
    "spot light facing away", Good(),
    [](vtkRefractiveScatteringFilter* f)
    {
      f->AutoLightOff();
      f->SetLightTypeToSpot();
      f->SetLightPosition(5, 5, -10);
      f->SetLightFocalPoint(5, 5, -20);
      f->SetLightConeAngle(10);
    },
    "no light reaches");
  ExpectError(
    "headlight", Good(),
    [](vtkRefractiveScatteringFilter* f)
    {
      vtkNew<vtkLight> l;
      l->SetLightTypeToHeadlight();
      f->AddLight(l);
    },
    "Headlights");
  ExpectError(
    "additional light of type 7", Good(),
    [](vtkRefractiveScatteringFilter* f)
    { f->AddAdditionalLight(7, 0, 0, 10, 0, 0, 0, 1, 1, 1, 1, 30); },
    "type");
  ExpectError(
    "additional light with NaN position", Good(),
    [nan](vtkRefractiveScatteringFilter* f)
    { f->AddAdditionalLight(1, nan, 0, 10, 0, 0, 0, 1, 1, 1, 1, 90); },
    "finite");
  // Magnitudes that would overflow (found by fuzzing), and too many rays.
  {
    auto v = Good();
    v->SetOrigin(0, 0, 1e300);
    ExpectError("grid origin 1e300", v, none, "1e30");
  }
  ExpectError(
    "light position 1e200", Good(),
    [](vtkRefractiveScatteringFilter* f)
    {
      f->AutoLightOff();
      f->SetLightPosition(0, 0, 1e200);
    },
    "1e30");
  ExpectError(
    "intensity 1e308", Good(),
    [](vtkRefractiveScatteringFilter* f) { f->SetLightIntensity(1e308); }, "1e30");
  {
    auto v = Good();
    v->SetSpacing(1.0, 1.0, 1e-4); // rays follow the smallest spacing
    ExpectError("ray count beyond 2^25", v, none, "rays, more than");
  }
  // Devices and faults.
  ExpectError(
    "unknown device", Good(),
    [](vtkRefractiveScatteringFilter* f) { f->SetDevice("no-such-device-xyz"); },
    "No OpenCL device");
  rs::testing::SetExtraBuildOptions(rs::testing::FailingBuildOptions());
  ExpectError("kernel build failure (injected)", Good(), none, "kernel build failed");
  rs::testing::SetExtraBuildOptions("");
  rs::testing::SetDeviceMemoryCap(200000);
  ExpectError("volume beyond device memory (capped)", Good(), none, "out of device memory");
  rs::testing::SetDeviceMemoryCap(0);

  // Out-of-range settings are clamped to the documented ranges (the XML
  // domains are the same) and the filter runs.
  {
    vtkNew<vtkRefractiveScatteringFilter> f;
    f->RenderImageOff(); // the irradiance volume only
    f->SetRayHistoryLength(0);
    f->SetBlockSize(100);
    f->SetStepSize(-1.0);
    f->SetGradientSmoothing(1e9);
    f->SetRaysPerVoxel(0.0);
    f->SetConvergenceThreshold(-1.0);
    f->SetMaxIterations(-5);
    f->SetStepsPerLaunch(0);
    f->SetLightConeAngle(500.0);
    const bool clamped = f->GetRayHistoryLength() == 1 && f->GetBlockSize() == 16 &&
      f->GetStepSize() == 0.01 && f->GetGradientSmoothing() == 16.0 &&
      f->GetRaysPerVoxel() == 0.01 && f->GetConvergenceThreshold() == 0.0 &&
      f->GetMaxIterations() == 1 && f->GetStepsPerLaunch() == 1 && f->GetLightConeAngle() == 90.0;
    std::printf("%s out-of-range settings clamp to [1, 16, 0.01, 16, 0.01, 0, 1, 1, 90]\n",
      clamped ? "  ok " : "ERROR: ");
    (clamped ? passed : failedCount)++;
  }
  ExpectSuccess("clamped k, step, smoothing, density", Good(),
    [](vtkRefractiveScatteringFilter* f)
    {
      f->SetRayHistoryLength(0);
      f->SetStepSize(100.0);
      f->SetGradientSmoothing(-3.0);
      f->SetRaysPerVoxel(1e9);
      f->SetMaxIterations(0);
      f->SetStepsPerLaunch(5000);
    });

  // Valid variants, and recovery after failures with one filter object.
  ExpectSuccess("float RGB (after failures)", Good(), none);
  ExpectSuccess("double arrays", WithArray(Filled<vtkDoubleArray>("sigma_s", 3, np, 0.3)), none);
  ExpectSuccess("integer grey sigma_a", WithArray(Filled<vtkIntArray>("sigma_a", 1, np, 0)), none);
  ExpectSuccess(
    "cell-data sigma_s", WithArray(Filled<vtkFloatArray>("sigma_s", 3, nc, 0.4), true), none);
  {
    auto v = Good();
    v->GetPointData()->RemoveArray("n");
    ExpectSuccess("no n array (n = 1)", v, none);
  }
  {
    vtkNew<vtkRefractiveScatteringFilter> same;
    same->RenderImageOff(); // the irradiance volume only
    rs::testing::SetDeviceMemoryCap(200000);
    const Outcome a = Run(Good(), none, same);
    rs::testing::SetDeviceMemoryCap(0);
    const Outcome b = Run(Good(), none, same);
    const bool ok = a.failed && !a.hasOutput && !b.failed && b.hasOutput;
    std::printf("%s same filter: fails under a memory cap, then runs\n", ok ? "  ok " : "ERROR: ");
    (ok ? passed : failedCount)++;
  }
  {
    // Time-dependent input: the data time passes through to the output.
    auto v = Good();
    v->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), 2.5);
    vtkNew<vtkRefractiveScatteringFilter> f;
    f->RenderImageOff(); // the irradiance volume only
    f->SetInputData(v);
    f->Update();
    vtkInformation* info = f->GetOutput()->GetInformation();
    const bool ok = info->Has(vtkDataObject::DATA_TIME_STEP()) &&
      info->Get(vtkDataObject::DATA_TIME_STEP()) == 2.5;
    std::printf("%s time passes through: output DATA_TIME_STEP %s\n",
      ok ? "  ok " : "ERROR: ", info->Has(vtkDataObject::DATA_TIME_STEP()) ? "2.5" : "missing");
    (ok ? passed : failedCount)++;
  }
  std::printf("bad-input corpus: %d passed, %d failed\n", passed, failedCount);
  return failedCount == 0 ? 0 : 1;
}
