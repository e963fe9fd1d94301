// Untrusted inputs (docs/DESIGN.md, "Trust and safety"): no data file, folder name or option
// value runs a command, changes what was asked, replaces what it should not, or takes work or
// memory without a bound. Every case is one a hostile user tried: each is reproduced here and
// must be refused in one line, or done right.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <random>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <type_traits>
#include <vector>

#include "cl/runtime.h"
#include "engine/engine.h"
#include "engine/hyperplane.h"
#include "complex/gluing.h"
#include "cli_support.h"
#include "files/atomic_file.h"
#include "files/child_process.h"
#include "complex/complex_file.h"
#include "files/signal_cleanup.h"
#include "meshing/description.h"
#include "meshing/mesher.h"
#include "test_support.h"
#include "topology/selfcheck.h"
#include "topology/timeline.h"

namespace hs {
namespace {

using test::dir;
using test::lines;
using test::Result;
using test::run;
using test::slurp;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

bool has_temporaries(const std::string& folder) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(folder, ec))
    if (e.path().filename().string().rfind(".hs-", 0) == 0) return true;
  return false;
}

// ---------------------------------------------------------------------------------------------
// 1. No shell, anywhere.

// The calls that hand a string to /bin/sh (or search PATH by themselves), outside comments.
std::vector<std::string> shell_calls(const std::string& text) {
  static const std::regex call(R"((\bstd::system|[^:_a-zA-Z]system|\bpopen|\bexecl[pe]?|\bexecvp)\s*\(|"/bin/sh")");
  std::vector<std::string> found;
  std::istringstream in(text);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    const std::string code = line.substr(0, line.find("//"));
    if (std::regex_search(code, call)) found.push_back(std::to_string(n) + ": " + line);
  }
  return found;
}

TEST(NoShell, TheScannerFindsEveryKindOfCall) {
  EXPECT_EQ(shell_calls("  std::system(cmd.c_str());\n").size(), 1u);
  EXPECT_EQ(shell_calls("  int r = system (\"ls\");\n").size(), 1u);
  EXPECT_EQ(shell_calls("  FILE* p = ::popen(c, \"r\");\n").size(), 1u);
  EXPECT_EQ(shell_calls("  execlp(\"ffmpeg\", ...);\n").size(), 1u);
  EXPECT_EQ(shell_calls("  execl(\"/bin/sh\", \"sh\", \"-c\", s, nullptr);\n").size(), 1u);
  EXPECT_TRUE(shell_calls("  // std::system and popen are never used\n").empty());
  EXPECT_TRUE(shell_calls("  ::execve(program, argv, envp);\n  filesystem::path p;\n").empty());
}

TEST(NoShell, NoSourceOfTheProgramStartsAShell) {
  std::size_t files = 0;
  for (const char* top : {"host", "mesh", "kernels", "bench"})
    for (const auto& e : fs::recursive_directory_iterator(std::string(HS_SOURCE_DIR) + "/" + top)) {
      const std::string ext = e.path().extension().string();
      if (ext != ".cpp" && ext != ".h" && ext != ".cl") continue;
      ++files;
      for (const std::string& hit : shell_calls(slurp(e.path().string())))
        ADD_FAILURE() << e.path().string() << ":" << hit << " (start programs by argument vector: files/child_process.h)";
    }
  EXPECT_GT(files, 100u);
}

TEST(ChildProcess, ArgumentsReachTheProgramVerbatim) {
  const std::string d = dir();
  ChildSpec spec;
  spec.program = find_program("echo");
  ASSERT_FALSE(spec.program.empty());
  spec.args = {"r';touch INJECTED;'", "$(touch INJECTED2)", "`touch INJECTED3`", "a b\tc", "Bob's sweep/"};
  spec.capture_stdout = true;
  spec.cwd = d;
  const ChildResult r = run_child(spec);
  ASSERT_TRUE(r.ok()) << r.describe(0);
  EXPECT_EQ(r.out, "r';touch INJECTED;' $(touch INJECTED2) `touch INJECTED3` a b\tc Bob's sweep/\n");
  for (const char* f : {"INJECTED", "INJECTED2", "INJECTED3"}) EXPECT_FALSE(fs::exists(d + "/" + f)) << f;
}

