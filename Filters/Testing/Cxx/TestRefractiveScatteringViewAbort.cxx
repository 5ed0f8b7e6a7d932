/**
 * @file TestRefractiveScatteringViewAbort.cxx
 * @brief Aborting vtkRefractiveScatteringFilter during the view pass.
 *
 * A 32^3 translucent cube lit from above, rendered to a 512 x 512 image.
 * The light pass takes the progress range [0, 0.8] and the view pass
 * [0.8, 1], reporting after each band of 128 rows. A ProgressEvent observer
 * calls SetAbortExecute(1) once the progress passes 0.85, i.e. after the
 * first band of the view pass. The test checks that Update() then returns
 * before the rest of the image is rendered, that both outputs (the
 * irradiance volume on port 0 and the image on port 1) are empty, and that a
 * warning, not an error, is reported; then that the next Update() of the
 * same filter is complete: it reuses the irradiance computed before the
 * abort (IrradianceReused = 1, only the view pass runs) and both outputs
 * equal those of a fresh filter bit for bit.
 */
#include "rsTestUtilities.h"

#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkRefractiveScatteringFilter.h"
#include "vtkSmartPointer.h"

#include <chrono>
#include <cstdio>
#include <cstring>

namespace
{
using Clock = std::chrono::steady_clock;

/** Aborts its filter once the progress passes Threshold (while Armed). */
class AbortInViewPass : public vtkCommand
{
public:
  static AbortInViewPass* New() { return new AbortInViewPass; }
  void Execute(vtkObject* caller, unsigned long, void* data) override
  {
    const double p = data ? *static_cast<double*>(data) : 0.0;
    this->MaxProgress = p > this->MaxProgress ? p : this->MaxProgress;
    if (this->Armed && !this->Requested && p >= this->Threshold && p < 1.0)
    {
      this->Requested = true;
      this->ProgressAtRequest = p;
      this->RequestTime = Clock::now();
      static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1);
    }
  }
  bool Armed = true;
  bool Requested = false;
  double Threshold = 0.85;
  double MaxProgress = 0.0;
  double ProgressAtRequest = 0.0;
  Clock::time_point RequestTime;
};

double Seconds(Clock::time_point a, Clock::time_point b)
{
  return std::chrono::duration<double>(b - a).count();
}

bool Check(bool ok, const char* what)
{
  std::printf("%s %s\n", ok ? "  ok " : "ERROR: ", what);
  return ok;
}

constexpr int N = 32;
constexpr int Pixels = 512;

void Configure(vtkRefractiveScatteringFilter* filter, vtkImageData* volume)
{
  const double down[3] = { 0.0, 0.0, -1.0 };
  filter->SetInputData(volume);
  filter->KeyLightOff();
  filter->AddLight(rstest::Directional(down, 1.0));
  filter->SetRaysPerVoxel(1.0);
  filter->MultipleScatteringOff();
  filter->SetImageSize(Pixels, Pixels);
}

bool SameArray(vtkDataArray* a, vtkDataArray* b)
{
  return a && b && a->GetNumberOfValues() == b->GetNumberOfValues() &&
    a->GetDataType() == b->GetDataType() &&
    std::memcmp(a->GetVoidPointer(0), b->GetVoidPointer(0),
      static_cast<std::size_t>(a->GetNumberOfValues()) * a->GetDataTypeSize()) == 0;
}
}

