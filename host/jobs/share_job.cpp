#include "jobs/share_job.h"

#include <algorithm>
#include <filesystem>
#include <memory>
#include <sstream>

#include "complex/trusted_file.h"
#include "files/atomic_file.h"
#include "files/error.h"
#include "jobs/selfcheck_job.h"
#include "jobs/timeline_job.h"

namespace hs {

PageComplex page_complex(const ComplexFile& f, const std::string& name) {
  const DeviceArrays d = f.arrays();
  PageComplex page;
  page.vertices = d.vertices;
  page.tets = d.tets;
  page.position = d.position;
  page.normal4 = f.exact_normals() ? d.normal4 : nullptr;
  page.tet_vertices = d.tet_vertices;
  page.glue = d.glue;
  page.name = name;
  page.field = f.field_name();
  page.field_scale = f.field_scale();
  return page;
}

ShareReport run_share_job(const ShareJob& job) {
  if (!have_page_slicer())
    throw std::runtime_error("share: this build has no page slicer (emscripten was not found when it was built): "
                             "install the Debian package emscripten and rebuild");
  check_output_path(job.output);
  const TrustedFile trusted = open_valid_complex(job.file, ComplexFile::Arrays::Engine);
  const ComplexFile& c = trusted.file;
  if (c.num_tets() == 0) throw FileError(job.file, "the complex has no tetrahedra");
  if (c.num_tets() > std::min(job.max_tets, kMaxPageTets))
    throw FileError(job.file, std::to_string(c.num_tets()) + " tetrahedra: too large for a page (at most " +
                                  std::to_string(std::min(job.max_tets, kMaxPageTets)) +
                                  ": the browser holds the complex four times in at most 2 GiB while it opens, "
                                  "and a larger page takes longer to open than a reader waits)");
  // The timeline along w, on an engine over the file already open.
  TimelineJob tj;
  tj.file = job.file;
  tj.engine.backend = Backend::Auto;
  const std::unique_ptr<Engine> engine = make_engine(c, tj.engine);
  const TimelineReport timeline = timeline_report(tj, compute_timeline(*engine, Hyperplane::make(tj.normal, 0.0), tj.options),
                                                  c.field_name(), c.field_scale());
  PageComplex page = page_complex(c, std::filesystem::path(job.file).stem().string());
  page.non_orientable = !trusted.validation.topology.oriented;
  page.timeline = to_json(timeline)["timeline"];  // the merged intervals
  if (job.offset) page.default_offset = *job.offset, page.has_default_offset = true;
  // The self-intersection curves of an immersed complex: its double-point surface, which the
  // page cuts by each hyperplane. A self-check the job refuses (too many candidate pairs) is
  // said in the page and the report, and the page has no curves.
  SelfCheckJob check;
  check.file = job.file;
  check.engine.backend = Backend::Auto;
  ShareReport r;
  try {
    const SelfCheckResult sc = run_selfcheck_job(check);
    r.embedded = sc.check.embedded();
    page.double_point_position = sc.check.surface.position;
    page.double_point_triangles = sc.check.surface.triangles;
    r.double_point_triangles = sc.check.surface.num_triangles();
  } catch (const ArgumentError& e) {
    page.double_points_note = r.double_points_note = std::string("the self-check did not run: ") + e.what();
  }
  r.file = job.file;
  r.output = job.output;
  r.vertices = page.vertices;
  r.tets = page.tets;
  r.timeline_intervals = timeline.timeline.merged.size();
  const std::string html = make_share_page(page, &r.figures);
  write_file_atomically(job.output, [&](std::ostream& out) { out << html; });
  return r;
}

nlohmann::ordered_json to_json(const ShareReport& r) {
  nlohmann::ordered_json j;
  j["file"] = r.file;
  j["output"] = r.output;
  j["vertices"] = r.vertices;
  j["tets"] = r.tets;
  j["timeline_intervals"] = r.timeline_intervals;
  if (r.double_points_note.empty()) j["embedded"] = r.embedded;
  j["double_point_triangles"] = r.double_point_triangles;
  j["page_bytes"] = r.figures.page_bytes;
  j["payload_bytes"] = r.figures.payload_bytes;
  j["packed_bytes"] = r.figures.packed_bytes;
  j["slicer_bytes"] = r.figures.slicer_bytes;
  return j;
}

std::string describe(const ShareReport& r) {
  std::ostringstream s;
  s << r.output << ": a page of " << r.file << " (" << r.tets << " tetrahedra, " << r.timeline_intervals
    << " timeline intervals, "
    << (r.double_points_note.empty() ? (r.embedded ? std::string("embedded")
                                                   : std::to_string(r.double_point_triangles) + " double-point triangles")
                                     : r.double_points_note)
    << "), " << r.figures.page_bytes / 1024 << " KiB: the complex "
    << r.figures.payload_bytes / 1024 << " KiB (" << r.figures.packed_bytes / 1024 << " KiB unpacked), the slicer "
    << r.figures.slicer_bytes / 1024 << " KiB; open it in a browser, no network needed";
  return s.str();
}

}  // namespace hs
