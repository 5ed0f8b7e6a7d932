// Multiple scattering through the whole filter, and its energy budget.
// The lattice is linear and time-invariant, so once converged
// (threshold 1e-6) Blocked and Global agree within 1e-4, and so do Concurrent
// and Sequential, at albedo 0.5 and 0.99, and after convergence less than
// 1e-3 of the injected power is left in the lattice. Bookkeeping guards
// (1e-5, not physics): the marching's entered power = absorbed + escaped +
// in flight + scattered; the lattice receives the scattered power; it equals
// absorbed + escaped + remaining in the lattice; Irradiance =
// DirectIrradiance + ScatteredIrradiance. The Automatic lattice mode and
// schedule (the defaults) run Global and Sequential on a CPU device (these
// tests run on PoCL's): the field data LatticeMode and Schedule say so, and
// the irradiance is bit for bit the explicit Global + Sequential run's;
// explicit choices are reported as given. LatticeExtrapolation (the default)
// stops albedo 0.99 in fewer steps than the plain iteration, both within 1e-3
// of the fluence converged to 1e-6, and so is a rough heterogeneous medium.
#include "rsTestUtilities.h"
#include "vtkRefractiveScatteringFilter.h"

#include <vtkStringArray.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace
{
vtkSmartPointer<vtkImageData> Sphere(double albedo)
{
  const int n = 24;
  const double origin[3] = { -11.5, -11.5, -11.5 };
  return rstest::MakeVolume(n, n, n, 1.0, origin,
    [&](int i, int j, int k, float* s, float* a, float&)
    {
      const double x = origin[0] + i, y = origin[1] + j, z = origin[2] + k;
      if (x * x + y * y + z * z <= 10.0 * 10.0)
      {
        const float sigmaT[3] = { 0.5f, 1.0f, 2.0f };
        for (int c = 0; c < 3; ++c)
        {
          s[c] = static_cast<float>(albedo) * sigmaT[c];
          a[c] = static_cast<float>(1.0 - albedo) * sigmaT[c];
        }
      }
    });
}

vtkSmartPointer<vtkImageData> Run(vtkImageData* volume, int lattice, int schedule)
{
  vtkNew<vtkRefractiveScatteringFilter> f;
  f->RenderImageOff(); // the irradiance volume only
  f->SetInputData(volume);
  f->SetLattice(lattice);
  f->SetSchedule(schedule);
  f->SetConvergenceThreshold(1e-6);
  f->SetMaxIterations(1000000);
  f->SetRaysPerVoxel(2);
  f->Update();
  auto out = vtkSmartPointer<vtkImageData>::New();
  out->ShallowCopy(f->GetOutput());
  return out;
}

std::string FieldString(vtkImageData* out, const char* name)
{
  auto* a = vtkStringArray::SafeDownCast(out->GetFieldData()->GetAbstractArray(name));
  return a && a->GetNumberOfValues() == 1 ? a->GetValue(0) : std::string("(missing)");
}

double WorstRelative(vtkDataArray* a, vtkDataArray* b)
{
  double peak = 0.0;
  for (vtkIdType i = 0; i < a->GetNumberOfValues(); ++i)
  {
    peak = std::max(peak, std::abs(a->GetComponent(i / 3, i % 3)));
  }
  double worst = 0.0;
  for (vtkIdType i = 0; i < a->GetNumberOfValues(); ++i)
  {
    const double x = a->GetComponent(i / 3, i % 3), y = b->GetComponent(i / 3, i % 3);
    // relative where the fluence matters (above 1e-3 of the peak)
    if (std::abs(x) > 1e-3 * peak)
    {
      worst = std::max(worst, std::abs(y / x - 1.0));
    }
  }
  return worst;
}
}

