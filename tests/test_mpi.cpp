// slice under mpirun (cluster/mpi_run.h), with 1 to 4 ranks: the files are the single process's byte for
// byte, sweeps and every surface format, an orientable, a non-orientable and a bounded complex;
// its report the same but for the device and the times; and what it cannot do is refused once,
// by rank 0, with the same exit status on every rank.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_support.h"

namespace hs {
namespace {

using test::dir;
using test::run;
using test::slurp;

// mpirun with N ranks of hyperslice ARGS, in this test's folder (OpenMPI refuses root without
// the two variables; they change nothing for other users).
test::Result mpirun(int ranks, const std::string& args, const std::string& env = "") {
  return run(std::string(HS_MPIEXEC) + " -np " + std::to_string(ranks) + " --oversubscribe " + HS_BINARY + " " + args,
             false, "cd " + dir() + " && " + env + " OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 ");
}

test::Result here(const std::string& args) { return run(std::string(HS_BINARY) + " " + args, false, "cd " + dir() + " && "); }

std::string bytes_of(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

// Lines of ours (mpirun adds its own where a rank exits non-zero).
int our_lines(const std::string& err) {
  int n = 0;
  std::istringstream in(err);
  for (std::string line; std::getline(in, line);) n += line.rfind("hyperslice:", 0) == 0;
  return n;
}

// The JSON Lines of a report without what differs by design: the device and the times.
std::vector<nlohmann::json> reports(const std::string& text) {
  std::vector<nlohmann::json> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    nlohmann::json j = nlohmann::json::parse(line);
    for (const char* k : {"device", "ms", "ms_min"}) j.erase(k);
    out.push_back(j);
  }
  return out;
}

TEST(Mpi, SliceUnderMpirunWritesTheSingleProcessFilesByteForByte) {
  struct Model {
    const char* model;
    const char* sweep;
  };
  for (const Model& m : {Model{"torus3", "0.5:6.5:4"}, Model{"klein3", "-0.5:0.5:3"}, Model{"graph3", "0.2:2.5:3"}}) {
    const std::string name = m.model;
    ASSERT_EQ(here("mesh --model " + name + " --sites 2000 -q -o " + name + ".hsc").rc, 0) << name;
    ASSERT_EQ(here("validate " + name + ".hsc").rc, 0) << name;
    const test::Result one = here("slice " + name + ".hsc --sweep " + m.sweep + " -o one_" + name + ".vtp --json");
    ASSERT_EQ(one.rc, 0) << one.err;
    for (const int ranks : {1, 2, 3}) {
      const std::string many = "many" + std::to_string(ranks) + "_" + name;
      const test::Result r = mpirun(ranks, "slice " + name + ".hsc --sweep " + m.sweep + " -o " + many + ".vtp --json");
      ASSERT_EQ(r.rc, 0) << name << ", " << ranks << " ranks: " << r.err;
      EXPECT_EQ(reports(r.out), reports(one.out)) << name << ", " << ranks << " ranks";
      for (int k = 0; k < (name == "torus3" ? 4 : 3); ++k) {
        const std::string suffix = "_000" + std::to_string(k) + ".vtp";
        EXPECT_EQ(bytes_of(dir() + "/" + many + suffix), bytes_of(dir() + "/one_" + name + suffix))
            << name << ", " << ranks << " ranks, section " << k;
      }
      // The collection names the other files; it is the same but for their names.
      std::string pvd = slurp(dir() + "/" + many + ".pvd"), want = slurp(dir() + "/one_" + name + ".pvd");
      for (std::size_t at; (at = pvd.find(many)) != std::string::npos;) pvd.replace(at, many.size(), "one_" + name);
      EXPECT_EQ(pvd, want) << name;
    }
  }
  // PLY and OBJ too.
  for (const char* ext : {".ply", ".obj"}) {
    ASSERT_EQ(here(std::string("slice torus3.hsc --offset 2.9 -o one") + ext).rc, 0);
    ASSERT_EQ(mpirun(4, std::string("slice torus3.hsc --offset 2.9 -o many") + ext).rc, 0);
    EXPECT_EQ(bytes_of(dir() + "/many" + ext), bytes_of(dir() + "/one" + ext)) << ext;
    EXPECT_FALSE(bytes_of(dir() + "/one" + ext).empty());
  }
}

TEST(Mpi, WhatItCannotDoIsRefusedOnceWithTheSameStatusOnEveryRank) {
  ASSERT_EQ(here("mesh --sites 1000 -q -o t.hsc").rc, 0);
  // Never validated (the cache of validated files not read): no rank can validate the whole.
  test::Result r = mpirun(2, "slice t.hsc --offset 2.9", "HYPERSLICE_NO_CACHE=1");
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.err.find("not validated on this machine: run 'hyperslice validate t.hsc'"), std::string::npos) << r.err;
  EXPECT_EQ(our_lines(r.err), 1) << r.err;
  ASSERT_EQ(here("validate t.hsc").rc, 0);
  // The self-check needs the whole complex.
  r = mpirun(3, "slice t.hsc --offset 2.9 --crossings");
  EXPECT_NE(r.rc, 0);
  EXPECT_NE(r.err.find("--crossings: the self-check needs the whole complex"), std::string::npos) << r.err;
  EXPECT_EQ(our_lines(r.err), 1) << r.err;
  // Only slice runs distributed.
  r = mpirun(2, "info t.hsc");
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.err.find("only 'slice' runs under mpirun (2 ranks)"), std::string::npos) << r.err;
  EXPECT_EQ(our_lines(r.err), 1) << r.err;
  // A byte of the body changed: the ranks' block digests do not make the header's.
  {
    std::string bytes = bytes_of(dir() + "/t.hsc");
    bytes[bytes.size() - 7] ^= 1;
    std::ofstream(dir() + "/bad.hsc", std::ios::binary) << bytes;
  }
  r = mpirun(2, "slice bad.hsc --offset 2.9");
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.err.find("bad.hsc: digest: the data does not match its digest"), std::string::npos) << r.err;
  // Nothing written where the job is refused.
  r = mpirun(2, "slice bad.hsc --offset 2.9 -o out.vtp");
  EXPECT_FALSE(std::filesystem::exists(dir() + "/out.vtp"));
}

}  // namespace
}  // namespace hs
