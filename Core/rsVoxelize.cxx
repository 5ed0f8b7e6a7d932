#include "rsVoxelize.h"

#include "rsNoise.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <sstream>
#include <unordered_map>
#include <utility>

namespace rs
{

namespace
{

/** One triangle of any mesh, projected on the (y, z) plane for the x-line tests. */
struct LineTriangle
{
  std::int64_t Vertex[3]; // global point indices (into the concatenated points)
  int Mesh;               // index of its mesh
};

/** 2D orientation of p against the directed edge p0 -> p1, in (y, z). */
inline double Orient(const double* p0, const double* p1, double py, double pz)
{
  return (p1[1] - p0[1]) * (pz - p0[2]) - (p1[2] - p0[2]) * (py - p0[1]);
}

/**
 * Edge function of edge (a -> b) at (py, pz), always evaluated from the
 * lower-indexed vertex so that the two triangles sharing an edge get exactly
 * opposite values.
 */
inline double EdgeFunction(
  const std::vector<double>& pts, std::int64_t a, std::int64_t b, double py, double pz)
{
  if (a < b)
  {
    return Orient(&pts[3 * a], &pts[3 * b], py, pz);
  }
  return -Orient(&pts[3 * b], &pts[3 * a], py, pz);
}

/**
 * Top-left rule: whether a point exactly on the directed edge a -> b of a
 * counter-clockwise (in y, z) triangle belongs to it. Of the two directions of
 * an edge exactly one qualifies.
 */
inline bool TopLeft(const std::vector<double>& pts, std::int64_t a, std::int64_t b)
{
  const double dy = pts[3 * b + 1] - pts[3 * a + 1];
  const double dz = pts[3 * b + 2] - pts[3 * a + 2];
  return dz < 0.0 || (dz == 0.0 && dy < 0.0);
}

/**
 * Where the line {(t, py, pz)} crosses triangle t, or false when it does not
 * (or the triangle is edge-on in the projection).
 */
bool CrossLine(
  const std::vector<double>& pts, const LineTriangle& t, double py, double pz, double& x)
{
  const std::int64_t v[3] = { t.Vertex[0], t.Vertex[1], t.Vertex[2] };
  // e[i]: edge function of the edge opposite vertex i (v[i+1] -> v[i+2]).
  double e[3];
  for (int i = 0; i < 3; ++i)
  {
    e[i] = EdgeFunction(pts, v[(i + 1) % 3], v[(i + 2) % 3], py, pz);
  }
  const bool anyPos = e[0] > 0.0 || e[1] > 0.0 || e[2] > 0.0;
  const bool anyNeg = e[0] < 0.0 || e[1] < 0.0 || e[2] < 0.0;
  if (anyPos == anyNeg)
  {
    return false; // outside (mixed signs) or degenerate (all zero)
  }
  const double s = anyPos ? 1.0 : -1.0;
  for (int i = 0; i < 3; ++i)
  {
    if (e[i] == 0.0)
    {
      // On that edge: in the counter-clockwise orientation the edge runs
      // v[i+1] -> v[i+2] when s > 0 and the other way when s < 0.
      const std::int64_t a = v[(i + 1) % 3], b = v[(i + 2) % 3];
      if (!(s > 0.0 ? TopLeft(pts, a, b) : TopLeft(pts, b, a)))
      {
        return false;
      }
    }
  }
  double sum = 0.0, acc = 0.0;
  for (int i = 0; i < 3; ++i)
  {
    const double w = s * e[i];
    sum += w;
    acc += w * pts[3 * v[i]];
  }
  x = acc / sum;
  return true;
}

/** The clipped dual cell of point j along an axis: [lo, hi]. */
inline void VoxelInterval(const VoxelGrid& g, int axis, int j, double& lo, double& hi)
{
  const double o = g.Origin[axis], h = g.Spacing[axis];
  const double last = o + (g.Dimensions[axis] - 1) * h;
  lo = std::max(o, o + (j - 0.5) * h);
  hi = std::min(last, o + (j + 0.5) * h);
}

/**
 * Generator g of the rank-1 lattice {((l + 1/2) / N, ((l g mod N) + 1/2) / N)}
 * of N points with the largest shortest distance on the unit torus (the
 * best spread for its size; g coprime to N so both projections are N
 * distinct strata). O(N^2), computed once per call.
 */
int LatticeGenerator(int N)
{
  if (N <= 2)
  {
    return 1;
  }
  int best = 1;
  double bestDistance = -1.0;
  for (int g = 1; g < N; ++g)
  {
    if (std::gcd(g, N) != 1)
    {
      continue;
    }
    double shortest = 1e300;
    for (int l = 1; l < N && shortest > bestDistance; ++l)
    {
      const double dy = static_cast<double>(l) / N;
      double dz = static_cast<double>((static_cast<std::int64_t>(l) * g) % N) / N;
      dz = std::min(dz, 1.0 - dz);
      const double dyw = std::min(dy, 1.0 - dy);
      shortest = std::min(shortest, dyw * dyw + dz * dz);
    }
    if (shortest > bestDistance)
    {
      bestDistance = shortest;
      best = g;
    }
  }
  return best;
}

bool Finite(double v)
{
  return std::isfinite(v);
}

std::string CheckMaterial(const VoxelMaterial& m)
{
  for (int c = 0; c < 3; ++c)
  {
    if (!Finite(m.Scattering[c]) || m.Scattering[c] < 0.0 || !Finite(m.Absorption[c]) ||
      m.Absorption[c] < 0.0)
    {
      return "sigma_s and sigma_a must be finite and non-negative";
    }
  }
  if (!Finite(m.Index) || m.Index < 1.0)
  {
    return "the refractive index must be finite and at least 1";
  }
  if (!Finite(m.NoiseAmplitude) || m.NoiseAmplitude < 0.0)
  {
    return "the noise amplitude must be finite and non-negative";
  }
  if (m.NoiseAmplitude > 0.0 && (!Finite(m.NoiseScale) || m.NoiseScale <= 0.0))
  {
    return "the noise scale must be finite and positive";
  }
  if (m.NoiseOctaves < 1 || m.NoiseOctaves > 16)
  {
    return "the noise octaves must be in [1, 16]";
  }
  return {};
}

}

//------------------------------------------------------------------------------
double VoxelTexture::Sample(double x, double y, double z) const
{
  const double p[3] = { x, y, z };
  int i0[3];
  double f[3];
  for (int a = 0; a < 3; ++a)
  {
    const int n = this->Dimensions[a];
    double t = (p[a] - this->Origin[a]) / this->Spacing[a];
    t = std::clamp(t, 0.0, static_cast<double>(n - 1));
    int i = std::min(static_cast<int>(t), std::max(n - 2, 0));
    i0[a] = i;
    f[a] = n > 1 ? t - i : 0.0;
  }
  double value = 0.0;
  for (int c = 0; c < 8; ++c)
  {
    double w = 1.0;
    std::size_t idx[3];
    for (int a = 0; a < 3; ++a)
    {
      const int bit = (c >> a) & 1;
      w *= bit ? f[a] : 1.0 - f[a];
      idx[a] = static_cast<std::size_t>(std::min(i0[a] + bit, this->Dimensions[a] - 1));
    }
    if (w != 0.0)
    {
      value += w *
        this->Values[idx[0] +
          static_cast<std::size_t>(this->Dimensions[0]) *
            (idx[1] + static_cast<std::size_t>(this->Dimensions[1]) * idx[2])];
    }
  }
  return value;
}

//------------------------------------------------------------------------------
std::string CheckClosedMesh(const VoxelMesh& mesh)
{
  if (mesh.Points.size() % 3 != 0 || mesh.Triangles.size() % 3 != 0)
  {
    return "the point or triangle list is truncated";
  }
  const auto np = static_cast<std::int64_t>(mesh.Points.size() / 3);
  const std::size_t nt = mesh.Triangles.size() / 3;
  if (nt == 0)
  {
    return "it has no triangles";
  }
  for (double v : mesh.Points)
  {
    if (!Finite(v))
    {
      return "it has a non-finite point coordinate";
    }
  }
  // Edge (lo, hi) -> number of uses as lo -> hi and as hi -> lo.
  std::unordered_map<std::uint64_t, std::array<int, 2>> edges;
  edges.reserve(nt * 2);
  for (std::size_t t = 0; t < nt; ++t)
  {
    const std::int64_t* v = &mesh.Triangles[3 * t];
    for (int i = 0; i < 3; ++i)
    {
      if (v[i] < 0 || v[i] >= np)
      {
        return "triangle " + std::to_string(t) + " has an invalid point index";
      }
    }
    if (v[0] == v[1] || v[1] == v[2] || v[2] == v[0])
    {
      return "triangle " + std::to_string(t) + " repeats a point (degenerate)";
    }
    for (int i = 0; i < 3; ++i)
    {
      const std::int64_t a = v[i], b = v[(i + 1) % 3];
      const std::uint64_t key =
        static_cast<std::uint64_t>(std::min(a, b)) * static_cast<std::uint64_t>(np) +
        static_cast<std::uint64_t>(std::max(a, b));
      ++edges[key][a < b ? 0 : 1];
    }
  }
  std::size_t open = 0, nonManifold = 0, misoriented = 0;
  std::uint64_t example[3] = { 0, 0, 0 };
  for (const auto& kv : edges)
  {
    const int uses = kv.second[0] + kv.second[1];
    if (uses == 1)
    {
      example[0] = open++ ? example[0] : kv.first;
    }
    else if (uses > 2)
    {
      example[1] = nonManifold++ ? example[1] : kv.first;
    }
    else if (kv.second[0] != 1)
    {
      example[2] = misoriented++ ? example[2] : kv.first;
    }
  }
  auto edgeName = [np](std::uint64_t key)
  {
    return "(" + std::to_string(key / static_cast<std::uint64_t>(np)) + ", " +
      std::to_string(key % static_cast<std::uint64_t>(np)) + ")";
  };
  std::ostringstream os;
  if (nonManifold)
  {
    os << "it is non-manifold: " << nonManifold
       << " edges are shared by more than two triangles (e.g. points " << edgeName(example[1])
       << ")";
  }
  else if (open)
  {
    os << "it is open: " << open << " edges belong to only one triangle (e.g. the edge between "
       << "points " << edgeName(example[0]) << ")";
  }
  else if (misoriented)
  {
    os << "it is not consistently oriented: " << misoriented
       << " edges are used twice in the same direction (e.g. points " << edgeName(example[2])
       << "); reorient its triangles (e.g. Generate Surface Normals with Consistency on)";
  }
  return os.str();
}

//------------------------------------------------------------------------------
double MeshVolume(const VoxelMesh& mesh)
{
  if (mesh.Points.size() < 3)
  {
    return 0.0;
  }
  const double* o = &mesh.Points[0];
  double v6 = 0.0;
  for (std::size_t t = 0; t + 2 < mesh.Triangles.size(); t += 3)
  {
    const double* a = &mesh.Points[3 * mesh.Triangles[t]];
    const double* b = &mesh.Points[3 * mesh.Triangles[t + 1]];
    const double* c = &mesh.Points[3 * mesh.Triangles[t + 2]];
    const double ax = a[0] - o[0], ay = a[1] - o[1], az = a[2] - o[2];
    const double bx = b[0] - o[0], by = b[1] - o[1], bz = b[2] - o[2];
    const double cx = c[0] - o[0], cy = c[1] - o[1], cz = c[2] - o[2];
    v6 += ax * (by * cz - bz * cy) - ay * (bx * cz - bz * cx) + az * (bx * cy - by * cx);
  }
  return std::abs(v6) / 6.0;
}

//------------------------------------------------------------------------------
bool VoxelizeMeshes(const std::vector<VoxelMesh>& meshes, const VoxelGrid& grid,
  const VoxelTexture* texture, int samplesPerAxis, VoxelVolume& out, std::string& error,
  const std::function<bool(double)>& progress)
{
  out = VoxelVolume();
  for (int a = 0; a < 3; ++a)
  {
    if (grid.Dimensions[a] < 2 || !Finite(grid.Origin[a]) || !Finite(grid.Spacing[a]) ||
      grid.Spacing[a] <= 0.0)
    {
      error = "the grid needs at least 2 points and a finite positive spacing along each axis";
      return false;
    }
  }
  const int S = samplesPerAxis;
  if (S < 1 || S > 16)
  {
    error = "the samples per axis must be in [1, 16]";
    return false;
  }
  const int nx = grid.Dimensions[0], ny = grid.Dimensions[1], nz = grid.Dimensions[2];
  const double points = static_cast<double>(nx) * ny * nz;
  if (points > 1.0e9)
  {
    error = "the grid has more than 1e9 points";
    return false;
  }
  if (texture)
  {
    const double tn =
      static_cast<double>(texture->Dimensions[0]) * texture->Dimensions[1] * texture->Dimensions[2];
    if (texture->Dimensions[0] < 1 || texture->Dimensions[1] < 1 || texture->Dimensions[2] < 1 ||
      tn != static_cast<double>(texture->Values.size()))
    {
      error = "the texture's values do not match its dimensions";
      return false;
    }
    for (int a = 0; a < 3; ++a)
    {
      if (!Finite(texture->Origin[a]) || !Finite(texture->Spacing[a]) || texture->Spacing[a] <= 0.0)
      {
        error = "the texture needs a finite origin and a finite positive spacing";
        return false;
      }
    }
    for (float v : texture->Values)
    {
      if (!std::isfinite(v) || v < 0.0f)
      {
        error = "the texture's values must be finite and non-negative";
        return false;
      }
    }
  }

  // Meshes: check, concatenate the points, rank by volume.
  const int nm = static_cast<int>(meshes.size());
  std::vector<double> pts;
  std::vector<LineTriangle> tris;
  std::vector<double> volume(nm, 0.0);
  for (int m = 0; m < nm; ++m)
  {
    const std::string defect = CheckClosedMesh(meshes[m]);
    if (!defect.empty())
    {
      error = "mesh " + std::to_string(m) + " is not a closed surface: " + defect;
      return false;
    }
    const std::string bad = CheckMaterial(meshes[m].Material);
    if (!bad.empty())
    {
      error = "mesh " + std::to_string(m) + ": " + bad;
      return false;
    }
    if (meshes[m].Material.UseTexture && !texture)
    {
      error = "mesh " + std::to_string(m) + " uses the volumetric texture, but none is given";
      return false;
    }
    volume[m] = MeshVolume(meshes[m]);
    const auto base = static_cast<std::int64_t>(pts.size() / 3);
    pts.insert(pts.end(), meshes[m].Points.begin(), meshes[m].Points.end());
    for (std::size_t t = 0; t < meshes[m].Triangles.size(); t += 3)
    {
      LineTriangle lt;
      for (int i = 0; i < 3; ++i)
      {
        lt.Vertex[i] = base + meshes[m].Triangles[t + i];
      }
      lt.Mesh = m;
      tris.push_back(lt);
    }
  }
  // Priority: smallest volume first; equal volumes: the later mesh first.
  std::vector<int> order(nm);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
    [&volume](int a, int b)
    {
      const double va = volume[a], vb = volume[b];
      if (std::abs(va - vb) <= 1e-9 * std::max(va, vb))
      {
        return a > b;
      }
      return va < vb;
    });

