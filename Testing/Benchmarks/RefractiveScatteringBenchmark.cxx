// The device benchmark (prints numbers; not a test): the figures of
// Documentation/performance.md that need no ParaView, on any OpenCL device.
// The device bundle (scripts/device-check.sh) runs it on GPU nodes.
//
//   RefractiveScatteringBenchmark [--quick] [--device SPEC] [--out DIR]
//   RefractiveScatteringBenchmark --list    (the OpenCL devices found)
//
// On the device SPEC selects (as the filter's Device property, default
// "auto"; RS_OPENCL_DEVICE overrides it), with the default settings of the
// filter except where a case names one:
//  probe    the triad bandwidth (rsBandwidthProbe.h), 256 MiB buffers;
//  lattice  site-steps/s of each lattice mode and block size over 64 steps on
//           the dense sphere (radius 0.8 of [-1, 1]^3, albedo 0.95, mean free
//           path 2 voxels at 128^3), the Sequential schedule so that the
//           lattice runs alone, no diffuse bounces; its fraction of the probe
//           under the byte model below;
//  light    the light pass after a light change (the directional light turned
//           by 2 degrees about z) on the dense sphere and on the sphere
//           holding a Luneburg lens: the Automatic modes, then the blocked
//           lattice with the Concurrent and with the Sequential schedule, and
//           the device time during which marching and lattice kernels ran at
//           once (profiling events);
//  camera   a camera-only frame (the camera turned, the irradiance reused) at
//           512^2 and 1024^2 of both scenes.
// N = 128 (32 with --quick, with 32 MiB probe buffers). Prints a Markdown
// table and writes DIR/benchmark.md and DIR/benchmark.json (default: .).
//
// Byte model of the lattice (compulsory traffic per medium site; the same as
// Testing/Benchmarks/compare_benchmarks.py and Documentation/performance.md):
//  Blocked: per launch of S steps, P0-P2 read (48 B), the 6 float4 densities
//           read and written (192 B), the fluence and its Kahan term read and
//           written (64 B), the launch's increment written (16 B): 320 / S B
//           per site-step;
//  Global:  per step, the densities read and written (192 B), P0-P2 read
//           (48 B), the fluence, its Kahan term and the increment read and
//           written (96 B): 336 B per site-step.
#include "rsBandwidthProbe.h"
#include "rsLightTransport.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

