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
 * Output port 1 (the view pass, paper Sec. III-D): an image of ImageSize[0] x
 * ImageSize[1] x 1 points, pixel (0, 0) at the lower left, with the point
 * arrays Radiance (float RGB, linear, W / (world unit^2 sr): the radiance
 * reaching the camera through each pixel), Color (unsigned char RGB, tone
 * mapped, see AutoExposure) and Transmittance (float RGB, of the medium along
 * the camera ray). Camera rays march with the same ray equation as the light
 * rays, so they refract; they integrate the basic radiance L / n^2 (conserved
 * along rays) with the in-scattered sigma_s Irradiance / (4 pi n^2) of an
 * isotropic phase function, then continue straight to the optional ground
 * plane or the environment. Changing only the camera, the image settings,
 * the exposure or the plane's shading reuses the irradiance volume: only the
 * view pass runs (field data IrradianceReused = 1, ViewSeconds).
 *
 * Port 0's field data also carries what a renderer needs to redo the view
 * pass from it: one typed, versioned record, the unsigned-char array
 * RefractiveScatteringScene (vtkRSSceneRecord: the lights, the environment's
 * included; the ground plane and the light it received; the material array
 * names; StepSize and GradientSmoothing; the environment file's name and
 * hash). vtkRefractiveScatteringViewMapper reads it, and refuses a data set
 * saved with another version of the record or with none. For scripts, the
 * field data Lights (12 numbers per light, as AddAdditionalLight(), the
 * environment's lights included) and Device (the OpenCL device's name) are
 * informational: nothing reads them back.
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

