#include "files/child_process.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

extern char** environ;

namespace hs {

namespace {

using Clock = std::chrono::steady_clock;

bool is_executable_file(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(path.c_str(), X_OK) == 0;
}

// The environment for execve: the parent's, less the names `extra` sets, then `extra`.
std::vector<std::string> child_environment(const std::vector<std::string>& extra) {
  std::vector<std::string> env;
  for (char** e = environ; e && *e; ++e) {
    const std::string entry = *e;
    const std::string name = entry.substr(0, entry.find('='));
    bool replaced = false;
    for (const std::string& x : extra) replaced = replaced || x.substr(0, x.find('=')) == name;
    if (!replaced) env.push_back(entry);
  }
  env.insert(env.end(), extra.begin(), extra.end());
  return env;
}

std::vector<char*> pointers(std::vector<std::string>& text) {
  std::vector<char*> p;
  for (std::string& s : text) p.push_back(s.data());
  p.push_back(nullptr);
  return p;
}

// Between fork and execve only async-signal-safe calls: the parent may have other threads.
[[noreturn]] void exec_child(const char* program, char* const* argv, char* const* envp, int out_fd, const char* out_path,
                             const char* err_path, const char* cwd, pid_t parent) {
  // Dies with the parent. The parent may already be gone (it died between fork and prctl).
  if (::prctl(PR_SET_PDEATHSIG, SIGKILL) != 0 || ::getppid() != parent) ::_exit(127);
  const int in = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
  if (in < 0 || ::dup2(in, 0) < 0) ::_exit(127);
  if (out_fd < 0) {
    out_fd = ::open(out_path, O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC | O_NOFOLLOW, 0600);
    if (out_fd < 0) ::_exit(127);
  }
  if (::dup2(out_fd, 1) < 0) ::_exit(127);
  if (std::strcmp(err_path, "-") != 0) {
    const int err = ::open(err_path, O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC | O_NOFOLLOW, 0600);
    if (err < 0 || ::dup2(err, 2) < 0) ::_exit(127);
  }
  if (*cwd && ::chdir(cwd) != 0) ::_exit(127);
  // The parent's signal dispositions are inherited across exec only when ignored; the mask is.
  sigset_t none;
  sigemptyset(&none);
  ::sigprocmask(SIG_SETMASK, &none, nullptr);
  ::execve(program, argv, envp);
  ::_exit(127);
}

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

}  // namespace

std::string ChildResult::describe(double timeout_s) const {
  if (timed_out) return "killed after " + std::to_string(static_cast<long>(std::ceil(timeout_s))) + " s (the time limit)";
  if (exited) return "exit status " + std::to_string(exit_code);
  return "killed by signal " + std::to_string(signal);
}

std::string find_program(const std::string& name) {
  if (name.empty()) return "";
  if (name.find('/') != std::string::npos) return is_executable_file(name) ? name : "";
  const char* path = std::getenv("PATH");
  const std::string dirs = path && *path ? path : "/usr/local/bin:/usr/bin:/bin";
  std::size_t at = 0;
  while (at <= dirs.size()) {
    const std::size_t end = std::min(dirs.find(':', at), dirs.size());
    const std::string dir = dirs.substr(at, end - at);
    at = end + 1;
    if (dir.empty()) continue;  // an empty entry means ".": never searched
    const std::string candidate = dir + "/" + name;
    if (is_executable_file(candidate)) return candidate;
  }
  return "";
}

ChildResult run_child(const ChildSpec& spec) {
  if (!is_executable_file(spec.program)) throw std::runtime_error("cannot run " + spec.program + ": not an executable file");
  // Everything the child needs is made before fork.
  // The program by an absolute path: the child changes folder before execve.
  std::string program = spec.program;
  if (program[0] != '/') {
    char here[4096];
    if (!::getcwd(here, sizeof here)) throw std::runtime_error("cannot run " + spec.program + ": " + std::strerror(errno));
    program = std::string(here) + "/" + program;
  }
  std::vector<std::string> argv_text{program};
  argv_text.insert(argv_text.end(), spec.args.begin(), spec.args.end());
  std::vector<std::string> env_text = child_environment(spec.env);
  std::vector<char*> argv = pointers(argv_text), envp = pointers(env_text);
  const std::string out_path = spec.stdout_path.empty() ? "/dev/null" : spec.stdout_path;
  const std::string err_path = spec.stderr_path.empty() ? "/dev/null" : spec.stderr_path;
  int pipe_fd[2] = {-1, -1};
  if (spec.capture_stdout && ::pipe2(pipe_fd, O_CLOEXEC) != 0)
    throw std::runtime_error("cannot run " + spec.program + ": " + std::strerror(errno));
  const pid_t parent = ::getpid();
  const Clock::time_point forked = Clock::now();
  const pid_t pid = ::fork();
  if (pid < 0) {
    const int e = errno;
    if (pipe_fd[0] >= 0) ::close(pipe_fd[0]), ::close(pipe_fd[1]);
    throw std::runtime_error("cannot run " + spec.program + ": " + std::strerror(e));
  }
  if (pid == 0) exec_child(argv[0], argv.data(), envp.data(), pipe_fd[1], out_path.c_str(), err_path.c_str(),
                            spec.cwd.c_str(), parent);

  const Clock::time_point start = Clock::now();
  ChildResult r;
  auto left_ms = [&]() -> int {
    if (spec.timeout_s <= 0) return -1;
    const double left = spec.timeout_s - seconds_since(start);
    return left <= 0 ? 0 : static_cast<int>(std::ceil(left * 1000));
  };
  if (spec.capture_stdout) {
    ::close(pipe_fd[1]);
    char buf[8192];
    for (;;) {
      pollfd p{pipe_fd[0], POLLIN, 0};
      const int ms = left_ms();
      const int ready = ms == 0 ? 0 : ::poll(&p, 1, ms);
      if (ready < 0 && errno == EINTR) continue;
      if (ready == 0) {
        r.timed_out = true;
        break;
      }
      const ssize_t n = ::read(pipe_fd[0], buf, sizeof buf);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) break;
      r.out.append(buf, static_cast<std::size_t>(n));
    }
    ::close(pipe_fd[0]);
  }
  int status = 0;
  for (;;) {
    if (r.timed_out) ::kill(pid, SIGKILL);
    const pid_t w = ::waitpid(pid, &status, r.timed_out || spec.timeout_s <= 0 ? 0 : WNOHANG);
    if (w == pid) break;
    if (w < 0 && errno != EINTR) throw std::runtime_error("cannot wait for " + spec.program + ": " + std::strerror(errno));
    if (w == 0) {
      if (left_ms() == 0) r.timed_out = true;
      else {
        const timespec nap{0, 5'000'000};  // 5 ms: the helpers run for seconds, not microseconds
        ::nanosleep(&nap, nullptr);
      }
    }
  }
  r.wall_s = seconds_since(forked);
  r.exited = WIFEXITED(status);
  r.exit_code = r.exited ? WEXITSTATUS(status) : -1;
  r.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
  return r;
}

}  // namespace hs
