/**
 * @class   vtkAssignMaterialFilter
 * @brief   Attaches an optical material to a closed surface mesh, in its field data.
 *
 * vtkAssignMaterialFilter passes a vtkPolyData through unchanged (a shallow
 * copy) and adds the material that vtkVoxelizeMaterialsFilter gives the
 * volume the mesh encloses, as one-tuple field-data arrays (double):
 *  - "sigma_s" (3 components): scattering coefficient RGB, per world unit;
 *  - "sigma_a" (3 components): absorption coefficient RGB, per world unit;
 *  - "n" (1 component): refractive index;
 *  - "density_noise" (4 components): amplitude A, scale, octaves, seed of
 *    the fractal noise that modulates the density (factor
 *    max(0, 1 + A noise(p / scale)), noise in [-1, 1]; A = 0: homogeneous);
 *  - "density_texture" (1 component): 1 when the density is multiplied by
 *    the volumetric texture given to vtkVoxelizeMaterialsFilter, else 0.
 * Arrays of those names already in the input's field data are replaced in
 * the output (the input is never modified).
 *
 * @warning A negative or non-finite coefficient, an index below 1 or a
 * non-positive noise scale with noise on is an error (empty output).
 *
 * @sa vtkVoxelizeMaterialsFilter
 */
#ifndef vtkAssignMaterialFilter_h
#define vtkAssignMaterialFilter_h

#include "vtkPolyDataAlgorithm.h"
#include "vtkRefractiveScatteringFiltersModule.h" // for export macro

class VTKREFRACTIVESCATTERINGFILTERS_EXPORT vtkAssignMaterialFilter : public vtkPolyDataAlgorithm
{
public:
  static vtkAssignMaterialFilter* New();
  vtkTypeMacro(vtkAssignMaterialFilter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** Scattering coefficient sigma_s, RGB, per world unit. Default: (1, 1, 1). */
  vtkSetVector3Macro(Scattering, double);
  vtkGetVector3Macro(Scattering, double);
  ///@}

  ///@{
  /** Absorption coefficient sigma_a, RGB, per world unit. Default: (0.1, 0.1, 0.1). */
  vtkSetVector3Macro(Absorption, double);
  vtkGetVector3Macro(Absorption, double);
  ///@}

  ///@{
  /** Refractive index n, at least 1. Default: 1 (no refraction). */
  vtkSetClampMacro(RefractiveIndex, double, 1.0, 10.0);
  vtkGetMacro(RefractiveIndex, double);
  ///@}

  ///@{
  /**
   * Amplitude A of the fractal noise modulating the density: the factor is
   * max(0, 1 + A noise(p / NoiseScale)), noise in [-1, 1] with mean about 0.
   * Default: 0 (homogeneous). A = 1 gives densities from 0 to 2, mean about 1.
   */
  vtkSetClampMacro(NoiseAmplitude, double, 0.0, 1.0e6);
  vtkGetMacro(NoiseAmplitude, double);
  ///@}

  ///@{
  /** Size of the noise's first octave in world units. Default: 1. */
  vtkSetClampMacro(NoiseScale, double, 1.0e-12, VTK_DOUBLE_MAX);
  vtkGetMacro(NoiseScale, double);
  ///@}

  ///@{
  /** Octaves of the fractal noise (lacunarity 2, gain 0.5). Default: 4. */
  vtkSetClampMacro(NoiseOctaves, int, 1, 16);
  vtkGetMacro(NoiseOctaves, int);
  ///@}

  ///@{
  /** Seed of the noise. Default: 0. */
  vtkSetClampMacro(NoiseSeed, int, 0, VTK_INT_MAX);
  vtkGetMacro(NoiseSeed, int);
  ///@}

  ///@{
  /**
   * Multiply the density by the volumetric texture given to
   * vtkVoxelizeMaterialsFilter (its second input). Default: off.
   */
  vtkSetMacro(UseTexture, bool);
  vtkGetMacro(UseTexture, bool);
  vtkBooleanMacro(UseTexture, bool);
  ///@}

protected:
  vtkAssignMaterialFilter();
  ~vtkAssignMaterialFilter() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double Scattering[3];   // sigma_s RGB
  double Absorption[3];   // sigma_a RGB
  double RefractiveIndex; // n
  double NoiseAmplitude;  // A
  double NoiseScale;      // first-octave size
  int NoiseOctaves;       // octaves
  int NoiseSeed;          // seed
  bool UseTexture;        // multiply by the texture

private:
  vtkAssignMaterialFilter(const vtkAssignMaterialFilter&) = delete;
  void operator=(const vtkAssignMaterialFilter&) = delete;
};

#endif
