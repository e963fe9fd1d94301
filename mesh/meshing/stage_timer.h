// Stage bookkeeping shared by the meshing and import pipelines: timing into the report, a
// progress line per stage, and the common last stages (vertex 4-normals, validation).
#pragma once

#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "files/progress_ticker.h"
#include "meshing/mesher.h"

namespace hs::detail {

class StageTimer {
 public:
  StageTimer(std::vector<MeshStage>* stages, const ProgressFn& p) : stages_(stages), progress_(p) {}
  StageTimer(MeshReport* r, const ProgressFn& p) : StageTimer(r ? &r->stages : nullptr, p) {}
  void start(const std::string& name, const std::string& detail = "") {
    stop();
    name_ = name;
    t0_ = std::chrono::steady_clock::now();
    if (progress_) progress_(detail.empty() ? name : name + ": " + detail);
  }
  void stop() {
    if (name_.empty()) return;
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
    if (stages_) stages_->push_back({name_, s});
    name_.clear();
  }
  ~StageTimer() { stop(); }

 private:
  std::vector<MeshStage>* stages_;
  ProgressFn progress_;
  std::string name_;
  std::chrono::steady_clock::time_point t0_;
};

// Vertex 4-normals, then the full validation; returns the topology (also into the report).
// Throws std::runtime_error when the complex is invalid (a bug of the pipeline, or too coarse
// a mesh).
Topology finish_complex(TetComplex& c, StageTimer& timer, MeshReport* report);

}  // namespace hs::detail
