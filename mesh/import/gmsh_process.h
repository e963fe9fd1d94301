// Running hyperslice-gmsh, the process that holds Gmsh's SDK (import/gmsh_helper.cpp says why),
// and a private scratch folder for its files. Internal to hyperslice_import.
#pragma once

#include <string>
#include <vector>

namespace hs::detail {

// Runs `hyperslice-gmsh ARGS...` and waits. Throws std::runtime_error with the helper's own
// one-line error, or one line saying it is missing (a build with -DHS_WITH_GMSH=OFF, or a
// moved binary).
void run_gmsh_helper(const std::vector<std::string>& args);

// A fresh folder under $TMPDIR (or /tmp), removed with everything in it on destruction.
class ScratchFolder {
 public:
  ScratchFolder();
  ~ScratchFolder();
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;
  std::string file(const std::string& name) const { return path_ + "/" + name; }

 private:
  std::string path_;
};

}  // namespace hs::detail