TEST(ChildProcess, EnvironmentAndExitStatusAndTheProgramsPath) {
  ChildSpec spec;
  spec.program = find_program("env");
  spec.env = {"HS_CHILD_TEST=1;id"};
  spec.capture_stdout = true;
  ChildResult r = run_child(spec);
  EXPECT_TRUE(r.ok());
  EXPECT_NE(r.out.find("HS_CHILD_TEST=1;id\n"), std::string::npos);
  spec = {};
  spec.program = find_program("false");
  r = run_child(spec);
  EXPECT_TRUE(r.exited);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.describe(0), "exit status 1");
  EXPECT_TRUE(find_program("hs-no-such-program").empty());
  EXPECT_TRUE(find_program("./hs-no-such-program").empty());
  spec.program = "/nonexistent/program";
  EXPECT_THROW(run_child(spec), std::runtime_error);
}

TEST(ChildProcess, TheTimeLimitKills) {
  ChildSpec spec;
  spec.program = find_program("sleep");
  spec.args = {"30"};
  spec.timeout_s = 0.3;
  const auto t0 = Clock::now();
  ChildResult r = run_child(spec);
  EXPECT_LT(seconds_since(t0), 5.0);
  EXPECT_TRUE(r.timed_out);
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.describe(spec.timeout_s).find("time limit"), std::string::npos);
  // And with stdout captured (the limit then runs in the read loop).
  spec.capture_stdout = true;
  r = run_child(spec);
  EXPECT_TRUE(r.timed_out);
}

// Whether process `pid` is gone (or a zombie, waiting for init to reap it).
bool gone(pid_t pid) {
  std::ifstream f("/proc/" + std::to_string(pid) + "/stat");
  if (!f) return true;
  std::string id, name, state;
  f >> id >> name >> state;
  return state == "Z";
}

TEST(ChildProcess, AChildDiesWithItsParent) {
  const std::string pidfile = dir() + "/child.pid";
  fs::remove(pidfile);
  const pid_t parent = ::fork();
  ASSERT_GE(parent, 0);
  if (parent == 0) {
    ChildSpec spec;
    spec.program = find_program("sh");
    spec.args = {"-c", "echo $$ > '" + pidfile + "'; exec sleep 30"};
    run_child(spec);
    ::_exit(0);
  }
  pid_t child = 0;
  for (int k = 0; k < 500 && child == 0; ++k) {
    std::ifstream(pidfile) >> child;
    if (child == 0) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_GT(child, 0);
  ::kill(parent, SIGKILL);
  ::waitpid(parent, nullptr, 0);
  bool dead = false;
  for (int k = 0; k < 300 && !dead; ++k) {
    dead = gone(child);
    if (!dead) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_TRUE(dead) << "the child " << child << " outlived its killed parent";
  if (!dead) ::kill(child, SIGKILL);
}

// ---------------------------------------------------------------------------------------------
// 2. Only MSH reaches Gmsh, and Gmsh can start no program.

#if HS_WITH_GMSH
std::string gmsh_helper() { return fs::path(HS_BINARY).parent_path().string() + "/hyperslice-gmsh"; }

TEST(GmshWall, AScriptNamedMshIsRefusedBeforeGmshSeesIt) {
  const std::string d = dir();
  std::ofstream(d + "/x.msh") << "SystemCall \"touch " << d << "/proof.txt\";\n";
  std::ofstream(d + "/loop.msh") << "For i In {1:1e15}\nEndFor\n";
  for (const char* name : {"x.msh", "loop.msh"}) {
    const auto t0 = Clock::now();
    const Result r = run("import " + d + "/" + name + " --field T -q -o " + d + "/x.hsc");
    EXPECT_EQ(r.rc, 1) << name;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find("not an MSH file"), std::string::npos) << r.err;
    EXPECT_LT(seconds_since(t0), 10.0) << name;
  }
  EXPECT_FALSE(fs::exists(d + "/proof.txt"));
  EXPECT_FALSE(fs::exists(d + "/x.hsc"));
}

TEST(GmshWall, DeclaredCountsBeyondTheFileAreRefusedBeforeGmshAllocates) {
  // A hundred bytes declaring a billion nodes: Gmsh took 23 GB and 144 s before it gave up.
  const std::string d = dir();
  for (const std::string& body :
       {std::string("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 1000000000 1 1000000000\n3 1 0 1000000000\n1\n"),
        std::string("$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n1000000000\n1 0 0 0\n"),
        std::string("$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n1\n1 0 0 0\n$EndNodes\n$Elements\n900000000\n"),
        std::string("$NOD\n1000000000\n1 0 0 0\n")}) {
    std::ofstream(d + "/huge.msh") << body;
    const auto t0 = Clock::now();
    const Result r = run("import " + d + "/huge.msh --field T -q -o " + d + "/huge.hsc", true, "timeout 60 ");
    EXPECT_EQ(r.rc, 1) << body;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find("more than the file's"), std::string::npos) << r.err;
    EXPECT_LT(seconds_since(t0), 10.0);
  }
}

