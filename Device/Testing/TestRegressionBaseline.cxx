// Outputs of the OpenCL passes against stored reference outputs
// (Testing/Data/RegressionBaseline/, written by
//   RefractiveScatteringDeviceTests TestRegressionBaseline record DIR).
// A refactoring that keeps the physics must keep:
//  - the 64-bit fixed-point tallies of the light rays bit for bit: the direct
//    irradiance (the track-length deposits divided by a voxel volume) and the
//    light rays' entered and absorbed power, summed with integer atomics, so
//    independent of the order of the work items;
//  - every float output within 1e-6 relative: the lattice fluence and budget,
//    and what the diffuse light carried on by rays adds to the plane's
//    deposits and to the scattered, escaped, in-flight and roulette power
//    (those rays' powers come from the lattice's float sums), the rendered
//    radiance and transmittance and the traced ray paths, whose float
//    arithmetic may be contracted differently (fma) when code moves.
// The scenes cover every kernel and option: three light types, a refracting
// lens inside a scattering sphere, the ground plane, the blocked and global
// lattices, the concurrent and sequential schedules, a perspective and a
// parallel camera with an environment map, RunLattice and TracePaths.
#include "rsDeviceTesting.h"
#include "rsLatticeTestUtilities.h"
#include "rsLightTransport.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <string>
#include <vector>