  if (tris.size() > 0xFFFFFFFFu)
  {
    error = "more than 2^32 - 1 triangles";
    return false;
  }

  // 2D bins in (y, z) over the grid's bounds, one per voxel column.
  const double ylo = grid.Origin[1], zlo = grid.Origin[2];
  const double by = grid.Spacing[1], bz = grid.Spacing[2];
  const int nby = ny, nbz = nz;
  auto binY = [&](double y)
  { return std::clamp(static_cast<int>(std::floor((y - ylo) / by + 0.5)), 0, nby - 1); };
  auto binZ = [&](double z)
  { return std::clamp(static_cast<int>(std::floor((z - zlo) / bz + 0.5)), 0, nbz - 1); };
  const double yhi = ylo + (ny - 1) * by, zhi = zlo + (nz - 1) * bz;
  std::vector<std::size_t> binStart(static_cast<std::size_t>(nby) * nbz + 1, 0);
  std::vector<std::array<int, 4>> triBins(tris.size());
  for (std::size_t t = 0; t < tris.size(); ++t)
  {
    double y0 = 1e300, y1 = -1e300, z0 = 1e300, z1 = -1e300;
    for (int i = 0; i < 3; ++i)
    {
      const double* p = &pts[3 * tris[t].Vertex[i]];
      y0 = std::min(y0, p[1]);
      y1 = std::max(y1, p[1]);
      z0 = std::min(z0, p[2]);
      z1 = std::max(z1, p[2]);
    }
    if (y1 < ylo || y0 > yhi || z1 < zlo || z0 > zhi)
    {
      triBins[t] = { 0, -1, 0, -1 }; // no sample line can cross it
      continue;
    }
    triBins[t] = { binY(y0), binY(y1), binZ(z0), binZ(z1) };
    for (int k = triBins[t][2]; k <= triBins[t][3]; ++k)
    {
      for (int j = triBins[t][0]; j <= triBins[t][1]; ++j)
      {
        ++binStart[static_cast<std::size_t>(k) * nby + j + 1];
      }
    }
  }
  std::partial_sum(binStart.begin(), binStart.end(), binStart.begin());
  std::vector<std::uint32_t> binTris(binStart.back());
  {
    std::vector<std::size_t> fill(binStart.begin(), binStart.end() - 1);
    for (std::size_t t = 0; t < tris.size(); ++t)
    {
      for (int k = triBins[t][2]; k <= triBins[t][3]; ++k)
      {
        for (int j = triBins[t][0]; j <= triBins[t][1]; ++j)
        {
          binTris[fill[static_cast<std::size_t>(k) * nby + j]++] = static_cast<std::uint32_t>(t);
        }
      }
    }
  }

