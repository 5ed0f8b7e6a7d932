// Convergence studies of our renderer (light pass + lattice + view pass,
// rs::LightTransport) against ground truth, one study per call:
//
//   TestValidationConvergence resolution [full]
//     sphere_a0950 point-sampled on N^3 grids over [-1, 1]^3 against Mitsuba's
//     ANALYTIC sphere (truth/sphere_a0950_continuum.*: the continuous scene, not
//     a grid), and against Mitsuba on the same N^3 grid where that truth exists
//     (truth/sphere_a0950_n<N>.*, N = 64: sphere_a0950). CI: N = 32, 64; full:
//     32, 48, 64, 96, 128 (and the errors against our own 128^3 image).
//   TestValidationConvergence stepsize [full]
//     StepSize (delta, in voxels) at 64^3: sphere_a0950 against its Mitsuba
//     truth (n = 1: straight rays, so delta should not matter) and
//     luneburg_lens against the reference renderer's truth (curved rays: the
//     eikonal integration error). CI: delta = 1, 0.5, 0.25; full adds 2 and
//     0.125 and graded_sphere; errors also against our own smallest delta.
//   TestValidationConvergence threshold [full]
//     ConvergenceThreshold at 64^3 on sphere_a0999 (albedo 0.999: the slowest
//     lattice convergence): lattice steps, the convergence test's estimate of
//     the remaining fluence, the real deficit of the scattered fluence against
//     the last run (CI: 1e-2 ... 1e-6, reference 1e-6; full: 1e-1 ... 1e-6 in
//     half decades, reference 1e-8, and the global lattice at 1e-3 ... 1e-5),
//     the image error against Mitsuba.
//
// Settings otherwise as TestValidationView (RaysPerVoxel 16, 64 x 64 view at
// 16 samples per pixel, the 128 x 128 truth averaged 2 x 2, the metrics of
// rsValidationScenes.h). All runs use the same seed, so runs that differ in
// one setting trace the same rays where the setting allows. With
// RS_CONVERGENCE_OUTPUT set to a directory, the study writes <dir>/<study>.csv
// (Reference/Testing/Validation/make_convergence_plots.py makes the plots and the
// section of Documentation/validation.md from them). The full sweeps also give
// our noise floor (the RMSE between two seeds / sqrt 2); the truth's comes
// from its standard errors.
//
// Asserted ("ERROR: " on failure; limits from the measured numbers of
// Documentation/validation.md, section Convergence, given in brackets):
//  resolution: at 64^3 relative RMSE <= 0.09 (0.0603) and energy within 0.022
//    of the continuum (1.0181: the 64^3 grid's own truth reads 1.0185 of the
//    continuum's, ours 0.9996 of it); the 32^3 RMSE >= 1.5 x the 64^3 one
//    (2.1 x); against Mitsuba on the same grid, the energy within 0.03 at 64^3
//    (0.9996) and its error at 32^3 >= 1.5 x that at 64^3 (0.9744).
//  stepsize: sphere_a0950's energy changes by <= 0.3% from delta 1 to 0.25
//    (0.11%), its RMSE against Mitsuba <= 0.065 at delta 1 ... 0.25 (0.047);
//    luneburg_lens within RMSE 0.10 of its truth at delta 0.25 (0.0659), its
//    error against our delta 0.25 image >= 2 x smaller at 0.5 than at 1
//    (0.0009 to 0.0002 with the leapfrog step, second order: 5 x; the Euler
//    step before it gave 3.2 x, first order 3).
//  threshold: converged, the steps grow as the threshold falls; where the
//    threshold is in [100 x reference, 1e-2] the scattered fluence still
//    missing is 0.5-1.5 x the threshold (0.93-0.98) and the estimate is within
//    10% of it (3%); the steps per decade within 10% of their mean (362,
//    geometric decay); at 1e-5 the RMSE and energy against Mitsuba within 1e-4
//    of 1e-6's; RMSE <= 0.09 at 1e-4 (0.0661). These are of the plain
//    iteration (LatticeExtrapolation off); with the default extrapolated
//    tail, at 1e-2 ... 1e-4: converged and extrapolated, the scattered
//    fluence within the threshold of the plain 1e-6 run's, fewer steps.
#include "rsLightTransport.h"
#include "rsValidationScenes.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#ifndef RS_VALIDATION_DIR
#error "RS_VALIDATION_DIR must name Reference/Testing/Validation"
#endif

