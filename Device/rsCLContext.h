/**
 * @file rsCLContext.h
 * @brief The OpenCL device, its queues and the program cache.
 *
 * Device-layer internal header (it includes CL/opencl.hpp, which no file
 * outside Device/ may include). One CLContext is held per LightTransport: it
 * selects the device (ListDevices() names the specifications it accepts),
 * keeps two command queues (the marching queue and the diffusion queue, which
 * runs concurrently), builds programs from the shared types header, the
 * common prelude and one pass file with a map of defines, and caches them.
 * Guard() runs a pass and turns every failure into LastError().
 */
#ifndef rsCLContext_h
#define rsCLContext_h

#define CL_HPP_TARGET_OPENCL_VERSION 120
#define CL_HPP_MINIMUM_OPENCL_VERSION 120
#define CL_HPP_ENABLE_EXCEPTIONS
#include <CL/opencl.hpp>

#include <cstdint>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace rs
{
namespace device
{

/** A failure with a message for the user (bad input, no device, out of memory, abort). */
struct Failure : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

/** Preprocessor defines of a program: name to value. */
using Defines = std::map<std::string, std::string>;

class CLContext
{
public:
  /**
   * Selects the device: "auto" (first GPU, else first device), "gpu", "cpu",
   * "accelerator", "P:D" (platform and device indices), or a case-insensitive
   * part of the device name; RS_OPENCL_DEVICE overrides it. Keeps the
   * context, queues and programs when the device is the one already in use.
   */
  void EnsureDevice(const std::string& spec);

  /**
   * The program built from rsDeviceTypes.h, the prelude rsCommon.cl and the
   * pass file `source` with `defines` (cached by pass name and defines).
   */
  cl::Program& Program(const char* name, const char* source, const Defines& defines);

  /**
   * The whole source of a program of pass file `source`: the shared types
   * (rsDeviceTypes.h), the material fields' planes (RS_FIELD_<NAME>, from
   * rs::MaterialFields), the common prelude (rsCommon.cl), then the pass.
   */
  static std::string ProgramSource(const char* source);

  /** Device memory this context may use (the device's, or the test cap). */
  std::uint64_t MemoryLimit() const;

  /**
   * Runs `fn`; on a Failure, an OpenCL error or a host allocation failure
   * sets `error`, waits for the queues so that the device is usable for the
   * next run (forgets the device if even that fails) and returns false.
   */
  bool Guard(std::string& error, const std::function<void()>& fn);

  const cl::Device& Device() const { return this->Dev; }
  const cl::Context& Context() const { return this->Ctx; }
  cl::CommandQueue& Queue() { return this->MarchQueue; }
  cl::CommandQueue& DiffusionQueue() { return this->LatticeQueue; }
  const std::string& DeviceName() const { return this->Name; }
  /** CL_PLATFORM_NAME of the device in use (its driver). */
  const std::string& PlatformName() const { return this->Platform; }
  /** Whether the device in use is a CPU (CL_DEVICE_TYPE_CPU). */
  bool IsCpu() const { return (this->Dev.getInfo<CL_DEVICE_TYPE>() & CL_DEVICE_TYPE_CPU) != 0; }
  const std::string& DeviceKey() const { return this->Key; }
  std::uint64_t MaxAlloc() const { return this->MaxAllocBytes; }
  std::size_t MaxWorkGroup() const { return this->MaxWorkGroupSize; }
  std::uint64_t LocalMemory() const { return this->LocalMemoryBytes; }

  /** Fault injection for tests (rsDeviceTesting.h); 0 and "" are off. */
  static std::uint64_t& TestMemoryCap();
  static std::string& TestBuildOptions();

private:
  std::string BuildOptions(const Defines& defines) const;
  void Recover();

  std::string Key; // platform:device and name of the device in use
  cl::Device Dev;
  cl::Context Ctx;
  cl::CommandQueue MarchQueue;   // marching (and everything else)
  cl::CommandQueue LatticeQueue; // diffusion, concurrent with the marching
  std::string Name;
  std::string Platform;
  std::uint64_t DeviceMemory = 0;
  std::uint64_t MaxAllocBytes = 0;
  std::size_t MaxWorkGroupSize = 0;
  std::uint64_t LocalMemoryBytes = 0;
  std::map<std::string, cl::Program> Programs; // by pass name and build options
};

/** Device time of a profiled command, in s (0 when unavailable). */
double EventSeconds(const cl::Event& e);

/**
 * Device time during which a command of `a` and a command of `b` ran at once
 * (the union of a's intervals intersected with b's, from the profiling start
 * and end of each; commands without profiling information are left out).
 */
double OverlapSeconds(const std::vector<cl::Event>& a, const std::vector<cl::Event>& b);

}
}

#endif