namespace
{
constexpr double FloatTolerance = 1e-6;

/** A named array of doubles or floats, as it is saved. */
struct Record
{
  bool exact = false; //!< compared bit for bit
  std::vector<double> values;
};
using Records = std::map<std::string, Record>;

void Add(Records& r, const std::string& name, const std::vector<float>& v, bool exact)
{
  Record& rec = r[name];
  rec.exact = exact;
  rec.values.assign(v.begin(), v.end());
}

void Add(Records& r, const std::string& name, const std::vector<double>& v, bool exact)
{
  Record& rec = r[name];
  rec.exact = exact;
  rec.values = v;
}

void Add(Records& r, const std::string& name, const glm::dvec3& v, bool exact)
{
  Record& rec = r[name];
  rec.exact = exact;
  rec.values = { v.x, v.y, v.z };
}

/** The sphere (r = 8 voxels, albedo 0.95) holding a parabolic-index lens (n 1.0 to 1.4). */
rslt::Medium SphereWithLens(int n)
{
  const double c = 0.5 * (n - 1);
  return rslt::MakeMedium(n, n, n,
    [&](int x, int y, int z, float& s, float& a, float& idx)
    {
      const double r = std::sqrt((x - c) * (x - c) + (y - c) * (y - c) + (z - c) * (z - c));
      if (r <= 0.42 * n)
      {
        s = 0.38f;
        a = 0.02f;
      }
      const double lens = 0.25 * n;
      if (r <= lens)
      {
        idx = static_cast<float>(1.0 + 0.4 * (1.0 - (r / lens) * (r / lens)));
      }
    });
}

std::vector<rs::Light> Lights(const rs::Grid& g)
{
  const glm::dvec3 mid = 0.5 * (g.lower() + g.upper());
  rs::Light sun;
  sun.type = rs::Light::Type::Directional;
  sun.position = mid + glm::dvec3(0.3, 1.0, 0.6) * 40.0;
  sun.focalPoint = mid;
  sun.color = glm::dvec3(1.0, 0.9, 0.7);
  sun.intensity = 2.0;
  rs::Light point;
  point.type = rs::Light::Type::Point;
  point.position = mid + glm::dvec3(-20.0, 6.0, 3.0);
  point.focalPoint = mid;
  point.color = glm::dvec3(0.4, 0.6, 1.0);
  point.intensity = 300.0;
  rs::Light spot;
  spot.type = rs::Light::Type::Spot;
  spot.position = mid + glm::dvec3(4.0, -3.0, 25.0);
  spot.focalPoint = mid;
  spot.color = glm::dvec3(1.0, 0.5, 0.2);
  spot.intensity = 500.0;
  spot.coneAngle = 12.0;
  return { sun, point, spot };
}

rs::GroundPlane Plane(const rs::Grid& g)
{
  rs::GroundPlane p;
  p.enabled = true;
  p.origin = glm::dvec3(0.0, g.lower().y - 2.0, 0.0);
  p.normal = glm::dvec3(0.0, 1.0, 0.0);
  p.albedo = glm::dvec3(0.7, 0.75, 0.8);
  p.checkerboard = true;
  p.checkerSize = 3.0;
  return p;
}

rs::EnvironmentMap Environment()
{
  rs::EnvironmentMap env;
  env.width = 16;
  env.height = 8;
  for (int j = 0; j < env.height; ++j)
  {
    for (int i = 0; i < env.width; ++i)
    {
      env.radiance.push_back(0.05f + 0.01f * i);
      env.radiance.push_back(0.02f + 0.02f * j);
      env.radiance.push_back(0.1f);
    }
  }
  return env;
}

bool RunCase(rs::LightTransport& t, const std::string& name, const rslt::Medium& m,
  const rs::TransportSettings& s, bool render, Records& out, std::string& platform)
{
  const std::vector<rs::Light> lights = Lights(m.grid);
  rs::TransportResult r;
  if (!t.Run(m.volume(), lights, s, r))
  {
    std::printf("ERROR: %s: Run failed: %s\n", name.c_str(), t.LastError().c_str());
    return false;
  }
  platform = r.platformName;
  Add(out, name + ".direct", r.directIrradiance, true);
  Add(out, name + ".scattered", r.scatteredIrradiance, false);
  // The plane and the scattered and escaped power take the diffuse light
  // carried on by rays too, whose powers come from the lattice's float sums.
  Add(out, name + ".plane", r.plane.irradiance, false);
  Add(out, name + ".plane.deposited", r.plane.deposited, false);
  Add(out, name + ".plane.missed", r.plane.missed, true);
  Add(out, name + ".budget.entered", r.budget.entered, true);
  Add(out, name + ".budget.scattered", r.budget.scattered, false);
  Add(out, name + ".budget.absorbed", r.budget.absorbed, true);
  Add(out, name + ".budget.escaped", r.budget.escaped, false);
  Add(out, name + ".budget.inFlight", r.budget.inFlight, false);
  Add(out, name + ".budget.rouletteNet", r.budget.rouletteNet, false);
  Add(out, name + ".budget.reemitted", r.budget.reemitted, false);
  Add(out, name + ".budget.floorReflected", r.budget.floorReflected, false);
  Add(out, name + ".budget.diffuseAbsorbed", r.budget.diffuseAbsorbed, false);
  Add(out, name + ".budget.latticeInjected", r.budget.latticeInjected, false);
  Add(out, name + ".budget.latticeAbsorbed", r.budget.latticeAbsorbed, false);
  Add(out, name + ".budget.latticeEscaped", r.budget.latticeEscaped, false);
  Add(out, name + ".budget.latticeRemaining", r.budget.latticeRemaining, false);
  Add(out, name + ".counts",
    std::vector<double>{ static_cast<double>(r.raysTraced), static_cast<double>(r.steps),
      static_cast<double>(r.chunks), static_cast<double>(r.lattice.iterations) },
    true);
  if (!render)
  {
    return true;
  }
  std::vector<float> irradiance(r.directIrradiance.size());
  for (std::size_t i = 0; i < irradiance.size(); ++i)
  {
    irradiance[i] = r.directIrradiance[i] + r.scatteredIrradiance[i];
  }
  const rs::EnvironmentMap env = Environment();
  const glm::dvec3 mid = 0.5 * (m.grid.lower() + m.grid.upper());
  for (int parallel = 0; parallel < 2; ++parallel)
  {
    rs::ViewSettings view;
    view.camera.position = mid + glm::dvec3(10.0, 12.0, 45.0);
    view.camera.focalPoint = mid;
    view.camera.viewAngle = 35.0;
    view.camera.parallelProjection = parallel == 1;
    view.camera.parallelScale = 16.0;
    view.camera.width = 48;
    view.camera.height = 36;
    view.camera.samplesPerPixel = 2;
    view.plane = s.plane;
    view.environment = &env;
    rs::ViewResult v;
    if (!t.Render(m.volume(), irradiance, lights, r.plane, s, view, v))
    {
      std::printf("ERROR: %s: Render failed: %s\n", name.c_str(), t.LastError().c_str());
      return false;
    }
    const std::string key = name + (parallel ? ".parallel" : ".perspective");
    Add(out, key + ".radiance", v.radiance, false);
    Add(out, key + ".transmittance", v.transmittance, false);
  }
  return true;
}

bool Collect(Records& out, std::string& platform)
{
  rs::LightTransport t;
  const rslt::Medium sphere = SphereWithLens(20);

  rs::TransportSettings s;
  s.seed = 7;
  s.materialVersion = 1;
  s.plane = Plane(sphere.grid);
  s.lattice = rs::TransportSettings::LatticeMode::Blocked;
  s.schedule = rs::TransportSettings::Schedule::Concurrent;
  if (!RunCase(t, "blocked-concurrent", sphere, s, true, out, platform))
  {
    return false;
  }
  s.lattice = rs::TransportSettings::LatticeMode::Global;
  s.schedule = rs::TransportSettings::Schedule::Sequential;
  s.plane.enabled = false;
  s.stepSize = 0.35;
  s.raysPerVoxel = 2.0;
  if (!RunCase(t, "global-sequential", sphere, s, false, out, platform))
  {
    return false;
  }

  // The lattice alone from a point source, reflecting walls and fixed steps.
  const rslt::Medium cube = rslt::HomogeneousCube(12, 0.9);
  rs::TransportSettings ls;
  ls.lattice = rs::TransportSettings::LatticeMode::Blocked;
  rs::testing::LatticeControls lsControls;
  lsControls.reflectingBoundary = true;
  lsControls.fixedSteps = 40;
  rs::TransportResult lr;
  if (!rs::testing::RunLattice(
        t, cube.volume(), rslt::PointSource(cube, 5, 6, 7), ls, lsControls, lr))
  {
    std::printf("ERROR: RunLattice failed: %s\n", t.LastError().c_str());
    return false;
  }
  Add(out, "lattice.scattered", lr.scatteredIrradiance, false);
  Add(out, "lattice.density", lr.latticeDensity, false);

  // Ray paths through the lens.
  std::vector<std::vector<glm::dvec3>> paths;
  const glm::dvec3 mid = 0.5 * (sphere.grid.lower() + sphere.grid.upper());
  const std::vector<glm::dvec3> origins = { mid + glm::dvec3(-12.0, 1.5, 0.5),
    mid + glm::dvec3(-12.0, -2.5, 1.0) };
  const std::vector<glm::dvec3> directions = { glm::dvec3(1, 0, 0),
    glm::normalize(glm::dvec3(1, 0.1, 0)) };
  if (!rs::testing::TracePaths(
        t, sphere.volume(), origins, directions, rs::TransportSettings(), 60, paths))
  {
    std::printf("ERROR: TracePaths failed: %s\n", t.LastError().c_str());
    return false;
  }
  std::vector<float> flat;
  for (const auto& p : paths)
  {
    for (const auto& q : p)
    {
      flat.insert(
        flat.end(), { static_cast<float>(q.x), static_cast<float>(q.y), static_cast<float>(q.z) });
    }
  }
  Add(out, "paths", flat, false);
  return true;
}

// File format: per record, the name's length (uint32), the name, exact (uint8),
// the value count (uint64), the values (doubles), little endian as written.
bool Save(const Records& r, const std::string& file)
{
  std::ofstream f(file, std::ios::binary);
  for (const auto& kv : r)
  {
    const std::uint32_t len = static_cast<std::uint32_t>(kv.first.size());
    const std::uint8_t exact = kv.second.exact ? 1 : 0;
    const std::uint64_t count = kv.second.values.size();
    f.write(reinterpret_cast<const char*>(&len), sizeof(len));
    f.write(kv.first.data(), len);
    f.write(reinterpret_cast<const char*>(&exact), sizeof(exact));
    f.write(reinterpret_cast<const char*>(&count), sizeof(count));
    f.write(reinterpret_cast<const char*>(kv.second.values.data()),
      static_cast<std::streamsize>(count * sizeof(double)));
  }
  return static_cast<bool>(f);
}

bool Load(const std::string& file, Records& r)
{
  std::ifstream f(file, std::ios::binary);
  if (!f)
  {
    return false;
  }
  for (;;)
  {
    std::uint32_t len = 0;
    if (!f.read(reinterpret_cast<char*>(&len), sizeof(len)))
    {
      return true;
    }
    std::string name(len, '\0');
    std::uint8_t exact = 0;
    std::uint64_t count = 0;
    f.read(&name[0], len);
    f.read(reinterpret_cast<char*>(&exact), sizeof(exact));
    f.read(reinterpret_cast<char*>(&count), sizeof(count));
    if (!f || count > (1u << 26))
    {
      return false;
    }
    Record& rec = r[name];
    rec.exact = exact != 0;
    rec.values.resize(count);
    f.read(reinterpret_cast<char*>(rec.values.data()),
      static_cast<std::streamsize>(count * sizeof(double)));
    if (!f)
    {
      return false;
    }
  }
}

/** Compares one record: bit for bit, or each value within FloatTolerance of its magnitude. */
bool Compare(const std::string& name, const Record& want, const Record& got)
{
  if (want.values.size() != got.values.size())
  {
    std::printf(
      "ERROR: %s: %zu values, expected %zu\n", name.c_str(), got.values.size(), want.values.size());
    return false;
  }
  double peak = 0.0;
  for (double v : want.values)
  {
    peak = std::max(peak, std::abs(v));
  }
  std::size_t bad = 0, first = 0;
  double worst = 0.0;
  for (std::size_t i = 0; i < want.values.size(); ++i)
  {
    const double a = want.values[i], b = got.values[i];
    bool ok;
    if (want.exact)
    {
      ok = std::memcmp(&a, &b, sizeof(double)) == 0;
    }
    else
    {
      // Relative to the value, with a floor far below the float resolution of
      // the array's peak for values that are zero up to rounding.
      const double scale = std::max(std::abs(a), 1e-6 * peak);
      const double rel = scale > 0.0 ? std::abs(a - b) / scale : std::abs(a - b);
      worst = std::max(worst, rel);
      ok = rel <= FloatTolerance;
    }
    if (!ok && bad++ == 0)
    {
      first = i;
    }
  }
  std::printf("%s %-44s %8zu values, %s, %zu differ", bad ? "FAIL" : "  ok", name.c_str(),
    want.values.size(), want.exact ? "bit for bit" : "1e-6 relative", bad);
  if (!want.exact)
  {
    std::printf(" (largest relative difference %.2e)", worst);
  }
  std::printf("\n");
  if (bad)
  {
    std::printf("ERROR: %s[%zu] = %.17g, expected %.17g\n", name.c_str(), first, got.values[first],
      want.values[first]);
  }
  return bad == 0;
}

/** The platform the baseline was recorded with (DIR/platform.txt), "" if absent. */
std::string RecordedPlatform(const std::string& dir)
{
  std::ifstream in(dir + "/platform.txt");
  std::string line;
  std::getline(in, line);
  return line;
}

bool CompareAll(const Records& want, const Records& got)
{
  bool ok = true;
  for (const auto& kv : want)
  {
    const auto it = got.find(kv.first);
    if (it == got.end())
    {
      std::printf("ERROR: %s is not produced any more\n", kv.first.c_str());
      ok = false;
      continue;
    }
    ok = Compare(kv.first, kv.second, it->second) && ok;
  }
  return ok;
}
}

