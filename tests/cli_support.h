// Running the hyperslice program from tests: one folder per test, exit code and both streams.
#pragma once

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace hs::test {

namespace fs = std::filesystem;

struct Result {
  int rc;
  std::string out, err;
};

inline std::string slurp(const std::string& path) {
  std::ifstream f(path);
  return {std::istreambuf_iterator<char>(f), {}};
}

// One folder per test, since ctest runs tests in parallel.
inline std::string dir() {
  const std::string d = std::string(HS_TEST_TMP) + "/cli-" +
                        ::testing::UnitTest::GetInstance()->current_test_info()->name();
  fs::create_directories(d);
  return d;
}

// Runs `hyperslice ARGS` (or, with binary false, the command ARGS as it is), after `prefix`
// in the same shell (ulimit, say).
inline Result run(const std::string& args, bool binary = true, const std::string& prefix = "") {
  const std::string out = dir() + "/stdout", err = dir() + "/stderr";
  const std::string cmd = prefix + (binary ? std::string(HS_BINARY) + " " : std::string()) + args + " >" + out +
                          " 2>" + err;
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
}

inline int lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

}  // namespace hs::test