int TestRefractiveScatteringViewAbort(int, char*[])
{
  bool ok = true;
  const double origin[3] = { -1.0, -1.0, -1.0 };
  auto volume = rstest::MakeVolume(N, N, N, 2.0 / (N - 1), origin,
    [](int, int, int, float* s, float* a, float& n)
    {
      for (int c = 0; c < 3; ++c)
      {
        s[c] = 2.0f;
        a[c] = 0.2f;
      }
      n = 1.0f;
    });

  vtkNew<vtkRefractiveScatteringFilter> filter;
  Configure(filter, volume);
  vtkNew<rstest::ErrorObserver> messages;
  filter->AddObserver(vtkCommand::ErrorEvent, messages);
  filter->AddObserver(vtkCommand::WarningEvent, messages);
  vtkNew<AbortInViewPass> aborter;
  filter->AddObserver(vtkCommand::ProgressEvent, aborter);

  // 1. The run aborted in the view pass.
  const auto t0 = Clock::now();
  filter->Update();
  const auto t1 = Clock::now();
  const double latency = aborter->Requested ? Seconds(aborter->RequestTime, t1) : -1.0;
  std::printf("aborted at progress %.3f, %.2f s after the start; Update() returned %.3f s later\n",
    aborter->ProgressAtRequest, aborter->Requested ? Seconds(t0, aborter->RequestTime) : -1.0,
    latency);
  ok &= Check(aborter->Requested && aborter->ProgressAtRequest > 0.8,
    "the abort was requested during the view pass (progress > 0.8)");
  vtkImageData* out = filter->GetOutput(0);
  vtkImageData* image = vtkImageData::SafeDownCast(filter->GetOutputDataObject(1));
  ok &= Check(out->GetNumberOfPoints() == 0 && out->GetPointData()->GetNumberOfArrays() == 0,
    "port 0 (irradiance) is empty");
  ok &= Check(image && image->GetNumberOfPoints() == 0, "port 1 (image) is empty");
  ok &= Check(messages->ErrorCount == 0, "an abort is not an error");
  ok &= Check(messages->Warnings.find("view pass was aborted") != std::string::npos,
    "a warning says the view pass was aborted");

  // 2. The next run of the same filter: complete, the irradiance reused.
  aborter->Armed = false;
  aborter->MaxProgress = 0.0;
  messages->Clear();
  filter->SetAbortExecute(0);
  filter->Modified();
  const auto t2 = Clock::now();
  filter->Update();
  const double full = Seconds(t2, Clock::now());
  out = filter->GetOutput(0);
  image = vtkImageData::SafeDownCast(filter->GetOutputDataObject(1));
  std::printf("the next run (view pass only) takes %.2f s\n", full);
  ok &= Check(messages->ErrorCount == 0 && messages->Warnings.empty(),
    "the run after the abort reports no error or warning");
  ok &= Check(aborter->MaxProgress >= 1.0, "the run after the abort reached progress 1");
  ok &= Check(rstest::Field(out, "IrradianceReused", 0) == 1.0,
    "it reuses the irradiance of the aborted run (IrradianceReused = 1)");
  ok &= Check(latency >= 0.0 && (latency < 0.6 * full || latency < 0.25),
    "the abort returned before the rest of the image was rendered");
  ok &= Check(out->GetNumberOfPoints() == N * N * N, "port 0 has all the input's points");
  ok &= Check(image && image->GetNumberOfPoints() == Pixels * Pixels, "port 1 has all the pixels");

  // 3. Both outputs equal a fresh filter's, bit for bit.
  vtkNew<vtkRefractiveScatteringFilter> fresh;
  Configure(fresh, volume);
  fresh->Update();
  vtkImageData* freshImage = vtkImageData::SafeDownCast(fresh->GetOutputDataObject(1));
  ok &= Check(SameArray(out->GetPointData()->GetArray("Irradiance"),
                fresh->GetOutput(0)->GetPointData()->GetArray("Irradiance")),
    "the irradiance equals a fresh filter's, bit for bit");
  ok &= Check(image && freshImage &&
      SameArray(image->GetPointData()->GetArray("Radiance"),
        freshImage->GetPointData()->GetArray("Radiance")),
    "the image's radiance equals a fresh filter's, bit for bit");
  vtkDataArray* radiance = image ? image->GetPointData()->GetArray("Radiance") : nullptr;
  ok &= Check(radiance && radiance->GetRange(1)[1] > 0.0, "the image is not black");

  std::printf("%s\n", ok ? "VIEW-ABORT-OK" : "VIEW-ABORT-FAILED");
  return ok ? 0 : 1;
}
