// The memory-bandwidth probe of the benchmark (prints JSON; not a test).
//
//   RefractiveScatteringBandwidthProbe [Device = auto] [BufferMiB = 0: auto] [Repeats = 10]
//
// Runs the triad a = b + s c on three float4 buffers on the OpenCL device that
// Device selects (as the filter's Device property; RS_OPENCL_DEVICE overrides
// it) and prints one JSON object: the device, the buffer size (auto: at least
// 4x the device's reported cache and 256 MiB), the fastest and median launch
// and the bandwidth under the byte model of 48 B per element (2 reads and
// 1 write; a CPU's write-allocate read is not counted, as in STREAM).
#include "rsBandwidthProbe.h"

#include <cstdio>
#include <cstdlib>
#include <string>

int main(int argc, char* argv[])
{
  const std::string device = argc > 1 ? argv[1] : "auto";
  const std::uint64_t mib = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 0;
  const int repeats = argc > 3 ? std::atoi(argv[3]) : 10;
  rs::BandwidthProbe p;
  std::string error;
  if (!rs::MeasureBandwidth(device, mib << 20, repeats, p, error))
  {
    std::fprintf(stderr, "bandwidth probe failed: %s\n", error.c_str());
    return 1;
  }
  std::string name;
  for (char c : p.device)
  {
    if (c == '"' || c == '\\')
    {
      name += '\\';
    }
    name += c;
  }
  std::printf("{\"device\": \"%s\", \"buffer_bytes\": %llu, \"repeats\": %d, "
              "\"best_seconds\": %.6e, \"median_seconds\": %.6e, \"bytes_per_second\": %.6e, "
              "\"median_bytes_per_second\": %.6e, \"byte_model\": \"48 B per float4 element: "
              "2 reads + 1 write\"}\n",
    name.c_str(), static_cast<unsigned long long>(p.bufferBytes), p.repeats, p.bestSeconds,
    p.medianSeconds, p.bytesPerSecond, p.medianBytesPerSecond);
  return 0;
}
