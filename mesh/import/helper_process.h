// Running a reader process (hyperslice-gmsh for .msh, hyperslice-vtk for .vtu and .vtk), and a
// private scratch folder for its files. Internal to hyperslice_import.
//
// Why processes: the field's libraries read the hostile files. Gmsh's SDK exports TetGen's
// symbols (import/gmsh_helper.cpp); VTK 9.1's legacy reader frees memory twice on a crafted
// CELLS line (found by the import fuzzer). What a library does on a file, a crash included,
// stays in its process: hyperslice reports it in one line. Each helper confines itself
// (import/sandbox.h): it can start no program, and removes its scratch folder when stopped or
// orphaned.
#pragma once

#include <string>
#include <vector>

#include "files/signal_cleanup.h"

namespace hs::detail {

// A fresh folder "hyperslice-reader-XXXXXX" under $TMPDIR (or /tmp), removed with everything
// in it on destruction, and on SIGINT, SIGTERM or SIGHUP (signal_cleanup.h) with the files
// named by file().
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

// A reader's wall-clock limit: HS_READER_TIMEOUT_S where set (seconds), else 600.
double reader_timeout_s();

// Runs the helper `program` (a name: found beside the running program, else where the build
// put it) with ARGS, its stderr in `scratch`, and waits at most reader_timeout_s(). The helper
// dies with hyperslice. Throws std::runtime_error with one line: "LABEL: " and the helper's own
// last line, the time limit, the signal that ended it, or that it is missing (a build without
// the library, or a moved binary).
void run_helper(const std::string& program, const std::vector<std::string>& args, ScratchFolder& scratch,
                const std::string& label);

}  // namespace hs::detail
