// vtkOpticalMaterialFilter: exact piecewise-linear values of sigma_s,
// sigma_a and n at chosen scalars (absolute and normalised control points,
// a step, clamping beyond the ends, Density), any numeric input type, NaN
// scalars as vacuum, the input left untouched, and the bad-input errors.
#include "vtkCommand.h"
#include "vtkDataObject.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkOpticalMaterialFilter.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkShortArray.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"

#include "rsTestUtilities.h"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace
{
/** A 4 x 3 x 2 image whose point array `a` holds `values` (cycled). */
vtkSmartPointer<vtkImageData> Image(vtkDataArray* a, const std::vector<double>& values)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(4, 3, 2);
  a->SetNumberOfComponents(1);
  a->SetNumberOfTuples(24);
  for (vtkIdType i = 0; i < 24; ++i)
  {
    a->SetComponent(i, 0, values[i % values.size()]);
  }
  image->GetPointData()->SetScalars(a);
  return image;
}

std::string Quiet(std::string text)
{
  for (std::size_t p = text.find("ERROR: "); p != std::string::npos; p = text.find("ERROR: "))
  {
    text.replace(p, 7, "(error) ");
  }
  return text;
}

/** Compares point p of the output with sigma_t, albedo (RGB) and n. */
bool Expect(
  vtkImageData* out, vtkIdType p, double sigmaT, const double albedo[3], double n, const char* what)
{
  vtkDataArray* ss = out->GetPointData()->GetArray("sigma_s");
  vtkDataArray* sa = out->GetPointData()->GetArray("sigma_a");
  vtkDataArray* ni = out->GetPointData()->GetArray("n");
  if (!ss || !sa || !ni || ss->GetNumberOfComponents() != 3 || sa->GetNumberOfComponents() != 3)
  {
    std::printf("ERROR: %s: the output lacks sigma_s, sigma_a or n\n", what);
    return false;
  }
  bool ok = std::abs(ni->GetComponent(p, 0) - n) < 1e-6;
  for (int c = 0; c < 3; ++c)
  {
    ok = ok && std::abs(ss->GetComponent(p, c) - albedo[c] * sigmaT) < 1e-6 * (1 + sigmaT) &&
      std::abs(sa->GetComponent(p, c) - (1.0 - albedo[c]) * sigmaT) < 1e-6 * (1 + sigmaT);
  }
  std::printf("%s: sigma_s (%g, %g, %g), sigma_a (%g, %g, %g), n %g\n", what,
    ss->GetComponent(p, 0), ss->GetComponent(p, 1), ss->GetComponent(p, 2), sa->GetComponent(p, 0),
    sa->GetComponent(p, 1), sa->GetComponent(p, 2), ni->GetComponent(p, 0));
  if (!ok)
  {
    std::printf("ERROR: %s: expected sigma_t %g, albedo (%g, %g, %g), n %g\n", what, sigmaT,
      albedo[0], albedo[1], albedo[2], n);
  }
  return ok;
}
}

