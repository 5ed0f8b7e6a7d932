/**
 * @class   vtkRefractiveScatteringFilter
 * @brief   Light transport in heterogeneous translucent and refractive volumes (OpenCL).
 *
 * vtkRefractiveScatteringFilter computes the irradiance volume of a material
 * volume lit by directional, point and spot lights, after Bernabei et al., "A
 * Parallel Architecture for Interactively Rendering Scattering and Refraction
 * Effects" (IEEE CG&A 2012). Light rays are marched from the lights through the
 * medium with the eikonal ray equation (so they bend in gradient-index media
 * and at smoothed material boundaries), are attenuated by Beer-Lambert per RGB
 * channel and deposit their power-weighted path into the voxels they cross.
 *
 * Input: a 3D vtkImageData (any origin and spacing, identity direction matrix)
 * with the arrays named by ScatteringArrayName (sigma_s), AbsorptionArrayName
 * (sigma_a), each with 3 components (RGB) or 1 (grey), and optionally
 * RefractiveIndexArrayName (n, 1 component; n = 1 where absent). Coefficients
 * are per world unit of length and already include any occupancy weighting.
 * Any numeric array type is accepted and converted to float. Values are point
 * samples, trilinearly interpolated; the medium occupies the points' bounds
 * and outside is vacuum. Cell-data arrays are accepted when no point array of
 * that name exists: each point takes the average of the cells that share it.
 *
 * Lights: AddLight() takes vtkLight with its own meaning: non-positional =
 * directional, travelling from Position towards FocalPoint; positional with
 * ConeAngle >= 90 = point light; positional with a smaller ConeAngle = spot
 * with a hard edge at ConeAngle (the half-angle). DiffuseColor x Intensity is
 * the light's strength in physical units: the irradiance E (W per square world
 * unit, perpendicular to the beam) of a directional light, the radiant
 * intensity I (W/sr) of point and spot lights. vtkLight's attenuation values
 * and exponent are ignored (light falls off physically, by 1/r^2 and the
 * medium); headlights and camera lights are rejected, having no place in the
 * scene. Besides those lights, a key light is set by the Light* properties
 * (on by default, see KeyLight and AutoLight), and further lights by
 * AddAdditionalLight() (the ParaView panel's table).
 *
 * Output port 0: the input's geometry and arrays plus the float RGB point
 * arrays Irradiance (the scalar irradiance or fluence rate phi, the integral
 * of the radiance over the sphere, W per square world unit), DirectIrradiance
 * (carried by unscattered light) and ScatteredIrradiance (multiple
 * scattering: the power the rays scatter, diffused by a lattice-Boltzmann
 * method, see Documentation/lattice-boltzmann.md). DirectIrradiance is
 * computed where light interacts with the medium (sigma_t > 0 or a varying n)
 * and in the voxels next to it; empty space farther away reads 0. Field data:
 * the rays traced, the ray-equation steps, the time of each pass, the
 * lattice's iterations, estimated remaining fraction and convergence flag,
 * and the energy budget (power entered, scattered, absorbed, escaped, still
 * in flight, the lattice's injected, absorbed, escaped and remaining power, and
 * the net power gained by Russian roulette), each RGB, in W.
 *
 * @warning Runs on an OpenCL 1.2 device (Device: "auto" picks the first GPU,
 * else the first device; the environment variable RS_OPENCL_DEVICE overrides
 * it). Bad input (missing or mistyped arrays, non-3D data, negative or
 * non-finite coefficients, n < 1) or a device failure gives an error and an
 * empty output. The input is never modified.
 *
 * @sa vtkLight
 */
#ifndef vtkRefractiveScatteringFilter_h
#define vtkRefractiveScatteringFilter_h

#include "vtkImageAlgorithm.h"
#include "vtkRefractiveScatteringFiltersModule.h" // for export macro

#include <memory> // for std::unique_ptr
#include <string> // for std::string

class vtkLight;

