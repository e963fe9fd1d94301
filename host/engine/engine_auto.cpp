// Backend::Auto: both paths over one resident complex, each slice on the one that is faster at
// its size (engine_internal.h, kAutoSerialBelow): small sections on the sequential path, where
// the OpenCL path's fixed cost would dominate, large ones on the OpenCL path. The two give the
// same triangles in the same order, so which one ran changes only the time; backend() names it.
// Whole-complex queries (vertex links, double points) run on the OpenCL path. Without an
// OpenCL device every slice runs on the sequential path (EngineOptions::notice says so); any
// other OpenCL failure is an error.
#include <chrono>
#include <iostream>
#include <memory>
#include <stdexcept>

#include "cl/runtime.h"

#include "engine/engine.h"
#include "engine/engine_internal.h"
#include "engine/resident.h"

namespace hs {

namespace {

class AutoEngine final : public Engine {
 public:
  AutoEngine(const EngineOptions& o, std::shared_ptr<const ResidentComplex> r) : o_(o), r_(std::move(r)) {
    // One host-resident complex and one culling for both paths: the slice's own find is
    // answered from the one just made.
    blocks_ = std::make_shared<LiveBlocks>(r_->block_box);
    serial_ = make_serial_engine(o_, r_, blocks_);
    folded_hue_ = serial_->folded_hue();
    // A device the user named is checked now (one that does not exist is an error at once).
    if (o_.auto_opencl_after_ms <= 0 || o_.device >= 0) start_opencl();
    last_ = opencl_ ? opencl_.get() : serial_.get();
  }

  void slice(const Hyperplane& h, Surface& out) override {
    const std::size_t live_tets = blocks_->look_ahead(to_plane(h)).size() * std::size_t{kScanBlock};
    const bool large = live_tets >= kAutoSerialBelow;
    // Rent before buying: large slices run sequentially until they have cost what starting
    // PoCL costs, then the OpenCL path starts and takes them.
    if (large && !opencl_ && large_serial_ms_ >= o_.auto_opencl_after_ms) start_opencl();
    last_ = (large && opencl_) ? opencl_.get() : serial_.get();
    const auto t0 = std::chrono::steady_clock::now();
    last_->slice(h, out);
    if (large && last_ == serial_.get())
      large_serial_ms_ += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    stages_ = last_->last_stages();
    traffic_ = last_->last_traffic();
  }

  void vertex_links(const Hyperplane& h, std::vector<std::uint32_t>& code, std::vector<float>& height) override {
    whole()->vertex_links(h, code, height);
    stages_ = whole()->last_stages();
  }

  void double_pairs(DoublePairs& out) override {
    whole()->double_pairs(out);
    stages_ = whole()->last_stages();
  }

  // The path of the last slice ("opencl" or "serial"): what ran.
  std::string backend() const override { return last_->backend(); }
  std::string device() const override { return last_->device(); }
  unsigned parallelism() const override { return last_->parallelism(); }

 private:
  // The OpenCL path, once. No device at all: the sequential path alone, and said. A device
  // that was asked for and does not exist, or a program that does not build, is an error (it
  // propagates).
  void start_opencl() {
    if (opencl_ || no_device_) return;
    try {
      opencl_ = make_opencl_engine(o_, r_, blocks_);
    } catch (const NoOpenClDevice& e) {
      no_device_ = true;
      const std::string why = std::string(e.what()) + "; --backend auto runs on the sequential path";
      if (o_.notice) o_.notice(why);
      else std::cerr << "hyperslice: " << why << "\n";
    }
  }
  Engine* whole() {
    start_opencl();
    return opencl_ ? opencl_.get() : serial_.get();
  }
  EngineOptions o_;
  std::shared_ptr<const ResidentComplex> r_;
  std::unique_ptr<Engine> opencl_, serial_;
  std::shared_ptr<LiveBlocks> blocks_;
  Engine* last_ = nullptr;
  double large_serial_ms_ = 0.0;
  bool no_device_ = false;
};

}  // namespace

std::unique_ptr<Engine> make_auto_engine(const EngineOptions& o, std::shared_ptr<const ResidentComplex> r) {
  return std::make_unique<AutoEngine>(o, std::move(r));
}

}  // namespace hs
