// hyperslice timeline: where the section of a sweep changes its topology, and into what.
#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "cli/options.h"
#include "complex/complex_file.h"
#include "engine/engine.h"
#include "topology/timeline.h"
#ifdef HS_WITH_GRAPHICS
#include "plot/timeline_plot.h"
#endif

namespace hs::cli {

namespace {

struct TimelineArgs {
  std::string file, output, normal = "0,0,0,1";
  EngineOptions engine;
  double min_persistence = TimelineOptions{}.min_persistence;
  std::size_t max_slices = TimelineOptions{}.max_slices;
  bool json = false;
};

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
  return r == TimelineEvent::Role::Essential ? "essential" : r == TimelineEvent::Role::Transition ? "transition" : "cancelled";
}

// "index 1 x2, index 2" for the critical points of events first .. last.
std::string event_indices(const Timeline& tl, std::size_t first, std::size_t last) {
  std::map<int, int> count;
  for (std::size_t e = first; e <= last; ++e)
    for (const std::size_t k : tl.events[e].critical) count[tl.critical[k].index] += std::max(1, tl.critical[k].multiplicity);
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
    out += " in [" + number(value(tl.events[m.first_event].offset)) + ", " + number(value(tl.events[m.last_event].offset)) + "]";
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
    parts.push_back({{"surface", c.name()}, {"orientable", c.orientable}, {"genus", c.genus},
                     {"boundary_curves", c.boundary_curves}, {"euler", c.euler}, {"manifold", c.manifold}});
  j["surfaces"] = parts;
  return j;
}

void run_timeline(const TimelineArgs& a) {
  if (a.file.empty()) throw std::invalid_argument("timeline: a complex FILE is required");
  if (!(a.min_persistence >= 0.0 && a.min_persistence < 1.0))
    throw std::invalid_argument("--min-persistence must be in [0, 1)");
  const Hyperplane h = Hyperplane::make(parse_normal(a.normal), 0.0);
  if (!a.output.empty()) {
#ifdef HS_WITH_GRAPHICS
    check_timeline_plot_path(a.output);
#else
    throw std::invalid_argument("-o: this build has no graphics (configure with -DHS_WITH_GRAPHICS=ON for pictures)");
#endif
  }
  const TetComplex c = load_valid_complex(a.file);
  if (c.num_tets() == 0) throw std::invalid_argument(a.file + ": the complex has no tetrahedra");
  std::unique_ptr<Engine> engine = make_engine(c, a.engine);
  TimelineOptions options;
  options.min_persistence = a.min_persistence;
  options.max_slices = a.max_slices;
  // Progress only for a long run: after two seconds, a line per tenth.
  const auto begun = std::chrono::steady_clock::now();
  std::size_t shown = 0;
  options.progress = [&](std::size_t done, std::size_t total) {
    if (std::chrono::steady_clock::now() - begun < std::chrono::seconds(2) || 10 * done < shown * total) return;
    progress_line("timeline", "sliced " + std::to_string(done) + " of " + std::to_string(total) + " intervals");
    shown = 10 * done / total + 1;
  };
  const Timeline tl = compute_timeline(*engine, h, options);
  const bool isosurface = c.is_graph() && h.normal == glm::vec4(0, 0, 0, 1);
  const auto value = [&](double d) { return isosurface ? d / c.field_scale : d; };
  const std::string quantity = isosurface ? c.field_name : "offset";
  if (!a.output.empty()) {
#ifdef HS_WITH_GRAPHICS
    TimelinePlotLabels labels;
    labels.title = a.file + "  n = (" + a.normal + ")";
    labels.quantity = quantity;
    labels.scale = isosurface ? 1.0 / c.field_scale : 1.0;
    write_timeline_plot(tl, a.output, labels);
#endif
  }
  std::size_t essential = 0, transition = 0, cancelled = 0, cancelled_points = 0;
  for (const auto& e : tl.events) {
    essential += e.role == TimelineEvent::Role::Essential;
    transition += e.role == TimelineEvent::Role::Transition;
    if (e.role == TimelineEvent::Role::Cancelled) {
      ++cancelled;
      cancelled_points += e.critical.size();
    }
  }
  if (a.json) {
    nlohmann::ordered_json j;
    j["file"] = a.file;
    j["normal"] = {h.normal.x, h.normal.y, h.normal.z, h.normal.w};
    if (isosurface) j["field"] = {{"name", c.field_name}, {"scale", c.field_scale}};
    j["backend"] = tl.backend;
    j["device"] = engine->device();
    nlohmann::ordered_json crit = nlohmann::ordered_json::array();
    for (const auto& p : tl.critical)
      crit.push_back({{"vertex", p.vertex}, {"offset", p.offset}, {"index", p.index}, {"multiplicity", p.multiplicity},
                      {"boundary", p.boundary}, {"lower_betti", p.lower_betti}, {"euler_change", p.euler_change}});
    j["critical"] = crit;
    nlohmann::ordered_json events = nlohmann::ordered_json::array();
    for (const auto& e : tl.events) {
      std::vector<std::int32_t> vertices;
      for (const std::size_t k : e.critical) vertices.push_back(tl.critical[k].vertex);
      const std::size_t index = static_cast<std::size_t>(&e - tl.events.data());
      events.push_back({{"offset", e.offset}, {"vertices", vertices}, {"what", event_indices(tl, index, index)},
                        {"predicted_euler_change", e.predicted_euler_change},
                        {"measured_euler_change", e.measured_euler_change}, {"role", role_name(e.role)}});
    }
    j["events"] = events;
    nlohmann::ordered_json merged = nlohmann::ordered_json::array();
    for (std::size_t k = 0; k < tl.merged.size(); ++k) {
      const MergedInterval& m = tl.merged[k];
      nlohmann::ordered_json mj;
      mj["lo"] = json_number(m.lo);
      mj["hi"] = json_number(m.hi);
      if (isosurface) {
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
    j["timeline"] = merged;
    j["bookkeeping"] = {{"holds", tl.disagreements.empty()}, {"disagreements", tl.disagreements}};
    j["ms"] = {{"critical_points", tl.critical_ms}, {"slices", tl.slices_ms}, {"total", tl.total_ms}};
    print_json(j);
    return;
  }
  std::size_t sliced = 0;
  for (std::size_t i = 1; i + 1 < tl.intervals.size(); ++i) sliced += tl.intervals[i].sliced;
  std::cout << "timeline of " << a.file << " along n = (" << a.normal << "), " << tl.backend << ": "
            << tl.critical.size() << " critical points (" << number(tl.critical_ms) << " ms), " << tl.events.size()
            << " events; " << sliced << " slices (" << number(tl.slices_ms) << " ms)"
            << (sliced + 2 < tl.intervals.size() ? " of the intervals at least --min-persistence long (more events than --max-slices)" : "")
            << "\n";
  std::cout << "  " << std::left << std::setw(26) << (quantity + " interval") << std::setw(7) << "parts" << std::setw(7)
            << "Euler" << std::setw(34) << "section" << "then\n";
  for (std::size_t k = 0; k < tl.merged.size(); ++k) {
    const MergedInterval& m = tl.merged[k];
    const std::string interval = "(" + number(value(m.lo)) + ", " + number(value(m.hi)) + (k + 1 < tl.merged.size() ? "]" : ")");
    std::cout << "  " << std::setw(26) << interval << std::setw(7) << m.shape.components.size() << std::setw(7)
              << m.shape.euler << std::setw(34) << m.shape.describe();
    if (k + 1 < tl.merged.size()) std::cout << then_text(tl, k, value);
    std::cout << "\n";
  }
  std::cout << std::right;
  std::cout << "  events: " << essential << " essential, " << transition << " in transitions, " << cancelled
            << " cancelled (" << cancelled_points << " critical points in cancelling pairs); intervals under "
            << a.min_persistence << " of the range are passed through (--min-persistence)\n";
  if (tl.disagreements.empty()) {
    std::cout << "  Morse's bookkeeping holds at every event\n";
  } else {
    for (const auto& d : tl.disagreements) std::cout << "  warning: " << d << "\n";
  }
}

}  // namespace

void add_timeline_command(CLI::App& app) {
  auto a = std::make_shared<TimelineArgs>();
  CLI::App* cmd = app.add_subcommand(
      "timeline", "Where the section n.x = d changes its topology as d sweeps, and the section between (critical points)");
  cmd->add_option("file", a->file, "complex file (hyperslice mesh or import)");
  cmd->add_option("--normal", a->normal, "normal n1,n2,n3,n4 of the sweep (normalized)")->capture_default_str();
  add_backend_option(cmd, a->engine.backend);
  cmd->add_option("--min-persistence", a->min_persistence,
                  "cancel a blip (a section that reverts) shorter than this fraction of the height range; 0 keeps all")
      ->capture_default_str();
  cmd->add_option("--max-slices", a->max_slices,
                  "with more events than this, slice only the intervals at least --min-persistence long (at most "
                  "1/min-persistence + 1); 0: slice every interval")
      ->capture_default_str();
  cmd->add_option("-o,--output", a->output, "a picture of the timeline: .png or .svg");
  cmd->add_flag("--json", a->json, "one JSON object: critical points, events, the merged timeline");
  cmd->callback([a] { run_timeline(*a); });
}

}  // namespace hs::cli
