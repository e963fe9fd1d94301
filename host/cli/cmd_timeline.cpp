// hyperslice timeline: where the section of a sweep changes its topology, and into what.
#include <chrono>
#include <functional>
#include <iostream>
#include <memory>
#include <string>

#include "cli/commands.h"
#include "cli/options.h"
#include "files/error.h"
#include "jobs/timeline_job.h"
#ifdef HS_WITH_MPI
#include "cluster/mpi_run.h"
#endif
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

// Progress only for a long run: after two seconds, a line per tenth.
std::function<void(std::size_t, std::size_t)> progress_after_two_seconds() {
  const auto begun = std::chrono::steady_clock::now();
  auto shown = std::make_shared<std::size_t>(0);
  return [begun, shown](std::size_t done, std::size_t total) {
    if (std::chrono::steady_clock::now() - begun < std::chrono::seconds(2) || 10 * done < *shown * total) return;
    progress_line("timeline", "sliced " + std::to_string(done) + " of " + std::to_string(total) + " intervals");
    *shown = 10 * done / total + 1;
  };
}

void run_timeline(const TimelineArgs& a) {
  if (a.file.empty()) throw ArgumentError("timeline: a complex FILE is required");
  TimelineJob job;
  job.file = a.file;
  job.normal = parse_normal(a.normal);
  job.normal_text = a.normal;
  job.engine = a.engine;
  job.options.min_persistence = a.min_persistence;
  job.options.max_slices = a.max_slices;
  job.options.progress = progress_after_two_seconds();
  if (!a.output.empty()) {
#ifdef HS_WITH_GRAPHICS
    check_timeline_plot_path(a.output);
#else
    throw ArgumentError("-o: this build has no graphics (configure with -DHS_WITH_GRAPHICS=ON for pictures)");
#endif
  }
#ifdef HS_WITH_MPI
  // Under mpirun the ranks find the critical points and slice together; rank 0 reports.
  const bool distributed = mpi_size() > 1;
  const TimelineReport r = distributed ? run_distributed_timeline(job) : run_timeline_job(job);
  if (distributed && mpi_rank() != 0) return;
#else
  const TimelineReport r = run_timeline_job(job);
#endif
#ifdef HS_WITH_GRAPHICS
  if (!a.output.empty()) {
    TimelinePlotLabels labels;
    labels.title = a.file + "  n = (" + a.normal + ")";
    labels.quantity = r.isosurface ? r.field : "offset";
    labels.scale = r.isosurface ? 1.0 / r.field_scale : 1.0;
    write_timeline_plot(r.timeline, a.output, labels);
  }
#endif
  if (a.json) print_json(to_json(r));
  else std::cout << describe(r);
}

}  // namespace

void add_timeline_command(CLI::App& app) {
  auto a = std::make_shared<TimelineArgs>();
  CLI::App* cmd = app.add_subcommand(
      "timeline", "Where the section n.x = d changes its topology as d sweeps, and the section between (critical points)");
  cmd->add_option("file", a->file, "complex file (hyperslice mesh or import)");
  add_revalidate_option(cmd);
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
