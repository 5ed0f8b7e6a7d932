// Benchmark of the passes (prints numbers; not a test).
//
//   RefractiveScatteringBenchmark [N = 128] [RaysPerVoxel = 4] [MaxIterations = 2000] [view]
//
// A fully filled N^3 volume (the paper's Table I case), mean free path 2
// voxels, under a directional light. Prints:
//  1. marching alone (no diffusion) for k = 2 ... 64 and with a
//     gradient-index field: rays, steps, the time of each pass, rays/s and
//     steps/s of the marching kernel;
//  2. marching + diffusion for k = 2 ... 64 (Table I) and albedo 0.5 ... 0.999
//     (Fig. 11): lattice steps, lattice time, site updates/s and the lattice
//     kernel's effective memory bandwidth; Concurrent against Sequential;
//  3. the view pass on 512^2 and 1024^2 images of an N^3 translucent sphere
//     (radius 0.4 N, sigma_t 0.05 per voxel, with n = 1 or a Luneburg-like
//     index) over a ground plane: the view kernel's time, pixels/s and
//     steps/s, and the wall time of Render() with the volume reused from the
//     light pass (a camera-only change) and prepared afresh.
// With "view" as the fourth argument only part 3 runs.
// Effective bandwidth counts the compulsory traffic per site: the blocked
// kernel reads and writes the 6 float4 densities and the fluence, absorption
// and escape tallies once per launch and reads the 3 float4 parameters
// (384 bytes per site per launch).
#include "rsLightTransport.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace
{
struct Scene
{
  rs::Grid grid;
  std::vector<float> ss, sa, index;
  rs::Light sun;
};

Scene MakeScene(int n, double albedo)
{
  Scene s;
  s.grid.dims = { n, n, n };
  s.grid.spacing = glm::dvec3(1.0);
  const std::size_t np = s.grid.numberOfPoints();
  const float sigmaT = 0.5f;
  s.ss.assign(3 * np, static_cast<float>(albedo) * sigmaT);
  s.sa.assign(3 * np, static_cast<float>(1.0 - albedo) * sigmaT);
  s.index.resize(np);
  for (std::size_t i = 0; i < np; ++i)
  {
    s.index[i] = static_cast<float>(1.2 + 0.3 * static_cast<double>(i % n) / n);
  }
  s.sun.position = glm::dvec3(0.8 * n, 0.7 * n, 3.0 * n);
  s.sun.focalPoint = glm::dvec3(0.5 * n);
  return s;
}

bool Run(rs::LightTransport& t, const Scene& s, bool useIndex,
  const rs::TransportSettings& settings, rs::TransportResult& r, double& wall)
{
  rs::MaterialVolume m;
  m.grid = s.grid;
  m.sigma_s = s.ss.data();
  m.sigma_a = s.sa.data();
  m.n = useIndex ? s.index.data() : nullptr;
  const auto t0 = std::chrono::steady_clock::now();
  const bool ok = t.Run(m, { s.sun }, settings, r);
  wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!ok)
  {
    std::fprintf(stderr, "run failed: %s\n", t.LastError().c_str());
  }
  return ok;
}

