// Imported meshes and their isosurfaces (docs/DESIGN.md, "Imported meshes and isosurfaces"):
// VTK's own contour filter is the oracle, on meshes made here by Gmsh (a CAD part) and TetGen
// (a box), written by VTK's and Gmsh's writers, and on a re-imported `mesh --vtu` export; bad
// files get one-line errors naming the file and the array, cell or point.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include <vtkCellArray.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkMath.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkUnstructuredGridWriter.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLUnstructuredGridReader.h>
#include <vtkXMLUnstructuredGridWriter.h>

#define HS_FUZZ_IMPORT
#include "cli_support.h"
#include "fuzz/untrusted_input.h"
#include "test_support.h"
#include "files/atomic_file.h"
#include "complex/complex_file.h"
#include "complex/vtu_export.h"
#include "engine/engine.h"
#include "io/surface_writers.h"
#include "import/gmsh_part.h"
#include "import/import.h"
#include "jobs/import_job.h"
#include "files/error.h"
#include "import/tetgen_box.h"
#include "meshing/mesher.h"
#include "meshing/model.h"
#include "vtkpeer/contour.h"

namespace hs {
namespace {

using test::dir;
using test::run;
namespace fs = std::filesystem;

// Fixed seed, overridable: HS_TEST_SEED.
std::uint64_t seed() {
  const char* s = std::getenv("HS_TEST_SEED");
  return s ? std::strtoull(s, nullptr, 10) : 20261215;
}

double diagonal(const std::vector<glm::dvec3>& p) {
  glm::dvec3 lo(1e300), hi(-1e300);
  for (const auto& x : p) lo = glm::min(lo, x), hi = glm::max(hi, x);
  return glm::length(hi - lo);
}

// Writes a grid by VTK's own writers (.vtu XML or .vtk legacy by the extension).
void write_with_vtk(const std::string& path, const std::vector<glm::dvec3>& points, const std::vector<std::int64_t>& tets,
                    const std::vector<PointArray>& arrays, const std::vector<std::pair<int, std::vector<vtkIdType>>>& extra = {},
                    bool ascii = false) {
  vtkNew<vtkUnstructuredGrid> g;
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  for (const auto& x : points) pts->InsertNextPoint(x.x, x.y, x.z);
  g->SetPoints(pts);
  g->Allocate(static_cast<vtkIdType>(tets.size() / 4 + extra.size()));
  for (std::size_t t = 0; t < tets.size() / 4; ++t) {
    const vtkIdType ids[4] = {tets[4 * t], tets[4 * t + 1], tets[4 * t + 2], tets[4 * t + 3]};
    g->InsertNextCell(VTK_TETRA, 4, ids);
  }
  for (const auto& [type, ids] : extra) g->InsertNextCell(type, static_cast<vtkIdType>(ids.size()), ids.data());
  for (const auto& a : arrays) {
    vtkNew<vtkDoubleArray> d;
    d->SetName(a.name.c_str());
    d->SetNumberOfComponents(a.components);
    d->SetNumberOfTuples(static_cast<vtkIdType>(points.size()));
    for (std::size_t k = 0; k < a.values.size(); ++k) d->SetValue(static_cast<vtkIdType>(k), a.values[k]);
    g->GetPointData()->AddArray(d);
  }
  if (path.substr(path.size() - 4) == ".vtu") {
    vtkNew<vtkXMLUnstructuredGridWriter> w;
    w->SetFileName(path.c_str());
    w->SetInputData(g);
    ASSERT_EQ(w->Write(), 1) << path;
  } else {
    vtkNew<vtkUnstructuredGridWriter> w;
    w->SetFileName(path.c_str());
    w->SetInputData(g);
    if (ascii) w->SetFileTypeToASCII();
    else w->SetFileTypeToBinary();
    ASSERT_EQ(w->Write(), 1) << path;
  }
}

PointArray field_of(const std::vector<glm::dvec3>& points, const std::string& name, double (*f)(double, double, double)) {
  PointArray a;
  a.name = name;
  for (const auto& x : points) a.values.push_back(f(x.x, x.y, x.z));
  return a;
}

// Our section against VTK's isosurface: the same number of triangles and vertices; every
// vertex within `tol` of one of VTK's, one to one; the same triangles on the matched vertices.
void expect_same_isosurface(const Surface& ours, const VtkContour& vtk, double tol, const std::string& what) {
  const std::vector<glm::dvec3> vp = vtk.points();
  const std::vector<std::int64_t> vt = vtk.triangles();
  ASSERT_EQ(ours.num_triangles(), vt.size() / 3) << what;
  ASSERT_EQ(ours.num_vertices(), vp.size()) << what;
  const double cell = 4 * tol;
  auto key = [&](const glm::dvec3& p) {
    return std::array<std::int64_t, 3>{static_cast<std::int64_t>(std::floor(p.x / cell)),
                                        static_cast<std::int64_t>(std::floor(p.y / cell)),
                                        static_cast<std::int64_t>(std::floor(p.z / cell))};
  };
  std::map<std::array<std::int64_t, 3>, std::vector<std::int64_t>> grid;
  for (std::size_t k = 0; k < vp.size(); ++k) grid[key(vp[k])].push_back(static_cast<std::int64_t>(k));
  std::vector<std::int64_t> to_vtk(ours.num_vertices(), -1);
  std::vector<char> taken(vp.size(), 0);
  double worst = 0;
  for (std::size_t v = 0; v < ours.num_vertices(); ++v) {
    const glm::dvec3 p(ours.position[v]);
    const auto k = key(p);
    double best = 1e300;
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = grid.find({k[0] + dx, k[1] + dy, k[2] + dz});
          if (it == grid.end()) continue;
          for (std::int64_t j : it->second)
            if (glm::length(vp[j] - p) < best) best = glm::length(vp[j] - p), to_vtk[v] = j;
        }
    ASSERT_LE(best, tol) << what << ": vertex " << v << " has no VTK point within " << tol;
    ASSERT_FALSE(taken[to_vtk[v]]) << what << ": two of our vertices match VTK point " << to_vtk[v];
    taken[to_vtk[v]] = 1;
    worst = std::max(worst, best);
  }
  // The triangles on matched vertices. A tetrahedron cut in a quadrilateral gives two
  // triangles, and which diagonal splits it is a free choice: ours may be VTK's other one.
  using Tri = std::array<std::int64_t, 3>;
  auto sorted = [](Tri t) {
    std::sort(t.begin(), t.end());
    return t;
  };
  std::multiset<Tri> theirs;
  for (std::size_t t = 0; t < vt.size() / 3; ++t) theirs.insert(sorted({vt[3 * t], vt[3 * t + 1], vt[3 * t + 2]}));
  auto take = [&](const Tri& t) {
    const auto it = theirs.find(sorted(t));
    if (it == theirs.end()) return false;
    theirs.erase(it);
    return true;
  };
  for (std::size_t t = 0; t < ours.num_triangles(); ++t) {
    auto ours_tri = [&](std::size_t k) {
      return Tri{to_vtk[ours.triangles[3 * k]], to_vtk[ours.triangles[3 * k + 1]], to_vtk[ours.triangles[3 * k + 2]]};
    };
    const bool quad = t + 1 < ours.num_triangles() && ours.triangle_tet[t + 1] == ours.triangle_tet[t];
    if (!quad) {
      ASSERT_TRUE(take(ours_tri(t))) << what << ": our triangle " << t << " is not VTK's";
      continue;
    }
    const Tri p = ours_tri(t), q = ours_tri(t + 1);
    ++t;
    if (theirs.count(sorted(p)) && theirs.count(sorted(q))) {
      take(p), take(q);
      continue;
    }
    // The quadrilateral's corners: p's three and q's vertex not in p; the diagonal is the edge
    // p and q share, the other diagonal joins the two corners they do not share.
    std::int64_t lone_p = -1, lone_q = -1;
    std::vector<std::int64_t> shared;
    for (auto v : p) {
      if (std::find(q.begin(), q.end(), v) == q.end()) lone_p = v;
      else shared.push_back(v);
    }
    for (auto v : q)
      if (std::find(p.begin(), p.end(), v) == p.end()) lone_q = v;
    ASSERT_TRUE(lone_p >= 0 && lone_q >= 0 && shared.size() == 2) << what << ": tetrahedron " << ours.triangle_tet[t];
    ASSERT_TRUE(take({lone_p, lone_q, shared[0]}) && take({lone_p, lone_q, shared[1]}))
        << what << ": the quadrilateral of tetrahedron " << ours.triangle_tet[t] << " is not VTK's";
  }
  EXPECT_TRUE(theirs.empty()) << what << ": VTK has " << theirs.size() << " triangles we do not";
}

// The isovalues: fixed fractions of the field's range, nudged off every vertex value (a level
// through a vertex is a tie that two correct filters may break differently).
std::vector<double> isovalues(const std::vector<double>& f, std::vector<double> fractions) {
  const auto [lo, hi] = std::minmax_element(f.begin(), f.end());
  std::vector<double> out;
  for (double q : fractions) {
    double v = *lo + q * (*hi - *lo);
    while (std::any_of(f.begin(), f.end(), [&](double x) { return std::fabs(x - v) < 1e-9 * (*hi - *lo); }))
      v += 1e-7 * (*hi - *lo);
    out.push_back(v);
  }
  return out;
}

// Imports `mesh` as the graph of `field` (scale K), slices at each isovalue on both paths and
// compares with VTK on the file's own points and field.
void check_against_vtk(const TetMesh& mesh, const std::string& field, double scale, const std::vector<double>& fractions,
                       const std::string& what) {
  ImportOptions o;
  o.field = field;
  o.field_scale = scale;
  const TetComplex c = complex_from_mesh(mesh, o);
  ASSERT_TRUE(c.is_graph());
  const std::vector<double>& f = mesh.array(field)->values;
  VtkContour vtk(mesh.points, mesh.tets, f);
  const double tol = 1e-5 * diagonal(mesh.points);
  for (Backend backend : {Backend::OpenCL, Backend::Serial}) {
    auto engine = make_engine(c, {backend});
    for (double iso : isovalues(f, fractions)) {
      Surface s;
      engine->slice(Hyperplane::make({0, 0, 0, 1}, scale * iso), s);
      vtk.contour(iso);
      expect_same_isosurface(s, vtk, tol, what + " " + field + " = " + std::to_string(iso) + " (" + engine->backend() + ")");
      const SurfaceTopology top = analyze(s);
      EXPECT_TRUE(top.manifold && top.oriented) << what << " at " << iso;
    }
  }
}

#if HS_WITH_GMSH
TEST(Import, GmshCadPartIsosurfacesMatchVtkAndTheTopologyOfTheField) {
  const std::string path = dir() + "/part.msh";
  make_gmsh_part(path, {0.08, 4, false});
  const TetMesh mesh = read_tet_mesh(path);
  ASSERT_NE(mesh.array("temperature"), nullptr) << mesh.array_names();
  EXPECT_GT(mesh.num_tets(), 10000);
  EXPECT_GT(mesh.ignored_lower_dim.at("Triangle 3"), 0);  // Gmsh keeps the boundary triangles
  check_against_vtk(mesh, "temperature", 0.5, {0.15, 0.4, 0.8}, "Gmsh part");
  // The part is a solid torus (a box with a hole through it): Euler characteristic 0, its
  // boundary a torus. High above the gradient, the isosurface around the hot spot is a sphere.
  ImportOptions o;
  o.field = "temperature";
  ImportReport report;
  const TetComplex c = complex_from_mesh(mesh, o, &report);
  EXPECT_EQ(report.topology.euler, 0);
  EXPECT_EQ(report.topology.boundary_euler, 0);
  EXPECT_FALSE(report.topology.closed);
  EXPECT_EQ(report.coincident_points, 0);
  auto engine = make_engine(c);
  Surface s;
  engine->slice(Hyperplane::make({0, 0, 0, 1}, 63.1), s);
  const SurfaceTopology top = analyze(s);
  EXPECT_EQ(top.euler, 2);
  EXPECT_EQ(top.components, 1);
  EXPECT_TRUE(top.watertight && top.oriented);
}

TEST(Import, GmshVersionsAndEncodingsGiveTheSameComplex) {
  ImportOptions o;
  o.field = "temperature";
  std::vector<std::string> provenance;
  std::vector<std::int64_t> counts;
  for (int version : {2, 4})
    for (bool binary : {false, true}) {
      const std::string path = dir() + "/part" + std::to_string(version) + (binary ? "b" : "a") + ".msh";
      make_gmsh_part(path, {0.15, version, binary});
      const TetComplex c = import_complex(path, o);
      auto engine = make_engine(c);
      Surface s;
      engine->slice(Hyperplane::make({0, 0, 0, 1}, 41.7), s);
      counts.push_back(c.num_tets() * 1000003 + c.num_vertices() * 1009 + static_cast<std::int64_t>(s.num_triangles()));
    }
  for (std::int64_t k : counts) EXPECT_EQ(k, counts[0]);
}
#endif

double box_field(double x, double y, double z) { return std::sin(2 * x) + std::cos(3 * y) * z + 0.3 * x * y; }

TEST(Import, TetGenBoxWrittenByVtkAsVtuAndVtkMatchesVtk) {
  TetMesh box = tetgen_box_mesh(3000, seed(), {0, 0, 0}, {2, 1, 1});
  const PointArray f = field_of(box.points, "F", box_field);
  PointArray v3;
  v3.name = "velocity";
  v3.components = 3;
  v3.values.assign(3 * box.points.size(), 1.0);
  std::vector<std::int64_t> sizes;
  for (const std::string ext : {".vtu", ".vtk"}) {
    const std::string path = dir() + "/box" + ext;
    write_with_vtk(path, box.points, box.tets, {f, v3});
    const TetMesh mesh = read_tet_mesh(path);
    EXPECT_EQ(mesh.num_tets(), box.num_tets());
    EXPECT_EQ(mesh.array_names(), "F (1), velocity (3)");
    check_against_vtk(mesh, "F", 1.0, {0.2, 0.5, 0.7}, "TetGen box " + ext);
    ImportReport report;
    ImportOptions o;
    o.field = "F";
    complex_from_mesh(mesh, o, &report);
    EXPECT_EQ(report.topology.euler, 1);  // a ball
    EXPECT_EQ(report.topology.boundary_euler, 2);
    sizes.push_back(report.topology.edges);
  }
  EXPECT_EQ(sizes[0], sizes[1]);
}

TEST(Import, ReimportedMeshVtuIsTheSameComplexAndMatchesVtk) {
  for (const std::string model : {"torus3", "klein3"}) {
    SiteOptions so;
    so.sites = 3000;
    so.seed = seed();
    MeshReport mr;
    const TetComplex original = mesh_model(make_model(model, {}), so, &mr);
    const std::string path = dir() + "/" + model + ".vtu";
    write_vtu(original, path);
    ImportOptions o;
    o.position4 = {"R4"};
    ImportReport report;
    const TetComplex c = import_complex(path, o, &report);
    const Topology &a = mr.topology, &b = report.topology;
    EXPECT_EQ(std::make_tuple(a.vertices, a.edges, a.facets, a.tets, a.euler, a.orientable, a.closed),
              std::make_tuple(b.vertices, b.edges, b.facets, b.tets, b.euler, b.orientable, b.closed))
        << model;
    EXPECT_TRUE(b.oriented || !b.orientable) << model;
    // The same sections, by the oracle: VTK's isosurface of w over the export's points is our
    // section of the re-imported complex at w = d.
    const TetMesh mesh = read_tet_mesh(path);
    std::vector<double> w;
    const PointArray* r4 = mesh.array("R4");
    for (std::size_t p = 0; p < mesh.points.size(); ++p) w.push_back(r4->values[4 * p + 3]);
    VtkContour vtk(mesh.points, mesh.tets, w);
    auto ours = make_engine(c), theirs = make_engine(original);
    for (double d : isovalues(w, {0.3, 0.55})) {
      Surface s, s0;
      ours->slice(Hyperplane::make({0, 0, 0, 1}, d), s);
      theirs->slice(Hyperplane::make({0, 0, 0, 1}, d), s0);
      EXPECT_EQ(s.num_triangles(), s0.num_triangles()) << model << " at w = " << d;
      EXPECT_EQ(analyze(s).euler, analyze(s0).euler);
      vtk.contour(d);
      expect_same_isosurface(s, vtk, 1e-5 * diagonal(mesh.points), model + " re-imported at w = " + std::to_string(d));
    }
  }
}

// A hand-made mesh for the bad-input tests: two tetrahedra sharing a face.
TetMesh two_tets() {
  TetMesh m;
  m.file = "two.vtu";
  m.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
  m.tets = {0, 1, 2, 3, 1, 2, 3, 4};
  m.cell_ids = {0, 1};
  m.arrays.push_back({"F", 1, {0, 1, 2, 3, 4}});
  m.arrays.push_back({"V", 3, std::vector<double>(15, 0.0)});
  return m;
}

std::string import_error(const TetMesh& m, const ImportOptions& o) {
  try {
    complex_from_mesh(m, o);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(Import, BadMeshesAreRefusedNamingTheFileAndTheProblem) {
  ImportOptions f;
  f.field = "F";
  EXPECT_EQ(import_error(two_tets(), f), "");
  ImportOptions missing;
  missing.field = "T";
  EXPECT_EQ(import_error(two_tets(), missing), "two.vtu: no point array 'T' for --field (point arrays: F (1), V (3))");
  ImportOptions vector;
  vector.field = "V";
  EXPECT_EQ(import_error(two_tets(), vector), "two.vtu: point array 'V' has 3 components; --field needs 1");
  TetMesh nan = two_tets();
  nan.arrays[0].values[4] = std::nan("");
  EXPECT_NE(import_error(nan, f).find("two.vtu: point array 'F' at point 4 is nan (missing or not a finite number)"),
            std::string::npos) << import_error(nan, f);
  TetMesh short_array = two_tets();
  short_array.arrays[0].values.pop_back();
  EXPECT_NE(import_error(short_array, f).find("has 4 values for 5 points"), std::string::npos);
  TetMesh range = two_tets();
  range.tets[7] = 99;
  EXPECT_EQ(import_error(range, f), "two.vtu: cell 1: point id 99 out of range (5 points)");
  TetMesh repeat = two_tets();
  repeat.tets[7] = 1;
  EXPECT_EQ(import_error(repeat, f), "two.vtu: cell 1: point 1 appears twice (a degenerate tetrahedron)");
  TetMesh flat = two_tets();
  flat.points[4] = {0.5, 0.5, 0.0};  // in the plane z = 0 with points 1, 2 ... and 3? no: 1, 2, 4 and 3 are not coplanar
  flat.points.push_back({2, 2, 0});
  flat.arrays[0].values.push_back(5);
  flat.arrays[1].values.resize(18, 0.0);
  flat.tets = {0, 1, 2, 3, 0, 1, 2, 5};  // the second lies in z = 0
  flat.cell_ids = {10, 11};
  EXPECT_EQ(import_error(flat, f), "two.vtu: 1 degenerate tetrahedra (zero volume): cell 11");
  // Three tetrahedra on one face: not a manifold.
  TetMesh fan = two_tets();
  fan.points.push_back({-1, -1, -1});
  fan.arrays[0].values.push_back(5);
  fan.arrays[1].values.resize(18, 0.0);
  fan.tets.insert(fan.tets.end(), {5, 1, 2, 3});
  fan.cell_ids.push_back(7);
  EXPECT_NE(import_error(fan, f).find("a face shared by three or more tetrahedra (the mesh is not a manifold there)"),
            std::string::npos) << import_error(fan, f);
  EXPECT_EQ(import_error(fan, f).rfind("two.vtu: cell ", 0), 0u) << import_error(fan, f);
  ImportOptions both = f;
  both.position4 = {"V"};
  EXPECT_NE(import_error(two_tets(), both).find("give either --field NAME"), std::string::npos);
  ImportOptions zero = f;
  zero.field_scale = 0.0;
  EXPECT_NE(import_error(two_tets(), zero).find("--field-scale must be finite and nonzero"), std::string::npos);
  // Four scalar arrays as the immersion: the graph again, spelled out.
  TetMesh four = two_tets();
  for (int a = 0; a < 3; ++a) {
    PointArray coordinate{std::string(1, "XYZ"[a]), 1, {}};
    for (const auto& x : four.points) coordinate.values.push_back(x[a]);
    four.arrays.push_back(coordinate);
  }
  ImportOptions xyzw;
  xyzw.position4 = {"X", "Y", "Z", "F"};
  ImportReport r4;
  const TetComplex immersed = complex_from_mesh(four, xyzw, &r4);
  EXPECT_FALSE(immersed.is_graph());
  EXPECT_EQ(r4.topology.tets, 2);
  EXPECT_TRUE(r4.topology.oriented);
  std::vector<float> w;
  for (const auto& p : immersed.position) w.push_back(p.w);
  std::sort(w.begin(), w.end());
  EXPECT_EQ(w, (std::vector<float>{0, 1, 2, 3, 4}));
  ImportOptions p4;
  p4.position4 = {"F", "F", "V"};
  EXPECT_NE(import_error(two_tets(), p4).find("one 4-component array or four 1-component arrays"), std::string::npos);
}

TEST(Import, InvertedCellsAreReorientedAndUnsharedCoincidentPointsReported) {
  TetMesh box = tetgen_box_mesh(200, seed());
  box.arrays.push_back(field_of(box.points, "F", box_field));
  ImportOptions f;
  f.field = "F";
  ImportReport plain, flipped, split;
  const TetComplex a = complex_from_mesh(box, f, &plain);
  EXPECT_EQ(plain.reoriented, 0);  // TetGen's tetrahedra are positive
  TetMesh inverted = box;
  std::int64_t swapped = 0;
  for (std::int64_t t = 0; t < inverted.num_tets(); t += 3, ++swapped) std::swap(inverted.tets[4 * t], inverted.tets[4 * t + 1]);
  const TetComplex b = complex_from_mesh(inverted, f, &flipped);
  EXPECT_EQ(flipped.reoriented, swapped);
  EXPECT_TRUE(flipped.topology.oriented);
  Surface sa, sb;
  make_engine(a)->slice(Hyperplane::make({0, 0, 0, 1}, 0.4), sa);
  make_engine(b)->slice(Hyperplane::make({0, 0, 0, 1}, 0.4), sb);
  EXPECT_EQ(sa.num_triangles(), sb.num_triangles());
  EXPECT_EQ(analyze(sa).oriented, analyze(sb).oriented);
  // Two tetrahedra on one face whose three points are given twice: a crack, reported, not
  // merged, so the complex is two balls side by side.
  TetMesh cracked = two_tets();
  for (int i : {1, 2, 3}) {
    cracked.points.push_back(cracked.points[i]);
    cracked.arrays[0].values.push_back(cracked.arrays[0].values[i]);
  }
  cracked.arrays[1].values.resize(24, 0.0);
  cracked.tets = {0, 1, 2, 3, 5, 6, 7, 4};
  ImportReport crack;
  complex_from_mesh(cracked, f, &crack);
  EXPECT_EQ(crack.coincident_points, 3);
  EXPECT_EQ(crack.topology.boundary_facets, 8);
  EXPECT_EQ(crack.topology.euler, 2);
  ImportReport whole;
  complex_from_mesh(two_tets(), f, &whole);
  EXPECT_EQ(whole.coincident_points, 0);
  EXPECT_EQ(whole.topology.boundary_facets, 6);
}

// The import as a library call (jobs/import_job.h): a box written by VTK, imported with its
// field, lands as a graph complex (a ball: Euler 1, boundary) and its .vtu together; without a
// field or 4-positions it is refused naming the file's arrays, and nothing is written.
TEST(ImportJob, ImportsAFieldsGraphOrRefusesWithoutOneWritingNothing) {
  const TetMesh box = tetgen_box_mesh(200, seed());
  const std::string d = dir() + "/import-job";
  fs::create_directories(d);
  write_with_vtk(d + "/box.vtu", box.points, box.tets, {field_of(box.points, "F", box_field)});
  ImportJob job;
  job.file = d + "/box.vtu";
  job.output = d + "/box.hsc";
  job.vtu = d + "/box-out.vtu";
  job.options.field = "F";
  const ImportResult r = run_import_job(job);
  EXPECT_TRUE(r.complex.is_graph());
  EXPECT_EQ(r.report.topology.euler, 1);
  EXPECT_FALSE(r.report.topology.closed);
  EXPECT_TRUE(r.warning.empty());
  EXPECT_TRUE(fs::exists(job.output) && fs::exists(job.vtu));
  EXPECT_EQ(to_json(r)["field"]["name"], "F");
  EXPECT_NE(describe(r).find("the graph of 'F'"), std::string::npos) << describe(r);
  job.options.field.clear();
  job.output = d + "/none.hsc";
  job.vtu.clear();
  try {
    run_import_job(job);
    ADD_FAILURE() << "imported without a field";
  } catch (const ArgumentError& e) {
    EXPECT_NE(std::string(e.what()).find("point arrays"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(job.output));
}

TEST(Import, MixedCellsAreReportedAndSkipped) {
  TetMesh box = tetgen_box_mesh(50, seed());
  const std::string path = dir() + "/mixed.vtu";
  // A hexahedron over the eight corners and a boundary triangle beside the tetrahedra.
  write_with_vtk(path, box.points, box.tets, {field_of(box.points, "F", box_field)},
                 {{VTK_HEXAHEDRON, {0, 1, 3, 2, 4, 5, 7, 6}}, {VTK_TRIANGLE, {0, 1, 2}}});
  const TetMesh mesh = read_tet_mesh(path);
  EXPECT_EQ(mesh.num_tets(), box.num_tets());
  EXPECT_EQ(mesh.skipped_solids.at("Hexahedron"), 1);
  EXPECT_EQ(mesh.ignored_lower_dim.at("Triangle"), 1);
  const std::string only_hex = dir() + "/hex.vtu";
  write_with_vtk(only_hex, box.points, {}, {}, {{VTK_HEXAHEDRON, {0, 1, 3, 2, 4, 5, 7, 6}}});
  try {
    read_tet_mesh(only_hex);
    FAIL() << "a mesh without tetrahedra was read";
  } catch (const FileError& e) {
    EXPECT_EQ(std::string(e.what()), only_hex + ": no linear tetrahedra to slice (found 1 Hexahedron)");
  }
}

// What reading FILE says: "accepted", or the FileError's one line.
std::string error_of(const std::string& path) {
  try {
    read_tet_mesh(path);
  } catch (const FileError& e) {
    return std::string(e.what());
  }
  return std::string("accepted");
}

TEST(Import, DamagedFilesGetOneLineErrors) {
  const std::string d = dir();
  TetMesh box = tetgen_box_mesh(100, seed());
  write_with_vtk(d + "/good.vtu", box.points, box.tets, {field_of(box.points, "F", box_field)});
  const std::string good = test::slurp(d + "/good.vtu");
  std::ofstream(d + "/cut.vtu") << good.substr(0, good.size() / 2);
  std::ofstream(d + "/junk.vtu") << "not xml at all";
  std::ofstream(d + "/junk.vtk") << "# vtk DataFile Version 3.0\nhello\nASCII\nDATASET POLYDATA\n";
  std::ofstream(d + "/junk.msh") << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 2 1 9\n";
  std::ofstream(d + "/mesh.stl") << "solid x\n";
  for (const std::string name : {"cut.vtu", "junk.vtu", "junk.vtk", "junk.msh", "mesh.stl", "absent.vtu"}) {
    const std::string e = error_of(d + "/" + name);
    EXPECT_EQ(e.rfind(d + "/" + name + ": ", 0), 0u) << name << ": " << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << name << ": " << e;
  }
  EXPECT_EQ(error_of(d + "/good.vtu"), "accepted");
  EXPECT_NE(error_of(d + "/mesh.stl").find("unknown mesh format '.stl'"), std::string::npos);
  EXPECT_NE(error_of(d).find("not a regular file"), std::string::npos);
}

// A reader is trusted only when VTK says nothing: a truncated file (VTK only warns), a short
// array (VTK leaves the rest uninitialized), a declared size far beyond the data.
TEST(Import, TruncatedShortAndInflatedFilesAreRefused) {
  const std::string d = dir();
  TetMesh box = tetgen_box_mesh(300, seed());
  for (const bool ascii : {true, false}) {
    const std::string good = d + (ascii ? "/ascii.vtk" : "/binary.vtk");
    write_with_vtk(good, box.points, box.tets, {field_of(box.points, "F", box_field)}, {}, ascii);
    ASSERT_EQ(error_of(good), "accepted");
    const std::string bytes = test::slurp(good);
    for (const double cut : {0.5, 0.9, 0.95, 0.97, 0.98, 0.99, 0.995, 0.999}) {
      const std::string path = d + "/cut.vtk";
      std::ofstream(path, std::ios::binary) << bytes.substr(0, static_cast<std::size_t>(cut * double(bytes.size())));
      const std::string e = error_of(path);
      EXPECT_NE(e, "accepted") << (ascii ? "ASCII" : "binary") << " cut at " << cut;
      EXPECT_EQ(e.find('\n'), std::string::npos) << e;
    }
  }
  // Two values of a field for four points.
  std::ofstream(d + "/short.vtk") << "# vtk DataFile Version 3.0\nx\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 4 double\n"
                                     "0 0 0\n1 0 0\n0 1 0\n0 0 1\nCELLS 1 5\n4 0 1 2 3\nCELL_TYPES 1\n10\n"
                                     "POINT_DATA 4\nSCALARS T double 1\nLOOKUP_TABLE default\n1\n2\n";
  EXPECT_NE(error_of(d + "/short.vtk"), "accepted");
  // A .vtu that declares 40 million points for its few cells: refused before VTK allocates.
  write_with_vtk(d + "/small.vtu", box.points, box.tets, {field_of(box.points, "F", box_field)});
  std::string xml = test::slurp(d + "/small.vtu");
  const std::size_t at = xml.find("NumberOfPoints=\"");
  ASSERT_NE(at, std::string::npos);
  xml.replace(at, xml.find('"', at + 16) - at + 1, "NumberOfPoints=\"40000000\"");
  std::ofstream(d + "/inflated.vtu") << xml;
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_NE(error_of(d + "/inflated.vtu").find("more than its cells can use"), std::string::npos)
      << error_of(d + "/inflated.vtu");
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 5.0);
  // From the command line: one line, none of VTK's logger (no colour codes, no timestamps).
  std::ofstream(d + "/cut.vtk", std::ios::binary) << test::slurp(d + "/ascii.vtk").substr(0, 1000);
  const auto r = run("import " + d + "/cut.vtk --field F -q -o " + d + "/cut.hsc");
  EXPECT_EQ(r.rc, 1);
  EXPECT_EQ(test::lines(r.err), 1) << r.err;
  EXPECT_EQ(r.err.find('\x1b'), std::string::npos) << r.err;
  EXPECT_EQ(r.err.rfind("hyperslice: error: " + d + "/cut.vtk: ", 0), 0u) << r.err;
}

// What the import fuzzer found (tests/fuzz/regressions-import/), run as the fuzz target runs
// it: each is refused in one line naming the file.
TEST(Import, FuzzFindingsStayFixed) {
  int inputs = 0;
  for (const auto& e : fs::directory_iterator(std::string(HS_SOURCE_DIR) + "/tests/fuzz/regressions-import")) {
    const std::string bytes = test::slurp(e.path().string());
    const std::string refused =
        fuzz::import_input(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size(), dir());
    EXPECT_FALSE(refused.empty()) << e.path();
    EXPECT_EQ(refused.find('\n'), std::string::npos) << refused;
    EXPECT_EQ(refused.rfind(dir() + "/hs-fuzz-import-", 0), 0u) << refused;
    ++inputs;
  }
  EXPECT_GE(inputs, 1);
}

TEST(Import, AFieldScaleThatUnderflowsSinglePrecisionIsRefused) {
  const std::string d = dir();
  TetMesh box = tetgen_box_mesh(300, seed());
  write_with_vtk(d + "/box.vtk", box.points, box.tets, {field_of(box.points, "F", box_field)});
  fs::remove(d + "/k.hsc");
  for (const std::string k : {"1e-300", "1e-45", "1e40"}) {
    const auto r = run("import " + d + "/box.vtk --field F --field-scale " + k + " -q -o " + d + "/k.hsc");
    EXPECT_EQ(r.rc, 1) << k;
    EXPECT_EQ(test::lines(r.err), 1) << r.err;
    EXPECT_TRUE(r.err.find("not a normal single-precision number") != std::string::npos ||
                r.err.find("must be finite and nonzero") != std::string::npos)
        << k << ": " << r.err;
  }
  EXPECT_FALSE(fs::exists(d + "/k.hsc"));
  EXPECT_EQ(run("import " + d + "/box.vtk --field F --field-scale 1e-20 -q -o " + d + "/k.hsc").rc, 0);
}

#if HS_WITH_GMSH
TEST(ImportCli, FromAGmshPartToIsosurfacesThatParaViewLabels) {
  const std::string d = dir();
  test::fs::remove(d + "/part.hsc");
  ASSERT_EQ(run("gmsh-part -q --size 0.15 -o " + d + "/part.msh").rc, 0);
  // The output is checked before any work: a typo in -o costs nothing.
  auto r = run("import " + d + "/part.msh --field temperature -o " + d + "/no/such/dir/part.hsc");
  EXPECT_EQ(r.rc, 1);
  EXPECT_EQ(r.err.find("[import] read"), std::string::npos) << r.err;
  r = run("import " + d + "/part.msh -o " + d + "/part.hsc");
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.err.find("has the point arrays temperature (1)"), std::string::npos) << r.err;
  EXPECT_FALSE(test::fs::exists(d + "/part.hsc"));
  r = run("import -q --json " + d + "/part.msh --field temperature --field-scale 0.1 -o " + d + "/part.hsc");
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["field"]["name"], "temperature");
  EXPECT_EQ(j["euler"], 0);
  EXPECT_GT(j["peak_rss_mib"].get<double>(), 0.0);
  r = run("info --json " + d + "/part.hsc");
  EXPECT_EQ(nlohmann::json::parse(r.out)["field"]["scale"], 0.1);
  r = run("slice " + d + "/part.hsc --isovalues 30:70:3 --json -o " + d + "/iso.vtp");
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_EQ(test::lines(r.out), 3);
  EXPECT_NE(r.out.find("\"isovalue\":50.0"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"offset\":5.0"), std::string::npos) << r.out;
  // VTK reads the field name and the isovalue back from the section's field data.
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName((d + "/iso_0002.vtp").c_str());
  reader->Update();
  vtkFieldData* fd = reader->GetOutput()->GetFieldData();
  ASSERT_NE(fd->GetArray("isovalue"), nullptr);
  EXPECT_DOUBLE_EQ(fd->GetArray("isovalue")->GetTuple1(0), 70.0);
  auto* field = vtkStringArray::SafeDownCast(fd->GetAbstractArray("field"));
  ASSERT_NE(field, nullptr);
  EXPECT_EQ(field->GetValue(0), "temperature");
  EXPECT_GT(reader->GetOutput()->GetNumberOfCells(), 0);
  r = run("slice " + d + "/part.hsc --isovalues 30:70:3 --normal 1,0,0,0");
  EXPECT_NE(r.err.find("takes the default --normal"), std::string::npos) << r.err;
  // The imported graph's .vtu keeps the field by its name, F = w / K, beside w itself.
  r = run("import -q " + d + "/part.msh --field temperature --field-scale 0.1 -o " + d + "/part2.hsc --vtu " + d +
          "/part2.vtu");
  ASSERT_EQ(r.rc, 0) << r.err;
  vtkNew<vtkXMLUnstructuredGridReader> grid;
  grid->SetFileName((d + "/part2.vtu").c_str());
  grid->Update();
  vtkDataArray* temperature = grid->GetOutput()->GetPointData()->GetArray("temperature");
  vtkDataArray* w = grid->GetOutput()->GetPointData()->GetArray("w");
  ASSERT_NE(temperature, nullptr);
  ASSERT_NE(w, nullptr);
  for (vtkIdType v = 0; v < w->GetNumberOfTuples(); v += 37)
    EXPECT_NEAR(temperature->GetTuple1(v), w->GetTuple1(v) / 0.1, 1e-4 * std::abs(temperature->GetTuple1(v)) + 1e-6) << v;
}
#endif

// The .vtu's projections, read back by VTK: xyz is the first three coordinates of R^4; the
// stereographic projection maps the unit 3-sphere one to one onto R^3 (its inverse, applied to
// VTK's points, gives back the R4 array), and the file names the projection in its field data.
TEST(VtuExport, ProjectionsReadBackByVtk) {
  const TetComplex& c = test::sphere3(2);
  for (const VtuProjection projection : {VtuProjection::Xyz, VtuProjection::Yzw, VtuProjection::Stereographic}) {
    const std::string path = test::dir() + "/proj_" + vtu_projection_name(projection) + ".vtu";
    write_vtu(c, path, nullptr, projection);
    vtkNew<vtkXMLUnstructuredGridReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    vtkUnstructuredGrid* grid = reader->GetOutput();
    ASSERT_EQ(grid->GetNumberOfPoints(), c.num_vertices());
    vtkDataArray* code = grid->GetFieldData()->GetArray("projection");
    ASSERT_NE(code, nullptr);
    EXPECT_EQ(code->GetTuple1(0), static_cast<double>(projection));
    vtkDataArray* w = grid->GetPointData()->GetArray("w");
    ASSERT_NE(w, nullptr);
    EXPECT_EQ(grid->GetPointData()->GetScalars(), w);
    for (vtkIdType v = 0; v < grid->GetNumberOfPoints(); v += 97)
      EXPECT_EQ(float(w->GetTuple1(v)), c.position[static_cast<std::size_t>(v)].w) << v;
    std::set<std::array<float, 3>> distinct;
    for (vtkIdType v = 0; v < grid->GetNumberOfPoints(); ++v) {
      double p[3];
      grid->GetPoint(v, p);
      const glm::vec4& x = c.position[static_cast<std::size_t>(v)];
      distinct.insert({float(p[0]), float(p[1]), float(p[2])});
      if (projection == VtuProjection::Xyz) {
        EXPECT_EQ(float(p[0]), x.x);
        EXPECT_EQ(float(p[2]), x.z);
      } else if (projection == VtuProjection::Yzw) {
        EXPECT_EQ(float(p[0]), x.y);
        EXPECT_EQ(float(p[2]), x.w);
      } else {
        // The inverse of the stereographic projection from u: q.u = (|p|^2 - 1) / (|p|^2 + 1).
        const double r2 = p[0] * p[0] + p[1] * p[1] + p[2] * p[2];
        const double* u = kStereographicPole;
        const double qu = x.x * u[0] + x.y * u[1] + x.z * u[2] + x.w * u[3];
        ASSERT_NEAR((r2 - 1) / (r2 + 1), qu, 1e-4) << v;
      }
    }
    // Dropping w folds the sphere in two (each (x, y, z) twice, but for the equator);
    // stereographically every vertex has a point of its own.
    if (projection == VtuProjection::Stereographic) EXPECT_EQ(distinct.size(), std::size_t(c.num_vertices()));
    else EXPECT_LT(distinct.size(), std::size_t(c.num_vertices()));
  }
  EXPECT_THROW(parse_vtu_projection("polar"), std::invalid_argument);
}

// The .vtp and .vtu writers' zlib compression (the default, as ParaView saves): VTK's readers
// give the same points, cells and arrays, to the bit, as from the raw file, which is larger and
// says no compressor; an empty section, whose arrays have no blocks, reads as empty.
TEST(VtkXml, CompressedFilesReadAsTheRawOnes) {
  const TetComplex& c = test::torus3(2000);
  auto engine = make_engine(c, {Backend::Serial});
  Surface s, empty;
  engine->slice(Hyperplane::make({0, 0, 0, 1}, 2.9), s);
  engine->slice(Hyperplane::make({0, 0, 0, 1}, 40.0), empty);
  ASSERT_GT(s.num_triangles(), 1000u);
  const std::string d = test::dir();
  write_vtp(s, d + "/z.vtp", nullptr, {}, nullptr, true);
  write_vtp(s, d + "/raw.vtp", nullptr, {}, nullptr, false);
  write_vtp(empty, d + "/empty.vtp", nullptr, {}, nullptr, true);
  write_vtu(c, d + "/z.vtu", nullptr, VtuProjection::Xyz, true);
  write_vtu(c, d + "/raw.vtu", nullptr, VtuProjection::Xyz, false);
  for (const char* ext : {"vtp", "vtu"}) {
    const std::string z = d + "/z." + ext, raw = d + "/raw." + ext;
    EXPECT_NE(test::slurp(z).find("compressor=\"vtkZLibDataCompressor\""), std::string::npos) << ext;
    EXPECT_EQ(test::slurp(raw).find("compressor="), std::string::npos) << ext;
    EXPECT_LT(std::filesystem::file_size(z), std::filesystem::file_size(raw) * 3 / 4) << ext;
  }
  auto read_vtp = [](const std::string& path) {
    vtkNew<vtkXMLPolyDataReader> r;
    r->SetFileName(path.c_str());
    r->Update();
    vtkSmartPointer<vtkPolyData> out = r->GetOutput();
    return out;
  };
  auto same = [](vtkDataSet* a, vtkDataSet* b, const std::string& what) {
    ASSERT_EQ(a->GetNumberOfPoints(), b->GetNumberOfPoints()) << what;
    ASSERT_EQ(a->GetNumberOfCells(), b->GetNumberOfCells()) << what;
    for (vtkIdType v = 0; v < a->GetNumberOfPoints(); ++v) {
      double p[3], q[3];
      a->GetPoint(v, p);
      b->GetPoint(v, q);
      ASSERT_TRUE(p[0] == q[0] && p[1] == q[1] && p[2] == q[2]) << what << ", point " << v;
    }
    ASSERT_EQ(a->GetPointData()->GetNumberOfArrays(), b->GetPointData()->GetNumberOfArrays()) << what;
    for (int k = 0; k < a->GetPointData()->GetNumberOfArrays(); ++k) {
      vtkDataArray* x = a->GetPointData()->GetArray(k);
      vtkDataArray* y = b->GetPointData()->GetArray(x->GetName());
      ASSERT_NE(y, nullptr) << what << ": " << x->GetName();
      for (vtkIdType t = 0; t < x->GetNumberOfTuples(); ++t)
        for (int j = 0; j < x->GetNumberOfComponents(); ++j)
          ASSERT_EQ(x->GetComponent(t, j), y->GetComponent(t, j)) << what << ": " << x->GetName() << ", " << t;
    }
    for (vtkIdType f = 0; f < a->GetNumberOfCells(); f += 13) {
      vtkNew<vtkIdList> p, q;
      a->GetCellPoints(f, p);
      b->GetCellPoints(f, q);
      ASSERT_EQ(p->GetNumberOfIds(), q->GetNumberOfIds());
      for (vtkIdType i = 0; i < p->GetNumberOfIds(); ++i) ASSERT_EQ(p->GetId(i), q->GetId(i)) << what << ", cell " << f;
    }
  };
  const auto zp = read_vtp(d + "/z.vtp"), rp = read_vtp(d + "/raw.vtp");
  EXPECT_EQ(zp->GetNumberOfPoints(), static_cast<vtkIdType>(s.num_vertices()));
  same(zp, rp, "vtp");
  EXPECT_EQ(read_vtp(d + "/empty.vtp")->GetNumberOfPoints(), 0);
  vtkNew<vtkXMLUnstructuredGridReader> zu, ru;
  zu->SetFileName((d + "/z.vtu").c_str());
  ru->SetFileName((d + "/raw.vtu").c_str());
  zu->Update();
  ru->Update();
  EXPECT_EQ(zu->GetOutput()->GetNumberOfCells(), c.num_tets());
  same(zu->GetOutput(), ru->GetOutput(), "vtu");
}

}  // namespace
}  // namespace hs

