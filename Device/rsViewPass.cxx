#include "rsViewPass.h"

#include "rsDeviceCommon.h"
#include "rsMarchPass.h"
#include "rsViewKernel.h"

#include <algorithm>
#include <cstring>
#include <sstream>

namespace rs
{
namespace device
{

namespace
{
constexpr double Pi = 3.14159265358979323846;

// rs::Light's type codes are the kernels' rs_light_type.
static_assert(static_cast<int>(Light::Type::Directional) == RS_LIGHT_DIRECTIONAL &&
    static_cast<int>(Light::Type::Point) == RS_LIGHT_POINT &&
    static_cast<int>(Light::Type::Spot) == RS_LIGHT_SPOT,
  "Light::Type and rs_light_type disagree");

rs_int LightType(Light::Type t)
{
  return Light::Code(t);
}

/** `b` with `count` elements: the one it is when it has them, else a new buffer. */
template<class T>
void Ensure(CLBuffer<T>& b, CLContext& ctx, const char* name, std::size_t count,
  cl_mem_flags flags = CL_MEM_READ_WRITE)
{
  if (b.Size() != count)
  {
    b = CLBuffer<T>();
    b = CLBuffer<T>(ctx, name, count, flags);
  }
}

/** FNV-1a over 64-bit words (and the tail bytes) of `n` bytes at `p`, continuing `h`. */
std::uint64_t HashBytes(const void* p, std::size_t n, std::uint64_t h)
{
  const unsigned char* c = static_cast<const unsigned char*>(p);
  std::size_t i = 0;
  for (; i + 8 <= n; i += 8)
  {
    std::uint64_t w;
    std::memcpy(&w, c + i, 8);
    h = (h ^ w) * 0x100000001b3ull;
  }
  for (; i < n; ++i)
  {
    h = (h ^ c[i]) * 0x100000001b3ull;
  }
  return h;
}
}

//------------------------------------------------------------------------------
rs_view_params ViewPass::ViewParams(
  const PreparedVolume& vol, const PlaneIrradiance& plane, const ViewSettings& view)
{
  const double h = vol.h;
  const Camera& cam = view.camera;
  glm::dvec3 f, r, u;
  CameraFrame(cam, f, r, u);
  rs_view_params P{};
  const glm::dvec3 cp = vol.ToKernel(cam.position);
  P.cam_pos = Float4(cp.x, cp.y, cp.z, cam.parallelProjection ? 1.0 : 0.0);
  P.cam_fwd = Float4(f.x, f.y, f.z, std::tan(0.5 * cam.viewAngle * Pi / 180.0));
  P.cam_right = Float4(r.x, r.y, r.z, cam.parallelScale / h);
  P.cam_up = Float4(u.x, u.y, u.z, static_cast<double>(cam.width) / cam.height);
  const GroundPlane& gp = view.plane;
  if (gp.enabled)
  {
    const glm::dvec3 o = vol.ToKernel(gp.origin), N = gp.unitNormal(), U = gp.axisU(),
                     V = gp.axisV();
    P.plane_o = Float4(o.x, o.y, o.z, 1.0);
    P.plane_n = Float4(N.x, N.y, N.z, gp.checkerboard ? 1.0 : 0.0);
    P.plane_u = Float4(U.x, U.y, U.z, gp.checkerSize / h);
    P.plane_v = Float4(V.x, V.y, V.z, gp.checkerDarkFactor);
    P.albedo = Float4(gp.albedo.x, gp.albedo.y, gp.albedo.z);
    const glm::dvec3 rel = plane.origin - gp.origin;
    P.plane_map = Float4(glm::dot(rel, U) / h, glm::dot(rel, V) / h, plane.texel / h, h);
  }
  else
  {
    P.plane_map = Float4(0, 0, 1, h);
  }
  const EnvironmentMap* env =
    view.environment && !view.environment->empty() ? view.environment : nullptr;
  if (env)
  {
    const glm::dvec3 eu = glm::normalize(env->up);
    const glm::dvec3 er = glm::normalize(env->right - glm::dot(env->right, eu) * eu);
    const glm::dvec3 ef = glm::cross(eu, er);
    P.env_up = Float4(eu.x, eu.y, eu.z, 1.0);
    P.env_right = Float4(er.x, er.y, er.z);
    P.env_fwd = Float4(ef.x, ef.y, ef.z);
  }
  return P;
}

//------------------------------------------------------------------------------
std::vector<rs_light> ViewPass::Lights(const PreparedVolume& vol, const std::vector<Light>& lights)
{
  std::vector<rs_light> out(std::max<std::size_t>(lights.size(), 1), rs_light{});
  for (std::size_t l = 0; l < lights.size(); ++l)
  {
    const Light& L = lights[l];
    const glm::dvec3 pos = vol.ToKernel(L.position);
    const glm::dvec3 dir = glm::length(L.focalPoint - L.position) > 0.0
      ? glm::normalize(L.focalPoint - L.position)
      : glm::dvec3(0.0, 0.0, -1.0);
    const glm::dvec3 E = L.strength();
    out[l].position = Float4(pos.x, pos.y, pos.z);
    out[l].direction = Float4(dir.x, dir.y, dir.z);
    out[l].strength = Float4(E.x, E.y, E.z);
    out[l].type = LightType(L.type);
    out[l].cos_cone = static_cast<cl_float>(std::cos(L.coneAngle * Pi / 180.0));
  }
  return out;
}

//------------------------------------------------------------------------------
std::uint64_t ViewPass::Bytes(
  std::size_t points, std::size_t pixels, std::size_t texels, bool exitDirections)
{
  // sigma_t and the source per point, and the irradiance they are built from;
  // radiance, transmittance, steps (and the exit direction) per pixel; the
  // plane's irradiance per texel.
  const std::uint64_t perPixel =
    (exitDirections ? 3 : 2) * sizeof(cl_float4) + static_cast<std::uint64_t>(sizeof(cl_uint));
  return static_cast<std::uint64_t>(points) * (2 * sizeof(cl_float4) + 3 * sizeof(cl_float)) +
    pixels * perPixel + static_cast<std::uint64_t>(texels) * sizeof(cl_float4);
}

//------------------------------------------------------------------------------
void ViewPass::Run(const PreparedVolume& vol, const MaterialVolume& material,
  const std::vector<float>& irradiance, const std::vector<Light>& lights,
  const PlaneIrradiance& plane, const TransportSettings& settings, const ViewSettings& view,
  ViewResult& result, const ProgressCallback& progress)
{
  CLContext& ctx = this->Context;
  cl::CommandQueue& q = ctx.Queue();
  const Grid& g = material.grid;
  const std::size_t n = g.numberOfPoints();
  const GroundPlane& gp = view.plane;
  const std::size_t texels =
    static_cast<std::size_t>(std::max(plane.nu, 0)) * std::max(plane.nv, 0);

  const Camera& cam = view.camera;
  const int W = cam.width, H = cam.height;
  const std::size_t pixels = static_cast<std::size_t>(W) * H;
  const std::uint64_t need = ViewPass::Bytes(n, pixels, texels, view.exitDirections);
  const std::uint64_t limit = ctx.MemoryLimit();
  const std::uint64_t used = InitPass::Bytes(g, vol.pad);
  if (used + need > limit)
  {
    std::ostringstream os;
    os << "out of device memory: the view pass needs " << (used + need) / 1048576.0 << " MiB on "
       << ctx.DeviceName() << ", which offers " << limit / 1048576.0 << " MiB";
    throw Failure(os.str());
  }
  ViewBuffers& B = this->Buffers;
  if (B.context != ctx.Context()())
  {
    B = ViewBuffers();
    B.context = ctx.Context()();
  }
  cl::Program& program = ctx.Program("rsView.cl", rsViewKernel, MarchPass::KernelDefines(settings));
  // sigma_t and the in-scattering source, per h, built on the device from the
  // prepared material fields and the irradiance (rs_view_fields).
  // Kept from the last render when the material and the irradiance carry the
  // same nonzero versions (ViewSettings::irradianceVersion).
  const std::string fieldsKey = settings.materialVersion != 0 && view.irradianceVersion != 0
    ? InitPass::Signature(material, settings, ctx.DeviceKey()) + "|" +
      std::to_string(view.irradianceVersion)
    : std::string();
  result.fieldsReused =
    !fieldsKey.empty() && fieldsKey == B.fieldsKey && B.sigmaT.Size() == n && B.source.Size() == n;
  if (!result.fieldsReused)
  {
    B.fieldsKey.clear();
    Ensure(B.sigmaT, ctx, "sigma_t", n);
    Ensure(B.source, ctx, "source", n);
    Ensure(B.irradiance, ctx, "irradiance", 3 * n, CL_MEM_READ_ONLY);
    B.irradiance.Write(q, irradiance.data(), 3 * n, false);
    cl::Kernel kf(program, "rs_view_fields");
    SetArgs(kf, vol.fields, vol.nRaw, B.irradiance, B.sigmaT, B.source, vol.Dims());
    q.enqueueNDRangeKernel(kf, cl::NullRange, LinearRange(n), cl::NDRange(LinearLocal));
    B.fieldsKey = fieldsKey;
  }

  const rs_view_params params = ViewPass::ViewParams(vol, plane, view);
  CLBuffer<rs_view_params> bP(ctx, "view", 1, CL_MEM_READ_ONLY);
  bP.Write(q, &params, 1);
  const std::vector<rs_light> lightData = ViewPass::Lights(vol, lights);
  CLBuffer<rs_light> bLights(ctx, "lights", lightData.size(), CL_MEM_READ_ONLY);
  bLights.Write(q, lightData);

  // The plane's map: the deposits, plus the unobstructed light below
  // (rs_plane_direct_map), rebuilt when the plane, its deposits, the lights or
  // the volume's geometry change.
  const rs_volume geometry = vol.Geometry(settings.stepSize);
  rs_view_params planeParams = params;
  planeParams.cam_pos = planeParams.cam_fwd = planeParams.cam_right = planeParams.cam_up =
    Float4(0, 0, 0);
  std::uint64_t planeKey = 0xcbf29ce484222325ull;
  const int planeDims[3] = { gp.enabled ? 1 : 0, plane.nu, plane.nv };
  planeKey = HashBytes(planeDims, sizeof(planeDims), planeKey);
  planeKey = HashBytes(&planeParams, sizeof(planeParams), planeKey);
  planeKey = HashBytes(&geometry, sizeof(geometry), planeKey);
  planeKey = HashBytes(lightData.data(), lightData.size() * sizeof(rs_light), planeKey);
  if (gp.enabled)
  {
    planeKey =
      HashBytes(plane.irradiance.data(), plane.irradiance.size() * sizeof(float), planeKey);
  }
  planeKey |= 1; // never 0
  const bool planeFresh = B.planeKey != planeKey || B.planeE.Size() == 0;
  if (planeFresh)
  {
    std::vector<cl_float4> planeE(std::max<std::size_t>(texels, 1), Float4(0, 0, 0));
    for (std::size_t t = 0; gp.enabled && t < texels; ++t)
    {
      planeE[t] =
        Float4(plane.irradiance[3 * t], plane.irradiance[3 * t + 1], plane.irradiance[3 * t + 2]);
    }
    B.planeKey = 0;
    Ensure(B.planeE, ctx, "plane_E", planeE.size());
    B.planeE.Write(q, planeE, true);
  }
  CLBuffer<cl_float4>& bPlane = B.planeE;
  const EnvironmentMap* env =
    view.environment && !view.environment->empty() ? view.environment : nullptr;
  const std::size_t envPixels = env ? static_cast<std::size_t>(env->width) * env->height : 1;
  std::vector<cl_float4> envData(envPixels, Float4(0, 0, 0));
  for (std::size_t t = 0; env && t < envPixels; ++t)
  {
    envData[t] = Float4(env->radiance[3 * t], env->radiance[3 * t + 1], env->radiance[3 * t + 2]);
  }
  CLBuffer<cl_float4> bEnv(ctx, "environment", envPixels, CL_MEM_READ_ONLY);
  bEnv.Write(q, envData);

  Ensure(B.radiance, ctx, "radiance", pixels);
  Ensure(B.transmittance, ctx, "transmittance", pixels);
  Ensure(B.exitDirection, ctx, "exit_dir", view.exitDirections ? pixels : 1);
  Ensure(B.steps, ctx, "steps", pixels);

  if (gp.enabled && texels > 0 && planeFresh)
  {
    // The unobstructed light, blurred like the deposits, into the map.
    cl::Kernel kd(program, "rs_plane_direct_map");
    rs_view_image direct{};
    direct.counts = Int4(plane.nu, plane.nv, static_cast<int>(lights.size()));
    SetArgs(kd, bPlane, bP, bLights, direct, geometry);
    cl::Event e;
    q.enqueueNDRangeKernel(kd, cl::NullRange,
      cl::NDRange(RoundUp(static_cast<std::size_t>(plane.nu), 8),
        RoundUp(static_cast<std::size_t>(plane.nv), 8)),
      cl::NDRange(8, 8), nullptr, &e);
    e.wait();
    result.seconds += EventSeconds(e);
  }
  if (planeFresh)
  {
    B.planeKey = planeKey;
  }
  rs_view_image img{};
  img.image = Int4(W, H, cam.samplesPerPixel, static_cast<cl_int>(Hash32(settings.seed)));
  img.counts =
    Int4(gp.enabled ? plane.nu : 0, gp.enabled ? plane.nv : 0, static_cast<int>(lights.size()));
  img.env_dims.s[0] = env ? env->width : 1;
  img.env_dims.s[1] = env ? env->height : 1;
  img.want_exit = view.exitDirections ? 1 : 0;
  img.first_sample = view.firstSample;
  img.total_samples = view.totalSamples > 0 ? view.totalSamples : cam.samplesPerPixel;
  cl::Kernel kv(program, "rs_view");
  SetArgs(kv, vol.gradN, B.sigmaT, B.source, vol.cellOcc, vol.brickOcc, bPlane, bEnv, bP, bLights,
    B.radiance, B.transmittance, B.exitDirection, B.steps, geometry);
  // Bands of rows, so that progress is reported and an abort stops promptly.
  const int rows = std::max(1, std::min(H, static_cast<int>(65536 / std::max(W, 1))));
  for (int row0 = 0; row0 < H; row0 += rows)
  {
    img.row0 = row0;
    img.rows = rows;
    SetArgsFrom(kv, RS_VIEW_ARG_IMAGE, img);
    cl::Event e;
    q.enqueueNDRangeKernel(kv, cl::NullRange,
      cl::NDRange(RoundUp(static_cast<std::size_t>(W), 8),
        RoundUp(static_cast<std::size_t>(std::min(rows, H - row0)), 8)),
      cl::NDRange(8, 8), nullptr, &e);
    e.wait();
    result.seconds += EventSeconds(e);
    if (progress && !progress(std::min(1.0, static_cast<double>(row0 + rows) / H)))
    {
      throw Failure("aborted");
    }
  }
  this->ReadImage(view, pixels, result);
}

//------------------------------------------------------------------------------
void ViewPass::ReadImage(const ViewSettings& view, std::size_t pixels, ViewResult& result)
{
  cl::CommandQueue& q = this->Context.Queue();
  std::vector<cl_float4> rad(pixels), tr(pixels), ex(view.exitDirections ? pixels : 0);
  std::vector<cl_uint> steps(pixels);
  const ViewBuffers& B = this->Buffers;
  B.radiance.Read(q, rad.data(), pixels, false);
  B.transmittance.Read(q, tr.data(), pixels, false);
  if (view.exitDirections)
  {
    B.exitDirection.Read(q, ex.data(), pixels, false);
  }
  B.steps.Read(q, steps.data(), pixels, true);
  result.radiance.resize(3 * pixels);
  result.transmittance.resize(3 * pixels);
  result.exitDirection.resize(view.exitDirections ? 3 * pixels : 0);
  for (std::size_t p = 0; p < pixels; ++p)
  {
    for (int c = 0; c < 3; ++c)
    {
      result.radiance[3 * p + c] = rad[p].s[c];
      result.transmittance[3 * p + c] = tr[p].s[c];
      if (view.exitDirections)
      {
        result.exitDirection[3 * p + c] = ex[p].s[c];
      }
    }
    result.steps += steps[p];
  }
}

}
}
