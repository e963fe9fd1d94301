// The VTK peer (built with -DHS_WITH_VTK=ON where VTK is installed): the tool a visualization
// user would otherwise pick, on the same tetrahedra with the same scalar, in the same process.
//
//   vtkContour3DLinearGrid   s = n.x - d as point data, contour at 0, merged points, normals
//   vtk3DLinearGridPlaneCutter  points (x.e1, x.e2, s), cut by the plane z = 0 (its fast path;
//                               no merging, no normals; the plane is touched, not the filter,
//                               so its sphere tree over the grid is reused)
//
// Usage: build/bench/hs_bench_vtk [SITES...]   (default 800000; meshes from build/bench-cache)
#include <algorithm>
#include <cstdio>
#include <memory>
#include <vector>

#include <vtkCellArray.h>
#include <vtkCellType.h>
#include <vtkContour3DLinearGrid.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkLinearTransform.h>
#include <vtkNew.h>
#include <vtkPlane.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSMPTools.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtk3DLinearGridPlaneCutter.h>

#include "benchsuite/spec.h"
#include "benchsuite/suite.h"
#include "engine/engine.h"
#include "perf/timing.h"

namespace {

template <class F>
double median_ms(int repeat, F&& f) {
  f();  // warm heap
  return hs::time_repeated(repeat, f).median_ms;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::int64_t> sites;
  for (int i = 1; i < argc; ++i) sites.push_back(std::atoll(argv[i]));
  if (sites.empty()) sites = {800000};
  std::printf("VTK SMP backend %s, %d threads\n", vtkSMPTools::GetBackend(), vtkSMPTools::GetEstimatedNumberOfThreads());
  std::printf("%-8s %-8s %-28s %10s %10s\n", "sites", "plane", "method", "triangles", "ms");
  for (std::int64_t n : sites) {
    const hs::TetComplex c = hs::bench::cached_mesh(HS_BENCH_CACHE, {n, 1});
    const vtkIdType V = c.num_vertices(), T = c.num_tets();
    vtkNew<vtkIdTypeArray> conn, offsets;
    conn->SetNumberOfValues(4 * T);
    offsets->SetNumberOfValues(T + 1);
    for (vtkIdType k = 0; k < 4 * T; ++k) conn->SetValue(k, c.tet_vertices[k]);
    for (vtkIdType t = 0; t <= T; ++t) offsets->SetValue(t, 4 * t);
    vtkNew<vtkCellArray> cells;
    cells->SetData(offsets, conn);
    vtkNew<vtkUnsignedCharArray> types;
    types->SetNumberOfValues(T);
    for (vtkIdType t = 0; t < T; ++t) types->SetValue(t, VTK_TETRA);
    auto engine_cl = hs::make_engine(c, {hs::Backend::OpenCL});
    auto engine_seq = hs::make_engine(c, {hs::Backend::Serial});
    for (const auto& p : hs::bench::planes()) {
      const hs::Hyperplane h = hs::Hyperplane::make(p.normal, p.offset);
      hs::Surface s;
      const double ours_cl = median_ms(11, [&] { engine_cl->slice(h, s); });
      const double ours_seq = median_ms(11, [&] { engine_seq->slice(h, s); });
      const std::size_t ours_tris = s.num_triangles();
      // Contour grid: xyz of the section's basis, scalar s.
      vtkNew<vtkPoints> pts;
      pts->SetDataTypeToFloat();
      pts->SetNumberOfPoints(V);
      vtkNew<vtkFloatArray> scalar;
      scalar->SetName("s");
      scalar->SetNumberOfValues(V);
      vtkNew<vtkPoints> cut_pts;
      cut_pts->SetDataTypeToFloat();
      cut_pts->SetNumberOfPoints(V);
      for (vtkIdType v = 0; v < V; ++v) {
        const glm::vec4 x = c.position[v];
        const float a = glm::dot(x, h.e1), b = glm::dot(x, h.e2), z = glm::dot(x, h.e3);
        const float sv = glm::dot(x, h.normal) - h.offset;
        pts->SetPoint(v, a, b, z);
        scalar->SetValue(v, sv);
        cut_pts->SetPoint(v, a, b, sv);
      }
      vtkNew<vtkUnstructuredGrid> grid;
      grid->SetPoints(pts);
      grid->SetCells(types, cells);
      grid->GetPointData()->SetScalars(scalar);
      vtkNew<vtkContour3DLinearGrid> contour;
      contour->SetInputData(grid);
      contour->SetValue(0, 0.0);
      contour->MergePointsOn();
      contour->ComputeNormalsOn();
      contour->ComputeScalarsOff();
      contour->SequentialProcessingOff();
      const double vtk_contour = median_ms(11, [&] {
        contour->Modified();
        contour->Update();
      });
      const vtkIdType contour_tris = vtkPolyData::SafeDownCast(contour->GetOutputDataObject(0))->GetNumberOfCells();
      vtkNew<vtkUnstructuredGrid> cut_grid;
      cut_grid->SetPoints(cut_pts);
      cut_grid->SetCells(types, cells);
      vtkNew<vtkPlane> plane;
      plane->SetOrigin(0, 0, 0);
      plane->SetNormal(0, 0, 1);
      vtkNew<vtk3DLinearGridPlaneCutter> cutter;
      cutter->SetInputData(cut_grid);
      cutter->SetPlane(plane);
      cutter->MergePointsOff();
      cutter->ComputeNormalsOff();
      cutter->InterpolateAttributesOff();
      // A new plane each time (as a sweep would), so the cutter keeps the sphere tree it built
      // over the unchanged grid: its warm path.
      const double vtk_cut = median_ms(11, [&] {
        plane->Modified();
        cutter->Update();
      });
      const vtkIdType cut_tris = vtkPolyData::SafeDownCast(cutter->GetOutputDataObject(0))->GetNumberOfCells();
      const std::string name = std::to_string(n);
      std::printf("%-8s %-8s %-28s %10zu %10.2f\n", name.c_str(), p.name.c_str(), "hyperslice opencl (full)", ours_tris, ours_cl);
      std::printf("%-8s %-8s %-28s %10zu %10.2f\n", name.c_str(), p.name.c_str(), "hyperslice serial (full)", ours_tris, ours_seq);
      std::printf("%-8s %-8s %-28s %10lld %10.2f  (%.2fx ours)\n", name.c_str(), p.name.c_str(), "vtkContour3DLinearGrid",
                  static_cast<long long>(contour_tris), vtk_contour, vtk_contour / ours_cl);
      std::printf("%-8s %-8s %-28s %10lld %10.2f  (%.2fx ours)\n", name.c_str(), p.name.c_str(), "vtk3DLinearGridPlaneCutter",
                  static_cast<long long>(cut_tris), vtk_cut, vtk_cut / ours_cl);
      if (static_cast<std::size_t>(contour_tris) != ours_tris || static_cast<std::size_t>(cut_tris) != ours_tris)
        std::printf("  note: triangle counts differ from ours (%zu)\n", ours_tris);
    }
  }
  return 0;
}
