// `hyperslice share` as a library call: one self-contained HTML page of a complex file that
// slices the complex itself (web/share_page.h).
#pragma once

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "complex/complex_file.h"
#include "web/share_page.h"

namespace hs {

struct ShareJob {
  std::string file, output;
  std::optional<double> offset;  // where the page opens (default: the middle of the range along w)
  std::int64_t max_tets = kMaxPageTets;  // refused above (the tests lower it)
};

struct ShareReport {
  std::string file, output;
  std::int64_t vertices = 0, tets = 0;
  std::size_t timeline_intervals = 0;
  bool embedded = true;                    // the self-check found no double points
  std::size_t double_point_triangles = 0;  // of the double-point surface the page carries
  std::string double_points_note;          // why the self-check did not run, or empty
  PageFigures figures;
};

// What a page carries of a complex file's arrays (viewed: `f` must outlive it), with its name
// and field; no timeline, no double points.
PageComplex page_complex(const ComplexFile& f, const std::string& name);

// Checks the output path, loads and validates the complex, computes its timeline along w,
// writes the page (atomically: files/atomic_file.h). Throws FileError for a file that cannot be
// read, is not valid, holds no tetrahedra or more than max_tets (before anything is
// written), OutputError for an output that may not be written, std::runtime_error where this
// build has no page slicer.
ShareReport run_share_job(const ShareJob& job);

nlohmann::ordered_json to_json(const ShareReport& r);
std::string describe(const ShareReport& r);

}  // namespace hs
