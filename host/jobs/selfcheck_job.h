// `hyperslice selfcheck` as a library call: whether a complex file's image crosses itself, its
// double-point surface, written where asked.
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "engine/engine.h"
#include "topology/selfcheck.h"

namespace hs {

struct SelfCheckJob {
  std::string file, output;  // output: the double-point surface (.vtp, .ply or .obj), or none
  EngineOptions engine;
  double max_pairs = kSelfCheckMaxPairs;
  // Told the estimated candidate pairs before the search.
  std::function<void(double candidate_pairs)> estimate;
};

struct SelfCheckResult {
  std::string file, output, device;
  SelfCheck check;
};

// Checks the output, loads and validates the complex, refuses one whose estimated candidate
// pairs exceed max_pairs, runs the self-check and writes the surface. Throws ArgumentError for
// max_pairs < 1 or too many pairs, FileError for a file that cannot be read or written.
SelfCheckResult run_selfcheck_job(const SelfCheckJob& job);

// The selfcheck command's --json object and text.
nlohmann::ordered_json to_json(const SelfCheckResult& r);
std::string describe(const SelfCheckResult& r);

}  // namespace hs
