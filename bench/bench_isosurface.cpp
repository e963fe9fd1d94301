// Isosurfaces of an imported mesh, side by side with VTK (built with -DHS_WITH_VTK=ON):
// TetGen's Delaunay mesh of a box (POINTS random points, ~6.6 tetrahedra each) with the field
// F = sin(2x) + cos(3y) z + 0.3 x y, written once by VTK's XML writer (raw appended, zlib, as
// ParaView saves) into build/bench-cache; then, in one run:
//   import     hyperslice import's read + build of that .vtu (stages, peak memory)
//   slice      the OpenCL and sequential paths at three isovalues (welded, shaded, hued)
//   vtk        vtkContour3DLinearGrid on the same points and field (merged points, normals)
// Medians of 11 after a warm-up; ratios from the same run.
//
// Usage: build/bench/hs_bench_isosurface [POINTS]   (default 850000: about 5.6 million tetrahedra)
#include <sys/stat.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>
#include <vtkZLibDataCompressor.h>

#include "engine/engine.h"
#include "import/import.h"
#include "import/tetgen_box.h"
#include "perf/memory.h"
#include "perf/timing.h"
#include "vtkpeer/contour.h"

namespace {

double field(double x, double y, double z) { return std::sin(2 * x) + std::cos(3 * y) * z + 0.3 * x * y; }

void write_box(const std::string& path, std::int64_t points) {
  std::printf("making %s: TetGen, %lld points ...\n", path.c_str(), static_cast<long long>(points));
  const hs::TetMesh m = hs::tetgen_box_mesh(points, 1, {0, 0, 0}, {2, 1, 1});
  vtkNew<vtkUnstructuredGrid> g;
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(static_cast<vtkIdType>(m.points.size()));
  vtkNew<vtkDoubleArray> f;
  f->SetName("F");
  f->SetNumberOfValues(static_cast<vtkIdType>(m.points.size()));
  for (std::size_t p = 0; p < m.points.size(); ++p) {
    pts->SetPoint(static_cast<vtkIdType>(p), m.points[p].x, m.points[p].y, m.points[p].z);
    f->SetValue(static_cast<vtkIdType>(p), field(m.points[p].x, m.points[p].y, m.points[p].z));
  }
  g->SetPoints(pts);
  g->GetPointData()->AddArray(f);
  g->Allocate(m.num_tets());
  for (std::int64_t t = 0; t < m.num_tets(); ++t) {
    const vtkIdType ids[4] = {m.tets[4 * t], m.tets[4 * t + 1], m.tets[4 * t + 2], m.tets[4 * t + 3]};
    g->InsertNextCell(VTK_TETRA, 4, ids);
  }
  vtkNew<vtkXMLUnstructuredGridWriter> w;
  vtkNew<vtkZLibDataCompressor> zlib;
  w->SetFileName(path.c_str());
  w->SetInputData(g);
  w->SetDataModeToAppended();
  w->EncodeAppendedDataOff();
  w->SetCompressor(zlib);
  if (w->Write() != 1) {
    std::fprintf(stderr, "cannot write %s\n", path.c_str());
    std::exit(1);
  }
}

template <class F>
double median_ms(F&& f) {
  f();
  return hs::time_repeated(11, f).median_ms;
}

}  // namespace

int main(int argc, char** argv) {
  const std::int64_t points = argc > 1 ? std::atoll(argv[1]) : 850000;
  ::mkdir(HS_BENCH_CACHE, 0755);
  const std::string path = std::string(HS_BENCH_CACHE) + "/box_" + std::to_string(points) + ".vtu";
  struct stat cached {};
  if (::stat(path.c_str(), &cached) != 0) write_box(path, points);
  hs::ImportOptions o;
  o.field = "F";
  hs::ImportReport report;
  hs::Stopwatch clock;
  const hs::TetComplex c = hs::import_complex(path, o, &report);
  const double import_s = clock.seconds();
  std::printf("import %s: %lld tetrahedra, %lld vertices in %.2f s (", path.c_str(), static_cast<long long>(c.num_tets()),
              static_cast<long long>(c.num_vertices()), import_s);
  for (const auto& st : report.stages) std::printf(" %s %.2f", st.name.c_str(), st.seconds);
  std::printf(" ); peak memory %.0f MiB\n", hs::peak_rss_mib());
  // VTK on the file's own points and field.
  const hs::TetMesh mesh = hs::read_tet_mesh(path);
  hs::VtkContour vtk(mesh.points, mesh.tets, mesh.array("F")->values);
  auto cl = hs::make_engine(c, {hs::Backend::OpenCL});
  auto seq = hs::make_engine(c, {hs::Backend::Serial});
  std::printf("VTK %s; OpenCL device %s\n", hs::VtkContour::backend().c_str(), cl->device().c_str());
  std::printf("%-10s %10s %12s %12s %12s %10s %10s\n", "isovalue", "triangles", "opencl ms", "serial ms", "vtk ms",
              "vtk/opencl", "vtk/serial");
  for (double iso : {-0.5, 0.25, 1.0}) {
    const hs::Hyperplane h = hs::Hyperplane::make({0, 0, 0, 1}, iso);
    hs::Surface s;
    const double t_cl = median_ms([&] { cl->slice(h, s); });
    const double t_seq = median_ms([&] { seq->slice(h, s); });
    std::int64_t vtk_tris = 0;
    const double t_vtk = median_ms([&] { vtk_tris = vtk.contour(iso); });
    std::printf("%-10.2f %10zu %12.2f %12.2f %12.2f %10.2f %10.2f%s\n", iso, s.num_triangles(), t_cl, t_seq, t_vtk,
                t_vtk / t_cl, t_vtk / t_seq,
                static_cast<std::size_t>(vtk_tris) == s.num_triangles() ? "" : "  (VTK's triangle count differs)");
  }
  return 0;
}
