// `hyperslice timeline` as a library call: the critical points of n.x on a complex file, the
// events they make and the merged timeline of sections between them.
#pragma once

#include <glm/vec4.hpp>
#include <nlohmann/json.hpp>
#include <string>

#include "engine/engine.h"
#include "topology/timeline.h"

namespace hs {

struct TimelineJob {
  std::string file;
  glm::dvec4 normal{0, 0, 0, 1};
  std::string normal_text = "0,0,0,1";
  EngineOptions engine;
  TimelineOptions options;  // min_persistence in [0, 1), max_slices, progress
};

struct TimelineReport {
  std::string file, normal_text, device;
  glm::dvec4 normal{0, 0, 0, 1};  // as given
  Timeline timeline;
  double min_persistence = 0.0;
  // A graph complex swept along w: the timeline of its field's isosurfaces (values f = d / K).
  bool isosurface = false;
  std::string field;
  double field_scale = 1.0;
  // An offset as the report shows it: the field's value for an isosurface, else the offset.
  double value(double offset) const { return isosurface ? offset / field_scale : offset; }
};

// Loads and validates the complex and computes its timeline. Throws ArgumentError for a
// min_persistence outside [0, 1) or a bad normal, FileError for a file that cannot be read or
// holds no tetrahedra, and whatever the engine throws.
TimelineReport run_timeline_job(const TimelineJob& job);

// The report of a timeline computed for `job` (by run_timeline_job, or on an engine of the
// caller's: the distributed one, the share page's) of a complex with that field (empty: none).
TimelineReport timeline_report(const TimelineJob& job, Timeline timeline, const std::string& field_name,
                               double field_scale);

// The timeline command's --json object, and its text.
nlohmann::ordered_json to_json(const TimelineReport& r);
std::string describe(const TimelineReport& r);

}  // namespace hs
