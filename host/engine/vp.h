// The virtual-processor layer: the Connection Machine's vocabulary over OpenCL (docs/DESIGN.md,
// "Virtual processors").
//
//   virtual processor set  -> VpSet: `count` work-items, padded to the local size
//   parallel variable      -> Pvar<T>: a device buffer, one element per virtual processor
//   context (active set)   -> the slots of the active tetrahedra, enumerated by scan
//   router send / get      -> kernels that gather or scatter through tnext-computed addresses
//   a parallel program     -> VpKernel<Spec>: a kernel launched through its typed signature
#pragma once

#include <algorithm>
#include <cstddef>
#include <stdexcept>
#include <string>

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
  // Hands n elements of host memory at data to the device (CL_MEM_USE_HOST_PTR): on a device
  // that shares the host's memory (PoCL on the CPU) kernels then write there, and no read-back
  // copies the result. The memory must outlive the kernels that use the buffer, and the host
  // reads it only after mapping the buffer (clEnqueueMapBuffer). A later reserve() makes a
  // buffer of its own.
  void wrap(const cl::Context& ctx, T* data, std::size_t n) {
    capacity_ = 0;
    buffer_ = n > 0 ? cl::Buffer(ctx, CL_MEM_READ_WRITE | CL_MEM_USE_HOST_PTR, n * sizeof(T), data)
                    : cl::Buffer(ctx, CL_MEM_READ_WRITE, sizeof(T));
  }
  const cl::Buffer& buffer() const { return buffer_; }
  std::size_t capacity() const { return capacity_; }

 private:
  cl::Buffer buffer_;
  std::size_t capacity_ = 0;
};

// How one parameter of a generated kernel signature (kernels/NAME_signatures.h) is passed: a
// `const T*` (a __global const buffer) as a const Pvar<T>&, a `T*` as a Pvar<T>&, a value as
// itself.
template <class T>
struct VpArg {
  using type = const T&;
  static void set(cl::Kernel& k, cl_uint i, const T& v) { k.setArg(i, v); }
};
template <class T>
struct VpArg<const T*> {
  using type = const Pvar<T>&;
  static void set(cl::Kernel& k, cl_uint i, const Pvar<T>& p) { k.setArg(i, p.buffer()); }
};
template <class T>
struct VpArg<T*> {
  using type = Pvar<T>&;
  static void set(cl::Kernel& k, cl_uint i, Pvar<T>& p) { k.setArg(i, p.buffer()); }
};

// A kernel of a built program, bound by type: bind() takes exactly the kernel's parameters, in
// its order, each as VpArg says, so a change to the kernel's signature in the .cl file breaks
// every call site at compile time (the signature is generated from the source at build time).
// Spec is a struct of the generated header: name and signature.
template <class Spec, class Signature = typename Spec::signature>
class VpKernel;

template <class Spec, class... P>
class VpKernel<Spec, void(P...)> {
 public:
  VpKernel() = default;
  // Throws std::logic_error if the built kernel's parameter count differs from the signature's
  // (the program and the generated header come from different sources).
  explicit VpKernel(const cl::Program& program) : kernel_(program, Spec::name) {
    const cl_uint n = kernel_.getInfo<CL_KERNEL_NUM_ARGS>();
    if (n != sizeof...(P))
      throw std::logic_error(std::string("kernel ") + Spec::name + " takes " + std::to_string(n) +
                             " arguments, its generated signature " + std::to_string(sizeof...(P)));
  }
  static constexpr const char* name() { return Spec::name; }
  // Sets every argument; returns the kernel, ready to be enqueued.
  cl::Kernel& bind(typename VpArg<P>::type... args) {
    cl_uint i = 0;
    (VpArg<P>::set(kernel_, i++, args), ...);
    return kernel_;
  }

 private:
  cl::Kernel kernel_;
};

}  // namespace hs