class VTKREFRACTIVESCATTERINGFILTERS_EXPORT vtkRefractiveScatteringFilter : public vtkImageAlgorithm
{
public:
  static vtkRefractiveScatteringFilter* New();
  vtkTypeMacro(vtkRefractiveScatteringFilter, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum LightTypes
  {
    DIRECTIONAL = 0,
    POINT = 1,
    SPOT = 2
  };

  ///@{
  /**
   * Names of the material arrays. Defaults: "sigma_s", "sigma_a" and "n".
   * A missing scattering or absorption array is an error (no fallback to the
   * active scalars); a missing or empty refractive-index name means n = 1.
   */
  vtkSetStringMacro(ScatteringArrayName);
  vtkGetStringMacro(ScatteringArrayName);
  vtkSetStringMacro(AbsorptionArrayName);
  vtkGetStringMacro(AbsorptionArrayName);
  vtkSetStringMacro(RefractiveIndexArrayName);
  vtkGetStringMacro(RefractiveIndexArrayName);
  ///@}

  ///@{
  /**
   * Scene lights, with vtkLight's meaning (see the class description). The
   * filter keeps references and watches their modification time.
   */
  void AddLight(vtkLight* light);
  void RemoveAllLights();
  int GetNumberOfLights() const;
  vtkLight* GetLight(int i) const;
  ///@}

  ///@{
  /**
   * Further lights by value, one call per light (the ParaView panel's table):
   * type (0 directional, 1 point, 2 spot), position, focal point, RGB color,
   * intensity and cone half-angle in degrees.
   */
  void AddAdditionalLight(double type, double px, double py, double pz, double fx, double fy,
    double fz, double r, double g, double b, double intensity, double coneAngle);
  void RemoveAllAdditionalLights();
  int GetNumberOfAdditionalLights() const;
  ///@}

  ///@{
  /**
   * Use the key light set by the Light* properties. Default: on. Turn it off
   * to light the scene only with AddLight() and AddAdditionalLight() lights.
   */
  vtkSetMacro(KeyLight, bool);
  vtkGetMacro(KeyLight, bool);
  vtkBooleanMacro(KeyLight, bool);
  ///@}

  ///@{
  /**
   * Place the key light from the data bounds. Default: on. A directional key
   * light then shines from center + 2 D u towards the center of the bounds (D
   * the bounds' diagonal, u = (0.3, 0.4, 1) normalised); point and spot key
   * lights sit at center + 1.5 D u, and a spot's cone is widened to cover the
   * bounds. Off: LightPosition, LightFocalPoint and LightConeAngle are used
   * as given. LightType, LightColor and LightIntensity always apply.
   */
  vtkSetMacro(AutoLight, bool);
  vtkGetMacro(AutoLight, bool);
  vtkBooleanMacro(AutoLight, bool);
  ///@}

  ///@{
  /** Key light type: DIRECTIONAL (default), POINT or SPOT. */
  vtkSetClampMacro(LightType, int, DIRECTIONAL, SPOT);
  vtkGetMacro(LightType, int);
  void SetLightTypeToDirectional() { this->SetLightType(DIRECTIONAL); }
  void SetLightTypeToPoint() { this->SetLightType(POINT); }
  void SetLightTypeToSpot() { this->SetLightType(SPOT); }
  const char* GetLightTypeAsString() const;
  ///@}

  ///@{
  /** Key light position and focal point (world). Defaults: (0, 0, 1) and (0, 0, 0). */
  vtkSetVector3Macro(LightPosition, double);
  vtkGetVector3Macro(LightPosition, double);
  vtkSetVector3Macro(LightFocalPoint, double);
  vtkGetVector3Macro(LightFocalPoint, double);
  ///@}

  ///@{
  /**
   * Key light color (RGB, default white) and intensity (default 1): their
   * product is E in W / world unit^2 (directional) or I in W / sr (point, spot).
   */
  vtkSetVector3Macro(LightColor, double);
  vtkGetVector3Macro(LightColor, double);
  vtkSetClampMacro(LightIntensity, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(LightIntensity, double);
  ///@}

  ///@{
  /** Key spot light cone half-angle in degrees, in (0, 90]. Default: 30. */
  vtkSetClampMacro(LightConeAngle, double, 0.01, 90.0);
  vtkGetMacro(LightConeAngle, double);
  ///@}

  ///@{
  /**
   * k of the paper: voxel visits per ray per marching chunk (the length of
   * each ray's local history). Default: 16.
   */
  vtkSetClampMacro(RayHistoryLength, int, 1, 4096);
  vtkGetMacro(RayHistoryLength, int);
  ///@}

  ///@{
  /**
   * Multiple scattering by lattice-Boltzmann diffusion of the power the rays
   * scatter (Documentation/lattice-boltzmann.md). Default: on. Off gives the
   * direct (single-scattering source) result only: ScatteredIrradiance = 0.
   */
  vtkSetMacro(MultipleScattering, bool);
  vtkGetMacro(MultipleScattering, bool);
  vtkBooleanMacro(MultipleScattering, bool);
  ///@}

  enum LatticeModes
  {
    BLOCKED = 0,
    GLOBAL = 1
  };
  enum Schedules
  {
    CONCURRENT = 0,
    SEQUENTIAL = 1
  };

  ///@{
  /**
   * BLOCKED (default): blocks of BlockSize^3 voxels in local memory that
   * exchange density through interface buffers (the paper's). GLOBAL: one
   * unblocked lattice over the volume (the reference). Both converge to the
   * same result.
   */
  vtkSetClampMacro(Lattice, int, BLOCKED, GLOBAL);
  vtkGetMacro(Lattice, int);
  ///@}

  ///@{
  /**
   * CONCURRENT (default): each marching chunk's deposits are diffused while
   * the next chunk marches (a second command queue). SEQUENTIAL: all
   * marching, then all diffusion. Both give the same converged result.
   */
  vtkSetClampMacro(Schedule, int, CONCURRENT, SEQUENTIAL);
  vtkGetMacro(Schedule, int);
  ///@}

  ///@{
  /** b of the paper: edge of the diffusion blocks, in voxels, in [2, 16]. Default: 4. */
  vtkSetClampMacro(BlockSize, int, 2, 16);
  vtkGetMacro(BlockSize, int);
  ///@}

  ///@{
  /** Lattice steps per launch (and per convergence check). Default: 8. */
  vtkSetClampMacro(StepsPerLaunch, int, 1, 1024);
  vtkGetMacro(StepsPerLaunch, int);
  ///@}

  ///@{
  /**
   * The diffusion stops when the estimated fluence still to come (from the
   * geometric decay of successive increments) falls under this fraction of
   * the accumulated fluence at the monitored voxels. Default: 1e-3.
   */
  vtkSetClampMacro(ConvergenceThreshold, double, 0.0, 1.0);
  vtkGetMacro(ConvergenceThreshold, double);
  ///@}

  ///@{
  /** Upper bound of lattice steps; reaching it gives a warning. Default: 10000. */
  vtkSetClampMacro(MaxIterations, int, 1, VTK_INT_MAX);
  vtkGetMacro(MaxIterations, int);
  ///@}

  ///@{
  /** delta of the paper: the ray-equation step, in voxels. Default: 0.5. */
  vtkSetClampMacro(StepSize, double, 0.01, 4.0);
  vtkGetMacro(StepSize, double);
  ///@}

  ///@{
  /**
   * Standard deviation in voxels of the Gaussian applied to n before its
   * gradient is taken (outside the grid counts as vacuum, n = 1). 0 turns the
   * smoothing off. Default: 1.
   */
  vtkSetClampMacro(GradientSmoothing, double, 0.0, 16.0);
  vtkGetMacro(GradientSmoothing, double);
  ///@}

  ///@{
  /**
   * Light rays per voxel face area across the beam, measured where the beam
   * crosses the volume (stratified and jittered). Default: 4.
   */
  vtkSetClampMacro(RaysPerVoxel, double, 0.01, 4096.0);
  vtkGetMacro(RaysPerVoxel, double);
  ///@}

  ///@{
  /**
   * OpenCL device: "auto" (default: first GPU, else first device), "gpu",
   * "cpu", "P:D" (platform and device indices, see GetAvailableDevices()) or
   * part of the device name. RS_OPENCL_DEVICE in the environment overrides it.
   */
  vtkSetStringMacro(Device);
  vtkGetStringMacro(Device);
  ///@}

  ///@{
  /** Seed of the ray jitter and Russian roulette. Default: 0. */
  vtkSetMacro(RandomSeed, int);
  vtkGetMacro(RandomSeed, int);
  ///@}

  /** The OpenCL devices found, one per line ("P:D name (type)"). */
  static std::string GetAvailableDevices();

  /** Includes the modification times of the lights. */
  vtkMTimeType GetMTime() override;

protected:
  vtkRefractiveScatteringFilter();
  ~vtkRefractiveScatteringFilter() override;

  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* ScatteringArrayName = nullptr;      // sigma_s array
  char* AbsorptionArrayName = nullptr;      // sigma_a array
  char* RefractiveIndexArrayName = nullptr; // n array
  bool KeyLight = true;                     // use the Light* key light
  bool AutoLight = true;                    // place the key light from the bounds
  int LightType = DIRECTIONAL;              // key light type
  double LightPosition[3] = { 0.0, 0.0, 1.0 };
  double LightFocalPoint[3] = { 0.0, 0.0, 0.0 };
  double LightColor[3] = { 1.0, 1.0, 1.0 };
  double LightIntensity = 1.0;
  double LightConeAngle = 30.0;
  int RayHistoryLength = 16;          // k
  bool MultipleScattering = true;     // lattice-Boltzmann diffusion
  int Lattice = BLOCKED;              // lattice mode
  int Schedule = CONCURRENT;          // marching / diffusion overlap
  int StepsPerLaunch = 8;             // lattice steps per launch
  int BlockSize = 4;                  // b
  double ConvergenceThreshold = 1e-3; // diffusion stop criterion
  int MaxIterations = 10000;          // diffusion iteration bound
  double StepSize = 0.5;              // delta, voxels
  double GradientSmoothing = 1.0;     // Gaussian std. dev., voxels
  double RaysPerVoxel = 4.0;          // ray density
  char* Device = nullptr;             // OpenCL device choice
  int RandomSeed = 0;                 // jitter / roulette seed

private:
  vtkRefractiveScatteringFilter(const vtkRefractiveScatteringFilter&) = delete;
  void operator=(const vtkRefractiveScatteringFilter&) = delete;

  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
