/**
 * @file rsCLBuffer.h
 * @brief A typed, named device buffer, and kernel-argument binding.
 *
 * CLBuffer<T> holds `count` elements of T; its size in bytes comes from
 * Bytes(count), the same function the memory estimates use. SetArgs binds a
 * kernel's arguments in order (a CLBuffer binds its cl::Buffer).
 */
#ifndef rsCLBuffer_h
#define rsCLBuffer_h

#include "rsCLContext.h"

#include <algorithm>
#include <string>
#include <vector>

namespace rs
{
namespace device
{

template<class T>
class CLBuffer
{
public:
  CLBuffer() = default;
  CLBuffer(
    CLContext& context, const char* name, std::size_t count, cl_mem_flags flags = CL_MEM_READ_WRITE)
    : Name(name)
    , Count(count)
    , Buf(context.Context(), flags, CLBuffer::Bytes(count))
  {
  }

  /** Bytes of a buffer of `count` elements (OpenCL buffers are never empty). */
  static std::uint64_t Bytes(std::size_t count)
  {
    return std::max<std::uint64_t>(static_cast<std::uint64_t>(count) * sizeof(T), 16);
  }

  std::size_t Size() const { return this->Count; }
  const std::string& GetName() const { return this->Name; }
  const cl::Buffer& Get() const { return this->Buf; }
  bool Valid() const { return this->Buf() != nullptr; }

  /** Sets every element to `value`. */
  void Fill(cl::CommandQueue& q, const T& value)
  {
    q.enqueueFillBuffer(this->Buf, value, 0, this->Count * sizeof(T));
  }
  /** Writes the first `count` elements. */
  void Write(cl::CommandQueue& q, const T* data, std::size_t count, bool blocking = false)
  {
    q.enqueueWriteBuffer(this->Buf, blocking ? CL_TRUE : CL_FALSE, 0, count * sizeof(T), data);
  }
  void Write(cl::CommandQueue& q, const std::vector<T>& data, bool blocking = false)
  {
    this->Write(q, data.data(), data.size(), blocking);
  }
  /** Reads the first `count` elements. */
  void Read(cl::CommandQueue& q, T* data, std::size_t count, bool blocking = true) const
  {
    q.enqueueReadBuffer(this->Buf, blocking ? CL_TRUE : CL_FALSE, 0, count * sizeof(T), data);
  }

private:
  std::string Name;
  std::size_t Count = 0;
  cl::Buffer Buf;
};

template<class T>
void SetArg(cl::Kernel& k, cl_uint i, const CLBuffer<T>& b)
{
  k.setArg(i, b.Get());
}
template<class T>
void SetArg(cl::Kernel& k, cl_uint i, const T& v)
{
  k.setArg(i, v);
}

/** Binds the kernel's arguments from index `first` on, in order. */
template<class... A>
void SetArgsFrom(cl::Kernel& k, cl_uint first, const A&... args)
{
  cl_uint i = first;
  (SetArg(k, i++, args), ...);
}
template<class... A>
void SetArgs(cl::Kernel& k, const A&... args)
{
  SetArgsFrom(k, 0, args...);
}

}
}

#endif