/** Part 3: the view pass. */
int ViewBenchmark(rs::LightTransport& t, int n, double rpv)
{
  std::printf("\n3. View pass, %d^3 translucent sphere over a ground plane\n", n);
  std::printf("%-10s %6s %9s %9s %11s %11s %10s %10s\n", "case", "pixels", "view s", "Mpix/s",
    "steps", "steps/s", "reused s", "fresh s");
  Scene s;
  s.grid.dims = { n, n, n };
  s.grid.spacing = glm::dvec3(1.0);
  const std::size_t np = s.grid.numberOfPoints();
  s.ss.assign(3 * np, 0.0f);
  s.sa.assign(3 * np, 0.0f);
  s.index.assign(np, 1.0f);
  const double c = 0.5 * (n - 1), R = 0.4 * n;
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x)
      {
        const double r = std::sqrt((x - c) * (x - c) + (y - c) * (y - c) + (z - c) * (z - c));
        const std::size_t i =
          x + static_cast<std::size_t>(n) * (y + static_cast<std::size_t>(n) * z);
        if (r <= R)
        {
          for (int k = 0; k < 3; ++k)
          {
            s.ss[3 * i + k] = 0.045f;
            s.sa[3 * i + k] = 0.005f;
          }
          s.index[i] = static_cast<float>(std::sqrt(2.0 - (r / R) * (r / R)));
        }
      }
  s.sun.position = glm::dvec3(0.8 * n, 0.7 * n, 3.0 * n);
  s.sun.focalPoint = glm::dvec3(c);
  for (int useIndex = 0; useIndex < 2; ++useIndex)
  {
    rs::MaterialVolume m;
    m.grid = s.grid;
    m.sigma_s = s.ss.data();
    m.sigma_a = s.sa.data();
    m.n = useIndex ? s.index.data() : nullptr;
    rs::TransportSettings settings;
    settings.raysPerVoxel = rpv;
    settings.plane.enabled = true;
    settings.plane.origin = glm::dvec3(0.0, 0.0, -8.0);
    settings.materialVersion = 1 + useIndex;
    rs::TransportResult r;
    if (!t.Run(m, { s.sun }, settings, r))
    {
      std::fprintf(stderr, "run failed: %s\n", t.LastError().c_str());
      return 1;
    }
    std::vector<float> phi(r.directIrradiance);
    for (std::size_t i = 0; i < phi.size(); ++i)
    {
      phi[i] += r.scatteredIrradiance[i];
    }
    for (int pixels : { 512, 1024 })
    {
      rs::ViewSettings view;
      view.camera.position = glm::dvec3(c, c - 3.0 * n, c + 1.5 * n);
      view.camera.focalPoint = glm::dvec3(c);
      view.camera.viewUp = glm::dvec3(0, 0, 1);
      view.camera.width = view.camera.height = pixels;
      view.plane = settings.plane;
      rs::ViewResult v;
      double reused = 0.0, fresh = 0.0;
      for (int pass = 0; pass < 2; ++pass)
      {
        rs::TransportSettings vs = settings;
        vs.materialVersion = pass == 0 ? settings.materialVersion : 0; // 0: prepare afresh
        const auto t0 = std::chrono::steady_clock::now();
        if (!t.Render(m, phi, { s.sun }, r.plane, vs, view, v))
        {
          std::fprintf(stderr, "render failed: %s\n", t.LastError().c_str());
          return 1;
        }
        (pass == 0 ? reused : fresh) =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      }
      const double px = static_cast<double>(pixels) * pixels;
      std::printf("%-10s %6d %9.3f %9.3f %11llu %11.4g %10.3f %10.3f\n",
        useIndex ? "n varying" : "n = 1", pixels, v.seconds, px / v.seconds / 1e6,
        static_cast<unsigned long long>(v.steps), v.steps / v.seconds, reused, fresh);
    }
  }
  return 0;
}
}

