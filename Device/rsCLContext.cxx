#include "rsCLContext.h"

#include "rsCommonKernel.h"
#include "rsDeviceTypesKernel.h"
#include "rsLightTransport.h"
#include "rsScene.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <vector>

namespace rs
{
namespace device
{

namespace
{
/**
 * RS_FIELD_<NAME> (the field's name in upper case) for every plane of the
 * buffer of material fields, from rs::MaterialFields: the kernels read a
 * field with rs_field(fields, RS_FIELD_<NAME>, dims).
 */
std::string MaterialFieldDefines()
{
  std::string source;
  for (const MaterialFieldInfo& f : MaterialFields)
  {
    const int plane = MaterialFieldPlane(f.field);
    if (plane < 0)
    {
      continue;
    }
    std::string name = f.name;
    for (char& c : name)
    {
      c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    }
    source += "#define RS_FIELD_" + name + " " + std::to_string(plane) + "\n";
  }
  return source;
}

std::string ClErrorName(cl_int code)
{
  switch (code)
  {
    case CL_DEVICE_NOT_FOUND:
      return "CL_DEVICE_NOT_FOUND";
    case CL_MEM_OBJECT_ALLOCATION_FAILURE:
      return "CL_MEM_OBJECT_ALLOCATION_FAILURE";
    case CL_OUT_OF_RESOURCES:
      return "CL_OUT_OF_RESOURCES";
    case CL_OUT_OF_HOST_MEMORY:
      return "CL_OUT_OF_HOST_MEMORY";
    case CL_BUILD_PROGRAM_FAILURE:
      return "CL_BUILD_PROGRAM_FAILURE";
    case CL_INVALID_VALUE:
      return "CL_INVALID_VALUE";
    case CL_INVALID_BUFFER_SIZE:
      return "CL_INVALID_BUFFER_SIZE";
    case CL_INVALID_WORK_GROUP_SIZE:
      return "CL_INVALID_WORK_GROUP_SIZE";
    case CL_INVALID_KERNEL_ARGS:
      return "CL_INVALID_KERNEL_ARGS";
    case CL_PLATFORM_NOT_FOUND_KHR:
      return "CL_PLATFORM_NOT_FOUND_KHR";
    default:
      return "OpenCL error " + std::to_string(code);
  }
}

std::string Env(const char* name)
{
  const char* v = std::getenv(name);
  return v ? std::string(v) : std::string();
}

std::string Lower(std::string s)
{
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

std::string DeviceTypeName(cl_device_type t)
{
  if (t & CL_DEVICE_TYPE_GPU)
  {
    return "GPU";
  }
  if (t & CL_DEVICE_TYPE_CPU)
  {
    return "CPU";
  }
  if (t & CL_DEVICE_TYPE_ACCELERATOR)
  {
    return "accelerator";
  }
  return "other";
}

struct Candidate
{
  int platform;
  int index;
  cl::Device device;
  std::string name;
  cl_device_type type;
};

std::vector<Candidate> Candidates()
{
  std::vector<Candidate> out;
  std::vector<cl::Platform> platforms;
  try
  {
    cl::Platform::get(&platforms);
  }
  catch (const cl::Error&)
  {
    return out; // no ICD or no platform
  }
  for (std::size_t p = 0; p < platforms.size(); ++p)
  {
    std::vector<cl::Device> devices;
    try
    {
      platforms[p].getDevices(CL_DEVICE_TYPE_ALL, &devices);
    }
    catch (const cl::Error&)
    {
      continue;
    }
    for (std::size_t d = 0; d < devices.size(); ++d)
    {
      Candidate c{ static_cast<int>(p), static_cast<int>(d), devices[d],
        devices[d].getInfo<CL_DEVICE_NAME>(), devices[d].getInfo<CL_DEVICE_TYPE>() };
      out.push_back(c);
    }
  }
  return out;
}

Candidate Select(const std::string& requested)
{
  std::string spec = Env("RS_OPENCL_DEVICE");
  if (spec.empty())
  {
    spec = requested.empty() ? "auto" : requested;
  }
  const auto all = Candidates();
  if (all.empty())
  {
    throw Failure("No OpenCL platform or device found (is an OpenCL ICD such as "
                  "pocl-opencl-icd installed?)");
  }
  const std::string s = Lower(spec);
  auto pick = [&](cl_device_type t) -> const Candidate*
  {
    for (const auto& c : all)
    {
      if (c.type & t)
      {
        return &c;
      }
    }
    return nullptr;
  };
  const Candidate* found = nullptr;
  if (s == "auto")
  {
    found = pick(CL_DEVICE_TYPE_GPU);
    if (!found)
    {
      found = &all.front();
    }
  }
  else if (s == "gpu" || s == "cpu" || s == "accelerator")
  {
    found = pick(s == "gpu" ? CL_DEVICE_TYPE_GPU
                            : (s == "cpu" ? CL_DEVICE_TYPE_CPU : CL_DEVICE_TYPE_ACCELERATOR));
  }
  else
  {
    int p = -1, d = -1;
    char extra = 0;
    if (std::sscanf(s.c_str(), "%d:%d%c", &p, &d, &extra) == 2)
    {
      for (const auto& c : all)
      {
        if (c.platform == p && c.index == d)
        {
          found = &c;
        }
      }
    }
    else
    {
      for (const auto& c : all)
      {
        if (Lower(c.name).find(s) != std::string::npos)
        {
          found = &c;
          break;
        }
      }
    }
  }
  if (!found)
  {
    throw Failure("No OpenCL device matches \"" + spec + "\". Devices found:\n" + ListDevices());
  }
  return *found;
}

}

//------------------------------------------------------------------------------
namespace
{
using Interval = std::pair<cl_ulong, cl_ulong>;

/** The profiled intervals of `events`, merged into disjoint sorted intervals. */
std::vector<Interval> Union(const std::vector<cl::Event>& events)
{
  std::vector<Interval> all;
  for (const auto& e : events)
  {
    try
    {
      const cl_ulong a = e.getProfilingInfo<CL_PROFILING_COMMAND_START>();
      const cl_ulong b = e.getProfilingInfo<CL_PROFILING_COMMAND_END>();
      if (b > a)
      {
        all.emplace_back(a, b);
      }
    }
    catch (const cl::Error&)
    {
    }
  }
  std::sort(all.begin(), all.end());
  std::vector<Interval> merged;
  for (const auto& i : all)
  {
    if (!merged.empty() && i.first <= merged.back().second)
    {
      merged.back().second = std::max(merged.back().second, i.second);
    }
    else
    {
      merged.push_back(i);
    }
  }
  return merged;
}
}

//------------------------------------------------------------------------------
double OverlapSeconds(const std::vector<cl::Event>& a, const std::vector<cl::Event>& b)
{
  const std::vector<Interval> ua = Union(a), ub = Union(b);
  cl_ulong both = 0;
  std::size_t i = 0, j = 0;
  while (i < ua.size() && j < ub.size())
  {
    const cl_ulong lo = std::max(ua[i].first, ub[j].first);
    const cl_ulong hi = std::min(ua[i].second, ub[j].second);
    if (hi > lo)
    {
      both += hi - lo;
    }
    (ua[i].second < ub[j].second ? i : j)++;
  }
  return static_cast<double>(both) * 1e-9;
}

//------------------------------------------------------------------------------
double EventSeconds(const cl::Event& e)
{
  try
  {
    const cl_ulong a = e.getProfilingInfo<CL_PROFILING_COMMAND_START>();
    const cl_ulong b = e.getProfilingInfo<CL_PROFILING_COMMAND_END>();
    return b > a ? static_cast<double>(b - a) * 1e-9 : 0.0;
  }
  catch (const cl::Error&)
  {
    return 0.0;
  }
}

//------------------------------------------------------------------------------
std::uint64_t& CLContext::TestMemoryCap()
{
  static std::uint64_t cap = 0;
  return cap;
}

std::string& CLContext::TestBuildOptions()
{
  static std::string options;
  return options;
}

//------------------------------------------------------------------------------
void CLContext::EnsureDevice(const std::string& spec)
{
  const Candidate c = Select(spec);
  const std::string key = std::to_string(c.platform) + ":" + std::to_string(c.index) + c.name;
  if (key == this->Key)
  {
    return;
  }
  this->Programs.clear();
  this->Dev = c.device;
  this->Ctx = cl::Context(c.device);
  this->MarchQueue = cl::CommandQueue(this->Ctx, c.device, CL_QUEUE_PROFILING_ENABLE);
  this->LatticeQueue = cl::CommandQueue(this->Ctx, c.device, CL_QUEUE_PROFILING_ENABLE);
  this->MaxWorkGroupSize = c.device.getInfo<CL_DEVICE_MAX_WORK_GROUP_SIZE>();
  this->LocalMemoryBytes = c.device.getInfo<CL_DEVICE_LOCAL_MEM_SIZE>();
  this->Name = c.name;
  this->Platform = cl::Platform(c.device.getInfo<CL_DEVICE_PLATFORM>()).getInfo<CL_PLATFORM_NAME>();
  this->DeviceMemory = c.device.getInfo<CL_DEVICE_GLOBAL_MEM_SIZE>();
  this->MaxAllocBytes = c.device.getInfo<CL_DEVICE_MAX_MEM_ALLOC_SIZE>();
  this->Key = key;
}

//------------------------------------------------------------------------------
std::string CLContext::BuildOptions(const Defines& defines) const
{
  std::string options = "-cl-std=CL1.2";
  for (const auto& d : defines)
  {
    options += " -D" + d.first + "=" + d.second;
  }
  const std::string& extra = CLContext::TestBuildOptions();
  return extra.empty() ? options : options + " " + extra;
}

//------------------------------------------------------------------------------
std::string CLContext::ProgramSource(const char* source)
{
  return std::string(rsDeviceTypesKernel) + "\n" + MaterialFieldDefines() + rsCommonKernel + "\n" +
    source;
}

//------------------------------------------------------------------------------
cl::Program& CLContext::Program(const char* name, const char* source, const Defines& defines)
{
  const std::string options = this->BuildOptions(defines);
  const std::string key = std::string(name) + "|" + options;
  auto it = this->Programs.find(key);
  if (it != this->Programs.end())
  {
    return it->second;
  }
  cl::Program program(this->Ctx, ProgramSource(source));
  try
  {
    program.build({ this->Dev }, options.c_str());
  }
  catch (const cl::Error&)
  {
    std::string log;
    try
    {
      log = program.getBuildInfo<CL_PROGRAM_BUILD_LOG>(this->Dev);
    }
    catch (const cl::Error&)
    {
    }
    if (log.size() > 4000)
    {
      log = log.substr(0, 4000) + "\n[...]";
    }
    throw Failure(std::string("OpenCL kernel build failed for ") + name + " on " + this->Name +
      " with options \"" + options + "\":\n" + log);
  }
  return this->Programs.emplace(key, program).first->second;
}

//------------------------------------------------------------------------------
std::uint64_t CLContext::MemoryLimit() const
{
  const std::uint64_t cap = CLContext::TestMemoryCap();
  return cap > 0 ? std::min(this->DeviceMemory, cap) : this->DeviceMemory;
}

//------------------------------------------------------------------------------
void CLContext::Recover()
{
  try
  {
    if (this->MarchQueue())
    {
      this->MarchQueue.finish();
      this->LatticeQueue.finish();
    }
  }
  catch (const cl::Error&)
  {
    this->Key.clear();
  }
}

//------------------------------------------------------------------------------
bool CLContext::Guard(std::string& error, const std::function<void()>& fn)
{
  error.clear();
  try
  {
    fn();
  }
  catch (const Failure& f)
  {
    error = f.what();
  }
  catch (const cl::Error& e)
  {
    const cl_int code = e.err();
    if (code == CL_MEM_OBJECT_ALLOCATION_FAILURE || code == CL_OUT_OF_RESOURCES ||
      code == CL_OUT_OF_HOST_MEMORY || code == CL_INVALID_BUFFER_SIZE)
    {
      error = std::string("out of device memory (") + e.what() + ": " + ClErrorName(code) + ")";
    }
    else
    {
      error = std::string("OpenCL call ") + e.what() + " failed: " + ClErrorName(code);
    }
  }
  catch (const std::bad_alloc&)
  {
    error = "out of host memory";
  }
  if (error.empty())
  {
    return true;
  }
  this->Recover();
  return false;
}

}

//------------------------------------------------------------------------------
std::string ListDevices()
{
  std::ostringstream os;
  for (const auto& c : device::Candidates())
  {
    os << c.platform << ":" << c.index << " " << c.name << " (" << device::DeviceTypeName(c.type)
       << ")\n";
  }
  return os.str();
}

}
