// The OpenCL path: the Connection Machine emulated. A program's kernels (kernels/NAME.cl) are
// built for one device of one runtime; each launch binds the kernel's arguments by name (the
// generated args<Pvar> of kernels/NAME_signatures.h, in the kernel's order) and enqueues it
// over its virtual-processor set; nothing waits until wait(). The programs
// (engine/slice_program.h and the others) are written once over a Path; this is one.
#pragma once

#include <chrono>
#include <cstddef>
#include <map>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "cl/runtime.h"
#include "engine/engine.h"
#include "engine/resident.h"
#include "engine/vp.h"
#include "engine/vp_set.h"

namespace hs {

class ClPath {
 public:
  template <class T>
  using var = Pvar<T>;

  // Throws NoOpenClDevice without any device, std::runtime_error for a device index that does
  // not exist (cl/runtime.h). zero_copy: on a device that shares the host's memory (a CPU
  // device) the resident arrays and the results are the host's own memory
  // (CL_MEM_USE_HOST_PTR), no copy either way.
  ClPath(int device, bool profile, bool zero_copy);

  std::string backend() const { return "opencl"; }
  std::string device() const { return rt_.description(); }
  unsigned parallelism() const;
  bool shares_host_memory() const { return zero_copy_; }

  // Builds the program of kernel K once (K::program); a program that does not build throws
  // std::runtime_error with the build log's first error.
  template <class K>
  void build() {
    program(K::program, K::program_source());
  }
  // Enqueues K over `set` (launch(), engine/vp_set.h), building its program on first use.
  template <class K, class Args>
  void run(const VpSet& set, const char* stage, const Args& a) {
    if (set.count == 0) return;
    cl::Kernel& k = kernel(K::name, K::program, K::program_source(), std::tuple_size_v<decltype(a.tie())>);
    cl_uint i = 0;
    std::apply([&](auto&&... x) { (bind(k, i++, x), ...); }, a.tie());
    enqueue(k, set, stage);
  }
  template <class T>
  void reserve(Pvar<T>& v, std::size_t n) { v.reserve(rt_.context(), n); }
  // An array the kernels read and the host keeps for as long as v is used.
  template <class T>
  void resident(Pvar<T>& v, const std::vector<T>& data) {
    if (zero_copy_) v.wrap_read_only(rt_.context(), data.data(), data.size());
    else v.upload(rt_.context(), data.data(), data.size());
  }
  template <class T>
  void resident(Pvar<T>& v, const ResidentArray<T>& data) {
    if (zero_copy_) v.wrap_read_only(rt_.context(), data.data(), data.size());
    else v.upload(rt_.context(), data.data(), data.size());
  }
  // A few words for the next kernels (v reserved for them; data alive until wait()).
  template <class T>
  void send(Pvar<T>& v, const std::vector<T>& data) {
    if (!data.empty())
      rt_.queue().enqueueWriteBuffer(v.buffer(), CL_FALSE, 0, sizeof(T) * data.size(), data.data());
  }
  // Element i of v, waiting for the kernels before it.
  template <class T>
  T read_one(const Pvar<T>& v, std::size_t i) {
    T x;
    rt_.queue().enqueueReadBuffer(v.buffer(), CL_TRUE, sizeof(T) * i, sizeof(T), &x);
    return x;
  }
  // v becomes where the kernels write the result dst (already sized): dst itself with zero
  // copy, else a device buffer that deliver() reads back.
  template <class T>
  void output(Pvar<T>& v, std::vector<T>& dst) {
    if (zero_copy_) v.wrap(rt_.context(), dst.data(), dst.size());
    else v.reserve(rt_.context(), dst.size());
  }
  // The result in v to dst, by wait(): read back, or with zero copy mapped (so the host sees
  // what the kernels wrote) and unmapped again.
  template <class T>
  void deliver(Pvar<T>& v, std::vector<T>& dst) {
    if (dst.empty()) return;
    cl::Event* ev = profile_ ? &events_.emplace_back("readback", cl::Event()).second : nullptr;
    if (zero_copy_) {
      void* p = rt_.queue().enqueueMapBuffer(v.buffer(), CL_FALSE, CL_MAP_READ, 0, dst.size() * sizeof(T), nullptr, ev);
      rt_.queue().enqueueUnmapMemObject(v.buffer(), p);
    } else {
      rt_.queue().enqueueReadBuffer(v.buffer(), CL_FALSE, 0, dst.size() * sizeof(T), dst.data(), nullptr, ev);
    }
  }
  // A step the host runs between kernels (culling), timed on the host.
  template <class F>
  void on_host(const char* stage, F&& f);
  void begin();
  void wait();
  // The stages since begin(): host steps, then each kernel and read-back by its events.
  std::vector<StageTime> stages() const;
  // Runs f; an OpenCL error becomes std::runtime_error naming what was done and the device.
  template <class F>
  void guarded(const char* doing, F&& f) {
    try {
      f();
    } catch (const cl::Error& e) {
      fail(e, doing);
    }
  }

 private:
  const cl::Program& program(const char* file, const char* source);
  cl::Kernel& kernel(const char* name, const char* file, const char* source, std::size_t params);
  void enqueue(cl::Kernel& k, const VpSet& set, const char* stage);
  [[noreturn]] void fail(const cl::Error& e, const char* doing) const;
  template <class T>
  static void bind(cl::Kernel& k, cl_uint i, const Pvar<T>& v) { k.setArg(i, v.buffer()); }
  template <class T>
  static void bind(cl::Kernel& k, cl_uint i, const T& value) { k.setArg(i, value); }

  ClRuntime rt_;
  bool profile_, zero_copy_;
  std::map<std::string, cl::Program> programs_;
  std::map<std::string, cl::Kernel> kernels_;
  std::vector<StageTime> host_stages_;
  std::vector<std::pair<std::string, cl::Event>> events_;
};

template <class F>
void ClPath::on_host(const char* stage, F&& f) {
  if (!profile_) return f();
  const auto t0 = std::chrono::steady_clock::now();
  f();
  host_stages_.push_back({stage, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count()});
}

}  // namespace hs
