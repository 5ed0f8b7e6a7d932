/**
 * @file TestRefractiveScatteringAbort.cxx
 * @brief Aborting a long execution of vtkRefractiveScatteringFilter.
 *
 * A 64^3 volume with RaysPerVoxel 64 (about 340k rays) is lit from above. A
 * ProgressEvent observer calls SetAbortExecute(1) once the progress passes
 * 0.2. The test checks that Update() returns promptly after that request
 * (well before a full run would end), that the output is empty and a warning,
 * not an error, is reported; then that the next Update() of the same filter
 * gives a correct output: PowerEntered = E x the lit face area within 1%, and
 * the same irradiance, bit for bit, as a fresh filter.
 *
 * VTK 9.2 (ParaView 5.11): vtkAlgorithm::CheckAbort() returns true while
 * AbortExecute is set and marks the output aborted; the executive then
 * re-executes on the next Update() but does not reset AbortExecute, so the
 * one who aborted resets it (SetAbortExecute(0)) before running again.
 *
 * The absorption grows along x, so rays end by Russian roulette at different
 * depths and the progress (the fraction of finished rays) rises gradually.
 */
#include "rsTestUtilities.h"

#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkRefractiveScatteringFilter.h"
#include "vtkSmartPointer.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace
{
using Clock = std::chrono::steady_clock;

/** Aborts its filter once the progress passes Threshold (while Armed). */
class AbortAtProgress : public vtkCommand
{
public:
  static AbortAtProgress* New() { return new AbortAtProgress; }
  void Execute(vtkObject* caller, unsigned long, void* data) override
  {
    const double p = data ? *static_cast<double*>(data) : 0.0;
    ++this->Events;
    if (this->Verbose)
    {
      std::printf("  progress %.4f\n", p);
    }
    if (p > this->MaxProgress)
    {
      this->MaxProgress = p;
    }
    if (this->Armed && !this->Requested && p >= this->Threshold && p < 1.0)
    {
      this->Requested = true;
      this->ProgressAtRequest = p;
      this->RequestTime = Clock::now();
      static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1);
    }
  }
  void Reset()
  {
    this->Events = 0;
    this->MaxProgress = 0.0;
    this->Requested = false;
  }
  bool Armed = true;
  bool Verbose = true;
  bool Requested = false;
  double Threshold = 0.2;
  double MaxProgress = 0.0;
  double ProgressAtRequest = 0.0;
  int Events = 0;
  Clock::time_point RequestTime;
};

/** Counts executions (StartEvent is invoked before each RequestData). */
class CountStarts : public vtkCommand
{
public:
  static CountStarts* New() { return new CountStarts; }
  void Execute(vtkObject*, unsigned long, void*) override { ++this->Count; }
  int Count = 0;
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

constexpr int N = 64;
constexpr double E = 2.0;
constexpr double RaysPerVoxel = 64.0;

void Configure(vtkRefractiveScatteringFilter* filter, vtkImageData* volume)
{
  const double down[3] = { 0.0, 0.0, -1.0 };
  filter->SetInputData(volume);
  filter->KeyLightOff();
  filter->AddLight(rstest::Directional(down, E));
  filter->SetRaysPerVoxel(RaysPerVoxel);
}
}

