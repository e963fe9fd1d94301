// The paper's Plates 1-8 (Laszlo 1990, Section 6): torus3 (a = 4, b = 2) meshed at the
// paper's size, cut at w0 = 0.1 .. 6.6, rendered, and tabulated beside the paper's figures.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/engine.h"
#include "render/renderer.h"

namespace hs {

struct PlatesOptions {
  // folder: torus3.hsc, plate_1..8.png, plates.png, timeline.png, plates.md, plates.json
  std::string output = "plates";
  int width = 960, height = 720;
  std::int64_t sites = 6500;
  std::uint64_t seed = 1;
  Backend backend = Backend::Auto;
  std::optional<CameraView> camera;  // unset: framed on all eight sections
  std::function<void(const std::string&)> progress;
};

struct PlateRow {
  int plate = 0;
  double offset = 0, ms = 0;  // ms: median of five slices
  std::int64_t active = 0, triangles = 0, euler = 0, components = 0;
  // Where the plate lies on the topology timeline along w (topology/timeline.h): the merged
  // interval's section and ends, "(lo, hi]".
  std::string section, interval;
};

struct PlatesResult {
  std::vector<PlateRow> rows;
  std::string markdown;          // the table, as written to plates.md
  nlohmann::ordered_json json;   // as written to plates.json
  std::string folder;            // the output folder, ending in '/'
};

// The offsets of the eight plates: w0 = 0.1 + 6.5 k / 7.
std::vector<double> plate_offsets();

// Meshes, slices, renders and writes everything into o.output. Throws FileError and what the
// mesher, the engine and the renderer throw.
PlatesResult run_plates(const PlatesOptions& o);

}  // namespace hs
