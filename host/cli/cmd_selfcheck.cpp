// hyperslice selfcheck: whether the complex's image crosses itself, and where.
#include <cmath>
#include <iostream>
#include <memory>
#include <string>

#include "cli/commands.h"
#include "cli/options.h"
#include "files/error.h"
#include "jobs/selfcheck_job.h"

namespace hs::cli {

namespace {

struct SelfCheckArgs {
  std::string file, output;
  EngineOptions engine;
  bool json = false;
  double max_pairs = kSelfCheckMaxPairs;
};

void run_selfcheck_command(const SelfCheckArgs& a) {
  if (a.file.empty()) throw ArgumentError("selfcheck: a complex FILE is required");
  SelfCheckJob job;
  job.file = a.file;
  job.output = a.output;
  job.engine = a.engine;
  job.max_pairs = a.max_pairs;
  if (!a.json)
    job.estimate = [](double pairs) {
      progress_line("selfcheck", "about " + std::to_string(std::llround(pairs)) +
                                     " candidate pairs (boxes overlapping in R^4) to test exactly");
    };
  const SelfCheckResult r = run_selfcheck_job(job);
  if (a.json) print_json(to_json(r));
  else std::cout << describe(r);
}

}  // namespace

void add_selfcheck_command(CLI::App& app) {
  auto a = std::make_shared<SelfCheckArgs>();
  CLI::App* cmd = app.add_subcommand(
      "selfcheck", "Whether the complex is embedded in R^4 or crosses itself, and its double-point surface");
  cmd->add_option("file", a->file, "complex file (hyperslice mesh or import)");
  add_revalidate_option(cmd);
  add_backend_option(cmd, a->engine.backend);
  cmd->add_option("-o,--output", a->output,
                  "the double-point surface: .vtp, .ply or .obj (x, y, z of R^4; w as a point array in the .vtp)");
  cmd->add_flag("--json", a->json, "one JSON object: embedded, pairs, the double-point surface, times");
  cmd->add_option("--max-pairs", a->max_pairs,
                  "refuse a complex with more estimated candidate pairs than this (a dense image: quadratic work)")
      ->capture_default_str();
  cmd->callback([a] { run_selfcheck_command(*a); });
}

}  // namespace hs::cli
