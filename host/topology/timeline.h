// The topology timeline of a sweep (docs/DESIGN.md, "The topology timeline"): for one normal
// n, every offset at which the section n.x = d changes its topology, what happens there, and
// the topology of the section between. Morse theory puts the changes at the critical values
// of the height n.x, found vertex by vertex (engine/critical.h); one slice inside each
// interval between consecutive critical values gives the section there.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "engine/critical.h"
#include "engine/engine.h"
#include "engine/hyperplane.h"
#include "engine/surface.h"

namespace hs {

// The section on one interval: its components (in a canonical order: by name, then size) and
// their sum.
struct SectionShape {
  std::vector<ComponentTopology> components;
  std::int64_t euler = 0;
  std::int64_t triangles = 0;
  // Same surfaces, component by component (sizes aside).
  bool same_as(const SectionShape& o) const;
  // "2 x torus + sphere", or "empty".
  std::string describe() const;
};

// The critical points at one critical value (several where heights coincide to the bit, or
// lie so close that no single-precision offset separates them).
struct TimelineEvent {
  float offset = 0.0f;
  std::vector<std::size_t> critical;  // indices into Timeline::critical
  std::int64_t predicted_euler_change = 0;  // the sum of the critical points' euler_change
  std::int64_t measured_euler_change = 0;   // the section above less the section below
  // Essential: the one event between two merged intervals. Transition: one of several between
  // two merged intervals with different sections (a smooth critical point the mesh splits
  // into several close PL ones). Cancelled: between two intervals with the same section (a
  // cancelling pair: a saddle and an extremum, or a handle that comes and goes).
  enum class Role { Essential, Transition, Cancelled };
  Role role = Role::Essential;
};

// Between events e-1 and e (interval 0 lies below every vertex, the last above): empty there.
struct TimelineInterval {
  float lo = 0.0f, hi = 0.0f;  // -inf and +inf at the two ends
  float probe = 0.0f;          // the offset sliced (strictly inside); unused at the two ends
  // Whether the interval was sliced: every one, unless the events outnumber
  // TimelineOptions::max_slices; then only those at least min_persistence long (an unsliced
  // one is short, passed through on the way between two merged intervals). An unsliced
  // interval's shape has its Euler characteristic (the sum of the critical points' changes
  // below it) and no components.
  bool sliced = true;
  SectionShape shape;
};

// What the user sees along the sweep: the intervals at least min_persistence long, those with
// the same section merged when only short intervals lie between. Between two merged intervals
// lie the events first_event .. last_event (several when short intervals lie between).
struct MergedInterval {
  float lo = 0.0f, hi = 0.0f;
  std::size_t first = 0, last = 0;  // the intervals it spans
  SectionShape shape;
  // The events up to the next merged interval (none after the last).
  std::size_t first_event = 0, last_event = 0;
};

struct Timeline {
  Hyperplane plane;  // its normal; offset 0
  std::string backend, device;  // of the critical points (the whole-complex query)
  std::vector<CriticalPoint> critical;  // increasing (offset, vertex)
  std::vector<TimelineEvent> events;
  std::vector<TimelineInterval> intervals;  // events.size() + 1
  std::vector<MergedInterval> merged;
  // Where Morse's bookkeeping fails (predicted and measured changes differ), one line each:
  // only a non-generic or non-manifold input should cause it.
  std::vector<std::string> disagreements;
  double critical_ms = 0.0, slices_ms = 0.0, total_ms = 0.0;

  // The merged interval that holds offset d, or merged.size() when d lies among the events
  // between two. A slice at a critical value shows the section below it (a vertex on H counts
  // as above), so merged interval k holds (lo, hi].
  std::size_t merged_at(float d) const;
  // The offset just after the next change of section above d (below d for previous_change):
  // inside the merged interval that follows the change, a hundredth of the height range in
  // (or half-way, if it is shorter). d itself when there is none.
  float next_change(float d) const;
  float previous_change(float d) const;
};

struct TimelineOptions {
  // Intervals shorter than this fraction of the height range are passed through on the way
  // from one merged interval to the next (at the mesh's resolution a smooth critical point
  // often splits into several PL ones a few tetrahedra apart). 0 keeps every interval.
  double min_persistence = 0.01;
  // The most slices a timeline takes: when the intervals between events outnumber it (a
  // complex with noisy heights has thousands of critical points), only the intervals at least
  // min_persistence long are sliced, at most 1 / min_persistence + 1 of them. 0: no bound.
  std::size_t max_slices = 1000;
  // Called after each slice with (done, total).
  std::function<void(std::size_t, std::size_t)> progress;
};

// The timeline of h.normal (h.offset is ignored). Throws std::invalid_argument for a complex
// without tetrahedra, and whatever the engine throws.
Timeline compute_timeline(Engine& engine, const Hyperplane& h, const TimelineOptions& options = {});

// The section of a slice as the timeline reports it.
SectionShape section_shape(const Surface& s);

}  // namespace hs
