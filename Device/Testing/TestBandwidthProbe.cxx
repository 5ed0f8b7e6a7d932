// The bandwidth probe is a functional measurement: the triad kernel's result
// is checked inside MeasureBandwidth (a kernel that does not compute a = b + s c
// fails it), the buffers have the requested size, the figure is the byte model
// over the fastest launch (3 * bytes / seconds), and bad arguments fail with
// a message instead of a number. The figure's value itself is not asserted:
// speed is measured by the benchmark, not by tests.
#include "rsBandwidthProbe.h"

#include <cmath>
#include <cstdio>
#include <string>

int TestBandwidthProbe(int, char*[])
{
  int failures = 0;
  auto check = [&](bool ok, const char* what)
  {
    std::printf("%s: %s\n", ok ? "ok" : "FAILED", what);
    failures += ok ? 0 : 1;
  };

  rs::BandwidthProbe probe;
  std::string error;
  const std::uint64_t bytes = std::uint64_t(8) << 20;
  const bool ok = rs::MeasureBandwidth("auto", bytes, 3, probe, error);
  check(ok, "the probe runs and its triad result is right");
  if (!ok)
  {
    std::printf("%s\n", error.c_str());
  }
  std::printf("device %s, buffers %llu B, best %.3e s, median %.3e s, %.3e B/s\n",
    probe.device.c_str(), static_cast<unsigned long long>(probe.bufferBytes), probe.bestSeconds,
    probe.medianSeconds, probe.bytesPerSecond);
  check(probe.bufferBytes == bytes, "each buffer holds the requested bytes");
  check(probe.repeats == 3 && probe.bestSeconds > 0.0 && probe.medianSeconds >= probe.bestSeconds,
    "the fastest and the median of the timed launches");
  check(std::abs(probe.bytesPerSecond * probe.bestSeconds - 3.0 * static_cast<double>(bytes)) <=
      1e-9 * 3.0 * static_cast<double>(bytes),
    "bandwidth = 48 B per float4 element (2 reads, 1 write) over the fastest launch");

  rs::BandwidthProbe none;
  std::string noRepeats;
  const bool noRepeatsOk = rs::MeasureBandwidth("auto", bytes, 0, none, noRepeats);
  std::printf("no repeats: %s\n", noRepeats.c_str());
  check(!noRepeatsOk && !noRepeats.empty() && none.bytesPerSecond == 0.0,
    "no repeats: an error, no figure");
  std::string noDevice;
  const bool noDeviceOk = rs::MeasureBandwidth("no such device 42", bytes, 1, none, noDevice);
  std::printf("unknown device: %s\n", noDevice.c_str());
  check(!noDeviceOk && !noDevice.empty(), "an unknown device: an error");
  return failures == 0 ? 0 : 1;
}