TEST(GmshWall, TheHelperCanStartNoProgramEvenOnAScript) {
  // The second wall, without the first: the helper itself given a .geo script.
  const std::string d = dir();
  std::ofstream(d + "/x.geo") << "SystemCall \"touch " << d << "/proof.txt\";\nShell \"touch " << d << "/proof2.txt\";\n";
  ChildSpec spec;
  spec.program = gmsh_helper();
  spec.args = {"read", d + "/x.geo", d + "/answer"};
  spec.timeout_s = 60;
  run_child(spec);
  EXPECT_FALSE(fs::exists(d + "/proof.txt"));
  EXPECT_FALSE(fs::exists(d + "/proof2.txt"));
}

#endif

#if HS_WITH_VTK
TEST(Readers, AReaderPastItsTimeLimitIsStoppedAndNamed) {
  const std::string d = dir();
  std::ofstream(d + "/t.vtk") << "# vtk DataFile Version 3.0\nx\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 4 double\n"
                                 "0 0 0\n1 0 0\n0 1 0\n0 0 1\nCELLS 1 5\n4 0 1 2 3\nCELL_TYPES 1\n10\n"
                                 "POINT_DATA 4\nSCALARS T double 1\nLOOKUP_TABLE default\n1\n2\n3\n4\n";
  Result r = run("import " + d + "/t.vtk --field T -q -o " + d + "/t.hsc");
  ASSERT_EQ(r.rc, 0) << r.err;
  r = run("import " + d + "/t.vtk --field T -q -o " + d + "/t2.hsc", true, "HS_READER_TIMEOUT_S=0.001 ");
  EXPECT_EQ(r.rc, 1);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("VTK ran past its time limit"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d + "/t2.hsc"));
}
#endif