class vtkCamera;
class vtkImageData;
class vtkLight;
class vtkRSFilterScene;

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

  /**
   * The material fields (the values of rs::MaterialField, in the order of
   * rs::MaterialFields).
   */
  enum MaterialFields
  {
    SCATTERING = 0,       //!< sigma_s
    ABSORPTION = 1,       //!< sigma_a
    REFRACTIVE_INDEX = 2, //!< n
    MATERIAL_FIELD_COUNT = 3
  };

  ///@{
  /**
   * The name of the array read for material field `field` (MaterialFields).
   * Defaults: each field's default name in rs::MaterialFields ("sigma_s",
   * "sigma_a", "n"). A missing scattering or absorption array is an error (no
   * fallback to the active scalars); a missing or empty refractive-index name
   * means n = 1. A null name is the empty name; a field outside
   * MaterialFields is ignored (the getter returns null).
   */
  void SetMaterialArrayName(int field, const char* name);
  const char* GetMaterialArrayName(int field) const;
  ///@}

  ///@{
  /** The material arrays by field (SetMaterialArrayName). */
  void SetScatteringArrayName(const char* name) { this->SetMaterialArrayName(SCATTERING, name); }
  const char* GetScatteringArrayName() const { return this->GetMaterialArrayName(SCATTERING); }
  void SetAbsorptionArrayName(const char* name) { this->SetMaterialArrayName(ABSORPTION, name); }
  const char* GetAbsorptionArrayName() const { return this->GetMaterialArrayName(ABSORPTION); }
  void SetRefractiveIndexArrayName(const char* name)
  {
    this->SetMaterialArrayName(REFRACTIVE_INDEX, name);
  }
  const char* GetRefractiveIndexArrayName() const
  {
    return this->GetMaterialArrayName(REFRACTIVE_INDEX);
  }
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
  /**
   * LightType in the order of ParaView's light widget, which shows the cone
   * for value 1 (the Properties panel uses it): 0 directional, 1 spot,
   * 2 point.
   */
  void SetPanelLightType(int type);
  int GetPanelLightType() const;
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
    GLOBAL = 1,
    AUTOMATIC_LATTICE = 2
  };
  enum Schedules
  {
    CONCURRENT = 0,
    SEQUENTIAL = 1,
    AUTOMATIC_SCHEDULE = 2
  };

  ///@{
  /**
   * BLOCKED: blocks of BlockSize^3 voxels in local memory that exchange
   * density through interface buffers (the paper's). GLOBAL: one unblocked
   * lattice over the volume (barrier-free). AUTOMATIC_LATTICE (default):
   * GLOBAL on a CPU device, BLOCKED elsewhere. All converge to the same
   * result; the field data's LatticeMode says which ran.
   */
  vtkSetClampMacro(Lattice, int, BLOCKED, AUTOMATIC_LATTICE);
  vtkGetMacro(Lattice, int);
  ///@}

  ///@{
  /**
   * CONCURRENT: each marching chunk's deposits are diffused while the next
   * chunk marches (a second command queue). SEQUENTIAL: all marching, then
   * all diffusion. AUTOMATIC_SCHEDULE (default): SEQUENTIAL on a CPU device,
   * CONCURRENT elsewhere. All give the same converged result; the field
   * data's Schedule says which ran.
   */
  vtkSetClampMacro(Schedule, int, CONCURRENT, AUTOMATIC_SCHEDULE);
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
   * The diffusion stops when the estimated relative error of the scattered
   * fluence falls under this fraction: with LatticeExtrapolation, 3 times
   * the geometric tail of the extrapolated result's changes; or, where
   * smaller, the fluence still to come at the monitored voxels over the
   * accumulated. Default: 1e-3.
   */
  vtkSetClampMacro(ConvergenceThreshold, double, 0.0, 1.0);
  vtkGetMacro(ConvergenceThreshold, double);
  ///@}

  ///@{
  /**
   * Hand the density still in the lattice on as the extrapolated tail of
   * the iteration (a recurrence of the last launches' increments fitted over
   * the lattice, with the energy budget closed), so that high albedos stop
   * after 2.5-3 times fewer steps. Off: the plain iteration runs until what
   * is still to come falls under ConvergenceThreshold. Default: on.
   */
  vtkSetMacro(LatticeExtrapolation, bool);
  vtkGetMacro(LatticeExtrapolation, bool);
  vtkBooleanMacro(LatticeExtrapolation, bool);
  ///@}

  ///@{
  /** Upper bound of lattice steps; reaching it gives a warning. Default: 10000. */
  vtkSetClampMacro(MaxIterations, int, 1, VTK_INT_MAX);
  vtkGetMacro(MaxIterations, int);
  ///@}

  ///@{
  /**
   * Times the diffuse light that leaves the medium is carried on: re-emitted
   * from the surface (and, with a ground plane, what the plane reflects back)
   * as rays that reach the plane, other objects and concave parts of the
   * same object, and diffused again; it stops earlier once a bounce puts
   * back less than ConvergenceThreshold of the light's power. 0: that light is lost (the
   * paper's model). In [0, 64]. Default: 4. Needs MultipleScattering.
   */
  vtkSetClampMacro(DiffuseBounces, int, 0, 64);
  vtkGetMacro(DiffuseBounces, int);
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
   * smoothing off: the gradient of the point samples, which the sky-lit
   * validation scenes measure as the more accurate (the smoothed index's halo
   * bends rays that miss the object). Default: 0.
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

  ///@{
  /**
   * Render the image on output port 1 (the view pass). Default: on. Off
   * leaves port 1 empty and skips the view pass.
   */
  vtkSetMacro(RenderImage, bool);
  vtkGetMacro(RenderImage, bool);
  vtkBooleanMacro(RenderImage, bool);
  ///@}

  ///@{
  /**
   * The camera of the view pass, with vtkCamera's meaning (Position,
   * FocalPoint, ViewUp orthogonalised, ViewAngle = vertical field of view in
   * degrees, ParallelProjection with ParallelScale = half the image height).
   * When set it is used as given (AutoCamera does not apply) and its
   * modification time is watched. Default: none (the Camera* settings below).
   */
  void SetCamera(vtkCamera* camera);
  vtkCamera* GetCamera() const;
  ///@}

  ///@{
  /**
   * Camera settings used when no vtkCamera is set. Defaults: position
   * (0, -3, 1.5), focal point (0, 0, 0), view-up (0, 0, 1), view angle 30
   * degrees, perspective, parallel scale 1.
   */
  vtkSetVector3Macro(CameraPosition, double);
  vtkGetVector3Macro(CameraPosition, double);
  vtkSetVector3Macro(CameraFocalPoint, double);
  vtkGetVector3Macro(CameraFocalPoint, double);
  vtkSetVector3Macro(CameraViewUp, double);
  vtkGetVector3Macro(CameraViewUp, double);
  vtkSetClampMacro(CameraViewAngle, double, 0.01, 179.0);
  vtkGetMacro(CameraViewAngle, double);
  vtkSetMacro(CameraParallelProjection, bool);
  vtkGetMacro(CameraParallelProjection, bool);
  vtkBooleanMacro(CameraParallelProjection, bool);
  vtkSetClampMacro(CameraParallelScale, double, 1e-30, VTK_DOUBLE_MAX);
  vtkGetMacro(CameraParallelScale, double);
  ///@}

  ///@{
  /**
   * Frame the whole volume, as vtkRenderer::ResetCamera does: keep the view
   * direction (CameraPosition - CameraFocalPoint) and view-up, aim at the
   * centre of the data bounds and back off until the bounds' sphere fits the
   * vertical field of view (or set the parallel scale to its radius).
   * Default: on. Off: the camera settings are used as given.
   */
  vtkSetMacro(AutoCamera, bool);
  vtkGetMacro(AutoCamera, bool);
  vtkBooleanMacro(AutoCamera, bool);
  ///@}

  ///@{
  /** Image width and height in pixels, each in [1, 16384]. Default: 1024 x 1024. */
  vtkSetVector2Macro(ImageSize, int);
  vtkGetVector2Macro(ImageSize, int);
  ///@}

  ///@{
  /**
   * Camera rays per pixel, spread over the pixel's square (box filter) for
   * antialiased silhouettes; 1 traces the pixel centre. Default: 1.
   */
  vtkSetClampMacro(SamplesPerPixel, int, 1, 4096);
  vtkGetMacro(SamplesPerPixel, int);
  ///@}

  ///@{
  /**
   * Tone mapping of Radiance into the Color array: per channel
   *   Color = 255 sRGB(1 - exp(-Exposure L)),
   * sRGB the standard transfer curve. With AutoExposure (default on) the
   * exposure is chosen per image so that the 99.5th percentile of the
   * pixels' brightest channel maps to 0.9 (Exposure = ln 10 / L_99.5), and
   * the exposure used is in the image's field data; off, Exposure (default
   * 1, in square world units sr / W) is used.
   */
  vtkSetMacro(AutoExposure, bool);
  vtkGetMacro(AutoExposure, bool);
  vtkBooleanMacro(AutoExposure, bool);
  vtkSetClampMacro(Exposure, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Exposure, double);
  ///@}

  ///@{
  /**
   * An infinite Lambertian ground plane below the volume. Default: off. Its
   * irradiance is what the light rays deposit on it after leaving the
   * medium (transmitted, refracted and focused light: shadows and caustics)
   * plus E cos(theta) from every light whose straight path misses the
   * volume's bounds; its radiance is albedo / pi times that. Only its front
   * (the side the normal points to) is lit; its back is black. Multiply
   * scattered light leaving the medium does not light it, and it does not
   * light the medium.
   */
  vtkSetMacro(GroundPlane, bool);
  vtkGetMacro(GroundPlane, bool);
  vtkBooleanMacro(GroundPlane, bool);
  ///@}

  ///@{
  /**
   * Place the ground plane under the volume (default on): through the point
   * of the bounds lowest along the normal, moved down by the index-smoothing
   * margin and one voxel, so the volume stands on it. Off: GroundPlaneOrigin.
   */
  vtkSetMacro(AutoGroundPlane, bool);
  vtkGetMacro(AutoGroundPlane, bool);
  vtkBooleanMacro(AutoGroundPlane, bool);
  ///@}

  ///@{
  /**
   * Ground plane point, normal, albedo (RGB, each in [0, 1]), checkerboard
   * and its square size (world units; dark squares have a quarter of the
   * albedo; 0 selects 1/8 of the largest extent of the volume's bounds,
   * rs::AutoCheckerSize, so that the squares follow the data's size).
   * Defaults: (0, 0, 0), (0, 0, 1), (0.8, 0.8, 0.8), off, 0 (automatic). The
   * plane should not cut the volume's bounds (a warning says so): inside
   * them it is neither seen nor lit.
   */
  vtkSetVector3Macro(GroundPlaneOrigin, double);
  vtkGetVector3Macro(GroundPlaneOrigin, double);
  vtkSetVector3Macro(GroundPlaneNormal, double);
  vtkGetVector3Macro(GroundPlaneNormal, double);
  vtkSetVector3Macro(GroundPlaneAlbedo, double);
  vtkGetVector3Macro(GroundPlaneAlbedo, double);
  vtkSetMacro(Checkerboard, bool);
  vtkGetMacro(Checkerboard, bool);
  vtkBooleanMacro(Checkerboard, bool);
  vtkSetClampMacro(CheckerSize, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(CheckerSize, double);
  ///@}

  ///@{
  /**
   * Environment map: an equirectangular image (any format VTK's image
   * readers know by extension: .hdr, .png, .jpg, .tif, ...), or a
   * vtkImageData on input port 1, which takes precedence. Float pixels are
   * radiance (W / (world unit^2 sr)); 8- and 16-bit pixels are decoded from
   * sRGB to [0, 1]. Both are multiplied by EnvironmentScale (default 1).
   * Escaping camera rays see it (the background is black without one), and
   * it lights the medium and the ground plane through
   * EnvironmentLightSamples directional lights of equal solid angle (default
   * 32; 0: background only), each carrying the environment's power nearest
   * to its direction; with a ground plane, directions below it are dropped.
   * The mapping of directions to pixels follows EnvironmentUp (default
   * (0, 1, 0)) and EnvironmentRight (default (1, 0, 0)): the image centre is
   * up x right, its top row is up (Core/rsView.h). Default file: none.
   */
  vtkSetStringMacro(EnvironmentFileName);
  vtkGetStringMacro(EnvironmentFileName);
  vtkSetClampMacro(EnvironmentScale, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(EnvironmentScale, double);
  vtkSetClampMacro(EnvironmentLightSamples, int, 0, 4096);
  vtkGetMacro(EnvironmentLightSamples, int);
  vtkSetVector3Macro(EnvironmentUp, double);
  vtkGetVector3Macro(EnvironmentUp, double);
  vtkSetVector3Macro(EnvironmentRight, double);
  vtkGetVector3Macro(EnvironmentRight, double);
  ///@}

  /** The environment map as a vtkImageData on input port 1 (optional). */
  void SetEnvironmentData(vtkDataObject* image);
  void SetEnvironmentConnection(vtkAlgorithmOutput* output);

  /** The OpenCL devices found, one per line ("P:D name (type)"). */
  static std::string GetAvailableDevices();

  /** Includes the modification times of the lights. */
  vtkMTimeType GetMTime() override;

  ///@{
  /**
   * Memory budget in bytes (default 0: the host's physical memory).
   * RequestUpdateExtent refuses, with an error and before anything upstream
   * executes, an update extent whose points times GetBytesPerPoint() exceed
   * it: the check follows the extent actually asked of the input (the whole
   * extent today, a piece of it when the extent is split across processes).
   */
  vtkSetClampMacro(MemoryBudget, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(MemoryBudget, double);
  ///@}

  /**
   * Bytes per point that the passes need with the current settings: the
   * input's and output's arrays and the host copies (128), the device's
   * material volume (110) and, with MultipleScattering, the lattice on the
   * device and its host read-back (416). An estimate, not a bound.
   */
  double GetBytesPerPoint() const;

protected:
  vtkRefractiveScatteringFilter();
  ~vtkRefractiveScatteringFilter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  bool KeyLight = true;        // use the Light* key light
  bool AutoLight = true;       // place the key light from the bounds
  int LightType = DIRECTIONAL; // key light type
  double LightPosition[3] = { 0.0, 0.0, 1.0 };
  double LightFocalPoint[3] = { 0.0, 0.0, 0.0 };
  double LightColor[3] = { 1.0, 1.0, 1.0 };
  double LightIntensity = 1.0;
  double LightConeAngle = 30.0;
  int RayHistoryLength = 16;          // k
  bool MultipleScattering = true;     // lattice-Boltzmann diffusion
  int Lattice = AUTOMATIC_LATTICE;    // lattice mode
  int Schedule = AUTOMATIC_SCHEDULE;  // marching / diffusion overlap
  int StepsPerLaunch = 8;             // lattice steps per launch
  int BlockSize = 4;                  // b
  double ConvergenceThreshold = 1e-3; // diffusion stop criterion
  int MaxIterations = 10000;          // diffusion iteration bound
  bool LatticeExtrapolation = true;   // the iteration's tail extrapolated
  int DiffuseBounces = 4;             // re-emissions of the light leaving the medium
  double StepSize = 0.5;              // delta, voxels
  double GradientSmoothing = 0.0;     // Gaussian std. dev., voxels
  double RaysPerVoxel = 4.0;          // ray density
  char* Device = nullptr;             // OpenCL device choice
  int RandomSeed = 0;                 // jitter / roulette seed
  bool RenderImage = true;            // the view pass on port 1
  double CameraPosition[3] = { 0.0, -3.0, 1.5 };
  double CameraFocalPoint[3] = { 0.0, 0.0, 0.0 };
  double CameraViewUp[3] = { 0.0, 0.0, 1.0 };
  double CameraViewAngle = 30.0;
  bool CameraParallelProjection = false;
  double CameraParallelScale = 1.0;
  bool AutoCamera = true;
  int ImageSize[2] = { 1024, 1024 };
  int SamplesPerPixel = 1;
  bool AutoExposure = true;
  double Exposure = 1.0;
  bool GroundPlane = false;
  bool AutoGroundPlane = true;
  double GroundPlaneOrigin[3] = { 0.0, 0.0, 0.0 };
  double GroundPlaneNormal[3] = { 0.0, 0.0, 1.0 };
  double GroundPlaneAlbedo[3] = { 0.8, 0.8, 0.8 };
  bool Checkerboard = false;
  double CheckerSize = 0.0;
  double MemoryBudget = 0.0;  // bytes; 0: the host's physical memory
  bool ExtentRefused = false; // the last update extent was beyond MemoryBudget
  char* EnvironmentFileName = nullptr;
  double EnvironmentScale = 1.0;
  int EnvironmentLightSamples = 32;
  double EnvironmentUp[3] = { 0.0, 1.0, 0.0 };
  double EnvironmentRight[3] = { 1.0, 0.0, 0.0 };

private:
  vtkRefractiveScatteringFilter(const vtkRefractiveScatteringFilter&) = delete;
  void operator=(const vtkRefractiveScatteringFilter&) = delete;

  // The steps of RequestData: each reports its failure and returns false.
  bool ValidateInput(vtkImageData* input);
  bool UpdateMaterial(vtkImageData* input);
  bool RunLightPass(const vtkRSFilterScene& scene, double progressShare);
  bool RunViewPass(const vtkRSFilterScene& scene, double progressStart);

  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
