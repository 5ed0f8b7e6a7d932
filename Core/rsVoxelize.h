/**
 * @file rsVoxelize.h
 * @brief Voxelizing closed triangle meshes into a material volume with occupancy (paper Sec.
 * III-A).
 *
 * Pure C++ (no VTK). The grid's points are the voxel centres; the voxel of a
 * point is its dual cell [x - h/2, x + h/2]^3 clipped to the grid's bounds
 * (so boundary voxels are half or quarter size). Each voxel is supersampled
 * by N = S^3 lines parallel to x (S = samplesPerAxis) through the points of a
 * rank-1 lattice in (y, z): line l at y = (l + 1/2) / N and
 * z = ((l g mod N) + 1/2) / N of the voxel, g the generator with the largest
 * shortest distance on the torus, so the lines fill the voxel's face evenly
 * and have N distinct y and N distinct z strata. Each line is intersected
 * exactly with the meshes: a voxel's occupancy is the mean over its N lines
 * of the length of the line inside the meshes divided by the voxel's x
 * extent. So the occupancy is exact along x, and a surface crossing the
 * voxel is resolved in y and z by N lines rather than by S point layers; the
 * density factor (noise, texture) is sampled at the middle of each inside
 * piece of a line in a voxel (at least N samples per full voxel).
 *
 * Inside test: the parity of the crossings of the sample line with the mesh
 * (each line is intersected once with all triangles, through a 2D bin grid in
 * y, z). The 2D edge functions are evaluated from the lower-indexed vertex of
 * each edge, and a point on an edge or vertex belongs to the triangles whose
 * edge is "top-left" in the projection, so a line through a shared edge or
 * vertex counts it exactly once: the parity is exact for closed meshes,
 * whatever their orientation. CheckClosedMesh() rejects meshes that are not
 * closed, oriented 2-manifolds (every edge shared by exactly two triangles, in
 * opposite directions).
 *
 * Materials: a sample inside several meshes takes the material of the mesh
 * with the smallest enclosed volume (|signed volume|); equal volumes (relative
 * difference below 1e-9) go to the later mesh. So an object nested in another
 * takes its own material, and where meshes overlap the smaller one wins. Each
 * sample's coefficients are the mesh's sigma_s and sigma_a times a density
 * factor: 1, times max(0, 1 + A FractalNoise(p / scale)) with noise (A > 0),
 * times the texture's value at p (trilinear, clamped to its edge values
 * outside its bounds) when the mesh uses the texture. Per voxel, occupancy is
 * the fraction of its samples inside any mesh, sigma_s and sigma_a the
 * average over its samples (empty samples count 0) and
 * n = 1 + average of (n_mesh - 1) (vacuum 1): the occupancy-weighted mix.
 */
#ifndef rsVoxelize_h
#define rsVoxelize_h

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace rs
{

/** The material of one mesh. Defaults: those of vtkAssignMaterialFilter. */
struct VoxelMaterial
{
  double Scattering[3] = { 1.0, 1.0, 1.0 }; // sigma_s per world unit, RGB
  double Absorption[3] = { 0.1, 0.1, 0.1 }; // sigma_a per world unit, RGB
  double Index = 1.0;                       // refractive index n >= 1
  double NoiseAmplitude = 0.0;              // A; 0 = homogeneous
  double NoiseScale = 1.0;                  // feature size of the first octave, world units
  int NoiseOctaves = 4;                     // fractal octaves (>= 1)
  std::uint32_t NoiseSeed = 0;              // noise seed
  bool UseTexture = false;                  // multiply by the volumetric texture
};

/** A triangle mesh (points xyz, 3 point indices per triangle) and its material. */
struct VoxelMesh
{
  std::vector<double> Points;
  std::vector<std::int64_t> Triangles;
  VoxelMaterial Material;
};

/** The target grid: point dimensions (>= 2 each), origin and spacing (> 0). */
struct VoxelGrid
{
  int Dimensions[3] = { 2, 2, 2 };
  double Origin[3] = { 0.0, 0.0, 0.0 };
  double Spacing[3] = { 1.0, 1.0, 1.0 };
};

/** A scalar volume sampled trilinearly (point data, x fastest). */
struct VoxelTexture
{
  int Dimensions[3] = { 1, 1, 1 };
  double Origin[3] = { 0.0, 0.0, 0.0 };
  double Spacing[3] = { 1.0, 1.0, 1.0 };
  std::vector<float> Values;

  /** Trilinear value at (x, y, z), clamped to the edge values outside the bounds. */
  double Sample(double x, double y, double z) const;
};

/** The voxelized volume: per point, x fastest. */
struct VoxelVolume
{
  std::vector<float> Occupancy;  // 1 per point, in [0, 1]
  std::vector<float> Scattering; // 3 per point
  std::vector<float> Absorption; // 3 per point
  std::vector<float> Index;      // 1 per point
};

/**
 * Empty when `mesh` is a closed, oriented 2-manifold triangle mesh with
 * valid indices and finite points; otherwise a description of the first
 * defect found (an open edge, an edge shared by more than two triangles or
 * twice in the same direction, a bad index, a degenerate triangle).
 */
std::string CheckClosedMesh(const VoxelMesh& mesh);

/** |signed volume| enclosed by a closed oriented mesh (divergence theorem). */
double MeshVolume(const VoxelMesh& mesh);

/**
 * Voxelizes `meshes` (each checked by CheckClosedMesh) onto `grid` with
 * samplesPerAxis^3 sample lines per voxel (samplesPerAxis in [1, 64]). `texture` may be null unless
 * a mesh uses it. `progress` (may be empty) gets the fraction done and returns true to abort.
 * Returns false with `error` set on bad input or abort.
 */
bool VoxelizeMeshes(const std::vector<VoxelMesh>& meshes, const VoxelGrid& grid,
  const VoxelTexture* texture, int samplesPerAxis, VoxelVolume& out, std::string& error,
  const std::function<bool(double)>& progress = {});

}

#endif