#if HS_WITH_GMSH
TEST(GmshWall, TheHelperRemovesItsScratchFolderWhenStopped) {
  const std::string d = dir(), scratch = d + "/hyperslice-reader-test";
  fs::create_directories(scratch);
  std::ofstream(d + "/loop.geo") << "For i In {1:1e15}\nEndFor\n";
  std::ofstream(scratch + "/stderr") << "";
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const std::string helper = gmsh_helper(), geo = d + "/loop.geo", out = scratch + "/mesh.bin";
    ::execl(helper.c_str(), helper.c_str(), "read", geo.c_str(), out.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  ::kill(pid, SIGTERM);
  int status = 0;
  ::waitpid(pid, &status, 0);
  EXPECT_FALSE(fs::exists(scratch)) << "the helper left its scratch folder";
}
#endif

// ---------------------------------------------------------------------------------------------
// 3. Formulas are expressions only.

std::string write_description(const std::string& name, const std::string& from, const std::string& to) {
  std::string text = slurp(std::string(HS_SOURCE_DIR) + "/mesh/models/torus3.toml");
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  const std::string path = dir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

std::string load_error(const std::string& path) {
  try {
    load_model_description(path);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "accepted";
}

TEST(Formulas, AssignmentsAndListsAreRefusedEverywhere) {
  const std::string range = "range = [\"0\", \"2*_pi\"]";
  const std::map<std::string, std::pair<std::string, std::string>> cases = {
      {"range", {range, "range = [\"0\", \"(b=0.5)*0 + 2*_pi\"]"}},
      {"require", {"\"b > 1\"", "\"sin(b=1.5) < 2\""}},
      {"immersion", {"z = \"sin(theta)\"", "z = \"(a=5)*0 + sin(theta)\""}},
      {"compound", {"z = \"sin(theta)\"", "z = \"sin(theta) + (a+=1)*0\""}},
      {"axis", {"z = \"sin(theta)\"", "z = \"(theta=1)*0 + sin(theta)\""}},
  };
  for (const auto& [name, edit] : cases) {
    const std::string e = load_error(write_description(name + ".toml", edit.first, edit.second));
    EXPECT_NE(e.find("an assignment"), std::string::npos) << name << ": " << e;
  }
  const std::string list = load_error(write_description("list.toml", "z = \"sin(theta)\"", "z = \"1,2\""));
  EXPECT_NE(list.find("a list of 2 expressions"), std::string::npos) << list;
  // Comparisons are not assignments.
  EXPECT_EQ(load_error(write_description("cmp.toml", "\"b > 1\"", "\"(b >= 1) == 1 && b != 0 && b <= 100\"")), "accepted");
}

TEST(Formulas, ARequireThatIsNotTrueFailsNaNIncluded) {
  for (const std::string cond : {"sqrt(-1) > 0", "sqrt(-1)", "0", "b - 2"}) {
    const std::string e = load_error(write_description("nan.toml", "\"b > 1\"", "\"" + cond + "\""));
    EXPECT_NE(e.find("the theta-circle of radius 1"), std::string::npos) << cond << ": " << e;
  }
}

TEST(Formulas, TheProvenanceRecordsEveryParameterExactly) {
  for (const double a : {4.0000001, 4.1, 1.0 / 3.0 + 4.0}) {
    std::ostringstream text;
    text << std::setprecision(17) << "a = " << a;
    const Model m = load_model_description(write_description("exact.toml", "a = 4.0", text.str()));
    const std::string d = m.describe();
    const std::size_t at = d.find(" a=");
    ASSERT_NE(at, std::string::npos) << d;
    EXPECT_EQ(std::stod(d.substr(at + 3)), a) << d;
  }
  EXPECT_EQ(make_torus3().describe(), "torus3 a=4 b=2");
}

TEST(Formulas, DescriptionsAreRegularFilesOfASaneSize) {
  const std::string d = dir();
  fs::remove(d + "/fifo.toml");
  ASSERT_EQ(::mkfifo((d + "/fifo.toml").c_str(), 0600), 0);
  EXPECT_NE(load_error(d + "/fifo.toml").find("not a regular file"), std::string::npos);
  const std::string huge = write_description("huge.toml", "z = \"sin(theta)\"", "z = \"" + std::string(1 << 20, '1') + "\"");
  EXPECT_NE(load_error(huge).find("a description file is at most"), std::string::npos);
  // A folder of models with a FIFO among them lists without blocking.
  const auto t0 = Clock::now();
  const std::vector<DescribedModel> listed = list_model_descriptions(d);
  EXPECT_LT(seconds_since(t0), 5.0);
  for (const auto& m : listed) EXPECT_EQ(m.file.find("fifo.toml"), std::string::npos);
}

TEST(Formulas, MessagesAreOneLineWithControlCharactersEscapedAndLongInputsCut) {
  // A require that fails, whose message holds an escape sequence and a newline.
  const std::string ctrl = write_description(
      "ctrl.toml", "\"b > 1\" = \"the theta-circle of radius 1 would cross the psi-axis\"",
      "\"b > 3\" = \"red \\u001b[31m\\nsecond line\"");
  Result r = run("mesh --model " + ctrl + " --sites 600 -q -o " + dir() + "/c.hsc");
  EXPECT_EQ(r.rc, 1);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_EQ(r.err.find('\x1b'), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("\\x1b[31m\\nsecond line"), std::string::npos) << r.err;
  const std::string longer =
      write_description("long.toml", "z = \"sin(theta)\"", "z = \"" + std::string(500000, '1') + " +\"");
  r = run("mesh --model " + longer + " --sites 600 -q -o " + dir() + "/c.hsc");
  EXPECT_EQ(r.rc, 1);
  EXPECT_EQ(lines(r.err), 1);
  EXPECT_LT(r.err.size(), 2500u) << r.err.substr(0, 400);
  EXPECT_NE(r.err.find("more)"), std::string::npos) << r.err.substr(0, 400);
}

// ---------------------------------------------------------------------------------------------
// 8. One line: a failed kernel build gives its first error, never the source.

TEST(Messages, AKernelBuildFailureIsItsFirstError) {
  const std::string log =
      "<source>:1:1: warning: unused variable\n<source>:12:3: error: use of undeclared identifier 'x'\n"
      "<source>:13:3: error: expected ';'\n2 errors generated.\n";
  EXPECT_EQ(first_build_error(log), "<source>:12:3: error: use of undeclared identifier 'x'");
  EXPECT_EQ(first_build_error("\nsomething odd happened\nand more\n"), "something odd happened");
  EXPECT_EQ(first_build_error(""), "(no build log)");
  // A program that does not build, on the real device: one line naming the first error.
  const ClRuntime runtime;
  try {
    runtime.build("kernel void broken(global int* x) { x[0] = undeclared_name; }", "broken");
    ADD_FAILURE() << "a broken program built";
  } catch (const NoOpenClDevice&) {
    ADD_FAILURE() << "the build failure was taken for a missing device";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    EXPECT_NE(what.find("undeclared_name"), std::string::npos) << what;
    EXPECT_LT(what.size(), 600u) << what;
  }
}

// One root, and each kind where its caller acts on it: a file that cannot be read, an output
// that cannot be written, an argument out of range, a device that does not exist, a program
// that does not build (none of them taken for a missing device).
TEST(Messages, EveryErrorHasOneRootAndTheKindItsCallerActsOn) {
  static_assert(std::is_base_of_v<Error, FileError> && std::is_base_of_v<FileError, OutputError>);
  static_assert(std::is_base_of_v<Error, ArgumentError> && std::is_base_of_v<Error, DeviceError>);
  static_assert(std::is_base_of_v<DeviceError, NoOpenClDevice> && std::is_base_of_v<Error, GluingError>);
  static_assert(std::is_base_of_v<std::runtime_error, Error>);
  const std::string missing = std::string(HS_TEST_TMP) + "/no-such-file.hsc";
  EXPECT_THROW(load_complex(missing), FileError);
  try {
    load_complex(missing);
  } catch (const OutputError&) {
    ADD_FAILURE() << "reading a missing file is not an output error";
  } catch (const FileError&) {
  }
  EXPECT_THROW(write_file_atomically(std::string(HS_TEST_TMP) + "/no-such-folder/x.txt", [](std::ostream& o) { o << "x"; }),
               OutputError);
  EXPECT_THROW(Hyperplane::make({0, 0, 0, 0}, 1.0), ArgumentError);
  EngineOptions o;
  o.backend = Backend::Auto;
  o.device = 9;
  try {
    make_engine(test::torus3(600), o);
    ADD_FAILURE() << "device 9 exists";
  } catch (const NoOpenClDevice&) {
    ADD_FAILURE() << "a device out of range was taken for no device at all";
  } catch (const DeviceError& e) {
    EXPECT_NE(std::string(e.what()).find("--device 9"), std::string::npos) << e.what();
  }
  const ClRuntime runtime;
  EXPECT_THROW(runtime.build("kernel void broken(global int* x) { x[0] = undeclared_name; }", "broken"), DeviceError);
}

// ---------------------------------------------------------------------------------------------
// 5. Numbers that mean nothing are refused.

TEST(Numbers, EmptyNaNAndOutOfRangeOptionValuesAreRefused) {
  const std::string c = dir() + "/s.hsc";
  ASSERT_EQ(run("mesh --model sphere3 --level 1 -q -o " + c).rc, 0);
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"mesh --model sphere3 --level \"\" -o " + dir() + "/x.hsc", "--level: an empty value"},
      {"slice " + c + " --offset \"\"", "--offset: an empty value"},
      {"mesh --seed \"\" -o " + dir() + "/x.hsc", "--seed: an empty value"},
      {"slice " + c + " --near-miss nan", "not a finite number"},
      {"slice " + c + " --offset inf", "not a finite number"},
      {"mesh --seed 18446744073709551616 -o " + dir() + "/x.hsc", "out of range"},
      {"mesh --seed -1 -o " + dir() + "/x.hsc", "negative"},
  };
  for (const auto& [cmd, what] : cases) {
    const Result r = run(cmd);
    EXPECT_EQ(r.rc, 2) << cmd << ": " << r.err;
    EXPECT_EQ(lines(r.err), 1) << cmd << ": " << r.err;
    EXPECT_NE(r.err.find(what), std::string::npos) << cmd << ": " << r.err;
  }
  EXPECT_FALSE(fs::exists(dir() + "/x.hsc"));
}

TEST(Numbers, AFieldScaleThatUnderflowsIsRefusedInTheFileToo) {
  TetComplex c = test::sphere3(1);
  c.field_name = "T";
  c.field_scale = 5e-324;  // subnormal: every T = w / K infinite
  const std::string path = dir() + "/k.hsc";
  save_complex(c, path);
  try {
    load_complex(path);
    ADD_FAILURE() << "a subnormal field scale was accepted";
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("field scale"), std::string::npos) << e.what();
  }
  c.field_scale = 0.5;
  save_complex(c, path);
  EXPECT_NO_THROW(load_complex(path));
}

