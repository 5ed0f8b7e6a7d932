/**
 * @file rsTestUtilities.h
 * @brief Shared helpers of the filter tests: material volumes, an error
 * observer, and access to the output arrays and field data.
 */
#ifndef rsTestUtilities_h
#define rsTestUtilities_h

#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkRefractiveScatteringFilter.h"
#include "vtkSmartPointer.h"

#include <cmath>
#include <cstdio>
#include <functional>
#include <string>

namespace rstest
{

/** Records error and warning messages instead of printing them. */
class ErrorObserver : public vtkCommand
{
public:
  static ErrorObserver* New() { return new ErrorObserver; }
  void Execute(vtkObject*, unsigned long event, void* data) override
  {
    const std::string msg = data ? static_cast<const char*>(data) : "";
    if (event == vtkCommand::ErrorEvent)
    {
      this->Errors += msg + "\n";
      ++this->ErrorCount;
    }
    else
    {
      this->Warnings += msg + "\n";
    }
  }
  void Clear()
  {
    this->Errors.clear();
    this->Warnings.clear();
    this->ErrorCount = 0;
  }
  std::string Errors, Warnings;
  int ErrorCount = 0;
};

/** A material volume filled by f(i, j, k, sigma_s[3], sigma_a[3], n). */
inline vtkSmartPointer<vtkImageData> MakeVolume(int nx, int ny, int nz, double spacing,
  const double origin[3], const std::function<void(int, int, int, float*, float*, float&)>& f,
  bool withIndex = true)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(nx, ny, nz);
  image->SetSpacing(spacing, spacing, spacing);
  image->SetOrigin(origin[0], origin[1], origin[2]);
  vtkNew<vtkFloatArray> ss, sa, n;
  ss->SetName("sigma_s");
  sa->SetName("sigma_a");
  n->SetName("n");
  ss->SetNumberOfComponents(3);
  sa->SetNumberOfComponents(3);
  const vtkIdType np = image->GetNumberOfPoints();
  ss->SetNumberOfTuples(np);
  sa->SetNumberOfTuples(np);
  n->SetNumberOfTuples(np);
  for (int k = 0; k < nz; ++k)
  {
    for (int j = 0; j < ny; ++j)
    {
      for (int i = 0; i < nx; ++i)
      {
        const vtkIdType id = i + static_cast<vtkIdType>(nx) * (j + static_cast<vtkIdType>(ny) * k);
        float s[3] = { 0, 0, 0 }, a[3] = { 0, 0, 0 }, idx = 1.0f;
        f(i, j, k, s, a, idx);
        ss->SetTypedTuple(id, s);
        sa->SetTypedTuple(id, a);
        n->SetValue(id, idx);
      }
    }
  }
  image->GetPointData()->AddArray(ss);
  image->GetPointData()->AddArray(sa);
  if (withIndex)
  {
    image->GetPointData()->AddArray(n);
  }
  return image;
}

/** A directional vtkLight travelling along `dir` with irradiance E (grey). */
inline vtkSmartPointer<vtkLight> Directional(const double dir[3], double E)
{
  auto l = vtkSmartPointer<vtkLight>::New();
  l->SetPositional(false);
  l->SetFocalPoint(0, 0, 0);
  l->SetPosition(-dir[0], -dir[1], -dir[2]);
  l->SetColor(1, 1, 1);
  l->SetIntensity(E);
  return l;
}

/** A positional vtkLight: point light for cone >= 90, else a spot. */
inline vtkSmartPointer<vtkLight> Positional(
  const double pos[3], const double focal[3], double I, double cone)
{
  auto l = vtkSmartPointer<vtkLight>::New();
  l->SetPositional(true);
  l->SetPosition(pos[0], pos[1], pos[2]);
  l->SetFocalPoint(focal[0], focal[1], focal[2]);
  l->SetColor(1, 1, 1);
  l->SetIntensity(I);
  l->SetConeAngle(cone);
  return l;
}

/** Runs the filter on `volume` lit by `light` alone; returns a copy of the output. */
inline vtkSmartPointer<vtkImageData> RunWithLight(
  vtkImageData* volume, vtkLight* light, double raysPerVoxel, bool multipleScattering = false)
{
  vtkNew<vtkRefractiveScatteringFilter> filter;
  filter->RenderImageOff(); // the irradiance volume only
  filter->SetMultipleScattering(multipleScattering);
  filter->SetInputData(volume);
  filter->KeyLightOff();
  filter->AddLight(light);
  filter->SetRaysPerVoxel(raysPerVoxel);
  filter->Update();
  auto out = vtkSmartPointer<vtkImageData>::New();
  out->ShallowCopy(filter->GetOutput());
  return out;
}

inline vtkDataArray* Array(vtkImageData* image, const char* name)
{
  return image->GetPointData()->GetArray(name);
}

inline double Field(vtkImageData* image, const char* name, int component = 0)
{
  vtkDataArray* a = image->GetFieldData()->GetArray(name);
  return a ? a->GetComponent(0, component) : std::nan("");
}

/** Prints and checks |measured / expected - 1| <= tol. */
inline bool Near(const char* what, double measured, double expected, double tol)
{
  const double rel = std::abs(measured / expected - 1.0);
  const bool ok = rel <= tol;
  std::printf("%s %-56s measured %.6g expected %.6g rel. error %.2e (tol %.1e)\n",
    ok ? "  ok " : "ERROR: ", what, measured, expected, rel, tol);
  return ok;
}

/**
 * A bookkeeping guard, not a physics check: two sums of the same tallies
 * that agree by construction (a budget's terms and its total, a field and
 * its parts) must agree within 1e-5 relative, which catches a term lost or
 * counted twice but says nothing about the physics.
 */
inline bool Bookkeeping(const char* what, double measured, double expected)
{
  char label[192];
  std::snprintf(label, sizeof(label), "bookkeeping: %s", what);
  return Near(label, measured, expected, 1e-5);
}

}

#endif
