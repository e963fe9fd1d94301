#include "import/gmsh_process.h"

#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "complex/child_process.h"

namespace hs::detail {

namespace {

// Beside the running program (the build tree keeps them together), else where the build put it.
std::string helper_path() {
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const std::filesystem::path beside = self.parent_path() / "hyperslice-gmsh";
    if (::access(beside.c_str(), X_OK) == 0) return beside.string();
  }
#ifdef HS_GMSH_HELPER
  if (::access(HS_GMSH_HELPER, X_OK) == 0) return HS_GMSH_HELPER;
#endif
  return "";
}

}  // namespace

ScratchFolder::ScratchFolder() {
  const char* tmp = std::getenv("TMPDIR");
  std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/hyperslice-gmsh-XXXXXX";
  if (!::mkdtemp(pattern.data())) throw std::runtime_error("cannot make a scratch folder: " + std::string(std::strerror(errno)));
  path_ = pattern;
  folder_guard_ = RemoveOnSignal(path_, true);
}

ScratchFolder::~ScratchFolder() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

std::string ScratchFolder::file(const std::string& name) {
  const std::string path = path_ + "/" + name;
  file_guards_.emplace_back(path, false);
  return path;
}

double gmsh_helper_timeout_s() {
  const char* v = std::getenv("HS_GMSH_TIMEOUT_S");
  if (v && *v) {
    char* end = nullptr;
    const double s = std::strtod(v, &end);
    if (*end == 0 && s > 0 && s < 1e7) return s;
  }
  return 600;
}

void run_gmsh_helper(const std::vector<std::string>& args, ScratchFolder& scratch) {
  const std::string helper = helper_path();
  if (helper.empty())
    throw std::runtime_error(
        "Gmsh is not available: hyperslice-gmsh (built with -DHS_WITH_GMSH=ON and Debian's libgmsh-dev) is missing");
  ChildSpec spec;
  spec.program = helper;
  spec.args = args;
  spec.stderr_path = scratch.file("stderr");
  spec.timeout_s = gmsh_helper_timeout_s();
  const ChildResult r = run_child(spec);
  if (r.ok()) return;
  if (r.timed_out)
    throw std::runtime_error("Gmsh ran past its time limit (" + r.describe(spec.timeout_s) + "; HS_GMSH_TIMEOUT_S sets it)");
  std::ifstream f(spec.stderr_path);
  std::string message((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  // Gmsh's last complaint is the one that stopped it.
  while (!message.empty() && (message.back() == '\n' || message.back() == ' ')) message.pop_back();
  const auto nl = message.find_last_of('\n');
  if (nl != std::string::npos) message = message.substr(nl + 1);
  if (!r.exited) message = "Gmsh crashed (" + r.describe(0) + ")";
  throw std::runtime_error("Gmsh: " + (message.empty() ? std::string("failed (") + r.describe(0) + ")" : message));
}

}  // namespace hs::detail
