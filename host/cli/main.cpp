// hyperslice: cut 3-manifolds in R^4 by hyperplanes (Laszlo 1990).
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <iostream>
#include <string>

#include "cli/commands.h"
#include "cli/options.h"
#include "files/signal_cleanup.h"
#ifdef HS_WITH_MPI
#include "cluster/mpi_run.h"
#endif

namespace {

void add_commands(CLI::App& app) {
  hs::cli::add_mesh_command(app);
  hs::cli::add_import_command(app);
  hs::cli::add_gmsh_part_command(app);
  hs::cli::add_models_command(app);
  hs::cli::add_info_command(app);
  hs::cli::add_validate_command(app);
  hs::cli::add_upgrade_command(app);
  hs::cli::add_slice_command(app);
  hs::cli::add_timeline_command(app);
  hs::cli::add_selfcheck_command(app);
  hs::cli::add_export_command(app);
  hs::cli::add_share_command(app);
  hs::cli::add_render_command(app);
  hs::cli::add_demo_command(app);
  hs::cli::add_bench_command(app);
  hs::cli::add_view_command(app);
  hs::cli::check_every_value(app);
}

// --version answers on every subcommand too; an unknown first word is named (CLI11 alone would
// say only that a subcommand is required). Returns the exit status when the answer is given
// here, else -1.
int answer_before_parsing(const CLI::App& app, int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    if (std::string(argv[i]) == "--version") {
      std::cout << "hyperslice 0.1\n";
      return 0;
    }
  if (argc <= 1 || argv[1][0] == '-') return -1;
  std::string known;
  bool found = false;
  for (const CLI::App* sub : app.get_subcommands({})) {
    found = found || sub->get_name() == argv[1];
    known += (known.empty() ? "" : ", ") + sub->get_name();
  }
  if (found) return -1;
  std::cerr << "hyperslice: unknown command '" << argv[1] << "' (commands: " << known << "; see hyperslice --help)\n";
  return 2;
}

}  // namespace

namespace {

// The peak resident memory of this program since it started (VmHWM: the kernel resets it at
// exec, where wait4's ru_maxrss also counts the image of the process that forked it), written
// at exit to $HS_PEAK_REPORT in KiB: how `hyperslice bench` measures a command's peak
// (benchsuite/commands.h). An internal variable of the bench; nothing else reads the file.
void report_peak() {
  const char* path = std::getenv("HS_PEAK_REPORT");
  if (!path || !*path) return;
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("VmHWM:", 0) == 0) {
      std::ofstream(path, std::ios::trunc) << std::strtoll(line.c_str() + 6, nullptr, 10) << "\n";
      return;
    }
}

}  // namespace

int main(int argc, char** argv) {
  if (std::getenv("HS_PEAK_REPORT")) std::atexit(report_peak);
  // A write past a file-size limit must fail with EFBIG (reported, temporary removed), not kill
  // the process and leave the temporary behind.
  std::signal(SIGXFSZ, SIG_IGN);
  // SIGINT, SIGTERM, SIGHUP: the staged temporaries and scratch folders go, then the process.
  hs::remove_registered_on_signals();
  CLI::App app{"hyperslice: makes 3-manifolds in R^4 visible by cutting them with hyperplanes"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "hyperslice 0.1");
  add_commands(app);
  if (const int status = answer_before_parsing(app, argc, argv); status >= 0) return status;
#ifdef HS_WITH_MPI
  // Under mpirun: MPI for the run's length; only `slice` and `timeline` run distributed, and
  // only rank 0 says anything (cluster/mpi_run.h).
  hs::MpiSession mpi(argc, argv);
  const bool quiet = hs::mpi_rank() != 0;
  if (hs::mpi_size() > 1 && (argc < 2 || (std::string(argv[1]) != "slice" && std::string(argv[1]) != "timeline"))) {
    if (!quiet)
      std::cerr << "hyperslice: only 'slice' and 'timeline' run under mpirun (" << hs::mpi_size()
                << " ranks); run the other commands in one process\n";
    return 2;
  }
#else
  const bool quiet = false;
#endif
  // An output named as stdout itself (-o /dev/stdout, or the file stdout is redirected to):
  // the data goes there, and the command's report to stderr, so the two never mix.
  if (hs::names_stdout(argc, argv)) std::cout.rdbuf(std::cerr.rdbuf());
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const hs::cli::ExitStatus& e) {
    return e.code;  // the command has said what it had to say
  } catch (const CLI::ParseError& e) {
    if (!quiet) std::cerr << "hyperslice: " << hs::one_line(e.what()) << " (see hyperslice --help)\n";
    return 2;
  } catch (const std::exception& e) {
    if (!quiet) std::cerr << "hyperslice: error: " << hs::one_line(e.what()) << "\n";
    return 1;
  }
  return 0;
}