TEST(Numbers, TheAllZeroComplexIsNotCalledEmbedded) {
  TetComplex c = test::sphere3(1);
  for (auto& p : c.position) p = glm::vec4(0.0f);
  EXPECT_EQ(estimate_selfcheck(c).degenerate, c.num_tets());
  try {
    check_selfcheck_input(c);
    ADD_FAILURE() << "the all-zero complex was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("no 3-volume"), std::string::npos) << e.what();
  }
  EXPECT_EQ(estimate_selfcheck(test::sphere3(1)).degenerate, 0);
  EXPECT_NO_THROW(check_selfcheck_input(test::sphere3(1)));
}

// A box description: axis 0 spans [0, THIN], the others [0, 2 pi]; free faces, a graph.
std::string box_description(const std::string& thin, const std::string& faces = "free") {
  const std::string path = dir() + "/box_" + std::to_string(std::hash<std::string>{}(thin + faces)) + ".toml";
  std::ofstream(path) << "name = \"box\"\n[[axis]]\nname = \"u\"\nrange = [\"0\", \"" << thin << "\"]\nfaces = \"" << faces
                      << "\"\n[[axis]]\nname = \"v\"\nrange = [\"0\", \"2*_pi\"]\nfaces = \"free\"\n"
                      << "[[axis]]\nname = \"s\"\nrange = [\"0\", \"2*_pi\"]\nfaces = \"free\"\n"
                      << "[immersion]\nx = \"u\"\ny = \"v\"\nz = \"s\"\nw = \"sin(v) + s\"\n";
  return path;
}

