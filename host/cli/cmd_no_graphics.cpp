// The graphics commands in a build without graphics (-DHS_WITH_GRAPHICS=OFF): each is listed
// and answers with one line and exit 1, whatever its arguments.
#include <string>

#include "cli/commands.h"
#include "files/error.h"

namespace hs::cli {

namespace {

void add_unavailable(CLI::App& app, const std::string& name, const std::string& what) {
  CLI::App* cmd = app.add_subcommand(name, what + " (not in this build: it has no graphics)");
  cmd->allow_extras();
  cmd->callback([name] {
    throw ArgumentError(name + ": this build has no graphics (configure with -DHS_WITH_GRAPHICS=ON)");
  });
}

}  // namespace

void add_render_command(CLI::App& app) { add_unavailable(app, "render", "Render cross-sections to PNG"); }
void add_demo_command(CLI::App& app) { add_unavailable(app, "demo", "The paper's Plates 1-8"); }
void add_view_command(CLI::App& app) { add_unavailable(app, "view", "Interactive viewer"); }

}  // namespace hs::cli