namespace
{

struct Truth
{
  std::vector<float> image; //!< 64 x 64 (the 128 x 128 truth averaged 2 x 2)
  std::vector<float> se;    //!< its standard errors
};

struct Render
{
  std::vector<float> image;
  rs::TransportResult light;
  double seconds = 0.0;
};

bool LoadTruth(const std::string& name, const rs::validation::Scene& scene, Truth& t)
{
  const std::string dir = std::string(RS_VALIDATION_DIR) + "/truth/" + name;
  const int W = scene.camera.width, H = scene.camera.height;
  const std::vector<float> full =
    rs::validation::ReadFloats(dir + ".f32", 3 * static_cast<std::size_t>(W) * H);
  t.se =
    rs::validation::ReadFloats(dir + ".se64.f32", 3 * static_cast<std::size_t>(W / 2) * (H / 2));
  if (full.empty() || t.se.empty())
  {
    std::printf("ERROR: truth of %s missing\n", name.c_str());
    return false;
  }
  t.image = rs::validation::Downsample(full, W, H);
  return true;
}

/** Light pass + lattice + view pass of the scene at 64 x 64, 16 samples per pixel. */
bool RenderScene(rs::LightTransport& transport, const rs::validation::Scene& scene,
  const rs::TransportSettings& settings, Render& r)
{
  const auto start = std::chrono::steady_clock::now();
  const rs::MaterialVolume m = scene.material();
  r.light = rs::TransportResult();
  if (!transport.Run(m, scene.lights, settings, r.light))
  {
    std::printf("ERROR: light pass failed: %s\n", transport.LastError().c_str());
    return false;
  }
  std::vector<float> phi(r.light.directIrradiance.size());
  for (std::size_t i = 0; i < phi.size(); ++i)
  {
    phi[i] = r.light.directIrradiance[i] + r.light.scatteredIrradiance[i];
  }
  rs::ViewSettings view;
  view.camera = scene.camera;
  view.camera.width = scene.camera.width / 2;
  view.camera.height = scene.camera.height / 2;
  view.camera.samplesPerPixel = 16;
  view.environment = scene.environmentMap();
  rs::ViewResult image;
  rs::TransportSettings viewSettings = settings;
  viewSettings.materialVersion = 0; // the grid changes between calls
  if (!transport.Render(m, phi, scene.lights, rs::PlaneIrradiance(), viewSettings, view, image))
  {
    std::printf("ERROR: view pass failed: %s\n", transport.LastError().c_str());
    return false;
  }
  r.image = image.radiance;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return true;
}

rs::TransportSettings Defaults()
{
  return rs::validation::Settings();
}

/** Our own noise: half the relative RMSE between `r` and a run with another seed, times sqrt 2. */
double OursNoise(rs::LightTransport& transport, const rs::validation::Scene& scene,
  rs::TransportSettings settings, const Render& r)
{
  settings.seed = 12345;
  Render other;
  if (!RenderScene(transport, scene, settings, other))
  {
    return -1.0;
  }
  return rs::validation::Compare(other.image, r.image, nullptr, nullptr).rmse / std::sqrt(2.0);
}

/** sqrt(sum se^2 / sum t^2) over the pixels Compare selects: the truth's own share of the RMSE. */
double TruthNoise(const Truth& t)
{
  double tmax = 0.0;
  for (float x : t.image)
  {
    tmax = std::max(tmax, double(x));
  }
  double var = 0.0, den = 0.0;
  for (std::size_t p = 0; 3 * p < t.image.size(); ++p)
  {
    const double m = std::max({ t.image[3 * p], t.image[3 * p + 1], t.image[3 * p + 2] });
    if (m > 0.01 * tmax)
    {
      for (int c = 0; c < 3; ++c)
      {
        var += double(t.se[3 * p + c]) * t.se[3 * p + c];
        den += double(t.image[3 * p + c]) * t.image[3 * p + c];
      }
    }
  }
  return den > 0.0 ? std::sqrt(var / den) : 0.0;
}

double ScatteredTotal(const rs::TransportResult& r)
{
  double s = 0.0;
  for (float x : r.scatteredIrradiance)
  {
    s += x;
  }
  return s;
}

/** The point of largest direct irradiance (channel 0), in voxels from `focus`. */
double FocusError(
  const rs::validation::Scene& scene, const rs::TransportResult& r, const glm::dvec3& focus)
{
  const rs::Grid g = scene.grid();
  std::size_t best = 0;
  for (std::size_t i = 0; i < g.numberOfPoints(); ++i)
  {
    if (r.directIrradiance[3 * i] > r.directIrradiance[3 * best])
    {
      best = i;
    }
  }
  const int x = static_cast<int>(best % g.dims[0]);
  const int y = static_cast<int>((best / g.dims[0]) % g.dims[1]);
  const int z = static_cast<int>(best / (static_cast<std::size_t>(g.dims[0]) * g.dims[1]));
  return glm::length(g.origin + glm::dvec3(x, y, z) * g.spacing - focus) / g.spacing.x;
}

class Csv
{
public:
  explicit Csv(const std::string& study)
  {
    if (const char* dir = std::getenv("RS_CONVERGENCE_OUTPUT"))
    {
      this->Path = std::string(dir) + "/" + study + ".csv";
      this->Out.open(this->Path);
      if (!this->Out)
      {
        std::printf("ERROR: cannot write %s\n", this->Path.c_str());
      }
    }
  }
  ~Csv()
  {
    if (this->Out.is_open())
    {
      std::printf("wrote %s\n", this->Path.c_str());
    }
  }
  void Line(const std::string& line)
  {
    std::printf("CSV,%s\n", line.c_str());
    if (this->Out.is_open())
    {
      this->Out << line << "\n";
    }
  }

private:
  std::string Path;
  std::ofstream Out;
};

std::string Format(const char* fmt, ...) __attribute__((format(printf, 1, 2)));
std::string Format(const char* fmt, ...)
{
  char buffer[1024];
  va_list args;
  va_start(args, fmt);
  std::vsnprintf(buffer, sizeof(buffer), fmt, args);
  va_end(args);
  return buffer;
}

bool Check(bool condition, const std::string& message)
{
  if (!condition)
  {
    std::printf("ERROR: %s\n", message.c_str());
  }
  return condition;
}

//------------------------------------------------------------------------------
bool Resolution(bool full)
{
  rs::validation::Scene scene;
  Truth truth;
  if (!rs::validation::FindScene("sphere_a0950_continuum", scene) ||
    !LoadTruth("sphere_a0950_continuum", scene, truth))
  {
    return false;
  }
  const double pi = 3.14159265358979323846;
  const double R = scene.shapes[0].v[3];
  const std::vector<int> sizes =
    full ? std::vector<int>{ 32, 48, 64, 96, 128 } : std::vector<int>{ 32, 64 };
  rs::LightTransport transport;
  std::vector<Render> renders;
  std::vector<rs::validation::Comparison> cmps;
  std::vector<double> volumeRatio;
  std::vector<rs::validation::Comparison> gridVsOurs, gridVsContinuum;
  for (int n : sizes)
  {
    scene.n = n;
    scene.Build();
    // The point-sampled sphere: the trilinear field's integral is h^3 times the
    // sum of the point values, so its effective volume is h^3 x (points inside).
    std::size_t inside = 0;
    for (std::size_t i = 0; i < scene.sigma_s.size(); i += 3)
    {
      inside += scene.sigma_s[i] > 0.0f ? 1 : 0;
    }
    const double h = 2.0 / (n - 1);
    volumeRatio.push_back(inside * h * h * h / (4.0 / 3.0 * pi * R * R * R));
    Render r;
    if (!RenderScene(transport, scene, Defaults(), r))
    {
      return false;
    }
    renders.push_back(r);
    cmps.push_back(rs::validation::Compare(r.image, truth.image, nullptr, &truth.se));
    // Mitsuba on the same N^3 grid, where rendered (render_mitsuba_truth.py --grid N):
    // separates our solver's error at N from the grid's own (the grid truth against
    // the continuum).
    Truth gridTruth;
    const std::string gridName = n == 64 ? "sphere_a0950" : Format("sphere_a0950_n%d", n);
    std::ifstream probe(std::string(RS_VALIDATION_DIR) + "/truth/" + gridName + ".f32");
    if (probe && LoadTruth(gridName, scene, gridTruth))
    {
      gridVsOurs.push_back(
        rs::validation::Compare(r.image, gridTruth.image, nullptr, &gridTruth.se));
      gridVsContinuum.push_back(
        rs::validation::Compare(gridTruth.image, truth.image, nullptr, &truth.se));
      std::printf("resolution %3d^3: against Mitsuba on the same grid relative RMSE %.4f, energy "
                  "ratio %.4f; that grid truth against the continuum RMSE %.4f, energy %.4f\n",
        n, gridVsOurs.back().rmse, gridVsOurs.back().energyRatio, gridVsContinuum.back().rmse,
        gridVsContinuum.back().energyRatio);
    }
    else
    {
      gridVsOurs.push_back(rs::validation::Comparison());
      gridVsContinuum.push_back(rs::validation::Comparison());
    }
    std::printf("resolution %3d^3: %zu points inside (volume ratio %.4f, effective radius "
                "%.4f), relative RMSE %.4f, energy ratio %.4f, chi2 %.2f, %llu lattice steps, "
                "%.1f s\n",
      n, inside, volumeRatio.back(), R * std::cbrt(volumeRatio.back()), cmps.back().rmse,
      cmps.back().energyRatio, cmps.back().chi2,
      static_cast<unsigned long long>(r.light.lattice.iterations), r.seconds);
  }
  const std::size_t i64 = std::find(sizes.begin(), sizes.end(), 64) - sizes.begin();
  scene.n = 64;
  scene.Build();
  const double oursNoise = full ? OursNoise(transport, scene, Defaults(), renders[i64]) : -1.0;
  std::printf(
    "noise floors of the relative RMSE: truth %.4f, ours (64^3, two seeds; full sweep only) %.4f\n",
    TruthNoise(truth), oursNoise);

  Csv csv("resolution");
  csv.Line("n,spacing,volume_ratio,effective_radius,rmse,pixel_rmse,energy_ratio,chi2,"
           "rmse_vs_finest,energy_vs_finest,lattice_steps,seconds,truth_noise,ours_noise,"
           "rmse_vs_grid_truth,energy_vs_grid_truth,grid_truth_rmse,grid_truth_energy");
  for (std::size_t k = 0; k < sizes.size(); ++k)
  {
    const auto self =
      rs::validation::Compare(renders[k].image, renders.back().image, nullptr, nullptr);
    csv.Line(Format("%d,%.6f,%.5f,%.5f,%.5f,%.5f,%.5f,%.3f,%.5f,%.5f,%llu,%.2f,%.5f,%.5f,%.5f,"
                    "%.5f,%.5f,%.5f",
      sizes[k], 2.0 / (sizes[k] - 1), volumeRatio[k], R * std::cbrt(volumeRatio[k]), cmps[k].rmse,
      cmps[k].pixelRmse, cmps[k].energyRatio, cmps[k].chi2, self.rmse, self.energyRatio,
      static_cast<unsigned long long>(renders[k].light.lattice.iterations), renders[k].seconds,
      TruthNoise(truth), oursNoise, gridVsOurs[k].rmse, gridVsOurs[k].energyRatio,
      gridVsContinuum[k].rmse, gridVsContinuum[k].energyRatio));
  }
  bool ok = true;
  const auto& c32 = cmps.front();
  const auto& c64 = cmps[i64];
  // Measured: 64^3 relative RMSE 0.0603, energy ratio 1.0181; 32^3 0.1263 (2.1 x).
  ok &= Check(c64.rmse <= 0.09, Format("64^3 relative RMSE %.4f above 0.09", c64.rmse));
  ok &= Check(std::abs(c64.energyRatio - 1.0) <= 0.022,
    Format("64^3 energy ratio %.4f off by more than 0.022", c64.energyRatio));
  ok &= Check(c32.rmse >= 1.5 * c64.rmse,
    Format("32^3 relative RMSE %.4f not 1.5 x 64^3's %.4f", c32.rmse, c64.rmse));
  // Our solver's own energy error (against Mitsuba on the same grid; measured -5.1% at
  // 32^3, -2.2% at 64^3) shrinks with the spacing.
  const double b32 = std::abs(gridVsOurs.front().energyRatio - 1.0);
  const double b64 = std::abs(gridVsOurs[i64].energyRatio - 1.0);
  ok &= Check(gridVsOurs.front().energyRatio > 0.0 && gridVsOurs[i64].energyRatio > 0.0,
    "the grid truths truth/sphere_a0950_n32 and truth/sphere_a0950 are needed");
  ok &= Check(b64 <= 0.03,
    Format("64^3 energy against Mitsuba on the same grid off by %.4f, more than 0.03", b64));
  ok &= Check(b32 >= 1.5 * b64,
    Format("our energy error against Mitsuba on the grid at 32^3 (%.4f) is not 1.5 x 64^3's (%.4f)",
      b32, b64));
  return ok;
}

//------------------------------------------------------------------------------
bool StepSize(bool full)
{
  const std::vector<std::string> names = full
    ? std::vector<std::string>{ "sphere_a0950", "luneburg_lens", "graded_sphere" }
    : std::vector<std::string>{ "sphere_a0950", "luneburg_lens" };
  const std::vector<double> steps = full ? std::vector<double>{ 2.0, 1.0, 0.5, 0.25, 0.125 }
                                         : std::vector<double>{ 1.0, 0.5, 0.25 };
  rs::LightTransport transport;
  Csv csv("stepsize");
  csv.Line("scene,step,rmse,pixel_rmse,energy_ratio,chi2,rmse_vs_finest,energy_vs_finest,"
           "focus_voxels,march_steps,seconds,truth_noise,ours_noise");
  bool ok = true;
  for (const std::string& name : names)
  {
    rs::validation::Scene scene;
    Truth truth;
    if (!rs::validation::FindScene(name, scene) || !LoadTruth(name, scene, truth))
    {
      return false;
    }
    std::vector<Render> renders;
    std::vector<rs::validation::Comparison> cmps;
    for (double step : steps)
    {
      rs::TransportSettings s = Defaults();
      s.stepSize = step;
      Render r;
      if (!RenderScene(transport, scene, s, r))
      {
        return false;
      }
      renders.push_back(r);
      cmps.push_back(rs::validation::Compare(r.image, truth.image, nullptr, &truth.se));
    }
    const std::size_t iHalf = std::find(steps.begin(), steps.end(), 0.5) - steps.begin();
    const double oursNoise = full ? OursNoise(transport, scene, Defaults(), renders[iHalf]) : -1.0;
    std::printf(
      "%s: noise floors of the relative RMSE: truth %.4f, ours (two seeds; full sweep only) %.4f\n",
      name.c_str(), TruthNoise(truth), oursNoise);
    const bool lens = !scene.index.empty() && scene.index[0].kind == "luneburg";
    const glm::dvec3 focus = lens ? glm::dvec3(scene.index[0].v[0] + scene.index[0].v[3],
                                      scene.index[0].v[1], scene.index[0].v[2])
                                  : glm::dvec3(0.0);
    std::vector<rs::validation::Comparison> self;
    for (std::size_t k = 0; k < steps.size(); ++k)
    {
      self.push_back(
        rs::validation::Compare(renders[k].image, renders.back().image, nullptr, nullptr));
      const double focusError = lens ? FocusError(scene, renders[k].light, focus) : -1.0;
      std::printf("%s StepSize %.3f: relative RMSE %.4f, energy ratio %.4f, chi2 %.2f; against "
                  "StepSize %.3f: RMSE %.4f, energy %.4f; focus %.2f voxels; %.1f s\n",
        name.c_str(), steps[k], cmps[k].rmse, cmps[k].energyRatio, cmps[k].chi2, steps.back(),
        self[k].rmse, self[k].energyRatio, focusError, renders[k].seconds);
      csv.Line(Format("%s,%.4f,%.5f,%.5f,%.5f,%.3f,%.5f,%.5f,%.3f,%llu,%.2f,%.5f,%.5f",
        name.c_str(), steps[k], cmps[k].rmse, cmps[k].pixelRmse, cmps[k].energyRatio, cmps[k].chi2,
        self[k].rmse, self[k].energyRatio, focusError,
        static_cast<unsigned long long>(renders[k].light.steps), renders[k].seconds,
        TruthNoise(truth), oursNoise));
    }
    const std::size_t i1 = std::find(steps.begin(), steps.end(), 1.0) - steps.begin();
    const std::size_t iQuarter = std::find(steps.begin(), steps.end(), 0.25) - steps.begin();
    if (name == "sphere_a0950")
    {
      const double change =
        rs::validation::Compare(renders[i1].image, renders[iQuarter].image, nullptr, nullptr)
          .energyRatio;
      ok &= Check(std::abs(change - 1.0) <= 0.003,
        Format("sphere_a0950: energy changes by %.4f between StepSize 1 and 0.25", change - 1.0));
      for (std::size_t k = i1; k <= iQuarter; ++k)
      {
        ok &= Check(cmps[k].rmse <= 0.065,
          Format("sphere_a0950 StepSize %.3f: relative RMSE "
                 "%.4f above 0.065",
            steps[k], cmps[k].rmse));
      }
    }
    else if (name == "luneburg_lens")
    {
      ok &= Check(cmps[iQuarter].rmse <= 0.10,
        Format("luneburg_lens StepSize 0.25: relative RMSE %.4f above 0.10", cmps[iQuarter].rmse));
      const double e1 =
        rs::validation::Compare(renders[i1].image, renders[iQuarter].image, nullptr, nullptr).rmse;
      const double eHalf =
        rs::validation::Compare(renders[iHalf].image, renders[iQuarter].image, nullptr, nullptr)
          .rmse;
      // First-order integration (x += delta v / n, v += delta grad n) predicts
      // (1 - 0.25) / (0.5 - 0.25) = 3 for this ratio (second order: 5); measured 3.2.
      ok &= Check(e1 >= 2.0 * eHalf,
        Format("luneburg_lens: RMSE against StepSize 0.25 falls only from %.4f (StepSize 1) to "
               "%.4f (0.5), less than 2x",
          e1, eHalf));
    }
  }
  return ok;
}

//------------------------------------------------------------------------------
bool Threshold(bool full)
{
  rs::validation::Scene scene;
  Truth truth;
  if (!rs::validation::FindScene("sphere_a0999", scene) || !LoadTruth("sphere_a0999", scene, truth))
  {
    return false;
  }
  // The last threshold is the reference ("converged") run.
  const std::vector<double> thresholds = full
    ? std::vector<double>{ 1e-1, 3e-2, 1e-2, 3e-3, 1e-3, 3e-4, 1e-4, 3e-5, 1e-5, 3e-6, 1e-6, 1e-8 }
    : std::vector<double>{ 1e-2, 1e-3, 1e-4, 1e-5, 1e-6 };
  const double tightest = thresholds.back();
  rs::LightTransport transport;
  std::vector<Render> renders;
  for (double thr : thresholds)
  {
    // The study is of the lattice's own stopping rule and its estimate of
    // the fluence still to come: without the later bounces of the escaped
    // light, which converge the lattice again after each (lattice-boltzmann.md),
    // and of the plain iteration (the extrapolated one is checked below).
    rs::TransportSettings s = Defaults();
    s.convergenceThreshold = thr;
    s.diffuseBounces = 0;
    s.latticeExtrapolation = false;
    Render r;
    if (!RenderScene(transport, scene, s, r))
    {
      return false;
    }
    renders.push_back(r);
  }
  const Render& ref = renders.back();
  const double total = ScatteredTotal(ref.light);
  const std::size_t i4 = std::find(thresholds.begin(), thresholds.end(), 1e-4) - thresholds.begin();
  rs::TransportSettings noiseSettings = Defaults();
  noiseSettings.diffuseBounces = 0;
  const double oursNoise = full ? OursNoise(transport, scene, noiseSettings, renders[i4]) : -1.0;
  std::printf(
    "noise floors of the relative RMSE: truth %.4f, ours (two seeds; full sweep only) %.4f\n",
    TruthNoise(truth), oursNoise);
  // The global (unblocked) lattice, for the steps per decade (full sweep only).
  std::vector<double> globalThresholds;
  std::vector<Render> global;
  if (full)
  {
    for (double thr : { 1e-3, 1e-4, 1e-5 })
    {
      rs::TransportSettings s = Defaults();
      s.convergenceThreshold = thr;
      s.diffuseBounces = 0;
      s.lattice = rs::TransportSettings::LatticeMode::Global;
      Render r;
      if (!RenderScene(transport, scene, s, r))
      {
        return false;
      }
      globalThresholds.push_back(thr);
      global.push_back(r);
    }
  }

  Csv csv("threshold");
  csv.Line("lattice,threshold,lattice_steps,estimated_remaining,fluence_deficit,rmse,pixel_rmse,"
           "energy_ratio,chi2,rmse_vs_tightest,energy_vs_tightest,seconds,truth_noise,ours_noise");
  bool ok = true;
  auto row = [&](const char* lattice, double thr, const Render& r)
  {
    const auto cmp = rs::validation::Compare(r.image, truth.image, nullptr, &truth.se);
    const auto self = rs::validation::Compare(r.image, ref.image, nullptr, nullptr);
    const double deficit = 1.0 - ScatteredTotal(r.light) / total;
    std::printf("%s lattice, threshold %.0e: %6llu lattice steps, estimated remaining %.3e, real "
                "deficit of the scattered fluence against %.0e %.3e (%.3f x threshold); against "
                "Mitsuba RMSE %.5f, energy %.5f; against %.0e RMSE %.2e, energy %.7f; %.1f s\n",
      lattice, thr, static_cast<unsigned long long>(r.light.lattice.iterations),
      r.light.lattice.remainingFraction, tightest, deficit, deficit / thr, cmp.rmse,
      cmp.energyRatio, tightest, self.rmse, self.energyRatio, r.seconds);
    csv.Line(Format("%s,%.1e,%llu,%.4e,%.4e,%.5f,%.5f,%.5f,%.3f,%.4e,%.7f,%.2f,%.5f,%.5f", lattice,
      thr, static_cast<unsigned long long>(r.light.lattice.iterations),
      r.light.lattice.remainingFraction, deficit, cmp.rmse, cmp.pixelRmse, cmp.energyRatio,
      cmp.chi2, self.rmse, self.energyRatio, r.seconds, TruthNoise(truth), oursNoise));
    return deficit;
  };
  for (std::size_t k = 0; k < thresholds.size(); ++k)
  {
    const Render& r = renders[k];
    const double thr = thresholds[k];
    // The default lattice mode (Automatic: Global on CPU devices), as it ran.
    const double deficit = row(rs::LatticeModeName(r.light.latticeMode), thr, r);
    if (k + 1 == thresholds.size())
    {
      continue;
    }
    ok &= Check(r.light.lattice.converged, Format("threshold %.0e: not converged", thr));
    if (thr >= 100.0 * tightest && thr <= 1e-2)
    {
      // The stopping rule is honest and not wasteful: the fluence still missing is
      // about the threshold (measured 0.93-0.98 x against a run to 1e-8), and the
      // estimate matches it (measured within 3%; 11% at 1e-1, not checked).
      ok &= Check(deficit >= 0.5 * thr && deficit <= 1.5 * thr,
        Format("threshold %.0e: the scattered fluence is short by %.3e, not within 0.5-1.5 x "
               "the threshold",
          thr, deficit));
      const double est = r.light.lattice.remainingFraction;
      ok &= Check(std::abs(est / deficit - 1.0) <= 0.1,
        Format(
          "threshold %.0e: estimated remaining %.3e against the real %.3e", thr, est, deficit));
    }
  }
  for (std::size_t k = 0; k < global.size(); ++k)
  {
    row("global", globalThresholds[k], global[k]);
  }
  // The default, extrapolated tail: the scattered fluence within the
  // threshold of the plain iteration's converged one, in fewer steps.
  for (std::size_t k = 0; k + 1 < thresholds.size(); ++k)
  {
    const double thr = thresholds[k];
    if (thr > 1e-2 || thr < 1e-4)
    {
      continue;
    }
    rs::TransportSettings s = Defaults();
    s.convergenceThreshold = thr;
    s.diffuseBounces = 0;
    Render r;
    if (!RenderScene(transport, scene, s, r))
    {
      return false;
    }
    const double deficit = row("extrapolated", thr, r);
    std::printf("extrapolated, threshold %.0e: estimated error %.3e, extrapolated %d; %llu lattice "
                "steps against the plain iteration's %llu\n",
      thr, r.light.lattice.errorEstimate, r.light.lattice.extrapolated ? 1 : 0,
      static_cast<unsigned long long>(r.light.lattice.iterations),
      static_cast<unsigned long long>(renders[k].light.lattice.iterations));
    ok &= Check(r.light.lattice.converged && r.light.lattice.extrapolated,
      Format("extrapolated, threshold %.0e: not converged or not extrapolated", thr));
    ok &= Check(std::abs(deficit) <= thr,
      Format("extrapolated, threshold %.0e: the scattered fluence is off by %.3e, more than the "
             "threshold",
        thr, deficit));
    ok &= Check(r.light.lattice.iterations < renders[k].light.lattice.iterations,
      Format("extrapolated, threshold %.0e: %llu lattice steps, not fewer than the plain %llu", thr,
        static_cast<unsigned long long>(r.light.lattice.iterations),
        static_cast<unsigned long long>(renders[k].light.lattice.iterations)));
  }
  // A geometric tail: the same number of steps per decade of the threshold (within 10%).
  std::vector<double> perDecade;
  for (std::size_t k = 0; k + 1 < thresholds.size(); ++k)
  {
    for (std::size_t j = k + 1; j + 1 < thresholds.size(); ++j)
    {
      if (std::abs(thresholds[k] / thresholds[j] - 10.0) < 1e-6 && thresholds[k] <= 1e-2)
      {
        perDecade.push_back(static_cast<double>(renders[j].light.lattice.iterations) -
          static_cast<double>(renders[k].light.lattice.iterations));
      }
    }
  }
  double mean = 0.0;
  for (double d : perDecade)
  {
    mean += d / perDecade.size();
  }
  std::printf("lattice steps per decade of the threshold (from 1e-2): mean %.0f over %zu decades\n",
    mean, perDecade.size());
  for (double d : perDecade)
  {
    ok &= Check(std::abs(d / mean - 1.0) <= 0.1,
      Format("steps per decade %.0f, not within 10%% of their mean %.0f", d, mean));
  }
  const std::size_t i5 = std::find(thresholds.begin(), thresholds.end(), 1e-5) - thresholds.begin();
  const std::size_t i6 = std::find(thresholds.begin(), thresholds.end(), 1e-6) - thresholds.begin();
  const auto c5 = rs::validation::Compare(renders[i5].image, truth.image, nullptr, &truth.se);
  const auto c6 = rs::validation::Compare(renders[i6].image, truth.image, nullptr, &truth.se);
  ok &=
    Check(std::abs(c5.rmse - c6.rmse) <= 1e-4 && std::abs(c5.energyRatio - c6.energyRatio) <= 1e-4,
      Format("threshold 1e-5 against 1e-6: relative RMSE %.5f vs %.5f, energy %.5f vs %.5f",
        c5.rmse, c6.rmse, c5.energyRatio, c6.energyRatio));
  const auto c4 = rs::validation::Compare(renders[i4].image, truth.image, nullptr, &truth.se);
  ok &= Check(c4.rmse <= 0.09, Format("threshold 1e-4: relative RMSE %.4f above 0.09", c4.rmse));
  return ok;
}

}

int TestValidationConvergence(int argc, char* argv[])
{
  const std::string study = argc > 1 ? argv[1] : "";
  const bool full = argc > 2 && std::string(argv[2]) == "full";
  bool ok = false;
  if (study == "resolution")
  {
    ok = Resolution(full);
  }
  else if (study == "stepsize")
  {
    ok = StepSize(full);
  }
  else if (study == "threshold")
  {
    ok = Threshold(full);
  }
  else
  {
    std::printf("ERROR: usage: TestValidationConvergence resolution|stepsize|threshold [full]\n");
  }
  return ok ? 0 : 1;
}
