// Without any OpenCL platform (ctest runs this with OCL_ICD_VENDORS pointing
// to an empty folder, so the ICD loader finds no driver), the filter reports
// a clear error and produces no output; it does not crash.
#include "rsTestUtilities.h"
#include "vtkRefractiveScatteringFilter.h"

int TestRefractiveScatteringNoDevice(int, char*[])
{
  const double origin[3] = { 0, 0, 0 };
  auto volume = rstest::MakeVolume(8, 8, 8, 1.0, origin,
    [](int, int, int, float* s, float* a, float&)
    {
      s[0] = s[1] = s[2] = 0.1f;
      a[0] = a[1] = a[2] = 0.1f;
    });
  vtkNew<vtkRefractiveScatteringFilter> filter;
  vtkNew<rstest::ErrorObserver> obs;
  filter->AddObserver(vtkCommand::ErrorEvent, obs);
  filter->SetInputData(volume);
  filter->Update();
  const bool empty = filter->GetOutput()->GetNumberOfPoints() == 0;
  const bool named = obs->Errors.find("No OpenCL platform or device found") != std::string::npos;
  const std::size_t at = obs->Errors.find("): ");
  std::printf("%s no OpenCL platform: %s\n", (empty && named) ? "  ok " : "ERROR: ",
    at == std::string::npos ? "(no error)" : obs->Errors.substr(at + 3).c_str());
  return (empty && named) ? 0 : 1;
}
