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

#if HS_WITH_VTK
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPPolyDataReader.h>
#endif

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

// The JSON Lines of a report without what differs by design: the device, the times and the
// ranks' figures.
std::vector<nlohmann::json> reports(const std::string& text) {
  std::vector<nlohmann::json> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    nlohmann::json j = nlohmann::json::parse(line);
    for (const char* k : {"device", "ms", "ms_min", "ranks"}) j.erase(k);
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
      // Each rank's figures, on rank 0's report: the deal covers the complex once, and the own
      // tetrahedra cut are the section's.
      std::istringstream lines(r.out);
      for (std::string line; std::getline(lines, line);) {
        const nlohmann::json j = nlohmann::json::parse(line);
        if (ranks == 1) {
          EXPECT_FALSE(j.contains("ranks"));
          continue;
        }
        ASSERT_EQ(j["ranks"].size(), std::size_t(ranks)) << line;
        std::int64_t own = 0, cut = 0;
        for (int k = 0; k < ranks; ++k) {
          const nlohmann::json& f = j["ranks"][k];
          EXPECT_EQ(f["rank"], k);
          EXPECT_GT(f["ghost_tets"].get<std::int64_t>(), 0);
          EXPECT_GE(f["slice_ms"].get<double>(), 0.0);
          own += f["own_tets"].get<std::int64_t>();
          cut += f["cut_tets"].get<std::int64_t>();
        }
        EXPECT_EQ(own, j["tets"].get<std::int64_t>());
        EXPECT_EQ(cut, j["active_tets"].get<std::int64_t>());
      }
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

// A cube of n^3 cells, each cut into the 6 tetrahedra of its Kuhn subdivision (the paths from
// corner 0 to corner 7 along the axes, so that neighbouring cubes agree on their faces), with
// the point field F = x^2 + y^2 + z^2 (centred), as a legacy VTK file.
void write_kuhn_box(const std::string& path, int n) {
  std::ofstream f(path);
  const int m = n + 1;
  f << "# vtk DataFile Version 3.0\nkuhn box\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS " << m * m * m << " double\n";
  for (int z = 0; z < m; ++z)
    for (int y = 0; y < m; ++y)
      for (int x = 0; x < m; ++x) f << x << ' ' << y << ' ' << z << '\n';
  const int cells = 6 * n * n * n;
  f << "CELLS " << cells << ' ' << 5 * cells << '\n';
  const int axes[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x)
        for (const auto& a : axes) {
          int c[3] = {x, y, z};
          f << 4;
          for (int step = 0; step < 4; ++step) {
            if (step > 0) ++c[a[step - 1]];
            f << ' ' << c[0] + m * (c[1] + m * c[2]);
          }
          f << '\n';
        }
  f << "CELL_TYPES " << cells << '\n';
  for (int k = 0; k < cells; ++k) f << "10\n";
  f << "POINT_DATA " << m * m * m << "\nSCALARS F double 1\nLOOKUP_TABLE default\n";
  const double h = 0.5 * n;
  for (int z = 0; z < m; ++z)
    for (int y = 0; y < m; ++y)
      for (int x = 0; x < m; ++x) f << ((x - h) * (x - h) + (y - h) * (y - h) + (z - h) * (z - h)) / (h * h) << '\n';
}

// An imported mesh with a field: its isosurfaces under mpirun are the single process's files.
TEST(Mpi, IsosurfacesOfAnImportedFieldAreTheSingleProcesss) {
  write_kuhn_box(dir() + "/kuhn.vtk", 12);
  ASSERT_EQ(here("import kuhn.vtk --field F -q -o kuhn.hsc").rc, 0);
  ASSERT_EQ(here("validate kuhn.hsc").rc, 0);
  const test::Result one = here("slice kuhn.hsc --isovalues 0.3:1.5:3 -o iso_one.vtp --json");
  ASSERT_EQ(one.rc, 0) << one.err;
  for (const int ranks : {2, 4}) {
    const std::string many = "iso" + std::to_string(ranks);
    const test::Result r = mpirun(ranks, "slice kuhn.hsc --isovalues 0.3:1.5:3 -o " + many + ".vtp --json");
    ASSERT_EQ(r.rc, 0) << r.err;
    EXPECT_EQ(reports(r.out), reports(one.out)) << ranks << " ranks";
    for (int k = 0; k < 3; ++k) {
      const std::string suffix = "_000" + std::to_string(k) + ".vtp";
      EXPECT_EQ(bytes_of(dir() + "/" + many + suffix), bytes_of(dir() + "/iso_one" + suffix)) << ranks << " ranks, " << k;
    }
  }
  // The spheres F = 0.3 and 0.9 inside the box, F = 1.5 cut by it (a surface with boundary).
  const std::vector<nlohmann::json> j = reports(one.out);
  ASSERT_EQ(j.size(), 3u);
  EXPECT_EQ(j[0]["euler"], 2);
  EXPECT_EQ(j[1]["euler"], 2);
  EXPECT_EQ(j[2]["watertight"], false);
}

// The count of triangles in a .vtp piece, from its own field data ("triangles").
int piece_triangles(const std::string& path) {
  const std::string text = slurp(path);
  const std::size_t at = text.find("Name=\"triangles\"");
  if (at == std::string::npos) return -1;
  const std::size_t value = text.find('>', at) + 1;
  return std::stoi(text.substr(value, text.find('<', value) - value));
}

// -o OUT.pvtp: a ParaView parallel file, each rank's piece written by that rank (OUT_R.vtp),
// rank 0 writing the index; in one process, one piece. VTK's own parallel reader reads every
// one as the single process's section: the same triangles (the pieces' vertices on shared
// edges are repeated, one per piece).
TEST(Mpi, ParallelFilesHaveOnePiecePerRankThatVtkReadsAsTheSection) {
  ASSERT_EQ(here("mesh --sites 2000 -q -o p.hsc").rc, 0);
  ASSERT_EQ(here("validate p.hsc").rc, 0);
  const test::Result one = here("slice p.hsc --offset 2.9 --json");
  ASSERT_EQ(one.rc, 0) << one.err;
  const int triangles = nlohmann::json::parse(one.out)["triangles"];
  ASSERT_GT(triangles, 1000);
  for (const int ranks : {1, 3}) {
    const std::string out = "par" + std::to_string(ranks);
    const test::Result r = ranks == 1 ? here("slice p.hsc --offset 2.9 -o " + out + ".pvtp")
                                      : mpirun(ranks, "slice p.hsc --offset 2.9 -o " + out + ".pvtp");
    ASSERT_EQ(r.rc, 0) << r.err;
    int sum = 0;
    for (int k = 0; k < ranks; ++k) {
      const std::string piece = dir() + "/" + out + "_" + std::to_string(k) + ".vtp";
      ASSERT_TRUE(std::filesystem::exists(piece)) << piece;
      const int n = piece_triangles(piece);
      EXPECT_GT(n, 0) << piece;
      sum += n;
      EXPECT_NE(slurp(dir() + "/" + out + ".pvtp").find("<Piece Source=\"" + out + "_" + std::to_string(k) + ".vtp\"/>"),
                std::string::npos);
    }
    EXPECT_FALSE(std::filesystem::exists(dir() + "/" + out + "_" + std::to_string(ranks) + ".vtp"));
    EXPECT_EQ(sum, triangles) << ranks << " ranks";
#if HS_WITH_VTK
    vtkNew<vtkXMLPPolyDataReader> reader;
    reader->SetFileName((dir() + "/" + out + ".pvtp").c_str());
    reader->Update();
    vtkPolyData* data = reader->GetOutput();
    EXPECT_EQ(data->GetNumberOfPolys(), triangles) << ranks << " ranks";
    EXPECT_GE(data->GetNumberOfPoints(), nlohmann::json::parse(one.out)["vertices"].get<int>());
    for (const char* name : {"Normals", "angle", "rgb"}) EXPECT_NE(data->GetPointData()->GetArray(name), nullptr) << name;
#endif
  }
  // A sweep: one parallel file per offset, and the collection names them.
  ASSERT_EQ(mpirun(2, "slice p.hsc --sweep 1:3:3 -o sw.pvtp").rc, 0);
  const std::string pvd = slurp(dir() + "/sw.pvd");
  for (const char* f : {"sw_0000.pvtp", "sw_0001.pvtp", "sw_0002.pvtp"}) EXPECT_NE(pvd.find(f), std::string::npos) << f;
  EXPECT_TRUE(std::filesystem::exists(dir() + "/sw_0002_1.vtp"));
  // An output that cannot be written: nothing lands, on any rank.
  const test::Result bad = mpirun(2, "slice p.hsc --offset 2.9 -o nowhere/x.pvtp");
  EXPECT_NE(bad.rc, 0);
  EXPECT_FALSE(std::filesystem::exists(dir() + "/nowhere"));
}

// The timeline under mpirun: the ranks find the lower links of their vertices (a share with the
// stars of its vertices), gather them, and slice the intervals together; the critical points,
// events, merged intervals and bookkeeping are the single process's, on a closed, a
// non-orientable and a bounded complex, along w and an oblique normal.
TEST(Mpi, TimelineUnderMpirunIsTheSingleProcesss) {
  auto parts = [](const std::string& text) {
    const nlohmann::json j = nlohmann::json::parse(text);
    return nlohmann::json{{"critical", j["critical"]}, {"events", j["events"]}, {"timeline", j["timeline"]},
                          {"bookkeeping", j["bookkeeping"]}};
  };
  for (const char* model : {"torus3", "klein3", "graph3"}) {
    const std::string name = std::string("tl_") + model;
    ASSERT_EQ(here(std::string("mesh --model ") + model + " --sites 2000 -q -o " + name + ".hsc").rc, 0) << model;
    ASSERT_EQ(here("validate " + name + ".hsc").rc, 0) << model;
    for (const std::string normal : {"0,0,0,1", "0.2,-0.1,0.3,1"}) {
      const test::Result one = here("timeline " + name + ".hsc --normal " + normal + " --json");
      ASSERT_EQ(one.rc, 0) << one.err;
      const nlohmann::json want = parts(one.out);
      ASSERT_GT(want["critical"].size(), 2u) << model;
      for (const int ranks : {2, 3}) {
        const test::Result r = mpirun(ranks, "timeline " + name + ".hsc --normal " + normal + " --json");
        ASSERT_EQ(r.rc, 0) << model << ", " << ranks << " ranks: " << r.err;
        EXPECT_EQ(parts(r.out), want) << model << ", normal " << normal << ", " << ranks << " ranks";
        EXPECT_NE(nlohmann::json::parse(r.out)["device"].get<std::string>().find(std::to_string(ranks) + " MPI ranks"),
                  std::string::npos);
      }
    }
  }
}

TEST(Mpi, WhatItCannotDoIsRefusedOnceWithTheSameStatusOnEveryRank) {
  ASSERT_EQ(here("mesh --sites 1000 -q -o t.hsc").rc, 0);
  // Never validated (the cache of validated files not read): no rank can validate the whole.
  test::Result r = mpirun(2, "slice t.hsc --offset 2.9", "HYPERSLICE_NO_CACHE=1");
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.err.find("not validated on this machine: run 'hyperslice validate t.hsc'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("rank 0 of 2: "), std::string::npos) << r.err;  // the rank that found it
  EXPECT_EQ(our_lines(r.err), 1) << r.err;
  ASSERT_EQ(here("validate t.hsc").rc, 0);
  // The self-check needs the whole complex.
  r = mpirun(3, "slice t.hsc --offset 2.9 --crossings");
  EXPECT_NE(r.rc, 0);
  EXPECT_NE(r.err.find("--crossings: the self-check needs the whole complex"), std::string::npos) << r.err;
  EXPECT_EQ(our_lines(r.err), 1) << r.err;
  // Only slice and timeline run distributed.
  r = mpirun(2, "info t.hsc");
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.err.find("only 'slice' and 'timeline' run under mpirun (2 ranks)"), std::string::npos) << r.err;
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
  EXPECT_EQ(our_lines(r.err), 1) << r.err;
  // Nothing written where the job is refused.
  r = mpirun(2, "slice bad.hsc --offset 2.9 -o out.vtp");
  EXPECT_FALSE(std::filesystem::exists(dir() + "/out.vtp"));
}

}  // namespace
}  // namespace hs