int TestRefractiveScatteringLattice(int, char*[])
{
  bool ok = true;
  for (double albedo : { 0.5, 0.99 })
  {
    auto volume = Sphere(albedo);
    auto blockedConcurrent = Run(
      volume, vtkRefractiveScatteringFilter::BLOCKED, vtkRefractiveScatteringFilter::CONCURRENT);
    auto global =
      Run(volume, vtkRefractiveScatteringFilter::GLOBAL, vtkRefractiveScatteringFilter::CONCURRENT);
    auto sequential = Run(
      volume, vtkRefractiveScatteringFilter::BLOCKED, vtkRefractiveScatteringFilter::SEQUENTIAL);
    vtkDataArray* ref = rstest::Array(blockedConcurrent, "ScatteredIrradiance");
    if (!ref || !rstest::Array(global, "ScatteredIrradiance") ||
      !rstest::Array(sequential, "ScatteredIrradiance"))
    {
      std::printf("ERROR: missing output\n");
      return 1;
    }
    char what[128];
    std::snprintf(what, sizeof(what), "albedo %.2f: Blocked vs Global, worst voxel", albedo);
    ok &= rstest::Near(
      what, 1.0 + WorstRelative(ref, rstest::Array(global, "ScatteredIrradiance")), 1.0, 1e-4);
    std::snprintf(what, sizeof(what), "albedo %.2f: Concurrent vs Sequential, worst voxel", albedo);
    ok &= rstest::Near(
      what, 1.0 + WorstRelative(ref, rstest::Array(sequential, "ScatteredIrradiance")), 1.0, 1e-4);
    if (albedo == 0.5)
    {
      auto automatic = Run(volume, vtkRefractiveScatteringFilter::AUTOMATIC_LATTICE,
        vtkRefractiveScatteringFilter::AUTOMATIC_SCHEDULE);
      auto globalSequential = Run(
        volume, vtkRefractiveScatteringFilter::GLOBAL, vtkRefractiveScatteringFilter::SEQUENTIAL);
      const bool named = FieldString(automatic, "LatticeMode") == "Global" &&
        FieldString(automatic, "Schedule") == "Sequential" &&
        FieldString(blockedConcurrent, "LatticeMode") == "Blocked" &&
        FieldString(blockedConcurrent, "Schedule") == "Concurrent" &&
        FieldString(global, "LatticeMode") == "Global" &&
        FieldString(sequential, "Schedule") == "Sequential";
      std::printf("%s Automatic on a CPU device ran %s + %s (explicit: %s + %s, %s, %s)\n",
        named ? "  ok " : "ERROR: ", FieldString(automatic, "LatticeMode").c_str(),
        FieldString(automatic, "Schedule").c_str(),
        FieldString(blockedConcurrent, "LatticeMode").c_str(),
        FieldString(blockedConcurrent, "Schedule").c_str(),
        FieldString(global, "LatticeMode").c_str(), FieldString(sequential, "Schedule").c_str());
      ok &= named;
      ok &= rstest::Near("Automatic = explicit Global + Sequential, worst voxel",
        1.0 +
          WorstRelative(
            rstest::Array(globalSequential, "Irradiance"), rstest::Array(automatic, "Irradiance")),
        1.0, 0.0);
    }
    std::printf(
      "      lattice steps: blocked %.0f, global %.0f, sequential %.0f; converged %.0f %.0f %.0f\n",
      rstest::Field(blockedConcurrent, "LatticeIterations"),
      rstest::Field(global, "LatticeIterations"), rstest::Field(sequential, "LatticeIterations"),
      rstest::Field(blockedConcurrent, "LatticeConverged"),
      rstest::Field(global, "LatticeConverged"), rstest::Field(sequential, "LatticeConverged"));

    vtkImageData* out = blockedConcurrent;
    for (int c = 0; c < 3; ++c)
    {
      const double entered = rstest::Field(out, "PowerEntered", c);
      const double scattered = rstest::Field(out, "PowerScattered", c);
      const double march = rstest::Field(out, "PowerAbsorbed", c) +
        rstest::Field(out, "PowerDiffuseAbsorbed", c) + rstest::Field(out, "PowerEscaped", c) +
        rstest::Field(out, "PowerInFlight", c) + scattered;
      const double carried =
        rstest::Field(out, "PowerReemitted", c) + rstest::Field(out, "PowerFloorReflected", c);
      const double injected = rstest::Field(out, "PowerLatticeInjected", c);
      const double lattice = rstest::Field(out, "PowerLatticeAbsorbed", c) +
        rstest::Field(out, "PowerLatticeEscaped", c) + rstest::Field(out, "PowerInLattice", c);
      std::snprintf(what, sizeof(what), "albedo %.2f ch %d: marching budget closes", albedo, c);
      ok &= rstest::Bookkeeping(what, march, entered + carried);
      std::snprintf(
        what, sizeof(what), "albedo %.2f ch %d: lattice gets what was scattered", albedo, c);
      ok &= rstest::Bookkeeping(what, injected, scattered);
      std::snprintf(what, sizeof(what), "albedo %.2f ch %d: lattice budget closes", albedo, c);
      ok &= rstest::Bookkeeping(what, lattice, injected);
      // Converged to 1e-6: (almost) nothing may be left in the lattice, e.g.
      // stranded next to the medium where the lattice does not diffuse.
      const double left = rstest::Field(out, "PowerInLattice", c) / injected;
      std::printf("%s albedo %.2f ch %d: %.2e of the injected power left in the lattice (< 1e-3)\n",
        left < 1e-3 ? "  ok " : "ERROR: ", albedo, c, left);
      ok &= left < 1e-3;
    }
    vtkDataArray* total = rstest::Array(out, "Irradiance");
    vtkDataArray* direct = rstest::Array(out, "DirectIrradiance");
    double worst = 0.0;
    for (vtkIdType i = 0; i < total->GetNumberOfTuples(); ++i)
    {
      worst = std::max(worst,
        std::abs(total->GetComponent(i, 1) - direct->GetComponent(i, 1) - ref->GetComponent(i, 1)));
    }
    std::snprintf(
      what, sizeof(what), "albedo %.2f: Irradiance = Direct + Scattered (abs. error)", albedo);
    ok &= rstest::Bookkeeping(what, 1.0 + worst, 1.0);
  }
  {
    // LatticeExtrapolation at albedo 0.99 and the default threshold (1e-3):
    // fewer steps than the plain iteration, both within 1e-3 (relative L2 of
    // the scattered irradiance) of the plain iteration converged to 1e-6, and
    // the field data say which ran. DiffuseBounces 0, so that the difference
    // is the lattice's alone (the bounce rays would follow its escaped power).
    auto volume = Sphere(0.99);
    auto run = [&](bool extrapolate, double threshold, vtkImageData* input = nullptr)
    {
      vtkNew<vtkRefractiveScatteringFilter> f;
      f->RenderImageOff();
      f->SetInputData(input ? input : volume.GetPointer());
      f->SetRaysPerVoxel(2);
      f->SetDiffuseBounces(0);
      f->SetLatticeExtrapolation(extrapolate);
      f->SetConvergenceThreshold(threshold);
      f->SetMaxIterations(1000000);
      f->Update();
      auto out = vtkSmartPointer<vtkImageData>::New();
      out->ShallowCopy(f->GetOutput());
      return out;
    };
    auto truth = run(false, 1e-6);
    auto plain = run(false, 1e-3);
    auto fast = run(true, 1e-3);
    auto relativeL2 = [&](vtkImageData* out, vtkImageData* against = nullptr)
    {
      vtkDataArray* a = rstest::Array(out, "ScatteredIrradiance");
      vtkDataArray* b =
        rstest::Array(against ? against : truth.GetPointer(), "ScatteredIrradiance");
      double num = 0.0, den = 0.0;
      for (vtkIdType i = 0; a && b && i < b->GetNumberOfValues(); ++i)
      {
        const double x = a->GetComponent(i / 3, i % 3), y = b->GetComponent(i / 3, i % 3);
        num += (x - y) * (x - y);
        den += y * y;
      }
      return den > 0.0 ? std::sqrt(num / den) : 1.0;
    };
    const double plainSteps = rstest::Field(plain, "LatticeIterations");
    const double fastSteps = rstest::Field(fast, "LatticeIterations");
    const bool flags = rstest::Field(fast, "LatticeExtrapolated") == 1.0 &&
      rstest::Field(plain, "LatticeExtrapolated") == 0.0 &&
      rstest::Field(fast, "LatticeConverged") == 1.0 &&
      rstest::Field(plain, "LatticeConverged") == 1.0;
    std::printf("%s albedo 0.99: extrapolated %.0f steps, plain %.0f (fewer), flags %d\n",
      flags && fastSteps < plainSteps ? "  ok " : "ERROR: ", fastSteps, plainSteps, flags);
    ok &= flags && fastSteps < plainSteps;
    const double plainError = relativeL2(plain), fastError = relativeL2(fast);
    std::printf("%s albedo 0.99: relative L2 vs 1e-6: extrapolated %.2e (estimate %.2e), plain "
                "%.2e (< 1e-3)\n",
      fastError < 1e-3 && plainError < 1e-3 ? "  ok " : "ERROR: ", fastError,
      rstest::Field(fast, "LatticeErrorEstimate"), plainError);
    ok &= fastError < 1e-3 && plainError < 1e-3;

    // A heterogeneous medium with holes and a rough surface (sigma_t from
    // 0 to 4 per voxel, albedo 0.98), where the debts of the vacuum faces'
    // negative reflections are paid back slowly: whether the tail is
    // extrapolated or refused by its energy check, the default run is
    // within 1e-3 of the plain iteration to 1e-6.
    const double origin[3] = { -11.5, -11.5, -11.5 };
    auto rough = rstest::MakeVolume(24, 24, 24, 1.0, origin,
      [&](int i, int j, int k, float* ss, float* sa, float&)
      {
        const double x = origin[0] + i, y = origin[1] + j, z = origin[2] + k;
        const double noise =
          std::sin(0.9 * x + 1.3) * std::sin(0.7 * y + 0.4) * std::sin(1.1 * z + 2.1) +
          0.5 * std::sin(1.9 * x - 0.7 * z + 0.3);
        const double sigmaT = std::max(0.0, 1.0 + 2.0 * noise);
        if (x * x + y * y + z * z <= 10.0 * 10.0 && sigmaT > 0.0)
        {
          for (int c = 0; c < 3; ++c)
          {
            ss[c] = static_cast<float>(0.98 * sigmaT);
            sa[c] = static_cast<float>(0.02 * sigmaT);
          }
        }
      });
    auto roughTruth = run(false, 1e-6, rough);
    auto roughFast = run(true, 1e-3, rough);
    const double roughError = relativeL2(roughFast, roughTruth);
    std::printf(
      "%s rough medium: relative L2 vs 1e-6 %.2e (< 1e-3), %.0f steps, extrapolated %.0f, "
      "estimate %.2e\n",
      roughError < 1e-3 ? "  ok " : "ERROR: ", roughError,
      rstest::Field(roughFast, "LatticeIterations"),
      rstest::Field(roughFast, "LatticeExtrapolated"),
      rstest::Field(roughFast, "LatticeErrorEstimate"));
    ok &= roughError < 1e-3;
  }
  {
    // Hitting MaxIterations: a warning with the missing fraction, output kept.
    auto volume = Sphere(0.999);
    vtkNew<vtkRefractiveScatteringFilter> f;
    f->RenderImageOff(); // the irradiance volume only
    vtkNew<rstest::ErrorObserver> obs;
    f->AddObserver(vtkCommand::WarningEvent, obs);
    f->AddObserver(vtkCommand::ErrorEvent, obs);
    f->SetInputData(volume);
    f->SetMaxIterations(16);
    f->SetRaysPerVoxel(1);
    f->Update();
    const bool warned = obs->Warnings.find("MaxIterations") != std::string::npos;
    const bool flagged = rstest::Field(f->GetOutput(), "LatticeConverged") == 0.0 &&
      rstest::Field(f->GetOutput(), "LatticeIterations") >= 16.0;
    const bool output = rstest::Array(f->GetOutput(), "ScatteredIrradiance") != nullptr;
    std::printf("%s MaxIterations 16 at albedo 0.999: warning %d, not converged %d, output %d\n",
      (warned && flagged && output && obs->ErrorCount == 0) ? "  ok " : "ERROR: ", warned, flagged,
      output);
    ok &= warned && flagged && output && obs->ErrorCount == 0;
  }
  return ok ? 0 : 1;
}
