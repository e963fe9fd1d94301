// Child processes without a shell: every program hyperslice starts (ffmpeg, hyperslice-gmsh,
// the bench's thread-scaling children) is started here, from an argument vector, by fork and
// execve. No string is ever given to /bin/sh, so a file or folder name is only ever a name
// (docs/DESIGN.md, "Trust and safety"). A test (tests/test_cli_safety.cpp) scans the tree for
// std::system and popen.
//
// A child dies with its parent (PR_SET_PDEATHSIG): killing hyperslice never leaves one running.
#pragma once

#include <string>
#include <vector>

namespace hs {

struct ChildSpec {
  // An absolute or relative path to the program (find_program turns a bare name into one).
  std::string program;
  // argv[1..]; argv[0] is the program.
  std::vector<std::string> args;
  // "NAME=value" entries set in the child's environment, beside (and over) the parent's.
  std::vector<std::string> env;
  // Where the child's stdout and stderr go: a path ("" is /dev/null). capture_stdout reads
  // stdout into ChildResult::out instead; stderr_path "-" keeps the parent's stderr.
  std::string stdout_path, stderr_path;
  bool capture_stdout = false;
  // The child's working folder ("" keeps the parent's).
  std::string cwd;
  // Killed (SIGKILL) after this many seconds of wall-clock time; 0 is no limit.
  double timeout_s = 0;
};

struct ChildResult {
  bool exited = false;     // it returned from main or called exit
  int exit_code = -1;      // its status when `exited`
  int signal = 0;          // the signal that ended it, when not `exited`
  bool timed_out = false;  // it ran past timeout_s and was killed
  std::string out;         // its stdout, with capture_stdout
  double wall_s = 0;       // from just before it started to its exit
  bool ok() const { return exited && exit_code == 0; }
  // "exit status 3", "killed by signal 9", "killed after 30 s (the time limit)".
  std::string describe(double timeout_s) const;
};

// Runs the child and waits for it. Throws std::runtime_error when it cannot be started (no
// such program, fork failed), naming the program. The child's own failure is in the result.
ChildResult run_child(const ChildSpec& spec);

// The path of an executable regular file NAME on $PATH (NAME itself when it has a '/'), or ""
// when there is none. No shell, no `command -v`.
std::string find_program(const std::string& name);

}  // namespace hs
