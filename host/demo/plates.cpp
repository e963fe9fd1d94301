#include "demo/plates.h"

#include <filesystem>
#include <sstream>

#include "files/atomic_file.h"
#include "complex/complex_file.h"
#include "meshing/mesher.h"
#include "perf/timing.h"
#include "plot/timeline_plot.h"
#include "render/section_picture.h"
#include "topology/timeline.h"

namespace hs {

std::vector<double> plate_offsets() {
  std::vector<double> w0s;
  for (int k = 0; k < 8; ++k) w0s.push_back(0.1 + 6.5 * k / 7.0);
  return w0s;
}

PlatesResult run_plates(const PlatesOptions& o) {
  // The folder and every file in it are checked before the meshing; everything lands together
  // at the end, or nothing new is left.
  OutputFolder folder(o.output);
  PlatesResult result;
  result.folder = folder.file("");
  const std::string& dir = result.folder;
  std::vector<std::string> files{"torus3.hsc", "plates.png", "timeline.png", "plates.md", "plates.json"};
  for (int k = 1; k <= 8; ++k) files.push_back("plate_" + std::to_string(k) + ".png");
  if (std::filesystem::is_directory(o.output))
    for (const std::string& f : files) check_output_path(dir + f);
  OutputSet outputs;
  SiteOptions so;
  so.sites = o.sites;
  so.seed = o.seed;
  MeshReport report;
  Stopwatch mesh_clock;
  const TetComplex c = mesh_model(make_torus3(), so, &report, o.progress);
  folder.create();
  save_complex(c, dir + "torus3.hsc", &outputs);
  const double mesh_s = mesh_clock.seconds();
  auto engine = make_engine(c, {o.backend});
  Renderer renderer(o.width, o.height);
  const glm::dvec4 n(0, 0, 0, 1);
  const std::vector<double> w0s = plate_offsets();
  Camera cam = framed_camera(c, *engine, n, w0s);  // also warms up the kernels
  if (o.camera) cam.set_view(*o.camera);
  // The topology timeline along w, and where each plate lies on it.
  const Timeline tl = compute_timeline(*engine, Hyperplane::make(n, 0.0));
  TimelinePlotLabels labels;
  labels.title = "torus3 (a = 4, b = 2), " + std::to_string(o.sites) + " sites: the section w = w0 along w0";
  labels.quantity = "w0";
  write_timeline_plot(tl, dir + "timeline.png", labels, &outputs);
  const auto place = [&](double w0, PlateRow& row) {
    const std::size_t k = tl.merged_at(static_cast<float>(w0));
    if (k == tl.merged.size()) {
      row.section = "in a transition";
      return;
    }
    row.section = tl.merged[k].shape.describe();
    row.interval = "(" + format_fixed(tl.merged[k].lo) + ", " + format_fixed(tl.merged[k].hi) + "]";
  };
  std::vector<Image> frames;
  Surface s;
  for (int k = 0; k < 8; ++k) {
    const Hyperplane hp = Hyperplane::make(n, w0s[k]);
    const Timing t = time_repeated(5, [&] { engine->slice(hp, s); });
    const SurfaceTopology top = analyze(s);
    result.rows.push_back({k + 1, w0s[k], t.median_ms, static_cast<std::int64_t>(s.active_tets.size()),
                           static_cast<std::int64_t>(s.num_triangles()), top.euler, top.components, "", ""});
    place(w0s[k], result.rows.back());
    Image img = section_picture(renderer, s, cam,
                                section_caption(n, w0s[k], s, top, c.num_tets(), "PLATE " + std::to_string(k + 1)),
                                true, false);
    const std::string png = dir + "plate_" + std::to_string(k + 1) + ".png";
    write_png(img, png, &outputs);
    if (o.progress) o.progress("plate " + std::to_string(k + 1) + ": w0 = " + format_fixed(w0s[k]) + " -> " + png);
    frames.push_back(std::move(img));
  }
  write_png(contact_sheet(frames, 4, 2), dir + "plates.png", &outputs);

  // The table, beside the paper's figures (Section 6).
  std::ostringstream md;
  md << "# Plates 1-8: torus3 (a = 4, b = 2), " << o.sites << " sites, seed " << o.seed << "\n\n"
     << c.num_tets() << " tetrahedra over " << o.sites << " sites (the paper: 39,890 over 6,500); meshed in "
     << format_fixed(mesh_s) << " s; slices by " << engine->backend() << " on " << engine->device() << ", rendered by "
     << renderer.gl_renderer() << ".\n\n"
     << "| plate | w0 | tetrahedra cut | triangles | Euler characteristic | components | section | its interval of w0 | slice ms | the paper |\n"
     << "| ---: | ---: | ---: | ---: | ---: | ---: | --- | --- | ---: | --- |\n";
  for (const PlateRow& r : result.rows) {
    const char* paper = r.plate == 4 ? "7,075 cut, 18 cpu s (Personal IRIS)" : r.plate == 8 ? "438 cut, about 1 cpu s" : "";
    md << "| " << r.plate << " | " << format_fixed(r.offset) << " | " << r.active << " | " << r.triangles << " | " << r.euler
       << " | " << r.components << " | " << r.section << " | " << r.interval << " | " << format_fixed(r.ms, 3) << " | "
       << paper << " |\n";
  }
  md << "\nThe section changes its topology at w0 =";
  for (std::size_t k = 0; k + 1 < tl.merged.size(); ++k)
    md << (k ? ", " : " ") << format_fixed(tl.events[tl.merged[k].first_event].offset);
  md << " (hyperslice timeline; the smooth immersion's critical values are -7, -5, -3, -1, 1, 3, 5, 7): timeline.png.\n";
  result.markdown = md.str();
  nlohmann::ordered_json& j = result.json;
  j["model"] = c.provenance;
  j["tets"] = c.num_tets();
  j["mesh_seconds"] = mesh_s;
  j["backend"] = engine->backend();
  j["device"] = engine->device();
  j["renderer"] = renderer.gl_renderer();
  j["paper"] = {{"tets", 39890}, {"sites", 6500}, {"plate4_cut", 7075},
                {"plate4_cpu_s", 18.0}, {"plate8_cut", 438}, {"plate8_cpu_s", 1.0}};
  j["plates"] = nlohmann::ordered_json::array();
  for (const PlateRow& r : result.rows)
    j["plates"].push_back({{"plate", r.plate}, {"offset", r.offset}, {"active_tets", r.active},
                           {"triangles", r.triangles}, {"euler", r.euler}, {"components", r.components},
                           {"section", r.section}, {"interval", r.interval}, {"ms", r.ms}});
  const std::string json = j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  outputs.add(dir + "plates.md", [&](std::ostream& f) { f << result.markdown; });
  outputs.add(dir + "plates.json", [&](std::ostream& f) { f << json << "\n"; });
  outputs.commit();
  folder.keep();
  return result;
}

}  // namespace hs