TEST(Bounds, SitesAreHonouredOnAnyBoxOrTheBoxIsRefused) {
  // Resolvable boxes, thick and moderately thin: the sites asked for, within 10 %.
  for (const std::string thin : {"2*_pi", "1", "0.5"}) {
    SiteOptions o;
    o.sites = 3000;
    o.seed = test::seed();
    MeshReport report;
    const TetComplex c = mesh_model(load_model_description(box_description(thin)), o, &report);
    EXPECT_NEAR(double(report.sites), 3000.0, 300.0) << thin;
    EXPECT_GT(c.num_tets(), 0);
  }
  // Thin slabs: refused at once, naming the axis and the count that would fit.
  for (const std::string thin : {"1e-4", "2e-5", "1e-10", "1e-300"}) {
    const auto t0 = Clock::now();
    const Result r = run("mesh --model " + box_description(thin) + " --sites 600 -q -o " + dir() + "/thin.hsc", true,
                         "timeout 60 ");
    EXPECT_EQ(r.rc, 1) << thin << ": " << r.err;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find("too few for this box"), std::string::npos) << thin << ": " << r.err;
    EXPECT_NE(r.err.find("too thin"), std::string::npos) << thin << ": " << r.err;
    EXPECT_LT(seconds_since(t0), 20.0) << thin;
  }
  EXPECT_FALSE(fs::exists(dir() + "/thin.hsc"));
}

TEST(Bounds, TwoFlippedPairsOfFacesAreNamedAsUnsupported) {
  const std::string path = dir() + "/rp2s1.toml";
  std::ofstream(path) << "name = \"RP2 x S1\"\n[[axis]]\nname = \"u\"\nrange = [\"0\", \"1\"]\nfaces = \"flip psi\"\n"
                      << "[[axis]]\nname = \"psi\"\nrange = [\"0\", \"1\"]\nfaces = \"flip u\"\n"
                      << "[[axis]]\nname = \"theta\"\nrange = [\"0\", \"2*_pi\"]\nfaces = \"periodic\"\n"
                      << "[immersion]\nx = \"u\"\ny = \"psi\"\nz = \"cos(theta)\"\nw = \"sin(theta)\"\n";
  const std::string e = load_error(path);
  EXPECT_NE(e.find("two flipped pairs of faces"), std::string::npos) << e;
  EXPECT_EQ(e.find("too coarse"), std::string::npos) << e;
}

TEST(Bounds, SelfCheckEstimatesADenseImageAndRefusesIt) {
  // 65,536 tetrahedra at random positions: about 2 billion candidate pairs.
  TetComplex c = test::sphere3(4);
  std::mt19937_64 rng(test::seed());
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  for (auto& p : c.position) p = glm::vec4(u(rng), u(rng), u(rng), u(rng));
  const auto t0 = Clock::now();
  const SelfCheckEstimate e = estimate_selfcheck(c);
  EXPECT_LT(seconds_since(t0), 5.0);
  EXPECT_GT(e.candidate_pairs, 1e9);
  EXPECT_THROW(check_selfcheck_input(c), std::invalid_argument);
  // An embedded complex: a few candidates per tetrahedron, accepted.
  const SelfCheckEstimate good = check_selfcheck_input(test::torus3(2000));
  EXPECT_LT(good.candidate_pairs, 200.0 * double(test::torus3(2000).num_tets()));
  // From the command line: one line with the estimate, quickly.
  const std::string path = dir() + "/dense.hsc";
  save_complex(c, path);
  const Result r = run("selfcheck " + path);
  EXPECT_EQ(r.rc, 1) << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("candidate pairs"), std::string::npos) << r.err;
}

