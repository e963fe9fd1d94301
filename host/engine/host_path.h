// The sequential path: a program's kernels compiled as C++ (kernels/NAME_host.cpp, generated
// from the .cl file), each launch running its work-items one after another on the calling
// thread over host memory. The programs (engine/slice_program.h and the others) are written
// once over a Path; this is the Path of the baseline and of the parity tests, and the one a
// build without OpenCL (a distributed rank's host side, WebAssembly) runs.
#pragma once

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <memory>
#include <tuple>
#include <vector>

#include "engine/engine.h"
#include "engine/resident.h"
#include "engine/vp_set.h"

namespace hs {

// A parallel variable on the host: a vector of its own, or a view of one it does not own (an
// array of the resident complex, the caller's output). A view of a const vector is only ever
// passed where the kernel reads (the programs hold the resident arrays const).
template <class T>
class HostVar {
 public:
  // At least n elements of its own (a view is let go), capacity only growing as a Pvar's does.
  // They are left uninitialized, as a device buffer is: the pages a slice never writes are
  // never touched, so a reservation costs address space, not memory.
  void reserve(std::size_t n) {
    if (n > capacity_ || !own_) {
      capacity_ = std::max<std::size_t>(n + n / 2, 64);
      own_.reset(new T[capacity_]);
    }
    data_ = own_.get();
  }
  void view(const std::vector<T>& v) { data_ = const_cast<T*>(v.data()); }
  void view(const T* p) { data_ = const_cast<T*>(p); }
  void wrap(std::vector<T>& v) { data_ = v.data(); }
  T* data() const { return data_; }

 private:
  std::unique_ptr<T[]> own_;
  std::size_t capacity_ = 0;
  T* data_ = nullptr;
};

class HostPath {
 public:
  template <class T>
  using var = HostVar<T>;

  explicit HostPath(bool profile) : profile_(profile) {}

  std::string backend() const { return "serial"; }
  std::string device() const { return "host (one thread)"; }
  unsigned parallelism() const { return 1; }
  bool shares_host_memory() const { return true; }

  // The program of kernel K is part of the binary: nothing to build.
  template <class K>
  void build() {}
  // Runs work-items 0 .. set.count - 1 of K in order (launch(), engine/vp_set.h).
  template <class K, class Args>
  void run(const VpSet& set, const char* stage, const Args& a) {
    if (set.count == 0) return;
    timed(stage, [&] { std::apply([&](auto&&... x) { K::run_on_host(set.count, pass(x)...); }, a.tie()); });
  }
  // Where a program's buffers come from and its results go: here, always host memory.
  template <class T>
  void reserve(HostVar<T>& v, std::size_t n) { v.reserve(n); }
  template <class T>
  void resident(HostVar<T>& v, const std::vector<T>& data) { v.view(data); }
  template <class T>
  void resident(HostVar<T>& v, const ResidentArray<T>& data) { v.view(data.data()); }
  template <class T>
  void send(HostVar<T>& v, const std::vector<T>& data) { v.view(data); }
  template <class T>
  T read_one(const HostVar<T>& v, std::size_t i) const { return v.data()[i]; }
  template <class T>
  void output(HostVar<T>& v, std::vector<T>& dst) { v.wrap(dst); }
  template <class T>
  void deliver(HostVar<T>&, std::vector<T>&) {}
  // A step the host runs between kernels (culling), timed as the kernels are.
  template <class F>
  void on_host(const char* stage, F&& f) {
    timed(stage, f);
  }
  void begin() { stages_.clear(); }
  void wait() {}
  std::vector<StageTime> stages() const { return stages_; }
  // Runs f (a program's query); the host path has no failure of its own to translate.
  template <class F>
  void guarded(const char* /*doing*/, F&& f) { f(); }

 private:
  template <class T>
  static const T* pass(const HostVar<T>& v) { return v.data(); }
  template <class T>
  static T* pass(HostVar<T>& v) { return v.data(); }
  template <class T>
  static const T& pass(const T& value) { return value; }
  // Runs f, timed as `stage` in profile mode only (no clock read on a slice otherwise).
  template <class F>
  void timed(const char* stage, F&& f) {
    if (!profile_) return f();
    const auto t0 = std::chrono::steady_clock::now();
    f();
    stages_.push_back({stage, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count()});
  }
  bool profile_;
  std::vector<StageTime> stages_;
};

}  // namespace hs
