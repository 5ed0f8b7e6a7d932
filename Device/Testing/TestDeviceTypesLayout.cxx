// The structs of rsDeviceTypes.h have the same size and field offsets on the
// host and on the device: a kernel writes sizeof and the offsets it sees, the
// host compares them with its own; kernels copy each struct that is passed
// by value back, so a struct kernel argument arrives intact; and the
// argument indices of enum rs_kernel_arg name the arguments they mean.
#include "rsCLContext.h"
#include "rsDeviceTypes.h"
#include "rsMarchKernel.h"
#include "rsViewKernel.h"

#include <algorithm>
#include <cstddef>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace
{
/** A struct's size (field empty) or a field's offset, on the host. */
struct Entry
{
  const char* type;
  const char* field;
  std::size_t host;
};

#define RS_SIZE(T)                                                                                 \
  Entry                                                                                            \
  {                                                                                                \
#T, "", sizeof(T)                                                                              \
  }
#define RS_FIELD(T, f)                                                                             \
  Entry                                                                                            \
  {                                                                                                \
#T, #f, offsetof(T, f)                                                                         \
  }

/** The structs the kernels take by value. */
const char* const EchoedTypes[] = { "rs_volume", "rs_init_params", "rs_lattice_params",
  "rs_march_params", "rs_transfer_params", "rs_view_image" };

std::vector<Entry> Entries()
{
  return { RS_SIZE(rs_volume), RS_FIELD(rs_volume, spacing), RS_FIELD(rs_volume, dims),
    RS_FIELD(rs_volume, pad), RS_FIELD(rs_volume, max_steps), RS_SIZE(rs_plane_map),
    RS_FIELD(rs_plane_map, origin), RS_FIELD(rs_plane_map, normal), RS_FIELD(rs_plane_map, u),
    RS_FIELD(rs_plane_map, v), RS_FIELD(rs_plane_map, map), RS_FIELD(rs_plane_map, dims),
    RS_FIELD(rs_plane_map, scale), RS_SIZE(rs_march_params), RS_FIELD(rs_march_params, volume),
    RS_FIELD(rs_march_params, plane), RS_FIELD(rs_march_params, path_max),
    RS_FIELD(rs_march_params, num_rays), RS_SIZE(rs_init_params), RS_FIELD(rs_init_params, volume),
    RS_FIELD(rs_init_params, inv_2h), RS_FIELD(rs_init_params, radius),
    RS_FIELD(rs_init_params, axis), RS_FIELD(rs_init_params, eps), RS_SIZE(rs_lattice_params),
    RS_FIELD(rs_lattice_params, dims), RS_FIELD(rs_lattice_params, blocks),
    RS_FIELD(rs_lattice_params, count), RS_FIELD(rs_lattice_params, inv_scale),
    RS_FIELD(rs_lattice_params, num_sites), RS_SIZE(rs_transfer_params),
    RS_FIELD(rs_transfer_params, num_rays), RS_FIELD(rs_transfer_params, scale),
    RS_FIELD(rs_transfer_params, with_scatter), RS_SIZE(rs_view_image),
    RS_FIELD(rs_view_image, image), RS_FIELD(rs_view_image, counts),
    RS_FIELD(rs_view_image, env_dims), RS_FIELD(rs_view_image, row0), RS_FIELD(rs_view_image, rows),
    RS_FIELD(rs_view_image, want_exit), RS_SIZE(rs_view_params), RS_FIELD(rs_view_params, cam_pos),
    RS_FIELD(rs_view_params, cam_fwd), RS_FIELD(rs_view_params, cam_right),
    RS_FIELD(rs_view_params, cam_up), RS_FIELD(rs_view_params, plane_o),
    RS_FIELD(rs_view_params, plane_n), RS_FIELD(rs_view_params, plane_u),
    RS_FIELD(rs_view_params, plane_v), RS_FIELD(rs_view_params, albedo),
    RS_FIELD(rs_view_params, plane_map), RS_FIELD(rs_view_params, env_up),
    RS_FIELD(rs_view_params, env_right), RS_FIELD(rs_view_params, env_fwd), RS_SIZE(rs_light),
    RS_FIELD(rs_light, position), RS_FIELD(rs_light, direction), RS_FIELD(rs_light, strength),
    RS_FIELD(rs_light, type), RS_FIELD(rs_light, cos_cone) };
}

/** The kernel that writes what the device sees, one value per entry. */
std::string LayoutKernel(const std::vector<Entry>& entries)
{
  std::string s = "__kernel void rs_layout(__global uint* out)\n{\n";
  for (std::size_t i = 0; i < entries.size(); ++i)
  {
    const Entry& e = entries[i];
    const std::string k = std::to_string(i);
    if (!*e.field)
    {
      s += "  out[" + k + "] = (uint)sizeof(" + e.type + ");\n";
    }
    else
    {
      s += "  { " + std::string(e.type) + " t; out[" + k + "] = (uint)((__private char*)&t." +
        e.field + " - (__private char*)&t); }\n";
    }
  }
  s += "}\n";
  for (const char* type : EchoedTypes)
  {
    s += std::string("__kernel void echo_") + type + "(" + type + " p, __global " + type +
      "* out)\n{\n  *out = p;\n}\n";
  }
  return s;
}

/** Passes a T filled with a byte pattern by value to echo_<type>; 1 when it differs. */
template<class T>
int Echo(rs::device::CLContext& ctx, cl::Program& program, const char* type)
{
  T p;
  unsigned char* bytes = reinterpret_cast<unsigned char*>(&p);
  for (std::size_t i = 0; i < sizeof(p); ++i)
  {
    bytes[i] = static_cast<unsigned char>(i * 7 + 1);
  }
  cl::Kernel echo(program, (std::string("echo_") + type).c_str());
  cl::Buffer copy(ctx.Context(), CL_MEM_WRITE_ONLY, sizeof(p));
  echo.setArg(0, p);
  echo.setArg(1, copy);
  ctx.Queue().enqueueNDRangeKernel(echo, cl::NullRange, cl::NDRange(1));
  T back;
  ctx.Queue().enqueueReadBuffer(copy, CL_TRUE, 0, sizeof(back), &back);
  const bool same = std::memcmp(&p, &back, sizeof(p)) == 0;
  std::printf("%s %s by value: %zu bytes %s\n", same ? "  ok " : "ERROR:", type, sizeof(p),
    same ? "intact" : "differ");
  return same ? 0 : 1;
}

/** 1 when argument `index` of `kernel` (built with argument info) is not `name`. */
int ArgName(cl::Program& program, const char* kernel, cl_uint index, const char* name)
{
  cl::Kernel k(program, kernel);
  std::string got = k.getArgInfo<CL_KERNEL_ARG_NAME>(index);
  got.erase(std::find(got.begin(), got.end(), '\0'), got.end());
  const bool ok = got == name;
  std::printf("%s %s argument %u: %s (expected %s)\n", ok ? "  ok " : "ERROR:", kernel, index,
    got.c_str(), name);
  return ok ? 0 : 1;
}

/** Builds a pass's program as CLContext does, with kernel argument information. */
cl::Program ArgInfoProgram(rs::device::CLContext& ctx, const char* source)
{
  cl::Program program(ctx.Context(), rs::device::CLContext::ProgramSource(source));
  program.build({ ctx.Device() }, "-cl-std=CL1.2 -cl-kernel-arg-info");
  return program;
}
}

