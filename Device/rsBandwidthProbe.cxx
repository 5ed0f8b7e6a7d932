#include "rsBandwidthProbe.h"

#include "rsCLBuffer.h"
#include "rsProbeKernel.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace rs
{

//------------------------------------------------------------------------------
bool MeasureBandwidth(const std::string& deviceSpec, std::uint64_t bufferBytes, int repeats,
  BandwidthProbe& probe, std::string& error)
{
  device::CLContext ctx;
  return ctx.Guard(error,
    [&]()
    {
      ctx.EnsureDevice(deviceSpec);
      const cl::Device& dev = ctx.Device();
      const std::uint64_t cache = dev.getInfo<CL_DEVICE_GLOBAL_MEM_CACHE_SIZE>();
      if (bufferBytes == 0)
      {
        // At least 4x the cache the device reports, and 256 MiB.
        bufferBytes = std::max<std::uint64_t>(4 * cache, std::uint64_t(256) << 20);
      }
      bufferBytes = std::min(bufferBytes, ctx.MaxAlloc());
      bufferBytes = std::min(bufferBytes, ctx.MemoryLimit() / 4);
      const std::size_t count = static_cast<std::size_t>(bufferBytes / sizeof(cl_float4));
      if (count == 0 || repeats < 1)
      {
        throw device::Failure("bandwidth probe: empty buffers or no repeats");
      }
      device::CLBuffer<cl_float4> a(ctx, "triad a", count);
      device::CLBuffer<cl_float4> b(ctx, "triad b", count);
      device::CLBuffer<cl_float4> c(ctx, "triad c", count);
      cl::CommandQueue& q = ctx.Queue();
      a.Fill(q, cl_float4{ { 0.f, 0.f, 0.f, 0.f } });
      b.Fill(q, cl_float4{ { 1.f, 2.f, 3.f, 4.f } });
      c.Fill(q, cl_float4{ { 0.5f, 0.25f, 0.125f, 1.f } });

      cl::Program& program = ctx.Program("rsProbe.cl", rsProbeKernel, {});
      cl::Kernel triad(program, "rs_triad");
      const float s = 3.0f;
      device::SetArgs(triad, a, b, c, s, static_cast<cl_ulong>(count));
      const std::size_t local = 64;
      const std::size_t global = (count + local - 1) / local * local;
      std::vector<double> seconds;
      for (int r = 0; r <= repeats; ++r)
      {
        cl::Event e;
        q.enqueueNDRangeKernel(
          triad, cl::NullRange, cl::NDRange(global), cl::NDRange(local), nullptr, &e);
        e.wait();
        if (r > 0) // the first launch is the warm-up
        {
          seconds.push_back(device::EventSeconds(e));
        }
      }
      // The result must be the triad's, or the figure means nothing.
      const std::size_t probeAt[3] = { 0, count / 2, count - 1 };
      for (std::size_t i : probeAt)
      {
        cl_float4 v;
        q.enqueueReadBuffer(a.Get(), CL_TRUE, i * sizeof(cl_float4), sizeof(cl_float4), &v);
        const float expected[4] = { 2.5f, 2.75f, 3.375f, 7.f };
        for (int k = 0; k < 4; ++k)
        {
          if (v.s[k] != expected[k])
          {
            throw device::Failure("bandwidth probe: the triad kernel computed a wrong result");
          }
        }
      }
      std::sort(seconds.begin(), seconds.end());
      if (!(seconds.front() > 0.0))
      {
        throw device::Failure("bandwidth probe: the device reports no kernel time");
      }
      probe.device = ctx.DeviceName();
      probe.bufferBytes = static_cast<std::uint64_t>(count) * sizeof(cl_float4);
      probe.repeats = repeats;
      probe.bestSeconds = seconds.front();
      probe.medianSeconds = seconds[seconds.size() / 2];
      probe.bytesPerSecond = 3.0 * static_cast<double>(probe.bufferBytes) / probe.bestSeconds;
      probe.medianBytesPerSecond =
        3.0 * static_cast<double>(probe.bufferBytes) / probe.medianSeconds;
    });
}

}