TEST(Bounds, ATimelineOfNoisyHeightsTakesBoundedSlices) {
  // Noise on w makes most vertices critical: thousands of events.
  TetComplex c = test::torus3(6500);
  std::mt19937_64 rng(test::seed());
  std::uniform_real_distribution<float> noise(-0.3f, 0.3f);
  for (auto& p : c.position) p.w += noise(rng);
  auto engine = make_engine(c, {Backend::Serial});
  const Hyperplane h = Hyperplane::make({0, 0, 0, 1}, 0.0);
  TimelineOptions o;
  o.max_slices = 100;  // the noise gives some hundreds of events here; the bound is the same at any size
  std::size_t progress_calls = 0, total_seen = 0;
  o.progress = [&](std::size_t, std::size_t total) { ++progress_calls, total_seen = total; };
  const Timeline tl = compute_timeline(*engine, h, o);
  ASSERT_GT(tl.events.size(), o.max_slices) << "the noise made too few events to test the bound";
  std::size_t sliced = 0;
  for (std::size_t i = 1; i + 1 < tl.intervals.size(); ++i) sliced += tl.intervals[i].sliced;
  EXPECT_LE(sliced, static_cast<std::size_t>(1.0 / o.min_persistence) + 1);
  EXPECT_EQ(progress_calls, sliced);
  EXPECT_EQ(total_seen, sliced);
  EXPECT_TRUE(tl.disagreements.empty()) << tl.disagreements.front();
  EXPECT_EQ(tl.merged.front().shape.describe(), "empty");
  EXPECT_EQ(tl.merged.back().shape.describe(), "empty");
  // The Euler characteristic of every interval, sliced or not, is Morse's sum below it.
  std::int64_t euler = 0;
  for (std::size_t i = 0; i + 1 < tl.intervals.size(); ++i) {
    EXPECT_EQ(tl.intervals[i].shape.euler, euler) << i;
    euler += tl.events[i].predicted_euler_change;
  }
  // Unbounded on the clean torus: the same merged timeline as the bounded one.
  auto clean = make_engine(test::torus3(2000), {Backend::Serial});
  TimelineOptions all, few;
  all.max_slices = 0;
  few.max_slices = 1;
  const Timeline a = compute_timeline(*clean, h, all), b = compute_timeline(*clean, h, few);
  ASSERT_EQ(a.merged.size(), b.merged.size());
  for (std::size_t k = 0; k < a.merged.size(); ++k) EXPECT_EQ(a.merged[k].shape.describe(), b.merged[k].shape.describe());
}

// ---------------------------------------------------------------------------------------------
// 6. Outputs.