int main(int argc, char* argv[])
{
  const int n = argc > 1 ? std::atoi(argv[1]) : 128;
  const double rpv = argc > 2 ? std::atof(argv[2]) : 4.0;
  const int maxIterations = argc > 3 ? std::atoi(argv[3]) : 2000;
  const bool viewOnly = argc > 4 && std::string(argv[4]) == "view";
  const double sites = static_cast<double>(n) * n * n;
  rs::LightTransport t;
  rs::TransportResult r;
  double wall = 0.0;
  if (viewOnly)
  {
    return ViewBenchmark(t, n, rpv);
  }

  std::printf("1. Marching alone, %d^3, RaysPerVoxel %.0f\n", n, rpv);
  std::printf("%-10s %4s %9s %11s %8s %8s %8s %11s %11s\n", "case", "k", "rays", "steps", "init s",
    "march s", "xfer s", "rays/s", "steps/s");
  const Scene medium = MakeScene(n, 0.9);
  for (int useIndex = 0; useIndex < 2; ++useIndex)
  {
    for (int k : { 2, 4, 8, 16, 32, 64 })
    {
      rs::TransportSettings s;
      s.rayHistoryLength = k;
      s.raysPerVoxel = rpv;
      s.multipleScattering = false;
      if (!Run(t, medium, useIndex != 0, s, r, wall))
      {
        return 1;
      }
      std::printf("%-10s %4d %9llu %11llu %8.3f %8.3f %8.3f %11.4g %11.4g\n",
        useIndex ? "n varying" : "n = 1", k, static_cast<unsigned long long>(r.raysTraced),
        static_cast<unsigned long long>(r.steps), r.initSeconds, r.marchSeconds, r.transferSeconds,
        r.raysTraced / r.marchSeconds, r.steps / r.marchSeconds);
    }
  }

  auto printLattice = [&](const char* label, double value, const rs::TransportResult& res, double w)
  {
    const double updates = static_cast<double>(res.lattice.iterations) * sites;
    const double launches = static_cast<double>(res.lattice.iterations) / 8.0;
    std::printf("%-12s %6.3g %7llu %9.3f %9.3f %11.4g %9.2f %5d %9.3f\n", label, value,
      static_cast<unsigned long long>(res.lattice.iterations), res.marchSeconds,
      res.lattice.seconds, updates / res.lattice.seconds,
      384.0 * sites * launches / res.lattice.seconds / 1e9, res.lattice.converged ? 1 : 0, w);
  };
  std::printf(
    "\n2. Marching + diffusion (Blocked, b = 4, 8 steps per launch), %d^3, MaxIterations %d\n", n,
    maxIterations);
  std::printf("%-12s %6s %7s %9s %9s %11s %9s %5s %9s\n", "sweep", "value", "steps", "march s",
    "lattice s", "updates/s", "GB/s", "conv", "wall s");
  for (int k : { 2, 4, 8, 16, 32, 64 })
  {
    rs::TransportSettings s;
    s.rayHistoryLength = k;
    s.raysPerVoxel = rpv;
    s.maxIterations = maxIterations;
    if (!Run(t, medium, false, s, r, wall))
    {
      return 1;
    }
    printLattice("k (alb 0.9)", k, r, wall);
  }
  for (double albedo : { 0.5, 0.9, 0.99, 0.999 })
  {
    rs::TransportSettings s;
    s.raysPerVoxel = rpv;
    s.maxIterations = maxIterations;
    if (!Run(t, MakeScene(n, albedo), false, s, r, wall))
    {
      return 1;
    }
    printLattice("albedo", albedo, r, wall);
  }
  for (int sequential = 0; sequential < 2; ++sequential)
  {
    rs::TransportSettings s;
    s.raysPerVoxel = rpv;
    s.maxIterations = maxIterations;
    s.schedule = sequential ? rs::TransportSettings::Schedule::Sequential
                            : rs::TransportSettings::Schedule::Concurrent;
    if (!Run(t, MakeScene(n, 0.9), false, s, r, wall))
    {
      return 1;
    }
    printLattice(sequential ? "Sequential" : "Concurrent", 0.9, r, wall);
  }
  {
    rs::TransportSettings s;
    s.raysPerVoxel = rpv;
    s.maxIterations = maxIterations;
    s.lattice = rs::TransportSettings::LatticeMode::Global;
    if (!Run(t, MakeScene(n, 0.9), false, s, r, wall))
    {
      return 1;
    }
    std::printf("%-12s %6.3g %7llu %9.3f %9.3f %11.4g %9s %5d %9.3f\n", "Global", 0.9,
      static_cast<unsigned long long>(r.lattice.iterations), r.marchSeconds, r.lattice.seconds,
      static_cast<double>(r.lattice.iterations) * sites / r.lattice.seconds, "-",
      r.lattice.converged ? 1 : 0, wall);
  }
  if (ViewBenchmark(t, n, rpv) != 0)
  {
    return 1;
  }
  std::printf("device: %s\n", r.deviceName.c_str());
  return 0;
}
