// The subcommands of the hyperslice program. Each parses its options, calls one library
// function and prints; errors are thrown (main prints one line and exits 1, or 2 for usage).
#pragma once

#include <CLI/CLI.hpp>

namespace hs::cli {

// Thrown by a command that has already printed its result (a JSON object with valid: false,
// say) and only needs the process to exit with `code`.
struct ExitStatus {
  int code;
};

// Registers the subcommand on `app`; the callback runs it.
void add_mesh_command(CLI::App& app);
void add_import_command(CLI::App& app);
void add_gmsh_part_command(CLI::App& app);
void add_models_command(CLI::App& app);
void add_info_command(CLI::App& app);
void add_validate_command(CLI::App& app);
void add_upgrade_command(CLI::App& app);
void add_slice_command(CLI::App& app);
void add_timeline_command(CLI::App& app);
void add_selfcheck_command(CLI::App& app);
void add_export_command(CLI::App& app);
void add_share_command(CLI::App& app);
void add_bench_command(CLI::App& app);
// The graphics commands; in a build without graphics (-DHS_WITH_GRAPHICS=OFF) they say so in
// one line and exit 1.
void add_render_command(CLI::App& app);
void add_demo_command(CLI::App& app);
void add_view_command(CLI::App& app);

}  // namespace hs::cli
