/**
 * @file rsView.h
 * @brief The view pass's scene description: camera, ground plane, environment map.
 *
 * Part of the pure C++ core (no VTK, no OpenCL types). Conventions shared by
 * the OpenCL view pass (Device/Kernels/rsView.cl), the filter and any reference renderer:
 *
 * Camera (vtkCamera's meaning): the view direction is FocalPoint - Position;
 * ViewUp is orthogonalised against it; ViewAngle is the vertical field of view
 * in degrees; with ParallelProjection the image spans 2 ParallelScale world
 * units vertically. Pixel (i, j), i in [0, width), j in [0, height), has its
 * centre at the normalised screen position
 *   sx = (2 (i + 0.5) / width - 1) * aspect,  sy = 2 (j + 0.5) / height - 1,
 * aspect = width / height, and j = 0 is the bottom row (VTK's lower left).
 * A perspective ray goes from Position along
 *   normalize(forward + tan(ViewAngle / 2) (sx right + sy up)),
 * right = forward x up; a parallel ray starts at Position +
 * ParallelScale (sx right + sy up) along forward. With samplesPerPixel > 1 the
 * pixel's samples are spread over its square (a box filter) and averaged.
 *
 * Radiance is in W / (square world unit * sr), linear RGB, in vacuum (n = 1
 * at the camera). Inside a medium the view pass integrates the basic radiance
 * L / n^2, which is conserved along rays:
 *   d(L / n^2) / ds = -sigma_t L / n^2 + sigma_s phi / (4 pi n^2),
 * with phi the irradiance (fluence rate, the Irradiance array) and an
 * isotropic phase function.
 *
 * Environment map: an equirectangular RGB radiance image (width x height, row
 * 0 at the bottom, as vtkImageData). A world direction d maps to
 *   u = 0.5 + atan2(d . right, d . forward) / (2 pi),  v = 0.5 + asin(d . up) / pi,
 * forward = up x right (with the default up = +Y and right = +X, forward =
 * -Z, so VTK's default camera looks at the image centre). Pixel (i, j) covers
 * u in [i, i + 1] / width and v in [j, j + 1] / height; lookups are bilinear,
 * wrapping in u.
 */
#ifndef rsView_h
#define rsView_h

