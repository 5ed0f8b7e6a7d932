// Benchmark of the Init and Marching passes (prints numbers; not a test).
//
//   RefractiveScatteringBenchmark [points per axis = 128] [RaysPerVoxel = 4]
//
// A fully filled volume (the paper's Table I case): a homogeneous medium with
// sigma_t h = 0.02 and albedo 0.9, once with n = 1 and once with a
// gradient-index field n = 1.2 + 0.3 x / L, under a directional light.
// Prints, per case and per k (RayHistoryLength): rays, steps, the time of each
// pass, rays/s and steps/s of the marching kernel.
#include "rsLightTransport.h"

#include <cstdio>
#include <cstdlib>
#include <vector>

int main(int argc, char* argv[])
{
  const int n = argc > 1 ? std::atoi(argv[1]) : 128;
  const double rpv = argc > 2 ? std::atof(argv[2]) : 4.0;
  rs::Grid grid;
  grid.dims = { n, n, n };
  grid.spacing = glm::dvec3(1.0);
  const std::size_t np = grid.numberOfPoints();
  std::vector<float> ss(3 * np, 0.018f), sa(3 * np, 0.002f), index(np);
  for (std::size_t i = 0; i < np; ++i)
  {
    index[i] = static_cast<float>(1.2 + 0.3 * static_cast<double>(i % n) / n);
  }
  rs::Light sun;
  sun.position = glm::dvec3(0.5 * n + 0.3 * n, 0.5 * n + 0.2 * n, 3.0 * n);
  sun.focalPoint = glm::dvec3(0.5 * n);

  rs::LightTransport transport;
  std::printf("%-10s %4s %10s %12s %9s %9s %9s %12s %12s\n", "case", "k", "rays", "steps", "init s",
    "march s", "xfer s", "rays/s", "steps/s");
  for (int useIndex = 0; useIndex < 2; ++useIndex)
  {
    rs::MaterialVolume m;
    m.grid = grid;
    m.sigma_s = ss.data();
    m.sigma_a = sa.data();
    m.n = useIndex ? index.data() : nullptr;
    for (int k : { 4, 16, 64 })
    {
      rs::TransportSettings settings;
      settings.rayHistoryLength = k;
      settings.raysPerVoxel = rpv;
      rs::TransportResult r;
      if (!transport.Run(m, { sun }, settings, r))
      {
        std::fprintf(stderr, "run failed: %s\n", transport.LastError().c_str());
        return 1;
      }
      std::printf("%-10s %4d %10llu %12llu %9.3f %9.3f %9.3f %12.4g %12.4g\n",
        useIndex ? "n varying" : "n = 1", k, static_cast<unsigned long long>(r.raysTraced),
        static_cast<unsigned long long>(r.steps), r.initSeconds, r.marchSeconds, r.transferSeconds,
        r.raysTraced / r.marchSeconds, r.steps / r.marchSeconds);
      if (k == 64 && useIndex == 1)
      {
        std::printf("device: %s; %d^3 points, %.0f rays per voxel face; total wall %.3f s\n",
          r.deviceName.c_str(), n, rpv, r.totalSeconds);
      }
    }
  }
  return 0;
}
