// Benchmark of the passes (prints numbers; not a test).
//
//   RefractiveScatteringBenchmark [N = 128] [RaysPerVoxel = 4] [MaxIterations = 2000]
//
// A fully filled N^3 volume (the paper's Table I case), mean free path 2
// voxels, under a directional light. Prints:
//  1. marching alone (no diffusion) for k = 2 ... 64 and with a
//     gradient-index field: rays, steps, the time of each pass, rays/s and
//     steps/s of the marching kernel;
//  2. marching + diffusion for k = 2 ... 64 (Table I) and albedo 0.5 ... 0.999
//     (Fig. 11): lattice steps, lattice time, site updates/s and the lattice
//     kernel's effective memory bandwidth; Concurrent against Sequential.
// Effective bandwidth counts the compulsory traffic per site: the blocked
// kernel reads and writes the 6 float4 densities and the fluence, absorption
// and escape tallies once per launch and reads the 3 float4 parameters
// (384 bytes per site per launch).
#include "rsLightTransport.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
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
}

int main(int argc, char* argv[])
{
  const int n = argc > 1 ? std::atoi(argv[1]) : 128;
  const double rpv = argc > 2 ? std::atof(argv[2]) : 4.0;
  const int maxIterations = argc > 3 ? std::atoi(argv[3]) : 2000;
  const double sites = static_cast<double>(n) * n * n;
  rs::LightTransport t;
  rs::TransportResult r;
  double wall = 0.0;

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
  std::printf("device: %s\n", r.deviceName.c_str());
  return 0;
}
