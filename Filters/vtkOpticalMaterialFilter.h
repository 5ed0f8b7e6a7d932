/**
 * @class   vtkOpticalMaterialFilter
 * @brief   Maps a scalar field to an optical material (sigma_s, sigma_a, n) by transfer functions.
 *
 * vtkOpticalMaterialFilter takes a 3D vtkImageData with a 1-component point
 * array of any numeric type (input array 0, default: the active point
 * scalars) and outputs the same grid, a shallow copy of the input plus the
 * float point arrays "sigma_s" (RGB), "sigma_a" (RGB) and "n", computed from
 * the scalar s by three piecewise-linear transfer functions:
 *  - extinction sigma_t = Density * E(s) (per world unit of length);
 *  - albedo colour a(s) = (r, g, b), each in [0, 1]:
 *    sigma_s = a sigma_t and sigma_a = (1 - a) sigma_t per channel;
 *  - refractive index n(s) >= 1.
 * Each function is a list of control points (AddExtinctionPoint(s, e),
 * AddAlbedoPoint(s, r, g, b), AddIndexPoint(s, n)), sorted by s (points
 * with equal s make a step; the later-added point is taken at and after the
 * step), interpolated linearly between points and held constant beyond the
 * first and the last. With UseScalarRange (default on) the points' s are in
 * the normalised range [0, 1] of the array's range (0 = minimum,
 * 1 = maximum; a constant array maps to 0); off, they are absolute scalar
 * values. A NaN scalar gives vacuum (sigma = 0, n = 1).
 *
 * Defaults: extinction 0 -> 1 over the range ((0, 0), (1, 1)), Density 1,
 * albedo 0.9 grey ((0, 0.9, 0.9, 0.9), (1, 0.9, 0.9, 0.9)), n = 1
 * ((0, 1), (1, 1)): a translucent, scattering, non-refracting medium that
 * is clear at the array's minimum and densest at its maximum.
 *
 * @warning A missing or multi-component array, a non-3D input (fewer than 2
 * points on an axis), an empty transfer function, a negative extinction, an
 * albedo outside [0, 1], an index below 1 or a non-finite value give an error
 * and an empty output. The input is never modified. The range used with
 * UseScalarRange is that of the data the filter gets (the whole extent in a
 * serial pipeline).
 *
 * @sa vtkRefractiveScatteringFilter vtkVoxelizeMaterialsFilter
 */
#ifndef vtkOpticalMaterialFilter_h
#define vtkOpticalMaterialFilter_h

#include "vtkImageAlgorithm.h"
#include "vtkRefractiveScatteringFiltersModule.h" // for export macro

#include <vector> // for std::vector

class vtkDataArray;
class vtkImageData;
class vtkPiecewiseFunction;

class VTKREFRACTIVESCATTERINGFILTERS_EXPORT vtkOpticalMaterialFilter : public vtkImageAlgorithm
{
public:
  static vtkOpticalMaterialFilter* New();
  vtkTypeMacro(vtkOpticalMaterialFilter, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** Scale of the extinction function, per world unit of length. Default: 1. */
  vtkSetClampMacro(Density, double, 0.0, 1.0e30);
  vtkGetMacro(Density, double);
  ///@}

  ///@{
  /**
   * Control points' scalars in the normalised array range [0, 1] (on) or
   * absolute (off). Default: on.
   */
  vtkSetMacro(UseScalarRange, bool);
  vtkGetMacro(UseScalarRange, bool);
  vtkBooleanMacro(UseScalarRange, bool);
  ///@}

  ///@{
  /** Extinction transfer function E(s). Default: (0, 0), (1, 1). */
  void AddExtinctionPoint(double s, double e);
  void RemoveAllExtinctionPoints();
  int GetNumberOfExtinctionPoints() const;
  ///@}

  ///@{
  /** Albedo colour transfer function. Default: (0, 0.9, 0.9, 0.9), (1, 0.9, 0.9, 0.9). */
  void AddAlbedoPoint(double s, double r, double g, double b);
  void RemoveAllAlbedoPoints();
  int GetNumberOfAlbedoPoints() const;
  ///@}

  ///@{
  /** Refractive index transfer function n(s). Default: (0, 1), (1, 1). */
  void AddIndexPoint(double s, double n);
  void RemoveAllIndexPoints();
  int GetNumberOfIndexPoints() const;
  ///@}

  ///@{
  /**
   * Optional extinction function as a vtkPiecewiseFunction (ParaView's
   * transfer-function editor), used instead of the extinction points when
   * UseExtinctionFunction is on: E(s) = function value at s (same scalar
   * convention as the points: normalised with UseScalarRange). Defaults:
   * none, off.
   */
  void SetExtinctionFunction(vtkPiecewiseFunction* function);
  vtkGetObjectMacro(ExtinctionFunction, vtkPiecewiseFunction);
  vtkSetMacro(UseExtinctionFunction, bool);
  vtkGetMacro(UseExtinctionFunction, bool);
  vtkBooleanMacro(UseExtinctionFunction, bool);
  ///@}

  /** Also watches the extinction function. */
  vtkMTimeType GetMTime() override;

protected:
  vtkOpticalMaterialFilter();
  ~vtkOpticalMaterialFilter() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /**
   * The array to map (the selected one; with no name selected, the active
   * point scalars, else the first 1-component point array), or null after
   * an error: absent, not point data, not 1 value per point.
   */
  vtkDataArray* SelectScalars(vtkImageData* input);
  /** Whether the transfer-function points, the function and Density are valid (else an error). */
  bool CheckMaps();

  double Density;                           // extinction scale
  bool UseScalarRange;                      // normalised control points
  vtkPiecewiseFunction* ExtinctionFunction; // optional E(s)
  bool UseExtinctionFunction;               // E(s) from ExtinctionFunction

  std::vector<double> ExtinctionPoints; // s, e pairs in insertion order
  std::vector<double> AlbedoPoints;     // s, r, g, b
  std::vector<double> IndexPoints;      // s, n

private:
  vtkOpticalMaterialFilter(const vtkOpticalMaterialFilter&) = delete;
  void operator=(const vtkOpticalMaterialFilter&) = delete;
};

#endif
