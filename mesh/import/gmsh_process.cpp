#include "import/gmsh_process.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>

extern char** environ;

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
}

ScratchFolder::~ScratchFolder() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

void run_gmsh_helper(const std::vector<std::string>& args) {
  const std::string helper = helper_path();
  if (helper.empty())
    throw std::runtime_error(
        "Gmsh is not available: hyperslice-gmsh (built with -DHS_WITH_GMSH=ON and Debian's libgmsh-dev) is missing");
  ScratchFolder scratch;
  const std::string err = scratch.file("stderr");
  std::vector<std::string> argv_text{helper};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, helper.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) throw std::runtime_error("cannot run " + helper + ": " + std::strerror(spawned));
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return;
  std::ifstream f(err);
  std::string message((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  // Gmsh's last complaint is the one that stopped it.
  while (!message.empty() && (message.back() == '\n' || message.back() == ' ')) message.pop_back();
  const auto nl = message.find_last_of('\n');
  if (nl != std::string::npos) message = message.substr(nl + 1);
  if (WIFSIGNALED(status)) message = "Gmsh crashed (signal " + std::to_string(WTERMSIG(status)) + ")";
  throw std::runtime_error("Gmsh: " + (message.empty() ? std::string("failed") : message));
}

}  // namespace hs::detail