int TestDeviceTypesLayout(int, char*[])
{
  rs::device::CLContext ctx;
  std::string error;
  int bad = 0;
  const bool ran = ctx.Guard(error,
    [&]
    {
      ctx.EnsureDevice("auto");
      const std::vector<Entry> entries = Entries();
      const std::string source = LayoutKernel(entries);
      cl::Program& program = ctx.Program("layout", source.c_str(), {});
      cl::Kernel layout(program, "rs_layout");
      cl::Buffer out(ctx.Context(), CL_MEM_WRITE_ONLY, entries.size() * sizeof(cl_uint));
      layout.setArg(0, out);
      ctx.Queue().enqueueNDRangeKernel(layout, cl::NullRange, cl::NDRange(1));
      std::vector<cl_uint> device(entries.size());
      ctx.Queue().enqueueReadBuffer(
        out, CL_TRUE, 0, device.size() * sizeof(cl_uint), device.data());
      for (std::size_t i = 0; i < entries.size(); ++i)
      {
        const Entry& e = entries[i];
        const bool ok = device[i] == e.host;
        bad += ok ? 0 : 1;
        std::printf("%s %s%s%s: host %zu, device %u\n", ok ? "  ok " : "ERROR:", e.type,
          *e.field ? "." : " size", e.field, e.host, device[i]);
      }

      // Each struct passed by value arrives byte for byte.
      bad += Echo<rs_volume>(ctx, program, "rs_volume");
      bad += Echo<rs_init_params>(ctx, program, "rs_init_params");
      bad += Echo<rs_lattice_params>(ctx, program, "rs_lattice_params");
      bad += Echo<rs_march_params>(ctx, program, "rs_march_params");
      bad += Echo<rs_transfer_params>(ctx, program, "rs_transfer_params");
      bad += Echo<rs_view_image>(ctx, program, "rs_view_image");

      // The indices the host binds arguments by.
      cl::Program march = ArgInfoProgram(ctx, rsMarchKernel);
      bad += ArgName(march, "rs_march", RS_MARCH_ARG_HISTORY, "history");
      bad += ArgName(march, "rs_march", RS_MARCH_ARG_PARAMS, "params");
      bad += ArgName(march, "rs_transfer", RS_TRANSFER_ARG_ACC_SC, "acc_sc");
      cl::Program view = ArgInfoProgram(ctx, rsViewKernel);
      bad += ArgName(view, "rs_view", RS_VIEW_ARG_IMAGE, "img");
    });
  if (!ran)
  {
    std::printf("ERROR: %s\n", error.c_str());
    return 1;
  }
  return bad == 0 ? 0 : 1;
}
