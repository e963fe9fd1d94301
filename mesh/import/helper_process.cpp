#include "import/helper_process.h"

#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "files/child_process.h"

namespace hs::detail {

namespace {

// Beside the running program (an installed tree keeps them together), else where the build put it.
std::string helper_path(const std::string& program) {
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const std::filesystem::path beside = self.parent_path() / program;
    if (::access(beside.c_str(), X_OK) == 0) return beside.string();
  }
#ifdef HS_HELPER_DIR
  const std::string built = std::string(HS_HELPER_DIR) + "/" + program;
  if (::access(built.c_str(), X_OK) == 0) return built;
#endif
  return "";
}

}  // namespace

ScratchFolder::ScratchFolder() {
  const char* tmp = std::getenv("TMPDIR");
  std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/hyperslice-reader-XXXXXX";
  const SignalsHeld held;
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

double reader_timeout_s() {
  const char* v = std::getenv("HS_READER_TIMEOUT_S");
  if (v && *v) {
    char* end = nullptr;
    const double s = std::strtod(v, &end);
    if (*end == 0 && s > 0 && s < 1e7) return s;
  }
  return 600;
}

void run_helper(const std::string& program, const std::vector<std::string>& args, ScratchFolder& scratch,
                const std::string& label) {
  ChildSpec spec;
  spec.program = helper_path(program);
  if (spec.program.empty())
    throw std::runtime_error(label + " is not available: " + program + " (built beside hyperslice) is missing");
  spec.args = args;
  spec.stderr_path = scratch.file("stderr");
  spec.timeout_s = reader_timeout_s();
  const ChildResult r = run_child(spec);
  if (r.ok()) return;
  if (r.timed_out)
    throw std::runtime_error(label + " ran past its time limit (" + r.describe(spec.timeout_s) +
                             "; HS_READER_TIMEOUT_S sets it)");
  if (!r.exited) throw std::runtime_error(label + " crashed on the file (" + r.describe(0) + ")");
  std::ifstream f(spec.stderr_path);
  std::string message((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  // The library's last complaint is the one that stopped it.
  while (!message.empty() && (message.back() == '\n' || message.back() == ' ')) message.pop_back();
  const auto nl = message.find_last_of('\n');
  if (nl != std::string::npos) message = message.substr(nl + 1);
  if (message.empty()) throw std::runtime_error(label + ": failed (" + r.describe(0) + ")");
  throw std::runtime_error(message.rfind(label + ":", 0) == 0 ? message : label + ": " + message);
}

}  // namespace hs::detail
