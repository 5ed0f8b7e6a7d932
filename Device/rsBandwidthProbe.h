/**
 * @file rsBandwidthProbe.h
 * @brief The memory bandwidth of an OpenCL device, measured by a triad kernel.
 *
 * The benchmark prints the memory-bound kernels' rates as a fraction of this
 * figure, measured in the same run on the same device. The kernel
 * (Kernels/rsProbe.cl) computes a = b + s c on three float4 buffers and
 * counts 48 bytes per element (two reads, one write; a CPU's write-allocate
 * read of a is not counted, as in STREAM). Each buffer should be at least 4x
 * the last-level cache so that the figure is the memory's, not the cache's.
 */
#ifndef rsBandwidthProbe_h
#define rsBandwidthProbe_h

#include <cstdint>
#include <string>

namespace rs
{

struct BandwidthProbe
{
  std::string device;            // name of the OpenCL device
  std::uint64_t bufferBytes = 0; // bytes of each of the three buffers
  int repeats = 0;
  double bestSeconds = 0.0;    // fastest launch, device time (profiling events)
  double medianSeconds = 0.0;  // median launch
  double bytesPerSecond = 0.0; // 3 * bufferBytes / bestSeconds
  double medianBytesPerSecond = 0.0;
};

/**
 * Runs the triad `repeats` times (after one warm-up launch) on the device
 * that `deviceSpec` selects (as TransportSettings::device; RS_OPENCL_DEVICE
 * overrides it) and checks the result. False with `error` set on failure.
 */
bool MeasureBandwidth(const std::string& deviceSpec, std::uint64_t bufferBytes, int repeats,
  BandwidthProbe& probe, std::string& error);

}

#endif
