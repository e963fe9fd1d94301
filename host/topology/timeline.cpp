#include "topology/timeline.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <tuple>

namespace hs {

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

auto surface_key(const ComponentTopology& c) {
  return std::make_tuple(!c.manifold, !c.orientable, c.genus, c.boundary_curves, c.euler);
}

// A run of consecutive intervals [first, last] with one section.
struct Run {
  std::size_t first, last;
};

}  // namespace

bool SectionShape::same_as(const SectionShape& o) const {
  if (components.size() != o.components.size()) return false;
  for (std::size_t k = 0; k < components.size(); ++k)
    if (!components[k].same_surface(o.components[k])) return false;
  return true;
}

std::string SectionShape::describe() const {
  if (components.empty()) return "empty";
  std::string out;
  for (std::size_t k = 0; k < components.size();) {
    std::size_t j = k;
    while (j < components.size() && components[j].same_surface(components[k])) ++j;
    if (!out.empty()) out += " + ";
    if (j - k > 1) out += std::to_string(j - k) + " x ";
    out += components[k].name();
    k = j;
  }
  return out;
}

SectionShape section_shape(const Surface& s) {
  SectionShape shape;
  shape.components = analyze_components(s);
  std::stable_sort(shape.components.begin(), shape.components.end(),
                   [](const ComponentTopology& a, const ComponentTopology& b) {
                     return surface_key(a) < surface_key(b) || (surface_key(a) == surface_key(b) && a.faces > b.faces);
                   });
  for (const auto& c : shape.components) shape.euler += c.euler;
  shape.triangles = static_cast<std::int64_t>(s.num_triangles());
  return shape;
}

std::size_t Timeline::merged_at(float d) const {
  for (std::size_t k = 0; k < merged.size(); ++k)
    if (merged[k].lo < d && d <= merged[k].hi) return k;
  return merged.size();
}

namespace {

// Just inside merged interval k (k >= 1), above the change that starts it.
float just_after(const Timeline& tl, std::size_t k) {
  const MergedInterval& m = tl.merged[k];
  const double range = double(tl.critical.back().offset) - double(tl.critical.front().offset);
  const double hi = std::isfinite(m.hi) ? double(m.hi) : double(m.lo) + range;
  return static_cast<float>(double(m.lo) + std::min(0.5 * (hi - double(m.lo)), 0.01 * range));
}

}  // namespace

float Timeline::next_change(float d) const {
  for (std::size_t k = 1; k < merged.size(); ++k)
    if (just_after(*this, k) > d) return just_after(*this, k);
  return d;
}

float Timeline::previous_change(float d) const {
  for (std::size_t k = merged.size(); k-- > 1;)
    if (just_after(*this, k) < d) return just_after(*this, k);
  return d;
}

