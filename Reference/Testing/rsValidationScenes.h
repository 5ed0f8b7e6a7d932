/**
 * @file rsValidationScenes.h
 * @brief The validation scenes of Reference/Testing/Validation/scenes.txt on the C++ side.
 *
 * Test support (header only). Parses the shared scene file and builds the
 * point-sampled grids with the same rules as Reference/Testing/Validation/rs_scenes.py
 * (see the file's comment); reads the Mitsuba truth images and sidecars, and
 * holds the image metrics of the comparisons.
 */
#ifndef rsValidationScenes_h
#define rsValidationScenes_h

#include "rsLightTransport.h"
#include "rsScene.h"
#include "rsView.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace rs
{
namespace validation
{

struct Shape
{
  std::string kind;
  std::vector<double> v;
};

struct Scene
{
  std::string name;
  int n = 64;
  double lo = -1.0, hi = 1.0;
  Camera camera;
  std::vector<Light> lights;
  bool hasEnvironment = false;
  glm::dvec3 environment{ 0.0 };
  /** The environment lights the medium too (`sky`, `skymap`): no lights. */
  bool skyLit = false;
  std::vector<double> skyMap; //!< `skymap`'s zenith, horizon and ground colours (9 values)
  int spp = 0;
  std::vector<Shape> shapes;
  std::vector<Shape> index; //!< luneburg / graded / uniform spheres, nbox boxes of refractive index
  std::vector<float> sigma_s, sigma_a;
  std::vector<float> refractiveIndex; //!< empty when index-matched
  EnvironmentMap env;                 //!< 1 x 1 uniform map when hasEnvironment

  Grid grid() const
  {
    Grid g;
    g.dims = { this->n, this->n, this->n };
    g.origin = glm::dvec3(this->lo);
    g.spacing = glm::dvec3((this->hi - this->lo) / (this->n - 1));
    return g;
  }
  MaterialVolume material() const
  {
    MaterialVolume m;
    m.grid = this->grid();
    m.sigma_s = this->sigma_s.data();
    m.sigma_a = this->sigma_a.data();
    m.n = this->refractiveIndex.empty() ? nullptr : this->refractiveIndex.data();
    return m;
  }
  const EnvironmentMap* environmentMap() const
  {
    return this->hasEnvironment ? &this->env : nullptr;
  }

  /** The grids, as rs_scenes.build (double sums, then float). */
  void Build()
  {
    const int n = this->n;
    const std::size_t np = static_cast<std::size_t>(n) * n * n;
    std::vector<double> ss(3 * np, 0.0), sa(3 * np, 0.0);
    auto coord = [&](int i) { return this->lo + ((this->hi - this->lo) * i) / (n - 1); };
    for (int z = 0; z < n; ++z)
    {
      for (int y = 0; y < n; ++y)
      {
        for (int x = 0; x < n; ++x)
        {
          const double px = coord(x), py = coord(y), pz = coord(z);
          const std::size_t j = x + static_cast<std::size_t>(n) * (y + n * z);
          for (const Shape& s : this->shapes)
          {
            const std::vector<double>& v = s.v;
            double w = 0.0;
            const double *cs = nullptr, *ca = nullptr;
            if (s.kind == "sphere")
            {
              const double d2 =
                (px - v[0]) * (px - v[0]) + (py - v[1]) * (py - v[1]) + (pz - v[2]) * (pz - v[2]);
              w = d2 <= v[3] * v[3] ? 1.0 : 0.0;
              cs = &v[4];
              ca = &v[7];
            }
            else if (s.kind == "box")
            {
              w = (px >= v[0] && px <= v[3] && py >= v[1] && py <= v[4] && pz >= v[2] && pz <= v[5])
                ? 1.0
                : 0.0;
              cs = &v[6];
              ca = &v[9];
            }
            else
            {
              const double d2 =
                (px - v[0]) * (px - v[0]) + (py - v[1]) * (py - v[1]) + (pz - v[2]) * (pz - v[2]);
              w = v[4] * std::exp(-d2 / (2.0 * v[3] * v[3]));
              cs = &v[5];
              ca = &v[8];
            }
            for (int c = 0; c < 3; ++c)
            {
              ss[3 * j + c] += w * cs[c];
              sa[3 * j + c] += w * ca[c];
            }
          }
          if (x == 0 || y == 0 || z == 0 || x == n - 1 || y == n - 1 || z == n - 1)
          {
            for (int c = 0; c < 3; ++c)
            {
              ss[3 * j + c] = sa[3 * j + c] = 0.0;
            }
          }
        }
      }
    }
    this->sigma_s.assign(ss.begin(), ss.end());
    this->sigma_a.assign(sa.begin(), sa.end());
    this->refractiveIndex.clear();
    if (!this->index.empty())
    {
      this->refractiveIndex.assign(np, 1.0f);
      for (int z = 1; z < n - 1; ++z)
      {
        for (int y = 1; y < n - 1; ++y)
        {
          for (int x = 1; x < n - 1; ++x)
          {
            double value = 1.0;
            for (const Shape& s : this->index)
            {
              const std::vector<double>& v = s.v;
              if (s.kind == "nbox")
              {
                const double px = coord(x), py = coord(y), pz = coord(z);
                if (px >= v[0] && px <= v[3] && py >= v[1] && py <= v[4] && pz >= v[2] &&
                  pz <= v[5])
                {
                  value = v[6];
                }
                continue;
              }
              const double r =
                std::sqrt((coord(x) - v[0]) * (coord(x) - v[0]) +
                  (coord(y) - v[1]) * (coord(y) - v[1]) + (coord(z) - v[2]) * (coord(z) - v[2])) /
                v[3];
              if (r < 1.0)
              {
                value = s.kind == "luneburg" ? std::sqrt(std::max(2.0 - r * r, 1.0))
                  : s.kind == "uniform"      ? v[4]
                                             : 1.0 + v[4] * (1.0 - r * r);
              }
            }
            this->refractiveIndex[x + static_cast<std::size_t>(n) * (y + n * z)] =
              static_cast<float>(value);
          }
        }
      }
    }
    if (this->hasEnvironment && this->skyMap.size() == 9)
    {
      this->env = SkyMap(this->skyMap);
    }
    else if (this->hasEnvironment)
    {
      this->env.width = this->env.height = 1;
      this->env.radiance = { static_cast<float>(this->environment.x),
        static_cast<float>(this->environment.y), static_cast<float>(this->environment.z) };
    }
  }

  /**
   * The `skymap` environment: 128 x 64 equirectangular pixels (up +Y, right
   * +X, as the filter's defaults); above the horizon the radiance goes from
   * the horizon colour to the zenith colour linearly in the sine of the
   * elevation, below it is the ground colour (each pixel takes the value at
   * its centre's direction).
   */
  static EnvironmentMap SkyMap(const std::vector<double>& c)
  {
    EnvironmentMap m;
    m.width = 128;
    m.height = 64;
    m.radiance.resize(3 * static_cast<std::size_t>(m.width) * m.height);
    for (int j = 0; j < m.height; ++j)
    {
      const double elevation = (((j + 0.5) / m.height) - 0.5) * 3.14159265358979323846;
      const double u = std::sin(elevation);
      for (int i = 0; i < m.width; ++i)
      {
        for (int k = 0; k < 3; ++k)
        {
          const double L = u >= 0.0 ? c[3 + k] + u * (c[k] - c[3 + k]) : c[6 + k];
          m.radiance[3 * (i + static_cast<std::size_t>(m.width) * j) + k] = static_cast<float>(L);
        }
      }
    }
    return m;
  }

  /** Sum of sigma_s (a = 0), sigma_a (a = 1) of channel c, or n (a = 2), in double, as the sidecar.
   */
  double Sum(int a, int c) const
  {
    if (a == 2)
    {
      double t = 0.0;
      for (float v : this->refractiveIndex)
      {
        t += v;
      }
      return t;
    }
    const std::vector<float>& s = a == 0 ? this->sigma_s : this->sigma_a;
    double t = 0.0;
    for (std::size_t i = c; i < s.size(); i += 3)
    {
      t += s[i];
    }
    return t;
  }
};

inline std::vector<Scene> LoadScenes(const std::string& path)
{
  std::vector<Scene> scenes;
  std::ifstream in(path);
  std::string line;
  Scene cur;
  while (std::getline(in, line))
  {
    line = line.substr(0, line.find('#'));
    std::istringstream ls(line);
    std::string key;
    if (!(ls >> key))
    {
      continue;
    }
    std::vector<double> v;
    std::string type;
    if (key == "light")
    {
      ls >> type;
    }
    if (key == "scene")
    {
      cur = Scene();
      ls >> cur.name;
      continue;
    }
    double x;
    while (ls >> x)
    {
      v.push_back(x);
    }
    if (key == "end")
    {
      cur.Build();
      scenes.push_back(cur);
    }
    else if (key == "grid" && v.size() == 3)
    {
      cur.n = static_cast<int>(v[0]);
      cur.lo = v[1];
      cur.hi = v[2];
    }
    else if (key == "camera" && v.size() == 12)
    {
      cur.camera.position = glm::dvec3(v[0], v[1], v[2]);
      cur.camera.focalPoint = glm::dvec3(v[3], v[4], v[5]);
      cur.camera.viewUp = glm::dvec3(v[6], v[7], v[8]);
      cur.camera.viewAngle = v[9];
      cur.camera.width = static_cast<int>(v[10]);
      cur.camera.height = static_cast<int>(v[11]);
    }
    else if (key == "light" && v.size() == 11)
    {
      Light l;
      l.type = type == "directional" ? Light::Type::Directional
        : type == "point"            ? Light::Type::Point
                                     : Light::Type::Spot;
      l.position = glm::dvec3(v[0], v[1], v[2]);
      l.focalPoint = glm::dvec3(v[3], v[4], v[5]);
      l.color = glm::dvec3(v[6], v[7], v[8]);
      l.intensity = v[9];
      l.coneAngle = v[10];
      cur.lights.push_back(l);
    }
    else if (key == "environment" && v.size() == 3)
    {
      cur.hasEnvironment = true;
      cur.environment = glm::dvec3(v[0], v[1], v[2]);
    }
    else if (key == "sky" && v.size() == 3)
    {
      // A uniform SkyMap: 128 x 64 pixels, so that each environment light gathers many.
      cur.hasEnvironment = cur.skyLit = true;
      cur.environment = glm::dvec3(v[0], v[1], v[2]);
      cur.skyMap = { v[0], v[1], v[2], v[0], v[1], v[2], v[0], v[1], v[2] };
    }
    else if (key == "skymap" && v.size() == 9)
    {
      cur.hasEnvironment = cur.skyLit = true;
      cur.skyMap = v;
    }
    else if (key == "spp" && v.size() == 1)
    {
      cur.spp = static_cast<int>(v[0]);
    }
    else if (key == "luneburg" || key == "graded" || key == "uniform" || key == "nbox")
    {
      cur.index.push_back({ key, v });
    }
    else if (key == "sphere" || key == "box" || key == "blob")
    {
      cur.shapes.push_back({ key, v });
    }
  }
  return scenes;
}

/**
 * Our renderer's settings in every validation comparison: RaysPerVoxel 16,
 * the lattice to ConvergenceThreshold 1e-4 (MaxIterations high enough never to
 * stop it first), everything else the filter's defaults. materialVersion
 * stays 0 (no device cache) for callers that change the grid.
 */
/**
 * The relative error of a light pass's energy budget over the rays, the
 * lattice and the diffuse light carried on (channel 0): light in (entered,
 * floor-reflected, roulette) against absorbed, escaped, still in flight and
 * left in the lattice. A bookkeeping guard: it holds by construction.
 */
inline double BudgetError(const rs::TransportResult& r)
{
  const rs::EnergyBudget& b = r.budget;
  const double in = b.entered.x + b.floorReflected.x + b.rouletteNet.x;
  const double out = b.absorbed.x + b.diffuseAbsorbed.x + b.latticeAbsorbed.x + b.escaped.x +
    b.inFlight.x + (b.latticeEscaped.x - b.reemitted.x) + b.latticeRemaining.x;
  return std::abs(out - in) / in;
}

inline rs::TransportSettings Settings()
{
  rs::TransportSettings s;
  s.raysPerVoxel = 16.0;
  s.convergenceThreshold = 1e-4;
  s.maxIterations = 1000000;
  return s;
}

/**
 * The scene `name` of Reference/Testing/Validation/scenes.txt (RS_VALIDATION_DIR) into
 * `scene`; false, with an "ERROR: " line printed, when there is none.
 */
inline bool FindScene(const std::string& name, Scene& scene)
{
#ifdef RS_VALIDATION_DIR
  const std::string path = std::string(RS_VALIDATION_DIR) + "/scenes.txt";
#else
  const std::string path = "scenes.txt";
#endif
  for (const auto& s : LoadScenes(path))
  {
    if (s.name == name)
    {
      scene = s;
      return true;
    }
  }
  std::printf("ERROR: no scene %s in %s\n", name.c_str(), path.c_str());
  return false;
}

/**
 * Independent trilinear sampling of a MaterialVolume for the tests' quadratures
 * (point samples, vacuum outside the points' bounds).
 */
struct Sampler
{
  MaterialVolume m;
  glm::dvec3 Extinction(const glm::dvec3& p) const { return this->Get(p, 0) + this->Get(p, 1); }
  glm::dvec3 Scattering(const glm::dvec3& p) const { return this->Get(p, 0); }
  /** a = 0: sigma_s, 1: sigma_a. */
  glm::dvec3 Get(const glm::dvec3& p, int a) const
  {
    const Grid& g = this->m.grid;
    const glm::dvec3 u = (p - g.origin) / g.spacing;
    int i[3];
    double f[3];
    for (int k = 0; k < 3; ++k)
    {
      if (u[k] < 0.0 || u[k] > g.dims[k] - 1)
      {
        return glm::dvec3(0.0);
      }
      i[k] = std::min(static_cast<int>(u[k]), g.dims[k] - 2);
      f[k] = u[k] - i[k];
    }
    const float* s = a == 0 ? this->m.sigma_s : this->m.sigma_a;
    glm::dvec3 v(0.0);
    for (int c = 0; c < 8; ++c)
    {
      const int x = i[0] + (c & 1), y = i[1] + ((c >> 1) & 1), z = i[2] + ((c >> 2) & 1);
      const double w =
        ((c & 1) ? f[0] : 1 - f[0]) * ((c & 2) ? f[1] : 1 - f[1]) * ((c & 4) ? f[2] : 1 - f[2]);
      const std::size_t j = x + static_cast<std::size_t>(g.dims[0]) * (y + g.dims[1] * z);
      v += w * glm::dvec3(s[3 * j], s[3 * j + 1], s[3 * j + 2]);
    }
    return v;
  }
  /** Optical depth along the straight segment o + t d, t in [0, length], midpoint rule. */
  glm::dvec3 OpticalDepth(const glm::dvec3& o, const glm::dvec3& d, double length, double dt) const
  {
    const int n = std::max(1, static_cast<int>(std::ceil(length / dt)));
    const double h = length / n;
    glm::dvec3 tau(0.0);
    for (int k = 0; k < n; ++k)
    {
      tau += h * this->Extinction(o + (k + 0.5) * h * d);
    }
    return tau;
  }
};

/** The numbers in the JSON array that follows "key" in text (a tiny reader for the sidecars). */
inline std::vector<double> JsonNumbers(const std::string& text, const std::string& key)
{
  std::vector<double> out;
  const std::size_t k = text.find("\"" + key + "\"");
  if (k == std::string::npos)
  {
    return out;
  }
  std::size_t p = text.find(':', k) + 1;
  while (p < text.size() && std::isspace(static_cast<unsigned char>(text[p])))
  {
    ++p;
  }
  const bool array = p < text.size() && text[p] == '[';
  const std::size_t end = array ? text.find(']', p) : text.find_first_of(",}", p);
  std::string body = text.substr(array ? p + 1 : p, end - (array ? p + 1 : p));
  std::replace(body.begin(), body.end(), ',', ' ');
  std::istringstream ss(body);
  double x;
  while (ss >> x)
  {
    out.push_back(x);
  }
  return out;
}

inline std::string ReadText(const std::string& path)
{
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline std::vector<float> ReadFloats(const std::string& path, std::size_t count)
{
  std::vector<float> v(count, 0.0f);
  std::ifstream in(path, std::ios::binary);
  in.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(count * sizeof(float)));
  if (!in)
  {
    v.clear();
  }
  return v;
}

/** 2 x 2 box downsampling of an RGB image (pixel averages stay pixel averages). */
inline std::vector<float> Downsample(const std::vector<float>& img, int w, int h)
{
  const int W = w / 2, H = h / 2;
  std::vector<float> out(3 * static_cast<std::size_t>(W) * H);
  for (int j = 0; j < H; ++j)
  {
    for (int i = 0; i < W; ++i)
    {
      for (int c = 0; c < 3; ++c)
      {
        double s = 0.0;
        for (int b = 0; b < 2; ++b)
        {
          for (int a = 0; a < 2; ++a)
          {
            s += img[3 * ((2 * i + a) + static_cast<std::size_t>(w) * (2 * j + b)) + c];
          }
        }
        out[3 * (i + static_cast<std::size_t>(W) * j) + c] = static_cast<float>(0.25 * s);
      }
    }
  }
  return out;
}

/** Image comparison of a against the truth t (RGB, same size). */
struct Comparison
{
  double rmse = 0.0;        //!< sqrt(sum (a - t)^2 / sum t^2) over the selected pixels and channels
  double pixelRmse = 0.0;   //!< sqrt(mean ((a - t) / t)^2) over the selected values with t > 0
                            //!< (a column of the convergence studies' CSVs only; not asserted)
  double energyRatio = 0.0; //!< sum a / sum t over the whole image
  double chi2 = 0.0; //!< sum (a - t)^2 / sum (se_a^2 + se_t^2) over the selected values (1: noise)
  int selected = 0;
};

/**
 * Pixels whose largest channel exceeds 1% of the image's maximum are selected
 * (and, with `only`, whose entry in it is non-zero); the energy ratio covers
 * every pixel (every pixel of `only`).
 */
inline Comparison Compare(const std::vector<float>& a, const std::vector<float>& t,
  const std::vector<float>* seA, const std::vector<float>* seT,
  const std::vector<char>* only = nullptr)
{
  Comparison r;
  double tmax = 0.0;
  for (float x : t)
  {
    tmax = std::max(tmax, double(x));
  }
  double num = 0.0, den = 0.0, rel = 0.0, var = 0.0, sa = 0.0, st = 0.0;
  int nrel = 0;
  for (std::size_t p = 0; 3 * p < t.size(); ++p)
  {
    if (only && !(*only)[p])
    {
      continue;
    }
    double m = 0.0;
    for (int c = 0; c < 3; ++c)
    {
      sa += a[3 * p + c];
      st += t[3 * p + c];
      m = std::max(m, double(t[3 * p + c]));
    }
    if (!(m > 0.01 * tmax))
    {
      continue;
    }
    ++r.selected;
    for (int c = 0; c < 3; ++c)
    {
      const double d = double(a[3 * p + c]) - t[3 * p + c];
      num += d * d;
      den += double(t[3 * p + c]) * t[3 * p + c];
      if (t[3 * p + c] > 0.0f)
      {
        rel += d * d / (double(t[3 * p + c]) * t[3 * p + c]);
        ++nrel;
      }
      const double ea = seA ? (*seA)[3 * p + c] : 0.0, et = seT ? (*seT)[3 * p + c] : 0.0;
      var += ea * ea + et * et;
    }
  }
  r.rmse = den > 0.0 ? std::sqrt(num / den) : 0.0;
  r.pixelRmse = nrel > 0 ? std::sqrt(rel / nrel) : 0.0;
  r.energyRatio = st > 0.0 ? sa / st : 0.0;
  r.chi2 = var > 0.0 ? num / var : 0.0;
  return r;
}

}
}

#endif
