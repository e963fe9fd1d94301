// hyperslice share: one HTML page of a complex that slices it in the reader's browser.
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "cli/commands.h"
#include "cli/options.h"
#include "files/error.h"
#include "jobs/share_job.h"

namespace hs::cli {

namespace {

struct ShareArgs {
  std::string file, output;
  std::optional<double> offset;
  bool json = false;
};

void run_share(const ShareArgs& a) {
  if (a.output.empty()) throw ArgumentError("share: -o PAGE.html is required");
  ShareJob job;
  job.file = a.file;
  job.output = a.output;
  job.offset = a.offset;
  const ShareReport r = run_share_job(job);
  if (a.json) print_json(to_json(r));
  else std::cout << describe(r) << "\n";
}

}  // namespace

void add_share_command(CLI::App& app) {
  auto a = std::make_shared<ShareArgs>();
  CLI::App* cmd = app.add_subcommand(
      "share",
      "Write one self-contained HTML page that slices the complex in the reader's browser (no network, no "
      "server): the complex, its timeline along w and the engine's own slicer compiled to WebAssembly. The reader "
      "moves the offset, turns the normal in 4-D, orbits the camera, copies a link to the view and saves a PNG. "
      "At most " + std::to_string(kMaxPageTets) + " tetrahedra.");
  cmd->add_option("file", a->file, "complex file")->required();
  cmd->add_option("-o,--output", a->output, "the page to write (.html)")->required();
  cmd->add_option("--offset", a->offset, "where the page opens (default: the middle of the complex's range along w)");
  cmd->add_flag("--json", a->json, "print one JSON object");
  add_revalidate_option(cmd);
  cmd->callback([a] { run_share(*a); });
}

}  // namespace hs::cli