namespace {

// Events: critical points grouped by critical value; a group whose value no single-precision
// offset separates from the previous one's joins it. Returns the highest critical value of each.
std::vector<float> group_events(Timeline& tl) {
  std::vector<float> top;
  for (std::size_t k = 0; k < tl.critical.size(); ++k) {
    const float c = tl.critical[k].offset;
    const bool joins = !tl.events.empty() &&
                       (c == top.back() || !(std::nextafter(top.back(), std::numeric_limits<float>::infinity()) < c));
    if (!joins) {
      tl.events.emplace_back();
      tl.events.back().offset = c;
      top.push_back(c);
    }
    TimelineEvent& e = tl.events.back();
    e.critical.push_back(k);
    e.predicted_euler_change += tl.critical[k].euler_change;
    top.back() = c;
  }
  return top;
}

// Intervals: empty below the first event and above the last; one slice inside each other.
// Bounded: the long intervals only (their number is at most 1 / min_persistence + 1, as they do
// not overlap); the short ones lie between merged intervals and are passed through. Returns how
// many are to be sliced.
std::size_t make_intervals(Timeline& tl, const std::vector<float>& top, const TimelineOptions& options,
                           double tolerance) {
  const std::size_t m = tl.events.size();
  const float inf = std::numeric_limits<float>::infinity();
  tl.intervals.resize(m + 1);
  tl.intervals[0].lo = -inf;
  tl.intervals[0].hi = tl.events[0].offset;
  tl.intervals[m].lo = top[m - 1];
  tl.intervals[m].hi = inf;
  for (std::size_t i = 1; i < m; ++i) {
    tl.intervals[i].lo = top[i - 1];
    tl.intervals[i].hi = tl.events[i].offset;
  }
  const bool bounded = options.max_slices > 0 && m > 1 && m - 1 > options.max_slices && tolerance > 0;
  const auto interval_length = [&](std::size_t i) {
    return static_cast<double>(tl.intervals[i].hi) - static_cast<double>(tl.intervals[i].lo);
  };
  std::size_t to_slice = 0;
  for (std::size_t i = 1; i < m; ++i) {
    tl.intervals[i].sliced = !bounded || interval_length(i) >= tolerance;
    to_slice += tl.intervals[i].sliced;
  }
  return to_slice;
}

// One slice at the middle of each interval to be sliced; the others get the Euler
// characteristic the critical points predict.
void slice_intervals(Engine& engine, Timeline& tl, const TimelineOptions& options, std::size_t to_slice) {
  const std::size_t m = tl.events.size();
  const float inf = std::numeric_limits<float>::infinity();
  Surface surface;
  std::size_t done = 0;
  for (std::size_t i = 1; i < m; ++i) {
    TimelineInterval& in = tl.intervals[i];
    float p = static_cast<float>(0.5 * (static_cast<double>(in.lo) + static_cast<double>(in.hi)));
    if (!(in.lo < p && p < in.hi)) p = std::nextafter(in.lo, inf);
    in.probe = p;
    if (in.sliced) {
      Hyperplane cut = tl.plane;
      cut.offset = p;
      engine.slice(cut, surface);
      in.shape = section_shape(surface);
      if (options.progress) options.progress(++done, to_slice);
    } else {
      in.shape.euler = tl.intervals[i - 1].shape.euler + tl.events[i - 1].predicted_euler_change;
    }
  }
  tl.intervals[0].probe = tl.intervals[0].hi;
  tl.intervals[m].probe = tl.intervals[m].lo;
}

// Morse's bookkeeping, event by event where both sides were sliced, else over the events
// between two sliced intervals together.
void check_bookkeeping(Timeline& tl) {
  const std::size_t m = tl.events.size();
  for (std::size_t e = 0; e < m; ++e) {
    TimelineEvent& ev = tl.events[e];
    ev.measured_euler_change = tl.intervals[e + 1].shape.euler - tl.intervals[e].shape.euler;
    if (tl.intervals[e].sliced && tl.intervals[e + 1].sliced && ev.measured_euler_change != ev.predicted_euler_change)
      tl.disagreements.push_back("at offset " + std::to_string(ev.offset) + ": the critical points predict a change of " +
                                 std::to_string(ev.predicted_euler_change) +
                                 " in the Euler characteristic, the sections on either side differ by " +
                                 std::to_string(ev.measured_euler_change));
  }
  for (std::size_t a = 0, b = 1; b <= m; ++b) {
    if (!tl.intervals[b].sliced) continue;
    if (b > a + 1) {
      std::int64_t predicted = 0;
      for (std::size_t e = a; e < b; ++e) predicted += tl.events[e].predicted_euler_change;
      const std::int64_t measured = tl.intervals[b].shape.euler - tl.intervals[a].shape.euler;
      if (measured != predicted)
        tl.disagreements.push_back("between offsets " + std::to_string(tl.events[a].offset) + " and " +
                                   std::to_string(tl.events[b - 1].offset) + ": the critical points predict a change of " +
                                   std::to_string(predicted) + " in the Euler characteristic, the sections differ by " +
                                   std::to_string(measured));
    }
    a = b;
  }
}

// Merge: runs of equal intervals (the sliced ones; an unsliced one is passed through); the long
// runs are what one sees, the short ones between two long runs a transition; two long runs
// with the same section and only a transition between are one (the transition cancels).
void merge_intervals(Timeline& tl, double tolerance) {
  const std::size_t m = tl.events.size();
  std::vector<Run> runs;
  for (std::size_t i = 0; i <= m; ++i) {
    if (!tl.intervals[i].sliced) continue;
    if (!runs.empty() && tl.intervals[runs.back().first].shape.same_as(tl.intervals[i].shape)) {
      for (std::size_t e = runs.back().last; e < i; ++e) tl.events[e].role = TimelineEvent::Role::Cancelled;
      runs.back().last = i;
    } else {
      runs.push_back({i, i});
    }
  }
  const auto length = [&](const Run& r) {
    return static_cast<double>(tl.intervals[r.last].hi) - static_cast<double>(tl.intervals[r.first].lo);
  };
  std::vector<Run> kept;  // long runs, merged
  for (const Run& r : runs) {
    if (!(length(r) >= tolerance) && r.first != 0 && r.last != m) continue;  // short: a transition
    if (!kept.empty() && tl.intervals[kept.back().first].shape.same_as(tl.intervals[r.first].shape)) {
      for (std::size_t e = kept.back().last; e < r.first; ++e) tl.events[e].role = TimelineEvent::Role::Cancelled;
      kept.back().last = r.last;
    } else {
      kept.push_back(r);
    }
  }
  for (std::size_t k = 0; k < kept.size(); ++k) {
    const Run& r = kept[k];
    MergedInterval mi;
    mi.first = r.first;
    mi.last = r.last;
    mi.lo = tl.intervals[r.first].lo;
    mi.hi = tl.intervals[r.last].hi;
    mi.shape = tl.intervals[r.first].shape;
    mi.first_event = r.last;
    mi.last_event = k + 1 < kept.size() ? kept[k + 1].first - 1 : r.last;
    if (k + 1 < kept.size() && mi.last_event > mi.first_event)
      for (std::size_t e = mi.first_event; e <= mi.last_event; ++e)
        if (tl.events[e].role == TimelineEvent::Role::Essential) tl.events[e].role = TimelineEvent::Role::Transition;
    tl.merged.push_back(mi);
  }
}

}  // namespace

Timeline compute_timeline(Engine& engine, const Hyperplane& h, const TimelineOptions& options) {
  const auto start = Clock::now();
  Timeline tl;
  tl.plane = h;
  tl.plane.offset = 0.0f;
  tl.critical = find_critical_points(engine, tl.plane);
  // The path and device of the critical points, the timeline's whole-complex query (an Auto
  // engine slices its small sections elsewhere afterwards): named together.
  tl.backend = engine.backend();
  tl.device = engine.device();
  tl.critical_ms = ms_since(start);
  if (tl.critical.empty()) throw std::invalid_argument("the complex has no critical point: it has no tetrahedra");
  const std::vector<float> top = group_events(tl);
  const double range = static_cast<double>(top.back()) - static_cast<double>(tl.events.front().offset);
  const double tolerance = options.min_persistence * range;
  const std::size_t to_slice = make_intervals(tl, top, options, tolerance);
  const auto slicing = Clock::now();
  slice_intervals(engine, tl, options, to_slice);
  tl.slices_ms = ms_since(slicing);
  check_bookkeeping(tl);
  merge_intervals(tl, tolerance);
  tl.total_ms = ms_since(start);
  return tl;
}

}  // namespace hs
