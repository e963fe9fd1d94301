// The virtual-processor layer: the Connection Machine's vocabulary over OpenCL (docs/DESIGN.md,
// "Virtual processors").
//
//   virtual processor set  -> VpSet (engine/vp_set.h): `count` work-items, padded to the local size
//   parallel variable      -> Pvar<T>: a device buffer, one element per virtual processor
//   context (active set)   -> the slots of the active tetrahedra, enumerated by scan
//   router send / get      -> kernels that gather or scatter through tnext-computed addresses
//   a parallel program     -> the kernels of a .cl file, each launched by name through its
//                             generated arguments (engine/vp_set.h: launch; engine/cl_path.h)
#pragma once

#include <algorithm>
#include <cstddef>
#include <stdexcept>
#include <string>

#include "cl/cl_config.h"
#include "engine/vp_set.h"

namespace hs {

// A parallel variable: a device buffer of T with a capacity that only grows, so a sequence of
// slices allocates once (and again only when a slice needs more than any before).
template <class T>
class Pvar {
 public:
  void reserve(const cl::Context& ctx, std::size_t n, cl_mem_flags flags = CL_MEM_READ_WRITE) {
    if (n <= capacity_ && capacity_ > 0) return;
    capacity_ = std::max<std::size_t>(n + n / 2, 64);
    buffer_ = cl::Buffer(ctx, flags, capacity_ * sizeof(T));
  }
  void upload(const cl::Context& ctx, const T* data, std::size_t n) {
    capacity_ = std::max<std::size_t>(n, 1);
    buffer_ = cl::Buffer(ctx, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, capacity_ * sizeof(T), const_cast<T*>(data));
  }
  // Hands n elements of host memory at data to the device (CL_MEM_USE_HOST_PTR): on a device
  // that shares the host's memory (PoCL on the CPU) kernels then write there, and no read-back
  // copies the result. The memory must outlive the kernels that use the buffer, and the host
  // reads it only after mapping the buffer (clEnqueueMapBuffer). A later reserve() makes a
  // buffer of its own.
  void wrap(const cl::Context& ctx, T* data, std::size_t n) {
    wrap(ctx, data, n, CL_MEM_READ_WRITE);
  }
  // The same for memory the kernels only read (a resident array the host keeps): one copy for
  // the host and a device that shares its memory.
  void wrap_read_only(const cl::Context& ctx, const T* data, std::size_t n) {
    wrap(ctx, const_cast<T*>(data), n, CL_MEM_READ_ONLY);
  }
  const cl::Buffer& buffer() const { return buffer_; }
  std::size_t capacity() const { return capacity_; }

 private:
  void wrap(const cl::Context& ctx, T* data, std::size_t n, cl_mem_flags access) {
    capacity_ = 0;
    buffer_ = n > 0 ? cl::Buffer(ctx, access | CL_MEM_USE_HOST_PTR, n * sizeof(T), data)
                    : cl::Buffer(ctx, access, sizeof(T));
  }
  cl::Buffer buffer_;
  std::size_t capacity_ = 0;
};

}  // namespace hs
