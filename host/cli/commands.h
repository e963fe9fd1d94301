// The subcommands of the hyperslice program. Each returns the process exit code; errors are
// reported by throwing (main prints one line and exits non-zero).
#pragma once

#include <CLI/CLI.hpp>

namespace hs::cli {

// Registers the subcommand on `app`; the callback runs it.
void add_mesh_command(CLI::App& app);
void add_info_command(CLI::App& app);
void add_validate_command(CLI::App& app);
void add_slice_command(CLI::App& app);
void add_render_command(CLI::App& app);
void add_demo_command(CLI::App& app);
void add_bench_command(CLI::App& app);
void add_view_command(CLI::App& app);

// Peak resident memory of this process, in MiB.
double peak_rss_mib();

}  // namespace hs::cli