namespace
{
using Clock = std::chrono::steady_clock;
using LatticeMode = rs::TransportSettings::LatticeMode;
using Schedule = rs::TransportSettings::Schedule;

double Since(Clock::time_point t0)
{
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

/** Lattice bytes per medium site and step (the byte model above). */
double BytesPerSiteStep(LatticeMode m, int stepsPerLaunch)
{
  return m == LatticeMode::Global ? 336.0 : 320.0 / stepsPerLaunch;
}

/** A scene on [-1, 1]^3 sampled at N^3 points, as the pvpython benchmark's. */
struct Scene
{
  std::string name;
  rs::Grid grid;
  std::vector<float> sigma_s, sigma_a, n;
  bool hasIndex = false;

  rs::MaterialVolume Material() const
  {
    rs::MaterialVolume m;
    m.grid = this->grid;
    m.sigma_s = this->sigma_s.data();
    m.sigma_a = this->sigma_a.data();
    m.n = this->hasIndex ? this->n.data() : nullptr;
    return m;
  }
};

/**
 * "sphere": radius 0.8, albedo 0.95, sigma_t = 0.5 per voxel at 128^3.
 * "lens": a shell of radius 0.8 (sigma_s 1.5, sigma_a 0.05 / 0.1 / 0.2)
 * holding a Luneburg lens of radius 0.45 (n = sqrt(2 - (r / 0.45)^2),
 * sigma_s 0.1), as Examples/pvpython/rs_scenes.py's sphere_with_lens.
 */
Scene MakeScene(const std::string& name, int N)
{
  Scene s;
  s.name = name;
  s.grid.dims = { N, N, N };
  s.grid.origin = glm::dvec3(-1.0);
  s.grid.spacing = glm::dvec3(2.0 / (N - 1));
  const std::size_t np = s.grid.numberOfPoints();
  s.sigma_s.assign(3 * np, 0.0f);
  s.sigma_a.assign(3 * np, 0.0f);
  s.n.assign(np, 1.0f);
  s.hasIndex = name == "lens";
  const double sigma_t = 0.5 / (2.0 / 127.0), albedo = 0.95;
  for (int z = 0; z < N; ++z)
  {
    for (int y = 0; y < N; ++y)
    {
      for (int x = 0; x < N; ++x)
      {
        const glm::dvec3 p = s.grid.origin + glm::dvec3(x, y, z) * s.grid.spacing;
        const double r = glm::length(p);
        const std::size_t i =
          x + static_cast<std::size_t>(N) * (y + static_cast<std::size_t>(N) * z);
        if (r > 0.8)
        {
          continue;
        }
        for (int c = 0; c < 3; ++c)
        {
          if (s.hasIndex)
          {
            const bool lens = r <= 0.45;
            s.sigma_s[3 * i + c] = lens ? 0.1f : 1.5f;
            s.sigma_a[3 * i + c] = lens ? 0.0f : static_cast<float>(0.05 * (1 << c));
          }
          else
          {
            s.sigma_s[3 * i + c] = static_cast<float>(albedo * sigma_t);
            s.sigma_a[3 * i + c] = static_cast<float>((1.0 - albedo) * sigma_t);
          }
        }
        if (s.hasIndex && r <= 0.45)
        {
          s.n[i] = static_cast<float>(std::sqrt(2.0 - (r / 0.45) * (r / 0.45)));
        }
      }
    }
  }
  return s;
}

glm::dvec3 Turned(const glm::dvec3& p, double degrees)
{
  const double c = std::cos(glm::radians(degrees)), s = std::sin(glm::radians(degrees));
  return glm::dvec3(c * p.x - s * p.y, s * p.x + c * p.y, p.z);
}

rs::Light Sun(double degrees)
{
  rs::Light l;
  l.position = Turned(glm::dvec3(0.6, 0.8, 3.0), degrees);
  l.focalPoint = glm::dvec3(0.0);
  return l;
}

/** One row of the table. */
struct Row
{
  std::string section, name;
  double value = 0.0;
  std::string unit, note;
};

class Benchmark
{
public:
  explicit Benchmark(std::string device)
    : Device(std::move(device))
  {
  }

  bool Probe(std::uint64_t bytes)
  {
    rs::BandwidthProbe p;
    std::string error;
    if (!rs::MeasureBandwidth(this->Device, bytes, 10, p, error))
    {
      std::fprintf(stderr, "bandwidth probe failed: %s\n", error.c_str());
      return false;
    }
    this->Bandwidth = p.bytesPerSecond;
    this->DeviceName = p.device;
    this->Add("probe", "triad bandwidth", p.bytesPerSecond / 1e9, "GB/s",
      std::to_string(p.bufferBytes >> 20) + " MiB buffers, 48 B per element, best of 10");
    return true;
  }

  bool Lattice(const Scene& s)
  {
    struct Case
    {
      LatticeMode mode;
      int block;
    };
    for (const Case c : { Case{ LatticeMode::Global, 4 }, Case{ LatticeMode::Blocked, 4 },
           Case{ LatticeMode::Blocked, 8 } })
    {
      rs::TransportSettings settings = this->Settings(s);
      settings.lattice = c.mode;
      settings.blockSize = c.block;
      settings.schedule = Schedule::Sequential;
      settings.diffuseBounces = 0;
      settings.maxIterations = 64;
      settings.convergenceThreshold = 1e-12;
      rs::TransportResult r;
      if (!this->Run(s, { Sun(0.0) }, settings, r))
      {
        return false;
      }
      const double rate = static_cast<double>(r.lattice.sites) * r.lattice.iterations /
        std::max(r.lattice.seconds, 1e-12);
      const double fraction =
        rate * BytesPerSiteStep(c.mode, settings.stepsPerLaunch) / std::max(this->Bandwidth, 1.0);
      char note[160];
      std::snprintf(note, sizeof(note), "%.1f%% of the probe; %llu sites, %llu steps in %.3f s",
        100.0 * fraction, static_cast<unsigned long long>(r.lattice.sites),
        static_cast<unsigned long long>(r.lattice.iterations), r.lattice.seconds);
      const std::string name = std::string(rs::LatticeModeName(c.mode)) +
        (c.mode == LatticeMode::Blocked ? " b=" + std::to_string(c.block) : std::string()) + " " +
        std::to_string(s.grid.dims[0]) + "^3";
      this->Add("lattice", name, rate / 1e6, "Msite-steps/s", note);
    }
    return true;
  }

  bool LightAndCamera(const Scene& s, bool camera)
  {
    struct Case
    {
      LatticeMode mode;
      Schedule schedule;
    };
    const std::string size = std::to_string(s.grid.dims[0]) + "^3";
    double seconds[3] = { 0.0, 0.0, 0.0 };
    int index = 0;
    rs::TransportResult automatic;
    for (const Case c : { Case{ LatticeMode::Automatic, Schedule::Automatic },
           Case{ LatticeMode::Blocked, Schedule::Concurrent },
           Case{ LatticeMode::Blocked, Schedule::Sequential } })
    {
      rs::TransportSettings settings = this->Settings(s);
      settings.lattice = c.mode;
      settings.schedule = c.schedule;
      rs::TransportResult r;
      // The first run builds the kernels and the volume; the second is the light change.
      if (!this->Run(s, { Sun(0.0) }, settings, r))
      {
        return false;
      }
      const auto t0 = Clock::now();
      if (!this->Run(s, { Sun(2.0) }, settings, r))
      {
        return false;
      }
      seconds[index] = Since(t0);
      char note[200];
      std::snprintf(note, sizeof(note),
        "%s + %s; %llu lattice steps; march %.3f s, lattice %.3f s, both at once %.3f s (device)",
        rs::LatticeModeName(r.latticeMode), rs::ScheduleName(r.schedule),
        static_cast<unsigned long long>(r.lattice.iterations), r.marchSeconds, r.lattice.seconds,
        r.concurrentSeconds);
      this->Add("light",
        s.name + " " + size + " " +
          (index == 0 ? std::string("default") : rs::ScheduleName(c.schedule)),
        seconds[index], "s", note);
      if (index == 0)
      {
        automatic = r;
      }
      ++index;
    }
    if (seconds[1] > 0.0)
    {
      this->Add("light", s.name + " " + size + " Sequential / Concurrent", seconds[2] / seconds[1],
        "x", "the blocked lattice's two schedules, wall clock");
    }
    if (!camera)
    {
      return true;
    }
    std::vector<float> irradiance(automatic.directIrradiance);
    for (std::size_t i = 0; i < irradiance.size(); ++i)
    {
      irradiance[i] += automatic.scatteredIrradiance[i];
    }
    const rs::TransportSettings settings = this->Settings(s);
    int turn = 0;
    for (int pixels : { 512, 1024 })
    {
      rs::ViewSettings view;
      view.camera.focalPoint = glm::dvec3(0.0);
      view.camera.viewUp = glm::dvec3(0.0, 0.0, 1.0);
      view.camera.width = view.camera.height = pixels;
      view.plane = settings.plane;
      rs::ViewResult v;
      double best = 1e300;
      for (int repeat = 0; repeat < 3; ++repeat)
      {
        view.camera.position = Turned(glm::dvec3(2.5, -3.0, 1.5), 3.0 * ++turn);
        const auto t0 = Clock::now();
        if (!this->Transport.Render(
              s.Material(), irradiance, { Sun(2.0) }, automatic.plane, settings, view, v))
        {
          std::fprintf(stderr, "render failed: %s\n", this->Transport.LastError().c_str());
          return false;
        }
        best = std::min(best, Since(t0));
      }
      char note[160];
      std::snprintf(note, sizeof(note), "best of 3; view kernel %.4f s, %.3g ray steps/s",
        v.seconds, static_cast<double>(v.steps) / std::max(v.seconds, 1e-12));
      this->Add("camera",
        s.name + " " + size + " " + std::to_string(pixels) + "x" + std::to_string(pixels), best,
        "s", note);
    }
    return true;
  }

  void Print(const std::string& dir) const
  {
    std::string md =
      "Device: " + this->DeviceName + "\n\n| section | case | value | unit | note |\n";
    md += "|---|---|---|---|---|\n";
    std::string json = "{\"device\": \"" + Escaped(this->DeviceName) + "\", \"rows\": [\n";
    for (std::size_t i = 0; i < this->Rows.size(); ++i)
    {
      const Row& r = this->Rows[i];
      char value[32];
      std::snprintf(value, sizeof(value), "%.4g", r.value);
      md += "| " + r.section + " | " + r.name + " | " + value + " | " + r.unit + " | " + r.note +
        " |\n";
      json += std::string(i ? ",\n" : "") + " {\"section\": \"" + r.section + "\", \"case\": \"" +
        Escaped(r.name) + "\", \"value\": " + value + ", \"unit\": \"" + r.unit +
        "\", \"note\": \"" + Escaped(r.note) + "\"}";
    }
    json += "\n]}\n";
    std::printf("\n%s", md.c_str());
    std::ofstream(dir + "/benchmark.md") << md;
    std::ofstream(dir + "/benchmark.json") << json;
  }

private:
  static std::string Escaped(const std::string& s)
  {
    std::string out;
    for (char c : s)
    {
      if (c == '"' || c == '\\')
      {
        out += '\\';
      }
      out += c;
    }
    return out;
  }

  /** The settings of a case on `scene` (its own material version: the volume is reused per scene).
   */
  rs::TransportSettings Settings(const Scene& scene) const
  {
    rs::TransportSettings s;
    s.device = this->Device;
    s.materialVersion = scene.hasIndex ? 2 : 1;
    s.plane.enabled = true;
    s.plane.origin = glm::dvec3(0.0, 0.0, -1.1);
    return s;
  }

  bool Run(const Scene& s, const std::vector<rs::Light>& lights,
    const rs::TransportSettings& settings, rs::TransportResult& r)
  {
    if (!this->Transport.Run(s.Material(), lights, settings, r))
    {
      std::fprintf(stderr, "run failed: %s\n", this->Transport.LastError().c_str());
      return false;
    }
    return true;
  }

  void Add(const std::string& section, const std::string& name, double value,
    const std::string& unit, const std::string& note)
  {
    this->Rows.push_back({ section, name, value, unit, note });
    std::printf("%-8s %-36s %10.4g %-14s %s\n", section.c_str(), name.c_str(), value, unit.c_str(),
      note.c_str());
    std::fflush(stdout);
  }

  std::string Device;
  std::string DeviceName;
  double Bandwidth = 0.0;
  rs::LightTransport Transport;
  std::vector<Row> Rows;
};
}

int main(int argc, char* argv[])
{
  bool quick = false;
  std::string device = "auto", out = ".";
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--list")
    {
      std::printf("%s", rs::ListDevices().c_str());
      return 0;
    }
    if (a == "--quick")
    {
      quick = true;
    }
    else if (a == "--device" && i + 1 < argc)
    {
      device = argv[++i];
    }
    else if (a == "--out" && i + 1 < argc)
    {
      out = argv[++i];
    }
    else
    {
      std::fprintf(stderr, "usage: %s [--quick] [--device SPEC] [--out DIR] | --list\n", argv[0]);
      return 2;
    }
  }
  const int N = quick ? 32 : 128;
  Benchmark b(device);
  if (!b.Probe((quick ? 32ull : 256ull) << 20))
  {
    return 1;
  }
  const Scene sphere = MakeScene("sphere", N);
  if (!b.Lattice(sphere) || !b.LightAndCamera(sphere, true) ||
    !b.LightAndCamera(MakeScene("lens", N), true))
  {
    return 1;
  }
  b.Print(out);
  return 0;
}