#include "rsScene.h"

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace rs
{

/** A pinhole (or parallel) camera, as vtkCamera, with the image size. */
struct Camera
{
  glm::dvec3 position{ 0.0, 0.0, 1.0 };
  glm::dvec3 focalPoint{ 0.0 };
  glm::dvec3 viewUp{ 0.0, 1.0, 0.0 };
  double viewAngle = 30.0; //!< vertical field of view, degrees
  bool parallelProjection = false;
  double parallelScale = 1.0; //!< half the image height in world units (parallel only)
  int width = 1024;
  int height = 1024;
  int samplesPerPixel = 1;
};

/**
 * An infinite Lambertian plane. Seen from the side its normal points to; its
 * back is black. With checkerboard on, the squares of size checkerSize (world
 * units, along the plane's axes U and V through origin) alternate between
 * albedo and albedo * checkerDarkFactor.
 */
struct GroundPlane
{
  bool enabled = false;
  glm::dvec3 origin{ 0.0 };
  glm::dvec3 normal{ 0.0, 0.0, 1.0 };
  glm::dvec3 albedo{ 0.8 };
  bool checkerboard = false;
  double checkerSize = 1.0;
  double checkerDarkFactor = 0.25;

  glm::dvec3 unitNormal() const { return glm::normalize(this->normal); }
  /** The plane's first axis: perpendicular to the normal, from the axis least aligned with it. */
  glm::dvec3 axisU() const
  {
    const glm::dvec3 n = this->unitNormal();
    glm::dvec3 e(0.0);
    int least = 0;
    for (int a = 1; a < 3; ++a)
    {
      if (std::abs(n[a]) < std::abs(n[least]))
      {
        least = a;
      }
    }
    e[least] = 1.0;
    return glm::normalize(glm::cross(e, n));
  }
  glm::dvec3 axisV() const { return glm::cross(this->unitNormal(), this->axisU()); }
};

/** An equirectangular environment (see the file comment for the mapping). */
struct EnvironmentMap
{
  int width = 0;
  int height = 0;
  std::vector<float> radiance; //!< 3 floats per pixel, W / (unit^2 sr)
  glm::dvec3 up{ 0.0, 1.0, 0.0 };
  glm::dvec3 right{ 1.0, 0.0, 0.0 };

  bool empty() const { return this->width <= 0 || this->height <= 0; }
};

/**
 * The light that the light rays deposit on the ground plane after leaving the
 * medium: a grid of texels on the plane (origin at texel (0, 0)'s corner, axes
 * the plane's U and V), irradiance in W / unit^2 per RGB channel.
 */
struct PlaneIrradiance
{
  glm::dvec3 origin{ 0.0 };
  double texel = 1.0;
  int nu = 0;
  int nv = 0;
  std::vector<float> irradiance; //!< 3 floats per texel, texel (a, b) at 3 (a + nu b)
  glm::dvec3 deposited{ 0.0 };   //!< power of the rays that landed on the map, W
  glm::dvec3 missed{ 0.0 };      //!< power of rays that hit the plane outside the map, W
};

/** What the view pass renders. */
struct ViewSettings
{
  Camera camera;
  GroundPlane plane;
  const EnvironmentMap* environment = nullptr; //!< null or empty: black background
  bool exitDirections = false;                 //!< test support: fill ViewResult::exitDirection
  /**
   * Progressive rendering: this render computes samples [firstSample,
   * firstSample + camera.samplesPerPixel) of an image of totalSamples samples
   * per pixel (0: camera.samplesPerPixel) and returns their mean. The sample
   * positions depend only on the pixel, the seed, the sample's index and
   * totalSamples, so the count-weighted mean of the renders of a split equals
   * one render of all the samples.
   */
  int firstSample = 0;
  int totalSamples = 0;
  /**
   * Nonzero: the irradiance given to Render() has these values whenever it
   * comes with this version (and TransportSettings::materialVersion is
   * nonzero too), so the view pass's per-point fields (sigma_t and the
   * in-scattering source) built from it are kept for the next render with
   * the same versions. 0: rebuilt every render.
   */
  std::uint64_t irradianceVersion = 0;
};

/** The rendered image, row by row from the bottom (pixel (i, j) at i + width j). */
struct ViewResult
{
  std::vector<float> radiance;      //!< 3 floats per pixel, W / (unit^2 sr)
  std::vector<float> transmittance; //!< 3 floats per pixel: of the medium along the ray
  std::vector<float>
    exitDirection;           //!< 3 floats per pixel (test support): direction after the medium
  std::uint64_t steps = 0;   //!< ray-equation steps of all view rays
  bool fieldsReused = false; //!< the per-point fields of the last render were kept
  double seconds = 0.0;      //!< view kernel (device time)
  double totalSeconds = 0.0; //!< wall clock of the view pass
};

/** The camera's orthonormal frame: forward, right, up (vtkCamera orthogonalises up). */
void CameraFrame(const Camera& c, glm::dvec3& forward, glm::dvec3& right, glm::dvec3& up);

/** Ray of the pixel sample at screen position (sx, sy) (see the file comment). */
void CameraRay(
  const Camera& camera, double sx, double sy, glm::dvec3& origin, glm::dvec3& direction);

/** Radiance of the environment in direction d (bilinear, as the view pass). */
glm::dvec3 EnvironmentRadiance(const EnvironmentMap& env, const glm::dvec3& d);

/**
 * Samples the environment into `count` directional lights of equal solid
 * angle (a Fibonacci sphere): each takes the power of the pixels nearest to
 * its direction, E_k = sum L dOmega over them (W / unit^2 across its beam).
 * With a ground plane, directions below it (on the side away from `sceneCenter`)
 * are dropped, the plane hiding them. Each light starts outside `radius` of
 * sceneCenter.
 */
std::vector<Light> EnvironmentLights(const EnvironmentMap& env, int count,
  const glm::dvec3& sceneCenter, double radius, const GroundPlane* plane);

/** Checks the view settings; returns an empty string when valid, else the reason. */
std::string ValidateView(const ViewSettings& view);

/**
 * Auto exposure of a radiance image (3 floats per pixel): ln 10 over the
 * 99.5th percentile of the pixels' brightest channel, so that this radiance
 * maps to 1 - 1/10 in ToneMap; 1 for a black image.
 */
double AutoExposure(const std::vector<float>& radiance);

/**
 * Tone maps radiance (3 floats per pixel) to 8-bit sRGB, 3 bytes per pixel:
 * 255 sRGB(1 - exp(-exposure L)).
 */
void ToneMap(const std::vector<float>& radiance, double exposure, unsigned char* rgb);

}

#endif
