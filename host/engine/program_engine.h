// An Engine over one path (HostPath or ClPath): the resident complex made the path's variables
// once, and the three programs that run on it (slice, critical points, double points), each
// written once over the path. engine_serial.cpp and engine_opencl.cpp instantiate it.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "engine/critical_program.h"
#include "engine/double_point_program.h"
#include "engine/engine.h"
#include "engine/engine_internal.h"
#include "engine/live_blocks.h"
#include "engine/resident.h"
#include "engine/resident_vars.h"
#include "engine/slice_program.h"

namespace hs {

template <class Path>
class ProgramEngine final : public Engine {
 public:
  // `host` is the one host-resident complex (shared with the other path under Backend::Auto);
  // `blocks` the culling, shared likewise, or null for one of its own.
  template <class... PathArgs>
  ProgramEngine(const EngineOptions& o, std::shared_ptr<const ResidentComplex> host,
                std::shared_ptr<LiveBlocks> blocks, PathArgs&&... path_args)
      : path_(std::forward<PathArgs>(path_args)...),
        host_(std::move(host)),
        vars_(path_, *host_),
        slice_(path_, vars_, host_->num_vertices(), host_->num_tets(), hue_bits(*host_, o.hue),
               blocks ? std::move(blocks) : std::make_shared<LiveBlocks>(host_->block_box), o.vertex_owners),
        critical_(path_, vars_, *host_, o.link_capacity),
        double_points_(path_, vars_, *host_) {
    folded_hue_ = host_->non_orientable;
  }

  void slice(const Hyperplane& h, Surface& out) override {
    path_.guarded("slicing", [&] {
      path_.begin();
      traffic_ = slice_.run(h, out);
      path_.wait();
      stages_ = path_.stages();
    });
    // Every triangle names surface vertices of this slice. A complex file's owner masks decide
    // which tetrahedron makes each vertex; masks that leave a crossed edge without an owner (a
    // crafted file, never validated) would leave its triangles without it.
    const std::size_t nv = out.position.size();
    for (const std::uint32_t v : out.triangles)
      if (v >= nv) throw std::invalid_argument("the engine refuses this complex: its owner masks leave an edge without an owner");
  }
  void vertex_links(const Hyperplane& h, std::vector<std::uint32_t>& code, std::vector<float>& height) override {
    path_.guarded("reading vertex links", [&] {
      path_.begin();
      critical_.run(h, code, height);
      stages_ = path_.stages();
    });
  }
  void double_pairs(DoublePairs& out) override {
    path_.guarded("looking for double points", [&] {
      path_.begin();
      double_points_.run(out);
      stages_ = path_.stages();
    });
  }
  std::string backend() const override { return path_.backend(); }
  std::string device() const override { return path_.device(); }
  unsigned parallelism() const override { return path_.parallelism(); }

 private:
  Path path_;
  std::shared_ptr<const ResidentComplex> host_;
  const ResidentVars<Path> vars_;
  SliceProgram<Path> slice_;
  CriticalProgram<Path> critical_;
  DoublePointProgram<Path> double_points_;
};

}  // namespace hs