int TestRefractiveScatteringAbort(int, char*[])
{
  bool ok = true;
  const double origin[3] = { 0.0, 0.0, 0.0 };
  auto volume = rstest::MakeVolume(N, N, N, 1.0, origin,
    [](int i, int, int, float* s, float* a, float& n)
    {
      const float sa = 0.5f * static_cast<float>(i) / static_cast<float>(N - 1);
      for (int c = 0; c < 3; ++c)
      {
        s[c] = 0.05f;
        a[c] = sa;
      }
      n = 1.0f;
    });

  vtkNew<vtkRefractiveScatteringFilter> filter;

  filter->RenderImageOff(); // the irradiance volume only
  Configure(filter, volume);
  vtkNew<rstest::ErrorObserver> messages;
  filter->AddObserver(vtkCommand::ErrorEvent, messages);
  filter->AddObserver(vtkCommand::WarningEvent, messages);
  vtkNew<AbortAtProgress> aborter;
  filter->AddObserver(vtkCommand::ProgressEvent, aborter);
  vtkNew<CountStarts> starts;
  filter->AddObserver(vtkCommand::StartEvent, starts);

  // 1. The aborted run.
  const auto t0 = Clock::now();
  filter->Update();
  const auto t1 = Clock::now();
  const double total = Seconds(t0, t1);
  const double latency = aborter->Requested ? Seconds(aborter->RequestTime, t1) : -1.0;
  std::printf("aborted run: %d progress events, abort requested at progress %.3f after %.2f s, "
              "Update() returned %.3f s later (%.2f s in all)\n",
    aborter->Events, aborter->ProgressAtRequest,
    aborter->Requested ? Seconds(t0, aborter->RequestTime) : -1.0, latency, total);
  ok &= Check(aborter->Requested, "the progress passed 0.2 and the abort was requested");
  ok &= Check(aborter->ProgressAtRequest < 0.5, "the abort came before half of the rays ended");
  ok &= Check(latency >= 0.0 && latency < 5.0, "Update() returned within 5 s of the request");
  vtkImageData* out = filter->GetOutput();
  ok &= Check(out->GetNumberOfPoints() == 0, "the aborted run's output is empty");
  ok &= Check(out->GetPointData()->GetArray("Irradiance") == nullptr,
    "the aborted run's output has no Irradiance array");
  ok &= Check(messages->ErrorCount == 0, "an abort is not an error");
  ok &= Check(messages->Warnings.find("aborted") != std::string::npos,
    "a warning says the light transport was aborted");
  if (messages->ErrorCount)
  {
    std::printf("errors:\n%s", messages->Errors.c_str());
  }

  // VTK 9.2's executive does not reset AbortExecute: whoever aborts resets it
  // (a filter that still has it set aborts again at its first progress check).
  std::printf("AbortExecute after the aborted Update(): %d\n", filter->GetAbortExecute() ? 1 : 0);

  // 2. The next execution of the same filter, not aborted.
  aborter->Armed = false;
  aborter->Reset();
  messages->Clear();
  filter->SetAbortExecute(0);
  filter->Modified();
  const int startsBefore = starts->Count;
  const auto t2 = Clock::now();
  filter->Update();
  const double full = Seconds(t2, Clock::now());
  ok &= Check(starts->Count == startsBefore + 1, "the filter executed once more");
  std::printf("a full run takes %.2f s\n", full);
  ok &= Check(messages->ErrorCount == 0 && messages->Warnings.empty(),
    "the run after the abort reports no error or warning");
  if (messages->ErrorCount || !messages->Warnings.empty())
  {
    std::printf("errors:\n%swarnings:\n%s", messages->Errors.c_str(), messages->Warnings.c_str());
  }
  ok &= Check(aborter->MaxProgress >= 1.0, "the run after the abort reached progress 1");
  ok &= Check(latency < 0.5 * full || latency < 0.25,
    "the abort returned in less than half a full run (or 0.25 s)");
  out = filter->GetOutput();
  ok &= Check(out->GetNumberOfPoints() == N * N * N, "the output has all the input's points");
  vtkDataArray* phi = out->GetPointData()->GetArray("Irradiance");
  ok &= Check(phi && phi->GetNumberOfTuples() == N * N * N && phi->GetNumberOfComponents() == 3,
    "the output has the Irradiance array");
  const double area = (N - 1) * (N - 1);
  for (int c = 0; c < 3; ++c)
  {
    ok &= rstest::Near(
      "PowerEntered = E x lit face area", rstest::Field(out, "PowerEntered", c), E * area, 0.01);
  }

  // 3. The same as a fresh filter's output, bit for bit.
  vtkNew<vtkRefractiveScatteringFilter> fresh;
  fresh->RenderImageOff(); // the irradiance volume only
  Configure(fresh, volume);
  fresh->Update();
  vtkDataArray* ref = fresh->GetOutput()->GetPointData()->GetArray("Irradiance");
  bool same = phi && ref && phi->GetNumberOfValues() == ref->GetNumberOfValues() &&
    phi->GetDataType() == ref->GetDataType();
  if (same)
  {
    same = std::memcmp(phi->GetVoidPointer(0), ref->GetVoidPointer(0),
             static_cast<std::size_t>(phi->GetNumberOfValues()) * phi->GetDataTypeSize()) == 0;
  }
  ok &= Check(same, "the irradiance after the abort equals a fresh filter's, bit for bit");

  std::printf("%s\n", ok ? "ABORT-OK" : "ABORT-FAILED");
  return ok ? 0 : 1;
}