namespace {

using namespace hs::test;

// VTK reads a section written with its self-intersection curves: the same triangles, the
// curves as line cells on points flagged self_intersection, and the double-point surface with
// its w array (an independent reader of the files slice --crossings and selfcheck write).
TEST(Import, VtkReadsTheCrossingCurvesAndTheDoublePoints) {
  const std::string d = dir(), f8 = d + "/f8_vtk.hsc";
  ASSERT_EQ(run("mesh --model " + std::string(HS_SOURCE_DIR) + "/mesh/models/figure8_torus3.toml --sites 1500 -q -o " + f8).rc, 0);
  Result r = run("slice " + f8 + " --offset 0.1 --crossings --json -o " + d + "/f8_vtk.vtp");
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName((d + "/f8_vtk.vtp").c_str());
  reader->Update();
  vtkPolyData* p = reader->GetOutput();
  EXPECT_EQ(p->GetNumberOfPolys(), j["triangles"].get<vtkIdType>());
  EXPECT_EQ(p->GetNumberOfLines(), j["self_intersection"]["segments"].get<vtkIdType>());
  ASSERT_GT(p->GetNumberOfLines(), 0);
  vtkDataArray* flag = p->GetPointData()->GetArray("self_intersection");
  ASSERT_NE(flag, nullptr);
  // Every line cell joins two flagged points, and their lengths add up to the reported length.
  double length = 0.0;
  vtkCellArray* lines = p->GetLines();
  lines->InitTraversal();
  vtkNew<vtkIdList> ids;
  while (lines->GetNextCell(ids)) {
    ASSERT_EQ(ids->GetNumberOfIds(), 2);
    double a[3], b[3];
    p->GetPoint(ids->GetId(0), a);
    p->GetPoint(ids->GetId(1), b);
    EXPECT_EQ(flag->GetTuple1(ids->GetId(0)), 1.0);
    EXPECT_EQ(flag->GetTuple1(ids->GetId(1)), 1.0);
    length += std::sqrt(vtkMath::Distance2BetweenPoints(a, b));
  }
  EXPECT_NEAR(length, j["self_intersection"]["length"].get<double>(), 1e-4 * length);
  r = run("selfcheck " + f8 + " --json -o " + d + "/f8_vtk_doubles.vtp");
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto k = nlohmann::json::parse(r.out);
  vtkNew<vtkXMLPolyDataReader> doubles;
  doubles->SetFileName((d + "/f8_vtk_doubles.vtp").c_str());
  doubles->Update();
  EXPECT_EQ(doubles->GetOutput()->GetNumberOfPolys(), k["double_points"]["triangles"].get<vtkIdType>());
  ASSERT_NE(doubles->GetOutput()->GetPointData()->GetArray("w"), nullptr);
}

}  // namespace
