#include "jobs/timeline_job.h"

#include <cmath>
#include <iomanip>
#include <map>
#include <memory>
#include <sstream>

#include "complex/complex_file.h"
#include "complex/trusted_file.h"
#include "files/error.h"

namespace hs {

namespace {

std::string number(double x) {
  if (std::isinf(x)) return x < 0 ? "-inf" : "+inf";
  std::ostringstream s;
  s << std::setprecision(6) << x;
  return s.str();
}

nlohmann::ordered_json json_number(double x) {
  if (!std::isfinite(x)) return nullptr;
  return x;
}

const char* role_name(TimelineEvent::Role r) {
  return r == TimelineEvent::Role::Essential    ? "essential"
         : r == TimelineEvent::Role::Transition ? "transition"
                                                : "cancelled";
}

// "index 1 x2, index 2" for the critical points of events first .. last.
std::string event_indices(const Timeline& tl, std::size_t first, std::size_t last) {
  std::map<int, int> count;
  for (std::size_t e = first; e <= last; ++e)
    for (const std::size_t k : tl.events[e].critical)
      count[tl.critical[k].index] += std::max(1, tl.critical[k].multiplicity);
  std::string out;
  for (const auto& [index, n] : count) {
    if (!out.empty()) out += ", ";
    out += index < 0 ? std::string("degenerate") : "index " + std::to_string(index);
    if (n > 1) out += " x" + std::to_string(n);
  }
  return out;
}

// What happens after merged interval k: "index 1" or, through a transition, "index 1 x3,
// index 2 x2 in [a, b]".
template <class Value>
std::string then_text(const Timeline& tl, std::size_t k, const Value& value) {
  const MergedInterval& m = tl.merged[k];
  std::string out = event_indices(tl, m.first_event, m.last_event);
  if (m.last_event > m.first_event)
    out += " in [" + number(value(tl.events[m.first_event].offset)) + ", " +
           number(value(tl.events[m.last_event].offset)) + "]";
  return out;
}

nlohmann::ordered_json shape_json(const SectionShape& s) {
  nlohmann::ordered_json j;
  j["components"] = s.components.size();
  j["euler"] = s.euler;
  j["triangles"] = s.triangles;
  j["section"] = s.describe();
  nlohmann::ordered_json parts = nlohmann::ordered_json::array();
  for (const auto& c : s.components)
    parts.push_back({{"surface", c.name()},
                     {"orientable", c.orientable},
                     {"genus", c.genus},
                     {"boundary_curves", c.boundary_curves},
                     {"euler", c.euler},
                     {"manifold", c.manifold}});
  j["surfaces"] = parts;
  return j;
}

struct EventCounts {
  std::size_t essential = 0, transition = 0, cancelled = 0, cancelled_points = 0;
};
EventCounts count_events(const Timeline& tl) {
  EventCounts n;
  for (const auto& e : tl.events) {
    n.essential += e.role == TimelineEvent::Role::Essential;
    n.transition += e.role == TimelineEvent::Role::Transition;
    if (e.role == TimelineEvent::Role::Cancelled) {
      ++n.cancelled;
      n.cancelled_points += e.critical.size();
    }
  }
  return n;
}

nlohmann::ordered_json events_json(const Timeline& tl) {
  nlohmann::ordered_json events = nlohmann::ordered_json::array();
  for (std::size_t index = 0; index < tl.events.size(); ++index) {
    const TimelineEvent& e = tl.events[index];
    std::vector<std::int32_t> vertices;
    for (const std::size_t k : e.critical) vertices.push_back(tl.critical[k].vertex);
    events.push_back({{"offset", e.offset},
                      {"vertices", vertices},
                      {"what", event_indices(tl, index, index)},
                      {"predicted_euler_change", e.predicted_euler_change},
                      {"measured_euler_change", e.measured_euler_change},
                      {"role", role_name(e.role)}});
  }
  return events;
}

nlohmann::ordered_json merged_json(const TimelineReport& r) {
  const Timeline& tl = r.timeline;
  const auto value = [&](double d) { return r.value(d); };
  nlohmann::ordered_json merged = nlohmann::ordered_json::array();
  for (std::size_t k = 0; k < tl.merged.size(); ++k) {
    const MergedInterval& m = tl.merged[k];
    nlohmann::ordered_json mj;
    mj["lo"] = json_number(m.lo);
    mj["hi"] = json_number(m.hi);
    if (r.isosurface) {
      mj["field_lo"] = json_number(value(m.lo));
      mj["field_hi"] = json_number(value(m.hi));
    }
    mj.update(shape_json(m.shape));
    if (k + 1 < tl.merged.size())
      mj["then"] = {{"what", then_text(tl, k, value)},
                    {"from", tl.events[m.first_event].offset},
                    {"to", tl.events[m.last_event].offset},
                    {"events", m.last_event - m.first_event + 1}};
    merged.push_back(mj);
  }
  return merged;
}

}  // namespace

TimelineReport run_timeline_job(const TimelineJob& job) {
  if (!(job.options.min_persistence >= 0.0 && job.options.min_persistence < 1.0))
    throw ArgumentError("--min-persistence must be in [0, 1)");
  const Hyperplane h = Hyperplane::make(job.normal, 0.0);
  // The file's arrays go to the engine as they lie: no TetComplex is made.
  const TrustedFile trusted = open_valid_complex(job.file, ComplexFile::Arrays::Engine);
  const ComplexFile& c = trusted.file;
  if (c.num_tets() == 0) throw FileError(job.file, "the complex has no tetrahedra");
  std::unique_ptr<Engine> engine = make_engine(c, job.engine);
  return timeline_report(job, compute_timeline(*engine, h, job.options), c.field_name(), c.field_scale());
}

TimelineReport timeline_report(const TimelineJob& job, Timeline timeline, const std::string& field_name,
                               double field_scale) {
  TimelineReport r;
  r.timeline = std::move(timeline);
  r.file = job.file;
  r.normal_text = job.normal_text;
  r.normal = job.normal;
  r.device = r.timeline.device;
  r.min_persistence = job.options.min_persistence;
  r.isosurface = !field_name.empty() && r.timeline.plane.normal == glm::vec4(0, 0, 0, 1);
  r.field = field_name;
  r.field_scale = field_scale;
  return r;
}

nlohmann::ordered_json to_json(const TimelineReport& r) {
  const Timeline& tl = r.timeline;
  nlohmann::ordered_json j;
  j["file"] = r.file;
  // The normal as given (as slice --json has it), and the unit normal the offsets are for.
  j["normal"] = {r.normal.x, r.normal.y, r.normal.z, r.normal.w};
  const glm::vec4 n = tl.plane.normal;
  j["unit_normal"] = {n.x, n.y, n.z, n.w};
  if (r.isosurface) j["field"] = {{"name", r.field}, {"scale", r.field_scale}};
  j["backend"] = tl.backend;
  j["device"] = r.device;
  nlohmann::ordered_json crit = nlohmann::ordered_json::array();
  for (const auto& p : tl.critical)
    crit.push_back({{"vertex", p.vertex},
                    {"offset", p.offset},
                    {"index", p.index},
                    {"multiplicity", p.multiplicity},
                    {"boundary", p.boundary},
                    {"lower_betti", p.lower_betti},
                    {"euler_change", p.euler_change}});
  j["critical"] = crit;
  j["events"] = events_json(tl);
  j["timeline"] = merged_json(r);
  j["bookkeeping"] = {{"holds", tl.disagreements.empty()}, {"disagreements", tl.disagreements}};
  j["stages_ms"] = {{"critical_points", tl.critical_ms}, {"slices", tl.slices_ms}, {"total", tl.total_ms}};
  return j;
}

std::string describe(const TimelineReport& r) {
  const Timeline& tl = r.timeline;
  const auto value = [&](double d) { return r.value(d); };
  const std::string quantity = r.isosurface ? r.field : "offset";
  std::ostringstream o;
  std::size_t sliced = 0;
  for (std::size_t i = 1; i + 1 < tl.intervals.size(); ++i) sliced += tl.intervals[i].sliced;
  o << "timeline of " << r.file << " along n = (" << r.normal_text << "), " << tl.backend << ": " << tl.critical.size()
    << " critical points (" << number(tl.critical_ms) << " ms), " << tl.events.size() << " events; " << sliced
    << " slices (" << number(tl.slices_ms) << " ms)"
    << (sliced + 2 < tl.intervals.size()
            ? " of the intervals at least --min-persistence long (more events than --max-slices)"
            : "")
    << "\n";
  o << "  " << std::left << std::setw(26) << (quantity + " interval") << std::setw(7) << "parts" << std::setw(7)
    << "Euler" << std::setw(34) << "section"
    << "then\n";
  for (std::size_t k = 0; k < tl.merged.size(); ++k) {
    const MergedInterval& m = tl.merged[k];
    const std::string interval =
        "(" + number(value(m.lo)) + ", " + number(value(m.hi)) + (k + 1 < tl.merged.size() ? "]" : ")");
    o << "  " << std::setw(26) << interval << std::setw(7) << m.shape.components.size() << std::setw(7) << m.shape.euler
      << std::setw(34) << m.shape.describe();
    if (k + 1 < tl.merged.size()) o << then_text(tl, k, value);
    o << "\n";
  }
  o << std::right;
  const EventCounts n = count_events(tl);
  o << "  events: " << n.essential << " essential, " << n.transition << " in transitions, " << n.cancelled
    << " cancelled (" << n.cancelled_points << " critical points in cancelling pairs); intervals under "
    << r.min_persistence << " of the range are passed through (--min-persistence)\n";
  if (tl.disagreements.empty()) {
    o << "  Morse's bookkeeping holds at every event\n";
  } else {
    for (const auto& d : tl.disagreements) o << "  warning: " << d << "\n";
  }
  return o.str();
}

}  // namespace hs
