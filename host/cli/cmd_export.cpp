// hyperslice export: the complex for other tools; today Regina (a data file, the isomorphism
// signature, the homology Regina computes).
#include <iostream>
#include <memory>
#include <string>

#include "cli/commands.h"
#include "cli/options.h"
#include "files/atomic_file.h"
#include "files/error.h"
#include "complex/complex_file.h"
#include "files/progress_ticker.h"
#ifdef HS_WITH_REGINA
#include "regina/regina_export.h"
#endif

namespace hs::cli {

namespace {

struct ExportArgs {
  std::string file, regina;
  bool isosig = false, json = false;
};

void run_export(const ExportArgs& a) {
  if (a.file.empty()) throw ArgumentError("export: a complex FILE is required");
#ifndef HS_WITH_REGINA
  throw ArgumentError("export: this build has no Regina (configure with -DHS_WITH_REGINA=ON)");
#else
  if (!a.regina.empty()) check_output_path(a.regina);
  const TetComplex c = load_valid_complex(a.file);
  ReginaSummary s;
  {
    // Regina's simplification (and signature) are quadratic: 5.7 s at 10,000 tetrahedra here.
    const double n = double(c.num_tets());
    ProgressTicker ticker([](const std::string& line) { progress_line("export", line); }, "regina",
                          (a.isosig ? 2.0 : 1.0) * 5.7 * (n / 1e4) * (n / 1e4));
    s = regina_summary(c, a.isosig);
  }
  if (!a.regina.empty()) write_regina_file(c, a.regina);
  if (a.json) print_json(to_json(s, a.file, a.isosig, a.regina));
  else if (a.isosig) std::cout << s.isosig << "\n";
  else std::cout << describe(s, a.file, a.regina);
#endif
}

}  // namespace

void add_export_command(CLI::App& app) {
  auto a = std::make_shared<ExportArgs>();
  CLI::App* cmd = app.add_subcommand("export", "The complex as a Regina triangulation: data file, isomorphism signature, homology");
  cmd->add_option("file", a->file, "complex file");
  add_revalidate_option(cmd);
  cmd->add_option("--regina", a->regina, "write a Regina data file (.rga, compressed XML)");
  cmd->add_flag("--isosig", a->isosig,
                "print Regina's isomorphism signature (quadratic in the size: minutes beyond a few thousand tetrahedra)");
  cmd->add_flag("--json", a->json, "one JSON object: tetrahedra, homology_h1, valid, orientable, closed (isosig with --isosig)");
  cmd->callback([a] { run_export(*a); });
}

}  // namespace hs::cli
