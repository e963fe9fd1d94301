// Running hyperslice-gmsh, the process that holds Gmsh's SDK (import/gmsh_helper.cpp says why),
// and a private scratch folder for its files. Internal to hyperslice_import.
#pragma once

#include <string>
#include <vector>

#include "complex/signal_cleanup.h"

namespace hs::detail {

// A fresh folder under $TMPDIR (or /tmp), removed with everything in it on destruction, and
// on SIGINT, SIGTERM or SIGHUP (signal_cleanup.h) with the files named by file().
class ScratchFolder {
 public:
  ScratchFolder();
  ~ScratchFolder();
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;
  // The path of NAME in the folder (registered for removal on a signal).
  std::string file(const std::string& name);

 private:
  std::string path_;
  RemoveOnSignal folder_guard_;
  std::vector<RemoveOnSignal> file_guards_;
};

// The helper's wall-clock limit: HS_GMSH_TIMEOUT_S where set (seconds), else 600.
double gmsh_helper_timeout_s();

// Runs `hyperslice-gmsh ARGS...` with its stderr in `scratch` and waits, at most
// gmsh_helper_timeout_s(). The helper dies with hyperslice. Throws std::runtime_error with
// the helper's own one-line error, the time limit, or one line saying it is missing (a build
// with -DHS_WITH_GMSH=OFF, or a moved binary).
void run_gmsh_helper(const std::vector<std::string>& args, ScratchFolder& scratch);

}  // namespace hs::detail