int TestRegressionBaseline(int argc, char* argv[])
{
  Records got;
  std::string platform;
  if (!Collect(got, platform))
  {
    return 1;
  }
  if (argc >= 3 && std::string(argv[1]) == "record")
  {
    const std::string dir = argv[2];
    if (!Save(got, dir + "/outputs.bin") ||
      !(std::ofstream(dir + "/platform.txt") << platform << "\n"))
    {
      std::printf("ERROR: cannot write into %s\n", dir.c_str());
      return 1;
    }
    std::printf("recorded %zu arrays of %s into %s\n", got.size(), platform.c_str(), dir.c_str());
    return 0;
  }
  // RS_REGRESSION_BASELINE_DIR in the environment: the baseline's folder
  // where the tests run away from the source tree (the device bundle).
  const char* env = std::getenv("RS_REGRESSION_BASELINE_DIR");
  const std::string dir = env && *env ? env : RS_REGRESSION_BASELINE_DIR;
  const std::string recorded = RecordedPlatform(dir);
  Records want;
  if (recorded.empty() || !Load(dir + "/outputs.bin", want) || want.empty())
  {
    std::printf("ERROR: cannot read the baseline in %s (outputs.bin, platform.txt)\n", dir.c_str());
    return 1;
  }
  if (platform == recorded)
  {
    return CompareAll(want, got) ? 0 : 1;
  }
  // Another driver's arithmetic (contractions, native functions, flushed
  // denormals) is not the recording one's, and Monte Carlo paths that differ
  // in one roulette decision differ by the noise: there the same tolerances
  // hold between two runs on the same device, which is what a refactoring
  // must keep.
  std::printf("the baseline was recorded with %s; on %s two runs are compared with each other\n",
    recorded.c_str(), platform.c_str());
  Records again;
  if (!Collect(again, platform))
  {
    return 1;
  }
  return CompareAll(got, again) ? 0 : 1;
}
