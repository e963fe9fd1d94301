// hyperslice export: the complex for other tools; today Regina (a data file, the isomorphism
// signature, the homology Regina computes).
#include <iostream>
#include <memory>
#include <sstream>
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
  bool isosig = false, isosig_simplified = false, json = false;
};

void run_export(const ExportArgs& a) {
  if (a.file.empty()) throw ArgumentError("export: a complex FILE is required");
#ifndef HS_WITH_REGINA
  throw ArgumentError("export: this build has no Regina (configure with -DHS_WITH_REGINA=ON)");
#else
  if (!a.regina.empty()) check_output_path(a.regina);
  const TetComplex c = load_valid_complex(a.file);
  // The exact signature's cost, said before it is paid.
  if (a.isosig && c.num_tets() >= 2000) {
    const double minutes = isosig_seconds_estimate(static_cast<long>(c.num_tets())) / 60.0;
    std::ostringstream say;
    say.precision(2);
    say << "--isosig on " << c.num_tets() << " tetrahedra: Regina's isoSig() takes about " << minutes
        << " minutes here (quadratic in the size); --isosig-simplified gives the simplified triangulation's in seconds";
    progress_line("export", say.str());
  }
  ReginaSummary s;
  {
    // Regina's simplification (and signature) are quadratic: 5.7 s at 10,000 tetrahedra here.
    const double n = double(c.num_tets());
    ProgressTicker ticker([](const std::string& line) { progress_line("export", line); }, "regina",
                          (a.isosig ? 2.0 : 1.0) * 5.7 * (n / 1e4) * (n / 1e4));
    s = regina_summary(c, a.isosig, a.isosig_simplified);
  }
  if (!a.regina.empty()) write_regina_file(c, a.regina);
  if (a.json) print_json(to_json(s, a.file, a.isosig, a.isosig_simplified, a.regina));
  else if (a.isosig || a.isosig_simplified) {
    if (a.isosig) std::cout << s.isosig << "\n";
    if (a.isosig_simplified) std::cout << s.isosig_simplified << "\n";
  }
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
                "print Regina's isomorphism signature (quadratic in the size: about 3.5 minutes at 10,000 tetrahedra here, an hour at the paper's 37,000; said before it starts)");
  cmd->add_flag("--isosig-simplified", a->isosig_simplified,
                "print the isomorphism signature of Regina's simplification of the triangulation (seconds: the "
                "same manifold's signature, though another mesh of it may simplify to another)");
  cmd->add_flag("--json", a->json,
                "one JSON object: tetrahedra, homology_h1, simplified_tetrahedra, valid, orientable, closed (isosig with "
                "--isosig, isosig_simplified with --isosig-simplified)");
  cmd->callback([a] { run_export(*a); });
}

}  // namespace hs::cli
