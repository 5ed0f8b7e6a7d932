// The structs of rsDeviceTypes.h have the same size and field offsets on the
// host and on the device: a kernel writes sizeof and the offsets it sees, the
// host compares them with its own; a second kernel copies a rs_march_params
// passed by value back, so a struct kernel argument arrives intact.
#include "rsCLContext.h"
#include "rsDeviceTypes.h"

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

std::vector<Entry> Entries()
{
  return { RS_SIZE(rs_volume), RS_FIELD(rs_volume, spacing), RS_FIELD(rs_volume, dims),
    RS_FIELD(rs_volume, pad), RS_FIELD(rs_volume, max_steps), RS_SIZE(rs_plane_map),
    RS_FIELD(rs_plane_map, origin), RS_FIELD(rs_plane_map, normal), RS_FIELD(rs_plane_map, u),
    RS_FIELD(rs_plane_map, v), RS_FIELD(rs_plane_map, map), RS_FIELD(rs_plane_map, dims),
    RS_FIELD(rs_plane_map, scale), RS_SIZE(rs_march_params), RS_FIELD(rs_march_params, volume),
    RS_FIELD(rs_march_params, plane), RS_FIELD(rs_march_params, path_max),
    RS_FIELD(rs_march_params, num_rays), RS_SIZE(rs_view_params), RS_FIELD(rs_view_params, cam_pos),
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
  s += "}\n__kernel void rs_echo(rs_march_params p, __global rs_march_params* out)\n"
       "{\n  *out = p;\n}\n";
  return s;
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

      // A struct passed by value arrives byte for byte.
      rs_march_params p;
      std::memset(&p, 0, sizeof(p));
      unsigned char* bytes = reinterpret_cast<unsigned char*>(&p);
      for (std::size_t i = 0; i < sizeof(p); ++i)
      {
        bytes[i] = static_cast<unsigned char>(i * 7 + 1);
      }
      cl::Kernel echo(program, "rs_echo");
      cl::Buffer copy(ctx.Context(), CL_MEM_WRITE_ONLY, sizeof(p));
      echo.setArg(0, p);
      echo.setArg(1, copy);
      ctx.Queue().enqueueNDRangeKernel(echo, cl::NullRange, cl::NDRange(1));
      rs_march_params back;
      ctx.Queue().enqueueReadBuffer(copy, CL_TRUE, 0, sizeof(back), &back);
      const bool same = std::memcmp(&p, &back, sizeof(p)) == 0;
      bad += same ? 0 : 1;
      std::printf("%s rs_march_params by value: %zu bytes %s\n",
        same ? "  ok " : "ERROR:", sizeof(p), same ? "intact" : "differ");
    });
  if (!ran)
  {
    std::printf("ERROR: %s\n", error.c_str());
    return 1;
  }
  return bad == 0 ? 0 : 1;
}
