// A volume beyond the memory budget is refused in RequestUpdateExtent, before
// the source upstream allocates it: a wavelet of 4001^3 points (never
// allocated), the same through a piece request, and an ordinary volume under
// a budget that still runs.
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkRTAnalyticSource.h"
#include "vtkRefractiveScatteringFilter.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include "rsTestUtilities.h"

#include <cstdio>
#include <string>

namespace
{
int failures = 0;

void Check(bool ok, const char* what)
{
  std::printf("%s %s\n", ok ? "ok  " : "FAIL", what);
  failures += ok ? 0 : 1;
}

/** A filter on a wavelet of the given whole extent, its errors recorded. */
struct Setup
{
  vtkNew<vtkRTAnalyticSource> Source;
  vtkNew<vtkRefractiveScatteringFilter> Filter;
  vtkNew<rstest::ErrorObserver> Errors;

  explicit Setup(int last)
  {
    this->Source->SetWholeExtent(0, last, 0, last, 0, last);
    // A non-negative Gaussian (no sine terms) of peak 1 per world unit.
    this->Source->SetMaximum(1.0);
    this->Source->SetXMag(0.0);
    this->Source->SetYMag(0.0);
    this->Source->SetZMag(0.0);
    this->Filter->SetInputConnection(this->Source->GetOutputPort());
    // The wavelet's RTData as both coefficients: only the pipeline matters here.
    this->Filter->SetScatteringArrayName("RTData");
    this->Filter->SetAbsorptionArrayName("RTData");
    this->Filter->RenderImageOff();
    this->Filter->MultipleScatteringOff();
    this->Filter->AddObserver(vtkCommand::ErrorEvent, this->Errors);
    this->Filter->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, this->Errors);
  }
};
}

int TestRefractiveScatteringMemoryBudget(int, char*[])
{
  {
    Setup s(4000);
    s.Filter->Update();
    vtkImageData* out = s.Filter->GetOutput();
    Check(s.Errors->Errors.find("memory budget") != std::string::npos,
      "a 4001^3 wavelet is refused with a memory-budget error");
    Check(out->GetNumberOfPoints() == 0, "the output is empty");
    Check(s.Source->GetOutput()->GetNumberOfPoints() == 0, "the source allocated nothing");
  }
  {
    Setup s(4000);
    s.Filter->UpdatePiece(1, 4, 0);
    Check(s.Errors->Errors.find("memory budget") != std::string::npos,
      "a piece request is refused by the extent asked of the input");
    // The extent first: the point count of a huge extent overflows an int.
    const int* e = s.Source->GetOutput()->GetExtent();
    Check(e[1] < e[0] || e[3] < e[2] || e[5] < e[4], "the source executed on an empty extent");
    Check(s.Source->GetOutput()->GetNumberOfPoints() == 0, "the source allocated nothing");
  }
  {
    // 16^3 points: refused under a budget of one byte per point too few,
    // accepted under the default budget.
    Setup s(15);
    const double bytes = 16.0 * 16.0 * 16.0 * s.Filter->GetBytesPerPoint();
    s.Filter->SetMemoryBudget(bytes - 1.0);
    s.Filter->Update();
    Check(s.Errors->Errors.find("memory budget") != std::string::npos,
      "a small budget refuses a small volume");
    s.Errors->Clear();
    s.Filter->SetMemoryBudget(0.0);
    s.Filter->Update();
    Check(s.Errors->ErrorCount == 0 && s.Filter->GetOutput()->GetNumberOfPoints() == 16 * 16 * 16 &&
        s.Filter->GetOutput()->GetPointData()->GetArray("Irradiance") != nullptr,
      "an ordinary volume still runs");
    if (s.Errors->ErrorCount)
    {
      std::printf("%s", s.Errors->Errors.c_str());
    }
  }
  return failures == 0 ? 0 : 1;
}
