// Energy that can fail. A homogeneous sphere of radius R under a directional
// light of irradiance E removes from the beam
//   P = pi R^2 E [1 - (1 - (1 + 2 sigma_t R) exp(-2 sigma_t R)) / (2 sigma_t^2 R^2)]
// (within 2%: the sphere is point-sampled and trilinearly interpolated); and
// the absorbed tally equals sum(sigma_a * DirectIrradiance * voxel volume)
// within 0.5%. That is a comparison of two estimators, not an identity: the
// tally integrates sigma_a along each ray piece, the sum multiplies point
// values of sigma_a by voxel-averaged fluence, and the two differ at the
// sphere's boundary voxels by O(sigma_t h) (0.7% at sigma_t h = 0.2 with R =
// 20 voxels); here R = 32 voxels and sigma_t h <= 0.125. Bookkeeping guard
// (1e-5, not physics): entered = scattered + absorbed + escaped + in flight.
// Then determinism: two runs give bit-identical irradiance (fixed-point
// integer accumulation does not depend on the order of the work items).
#include "rsAnalytic.h"
#include "rsTestUtilities.h"
#include "vtkRefractiveScatteringFilter.h"

#include <cstring>

namespace
{
const int N = 72;
const double H = 0.25;                          // world units per voxel
const double R = 8.0;                           // sphere radius, world units (32 voxels)
const double SigmaT[3] = { 0.0625, 0.25, 0.5 }; // per world unit: sigma_t R = 0.5, 2, 4
const double Albedo = 0.7;

vtkSmartPointer<vtkImageData> Sphere()
{
  const double origin[3] = { -0.5 * (N - 1) * H, -0.5 * (N - 1) * H, -0.5 * (N - 1) * H };
  return rstest::MakeVolume(N, N, N, H, origin,
    [&](int i, int j, int k, float* s, float* a, float&)
    {
      const double x = origin[0] + i * H, y = origin[1] + j * H, z = origin[2] + k * H;
      if (x * x + y * y + z * z <= R * R)
      {
        for (int c = 0; c < 3; ++c)
        {
          s[c] = static_cast<float>(Albedo * SigmaT[c]);
          a[c] = static_cast<float>((1.0 - Albedo) * SigmaT[c]);
        }
      }
    });
}

vtkSmartPointer<vtkImageData> Run(vtkImageData* volume, double E)
{
  const double dir[3] = { 0.2, -0.3, -1.0 };
  // With the diffusion on, so the determinism check covers the lattice too.
  return rstest::RunWithLight(volume, rstest::Directional(dir, E), 16.0, true);
}
}

int TestRefractiveScatteringEnergy(int, char*[])
{
  bool ok = true;
  const double E = 3.0;
  auto volume = Sphere();
  auto out = Run(volume, E);
  vtkDataArray* phi = rstest::Array(out, "DirectIrradiance");
  vtkDataArray* sa = rstest::Array(volume, "sigma_a");
  if (!phi)
  {
    std::printf("ERROR: no output\n");
    return 1;
  }
  std::printf("rays %.0f, steps %.0f, marching %.3f s\n", rstest::Field(out, "RaysTraced"),
    rstest::Field(out, "MarchingSteps"), rstest::Field(out, "MarchingSeconds"));
  for (int c = 0; c < 3; ++c)
  {
    const double entered = rstest::Field(out, "PowerEntered", c);
    const double scattered = rstest::Field(out, "PowerScattered", c);
    const double absorbed = rstest::Field(out, "PowerAbsorbed", c);
    const double escaped = rstest::Field(out, "PowerEscaped", c);
    const double inFlight = rstest::Field(out, "PowerInFlight", c);
    const double roulette = rstest::Field(out, "PowerRouletteNet", c);
    std::printf("channel %d: entered %.6g scattered %.6g absorbed %.6g escaped %.6g in flight "
                "%.3g roulette %.3g\n",
      c, entered, scattered, absorbed, escaped, inFlight, roulette);
    char what[96];
    std::snprintf(what, sizeof(what), "removed power, sigma_t R = %.1f", SigmaT[c] * R);
    ok &= rstest::Near(
      what, scattered + absorbed, rs::analytic::SphereRemovedPower(E, SigmaT[c], R), 0.02);
    double fromVolume = 0.0;
    for (vtkIdType i = 0; i < volume->GetNumberOfPoints(); ++i)
    {
      fromVolume += sa->GetComponent(i, c) * phi->GetComponent(i, c) * H * H * H;
    }
    std::snprintf(what, sizeof(what), "absorbed tally vs sum(sigma_a phi V), channel %d", c);
    ok &= rstest::Near(what, absorbed, fromVolume, 0.005);
    // The diffuse light carried on (escape and floor rays) enters the rays'
    // budget beside the light's.
    const double carried =
      rstest::Field(out, "PowerReemitted", c) + rstest::Field(out, "PowerFloorReflected", c);
    const double diffuseAbsorbed = rstest::Field(out, "PowerDiffuseAbsorbed", c);
    std::snprintf(
      what, sizeof(what), "entered+carried vs scattered+absorbed+escaped+in flight, ch. %d", c);
    ok &= rstest::Bookkeeping(
      what, entered + carried, scattered + absorbed + diffuseAbsorbed + escaped + inFlight);
    // The beam entering the sphere's bounding box: E times the box's
    // projected area is an upper bound of what enters the points' bounds.
    if (!(entered > 0.0))
    {
      std::printf("ERROR: nothing entered\n");
      ok = false;
    }
  }

  // Determinism: same input, fresh filter, bit-identical output.
  auto again = Run(volume, E);
  for (const char* name : { "DirectIrradiance", "Irradiance" })
  {
    vtkDataArray* a = rstest::Array(out, name);
    vtkDataArray* b = rstest::Array(again, name);
    const bool same = a && b && a->GetNumberOfValues() == b->GetNumberOfValues() &&
      std::memcmp(a->GetVoidPointer(0), b->GetVoidPointer(0),
        a->GetNumberOfValues() * a->GetDataTypeSize()) == 0;
    std::printf(
      "%s determinism: %s is bit-identical over two runs\n", same ? "  ok " : "ERROR: ", name);
    ok &= same;
  }
  return ok ? 0 : 1;
}
