// The virtual-processor layer: the Connection Machine's vocabulary over OpenCL (DESIGN.md).
//
//   virtual processor set  -> VpSet: `count` work-items, padded to the local size
//   parallel variable      -> Pvar<T>: a device buffer, one element per virtual processor
//   context (active set)   -> the slots of the active tetrahedra, enumerated by scan
//   router send / get      -> kernels that gather or scatter through tnext-computed addresses
#pragma once

#include <algorithm>
#include <cstddef>

#include "cl/cl_config.h"

namespace hs {

struct VpSet {
  std::size_t count = 0;
  // A power of two: PoCL runs a work-group on one thread, vectorized across its work-items;
  // measured here, 64 to 4096 give the same times.
  std::size_t local = 256;
  cl::NDRange global_range() const { return cl::NDRange(std::max<std::size_t>(1, (count + local - 1) / local) * local); }
  cl::NDRange local_range() const { return cl::NDRange(local); }
};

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
  const cl::Buffer& buffer() const { return buffer_; }
  std::size_t capacity() const { return capacity_; }

 private:
  cl::Buffer buffer_;
  std::size_t capacity_ = 0;
};

}  // namespace hs