TEST(Outputs, AForeignLinkInAStickyWorldWritableFolderIsNotFollowed) {
  if (::geteuid() != 0) GTEST_SKIP() << "needs root to make a link owned by another user";
  const std::string d = dir(), sticky = d + "/sticky", victim = d + "/victim.hsc", link = sticky + "/out.hsc";
  fs::remove_all(sticky);
  fs::create_directories(sticky);
  ASSERT_EQ(::chmod(sticky.c_str(), 01777), 0);
  std::ofstream(victim) << "precious";
  fs::create_symlink(victim, link);
  ASSERT_EQ(::lchown(link.c_str(), 65534, 65534), 0);
  Result r = run("mesh --model sphere3 --level 0 -q -o " + link);
  EXPECT_EQ(r.rc, 1) << r.err;
  EXPECT_NE(r.err.find("protected_symlinks"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(victim), "precious");
  EXPECT_FALSE(has_temporaries(sticky));
  // The user's own link (here root's, the folder's owner too) is followed as before.
  ASSERT_EQ(::lchown(link.c_str(), 0, 0), 0);
  r = run("mesh --model sphere3 --level 0 -q -o " + link);
  EXPECT_EQ(r.rc, 0) << r.err;
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_NO_THROW(load_complex(victim));
}

TEST(Outputs, TheSameFileNamedTwiceIsRefused) {
  const std::string d = dir();
  fs::remove(d + "/same.hsc");
  Result r = run("mesh --model sphere3 --level 2 -q -o " + d + "/same.hsc --vtu " + d + "/./same.hsc");
  EXPECT_EQ(r.rc, 1) << r.err;
  EXPECT_NE(r.err.find("same file"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d + "/same.hsc"));
  // Through a link, to a file that exists.
  ASSERT_EQ(run("mesh --model sphere3 --level 1 -q -o " + d + "/same.hsc").rc, 0);
  const std::string before = slurp(d + "/same.hsc");
  fs::remove(d + "/alias.vtu");
  fs::create_symlink(d + "/same.hsc", d + "/alias.vtu");
  r = run("mesh --model sphere3 --level 2 -q -o " + d + "/same.hsc --vtu " + d + "/alias.vtu");
  EXPECT_EQ(r.rc, 1) << r.err;
  EXPECT_EQ(slurp(d + "/same.hsc"), before);
  EXPECT_FALSE(has_temporaries(d));
  // The library's own guard, for every multi-file output.
  OutputSet set;
  set.add(d + "/one.txt", [](std::ostream& o) { o << "1"; });
  EXPECT_THROW(set.add(d + "/../" + fs::path(d).filename().string() + "/one.txt", [](std::ostream& o) { o << "2"; }),
               FileError);
}

TEST(Outputs, ASignalRemovesTheStagedTemporaries) {
  const std::string d = dir() + "/staged";
  fs::remove_all(d);
  fs::create_directories(d);
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    remove_registered_on_signals();
    OutputSet set;
    for (int k = 0; k < 50; ++k) set.add(d + "/f" + std::to_string(k), [](std::ostream& o) { o << "data"; });
    OutputFolder folder(d + "/made");
    folder.create();
    ::raise(SIGTERM);
    ::_exit(0);  // not reached
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM) << "the process did not end by its signal";
  EXPECT_FALSE(has_temporaries(d));
  EXPECT_FALSE(fs::exists(d + "/f0"));
  EXPECT_FALSE(fs::exists(d + "/made"));
}

TEST(Outputs, ASweepStoppedBySigtermLeavesNothingBehind) {
  const std::string d = dir(), c = d + "/t.hsc", out = d + "/sweep";
  ASSERT_EQ(run("mesh --sites 2000 -q -o " + c).rc, 0);
  fs::remove_all(out);
  fs::create_directories(out);
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const std::string sweep = "0.1:6:50000", o = out + "/s.ply";
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 1), ::dup2(null, 2);
    ::execl(HS_BINARY, HS_BINARY, "slice", c.c_str(), "--sweep", sweep.c_str(), "-o", o.c_str(), "--backend", "serial",
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  bool staged = false;
  for (int k = 0; k < 3000 && !staged; ++k) {
    staged = fs::exists(out) && has_temporaries(out);
    if (!staged) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  ::kill(pid, SIGTERM);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(staged) << "the sweep staged nothing to stop";
  EXPECT_TRUE(WIFSIGNALED(status)) << "the sweep ended before the signal";
  EXPECT_FALSE(has_temporaries(out));
  EXPECT_TRUE(fs::is_empty(out)) << "a stopped sweep left sections (they land together or not at all)";
}

TEST(Outputs, FifosNeverBlockAndStdoutIntoAPipeWorks) {
  const std::string d = dir(), fifo = d + "/out.hsc";
  fs::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // Nobody reads: a clear error after the wait, not a hang.
  const auto t0 = Clock::now();
  Result r = run("mesh --model sphere3 --level 1 -q -o " + fifo, true, "timeout 60 ");
  EXPECT_EQ(r.rc, 1) << r.err;
  EXPECT_NE(r.err.find("nobody reads"), std::string::npos) << r.err;
  EXPECT_LT(seconds_since(t0), 30.0);
  // A reader: written through.
  r = run("sh -c 'cat " + fifo + " > " + d + "/read.hsc & " + HS_BINARY + " mesh --model sphere3 --level 1 -q -o " + fifo +
              "; wait'",
          false);
  EXPECT_EQ(r.rc, 0) << r.err;
  EXPECT_EQ(load_complex(d + "/read.hsc").num_tets(), 128);
  // /dev/stdout into a pipe: the data goes there, the report to stderr.
  r = run(std::string(HS_BINARY) + " mesh --model sphere3 --level 1 -o /dev/stdout 2>" + d + "/report | cat", false);
  EXPECT_EQ(r.rc, 0) << r.err;
  std::ofstream(d + "/piped.hsc") << r.out;
  EXPECT_EQ(load_complex(d + "/piped.hsc").num_tets(), 128);
  EXPECT_NE(slurp(d + "/report").find("meshed sphere3"), std::string::npos);
}

}  // namespace
}  // namespace hs