int TestOpticalMaterial(int, char*[])
{
  bool ok = true;

  // Absolute control points on a short array.
  {
    vtkNew<vtkShortArray> a;
    a->SetName("density");
    // The 24 points cycle through these scalars.
    auto image = Image(a, { -10, 0, 50, 100, 150, 200, 250, 75 });
    const vtkMTimeType before = image->GetMTime();
    vtkNew<vtkOpticalMaterialFilter> f;
    f->SetInputData(image);
    f->UseScalarRangeOff();
    f->SetDensity(2.0);
    f->RemoveAllExtinctionPoints();
    f->AddExtinctionPoint(200, 4); // unsorted on purpose
    f->AddExtinctionPoint(0, 0);
    f->AddExtinctionPoint(100, 2);
    f->AddExtinctionPoint(100, 4); // a step at 100: 4 at and after it
    f->RemoveAllAlbedoPoints();
    f->AddAlbedoPoint(0, 1.0, 0.0, 0.5);
    f->AddAlbedoPoint(200, 0.0, 1.0, 0.5);
    f->RemoveAllIndexPoints();
    f->AddIndexPoint(0, 1.0);
    f->AddIndexPoint(200, 1.4);
    f->Update();
    vtkImageData* out = f->GetOutput();
    const double a0[3] = { 1.0, 0.0, 0.5 }, a50[3] = { 0.75, 0.25, 0.5 },
                 a75[3] = { 0.625, 0.375, 0.5 }, a100[3] = { 0.5, 0.5, 0.5 },
                 a150[3] = { 0.25, 0.75, 0.5 }, a200[3] = { 0.0, 1.0, 0.5 };
    ok &= Expect(out, 0, 0.0, a0, 1.0, "s = -10 (below the first point)");
    ok &= Expect(out, 1, 0.0, a0, 1.0, "s = 0");
    ok &= Expect(out, 2, 2.0 * 1.0, a50, 1.1, "s = 50");
    ok &= Expect(out, 7, 2.0 * 1.5, a75, 1.15, "s = 75");
    ok &= Expect(out, 3, 2.0 * 4.0, a100, 1.2, "s = 100 (the step)");
    ok &= Expect(out, 4, 2.0 * 4.0, a150, 1.3, "s = 150");
    ok &= Expect(out, 5, 2.0 * 4.0, a200, 1.4, "s = 200");
    ok &= Expect(out, 6, 2.0 * 4.0, a200, 1.4, "s = 250 (beyond the last point)");
    // The input is untouched; the output shares its scalar array.
    if (image->GetMTime() != before || image->GetPointData()->GetNumberOfArrays() != 1 ||
      out->GetPointData()->GetArray("density") != a.GetPointer() || out->GetNumberOfPoints() != 24)
    {
      std::printf("ERROR: the input was modified or not passed through\n");
      ok = false;
    }
  }

  // Defaults (normalised range) on unsigned char, float with NaN.
  {
    vtkNew<vtkUnsignedCharArray> a;
    a->SetName("ct");
    auto image = Image(a, { 20, 120, 70, 45 }); // range [20, 120]
    vtkNew<vtkOpticalMaterialFilter> f;
    f->SetInputData(image);
    f->Update();
    const double grey[3] = { 0.9, 0.9, 0.9 };
    ok &= Expect(f->GetOutput(), 0, 0.0, grey, 1.0, "defaults, minimum");
    ok &= Expect(f->GetOutput(), 1, 1.0, grey, 1.0, "defaults, maximum");
    ok &= Expect(f->GetOutput(), 2, 0.5, grey, 1.0, "defaults, mid-range");
    ok &= Expect(f->GetOutput(), 3, 0.25, grey, 1.0, "defaults, quarter range");

    vtkNew<vtkFloatArray> b;
    b->SetName("field");
    auto fimage = Image(b, { -2.0, std::nan(""), 6.0, 0.0 }); // range [-2, 6]
    vtkNew<vtkOpticalMaterialFilter> g;
    g->SetInputData(fimage);
    g->RemoveAllIndexPoints();
    g->AddIndexPoint(0.0, 1.0);
    g->AddIndexPoint(1.0, 1.8);
    g->Update();
    const double zero[3] = { 0.0, 0.0, 0.0 };
    ok &= Expect(g->GetOutput(), 1, 0.0, zero, 1.0, "NaN scalar (vacuum)");
    ok &= Expect(g->GetOutput(), 3, 0.25, grey, 1.2, "float, normalised 0.25");
  }

  // The extinction from a vtkPiecewiseFunction (ParaView's editor), in the
  // normalised range: a step from 0 to 1 at the middle, then 1 -> 0.5.
  {
    vtkNew<vtkDoubleArray> a;
    a->SetName("s");
    auto image = Image(a, { 0.0, 4.0, 5.0, 7.5, 10.0, 2.0 }); // range [0, 10]
    vtkNew<vtkPiecewiseFunction> function;
    function->AddPoint(0.0, 0.0);
    function->AddPoint(0.4, 0.0);
    function->AddPoint(0.6, 1.0);
    function->AddPoint(1.0, 0.5);
    vtkNew<vtkOpticalMaterialFilter> f;
    f->SetInputData(image);
    f->SetExtinctionFunction(function);
    f->Update();
    const double grey[3] = { 0.9, 0.9, 0.9 };
    // Off: the points (default ramp) are used.
    ok &= Expect(f->GetOutput(), 3, 0.75, grey, 1.0, "function set but off: the ramp");
    f->UseExtinctionFunctionOn();
    f->SetDensity(4.0);
    f->Update();
    ok &= Expect(f->GetOutput(), 0, 0.0, grey, 1.0, "function, s = 0");
    ok &= Expect(f->GetOutput(), 2, 4.0 * 0.5, grey, 1.0, "function, s = 0.5");
    ok &= Expect(f->GetOutput(), 3, 4.0 * 0.8125, grey, 1.0, "function, s = 0.75");
    ok &= Expect(f->GetOutput(), 4, 4.0 * 0.5, grey, 1.0, "function, s = 1");
    // Editing the function re-executes the filter (its MTime is watched).
    function->AddPoint(1.0, 0.25);
    f->Update();
    ok &= Expect(f->GetOutput(), 4, 4.0 * 0.25, grey, 1.0, "function edited, s = 1");
  }

  // Bad input: an error, an empty output, then recovery.
  {
    vtkNew<vtkDoubleArray> a;
    a->SetName("s");
    auto image = Image(a, { 0, 1, 2 });
    vtkNew<vtkDoubleArray> v;
    v->SetName("vec");
    v->SetNumberOfComponents(3);
    v->SetNumberOfTuples(24);
    v->FillValue(1.0);
    image->GetPointData()->AddArray(v);
    auto flat = vtkSmartPointer<vtkImageData>::New();
    flat->SetDimensions(4, 4, 1);
    vtkNew<vtkDoubleArray> fa;
    fa->SetName("s");
    fa->SetNumberOfTuples(16);
    fa->FillValue(1.0);
    flat->GetPointData()->SetScalars(fa);

    struct Case
    {
      const char* Name;
      const char* Expect;
      void (*Setup)(vtkOpticalMaterialFilter*);
    };
    const Case cases[] = {
      { "missing array", "no numeric array named 'nope'",
        [](vtkOpticalMaterialFilter* f)
        { f->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "nope"); } },
      { "3-component array", "needs 1 value per point",
        [](vtkOpticalMaterialFilter* f)
        { f->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "vec"); } },
      { "2D input", "3D image", nullptr },
      { "negative extinction", "extinction must be non-negative",
        [](vtkOpticalMaterialFilter* f) { f->AddExtinctionPoint(0.5, -1.0); } },
      { "albedo above 1", "albedo must be in [0, 1]",
        [](vtkOpticalMaterialFilter* f) { f->AddAlbedoPoint(0.5, 0.5, 1.5, 0.5); } },
      { "index below 1", "the index must be in [1, 10]",
        [](vtkOpticalMaterialFilter* f) { f->AddIndexPoint(0.5, 0.9); } },
      { "empty extinction", "has no control point",
        [](vtkOpticalMaterialFilter* f) { f->RemoveAllExtinctionPoints(); } },
      { "NaN control point", "non-finite",
        [](vtkOpticalMaterialFilter* f) { f->AddIndexPoint(std::nan(""), 1.0); } },
      { "editor on without a function", "extinction function has no point",
        [](vtkOpticalMaterialFilter* f) { f->UseExtinctionFunctionOn(); } },
    };
    vtkNew<rstest::ErrorObserver> obs;
    for (const Case& c : cases)
    {
      vtkNew<vtkOpticalMaterialFilter> f;
      f->AddObserver(vtkCommand::ErrorEvent, obs);
      f->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, obs);
      f->SetInputData(image);
      f->Update(); // good first, so that a stale output would show
      const bool goodFirst = obs->ErrorCount == 0 && f->GetOutput()->GetNumberOfPoints() == 24;
      if (c.Setup)
      {
        c.Setup(f);
      }
      else
      {
        f->SetInputData(flat);
      }
      f->Update();
      const bool named = obs->Errors.find(c.Expect) != std::string::npos;
      std::printf("%s: %s", c.Name, Quiet(obs->Errors).c_str());
      if (!goodFirst || obs->ErrorCount != 1 || !named || f->GetOutput()->GetNumberOfPoints() != 0)
      {
        std::printf("ERROR: '%s': %d errors (expected one containing '%s'), %lld output points\n",
          c.Name, obs->ErrorCount, c.Expect,
          static_cast<long long>(f->GetOutput()->GetNumberOfPoints()));
        ok = false;
      }
      obs->Clear();
    }
    if (image->GetPointData()->GetNumberOfArrays() != 2)
    {
      std::printf("ERROR: the input was modified\n");
      ok = false;
    }
  }
  return !ok;
}