  const std::size_t np = static_cast<std::size_t>(nx) * ny * nz;
  out.Occupancy.assign(np, 0.0f);
  out.Scattering.assign(3 * np, 0.0f);
  out.Absorption.assign(3 * np, 0.0f);
  out.Index.assign(np, 1.0f);

  // The sample lines of a voxel: a rank-1 lattice in (y, z) (see the header).
  const int lines = S * S * S;
  const int generator = LatticeGenerator(lines);
  std::vector<double> lineY(lines), lineZ(lines);
  for (int l = 0; l < lines; ++l)
  {
    lineY[l] = (l + 0.5) / lines;
    lineZ[l] = ((static_cast<std::int64_t>(l) * generator) % lines + 0.5) / lines;
  }
  std::vector<double> xlo(nx), xhi(nx);
  for (int i = 0; i < nx; ++i)
  {
    VoxelInterval(grid, 0, i, xlo[i], xhi[i]);
  }
  const double xFirst = xlo[0], xLast = xhi[nx - 1];

  const std::size_t slab = static_cast<std::size_t>(nx) * ny;
  std::vector<double> occ(slab), ss(3 * slab), sa(3 * slab), dn(slab);
  std::vector<std::pair<double, int>> events;
  std::vector<unsigned char> parity(nm);
  const double lineWeight = 1.0 / lines;
  for (int k = 0; k < nz; ++k)
  {
    std::fill(occ.begin(), occ.end(), 0.0);
    std::fill(ss.begin(), ss.end(), 0.0);
    std::fill(sa.begin(), sa.end(), 0.0);
    std::fill(dn.begin(), dn.end(), 0.0);
    double zl, zh;
    VoxelInterval(grid, 2, k, zl, zh);
    for (int j = 0; j < ny; ++j)
    {
      double yl, yh;
      VoxelInterval(grid, 1, j, yl, yh);
      const std::size_t row = static_cast<std::size_t>(j) * nx;
      for (int l = 0; l < lines; ++l)
      {
        const double y = yl + (yh - yl) * lineY[l];
        const double z = zl + (zh - zl) * lineZ[l];
        events.clear();
        const std::size_t bin = static_cast<std::size_t>(binZ(z)) * nby + binY(y);
        for (std::size_t q = binStart[bin]; q < binStart[bin + 1]; ++q)
        {
          const LineTriangle& t = tris[binTris[q]];
          double x;
          if (CrossLine(pts, t, y, z, x))
          {
            events.emplace_back(x, t.Mesh);
          }
        }
        if (events.empty())
        {
          continue;
        }
        std::sort(events.begin(), events.end());
        std::fill(parity.begin(), parity.end(), 0);
        auto winnerNow = [&]()
        {
          for (int r = 0; r < nm; ++r)
          {
            if (parity[order[r]])
            {
              return order[r];
            }
          }
          return -1;
        };
        // Deposits the inside piece [a, b] of mesh w into the voxels it spans:
        // its length as a fraction of each voxel's x extent, and the density
        // at the middle of its part in each voxel.
        auto deposit = [&](double a, double b, int w)
        {
          const VoxelMaterial& mat = meshes[w].Material;
          int i = std::clamp(
            static_cast<int>(std::floor((a - grid.Origin[0]) / grid.Spacing[0] + 0.5)), 0, nx - 1);
          while (i > 0 && xlo[i] > a)
          {
            --i;
          }
          while (i < nx - 1 && xhi[i] <= a)
          {
            ++i;
          }
          for (; i < nx && xlo[i] < b; ++i)
          {
            const double p0 = std::max(a, xlo[i]), p1 = std::min(b, xhi[i]);
            if (!(p1 > p0))
            {
              continue;
            }
            const double f = lineWeight * (p1 - p0) / (xhi[i] - xlo[i]);
            const double x = 0.5 * (p0 + p1);
            double density = 1.0;
            if (mat.NoiseAmplitude > 0.0)
            {
              const glm::dvec3 p(x, y, z);
              density *= std::max(0.0,
                1.0 +
                  mat.NoiseAmplitude *
                    FractalNoise(p / mat.NoiseScale, mat.NoiseOctaves, mat.NoiseSeed));
            }
            if (mat.UseTexture)
            {
              density *= texture->Sample(x, y, z);
            }
            const std::size_t v = row + i;
            occ[v] += f;
            for (int ch = 0; ch < 3; ++ch)
            {
              ss[3 * v + ch] += f * density * mat.Scattering[ch];
              sa[3 * v + ch] += f * density * mat.Absorption[ch];
            }
            dn[v] += f * (mat.Index - 1.0);
          }
        };
        // Walk the line: the winner is constant between crossings.
        std::size_t e = 0;
        double pos = xFirst;
        while (e < events.size() && events[e].first <= pos)
        {
          parity[events[e++].second] ^= 1;
        }
        int winner = winnerNow();
        while (pos < xLast)
        {
          const double next = e < events.size() ? std::min(events[e].first, xLast) : xLast;
          if (winner >= 0 && next > pos)
          {
            deposit(pos, next, winner);
          }
          pos = next;
          while (e < events.size() && events[e].first <= pos)
          {
            parity[events[e++].second] ^= 1;
          }
          winner = winnerNow();
        }
      }
    }
    const std::size_t base = static_cast<std::size_t>(k) * slab;
    for (std::size_t v = 0; v < slab; ++v)
    {
      out.Occupancy[base + v] = static_cast<float>(std::min(occ[v], 1.0));
      for (int ch = 0; ch < 3; ++ch)
      {
        out.Scattering[3 * (base + v) + ch] = static_cast<float>(ss[3 * v + ch]);
        out.Absorption[3 * (base + v) + ch] = static_cast<float>(sa[3 * v + ch]);
      }
      out.Index[base + v] = static_cast<float>(1.0 + dn[v]);
    }
    if (progress && progress(static_cast<double>(k + 1) / nz))
    {
      error = "aborted";
      out = VoxelVolume();
      return false;
    }
  }
  return true;
}

}
