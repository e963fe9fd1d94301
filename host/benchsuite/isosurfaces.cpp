// The suite's VTK records: VTK's contour filter on each torus plane, and the isosurface records
// (benchsuite/spec.h, IsoSpec): an imported mesh with a field, both paths and VTK on the same
// data in the same run.
#include <sys/stat.h>

#include <filesystem>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "benchsuite/commands.h"
#include "benchsuite/suite_internal.h"

#ifndef HS_WITH_VTK

namespace hs::bench {
std::int64_t run_vtk_user_job(const std::string&, double, const std::string&) {
  throw std::runtime_error("bench --vtk-job: this build has no VTK (-DHS_WITH_VTK=OFF)");
}
bool has_isosurface_records() { return false; }
void run_isosurface_records(const SuiteOptions&, SuiteResult&) {}
bool vtk_plane_record(const TetComplex&, const PlaneSpec&, int, int, const Record&, Record&, Record*) { return false; }
}  // namespace hs::bench

#else

#include <glm/geometric.hpp>
#include <vtkContour3DLinearGrid.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataWriter.h>
#include <vtkXMLUnstructuredGridReader.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>
#include <vtkZLibDataCompressor.h>

#include "engine/resident.h"
#include "import/import.h"
#include "import/tetgen_box.h"
#include "perf/memory.h"
#include "perf/timing.h"
#include "vtkpeer/contour.h"

namespace hs::bench {

std::int64_t run_vtk_user_job(const std::string& vtu, double offset, const std::string& vtp) {
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName(vtu.c_str());
  reader->Update();
  vtkUnstructuredGrid* grid = reader->GetOutput();
  vtkDataArray* r4 = grid ? grid->GetPointData()->GetArray("R4") : nullptr;
  if (!r4 || r4->GetNumberOfComponents() != 4) throw std::runtime_error(vtu + ": no point array R4 with 4 components");
  // The scalar n . R4 - d for n = (0, 0, 0, 1), as a Calculator would make it.
  vtkNew<vtkFloatArray> s;
  s->SetName("s");
  const vtkIdType n = r4->GetNumberOfTuples();
  s->SetNumberOfValues(n);
  for (vtkIdType i = 0; i < n; ++i) s->SetValue(i, static_cast<float>(r4->GetComponent(i, 3) - offset));
  grid->GetPointData()->AddArray(s);
  grid->GetPointData()->SetActiveScalars("s");
  vtkNew<vtkContour3DLinearGrid> contour;
  contour->SetInputData(grid);
  contour->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "s");
  contour->SetValue(0, 0.0);
  contour->MergePointsOn();
  contour->ComputeNormalsOn();
  contour->Update();
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetFileName(vtp.c_str());
  writer->SetInputConnection(contour->GetOutputPort());
  writer->SetDataModeToAppended();
  vtkNew<vtkZLibDataCompressor> zlib;
  writer->SetCompressor(zlib);
  if (writer->Write() != 1) throw std::runtime_error(vtp + ": VTK could not write it");
  vtkPolyData* out = vtkPolyData::SafeDownCast(contour->GetOutputDataObject(0));
  return out ? out->GetNumberOfPolys() : 0;
}

namespace {

// The spec's mesh as a user's file: written once by VTK, as ParaView saves.
std::string cached_vtu(const std::string& dir, const IsoSpec& spec, const std::function<void(const std::string&)>& progress) {
  const std::string path = dir + "/box_" + std::to_string(spec.points) + "_seed" + std::to_string(spec.seed) + ".vtu";
  if (std::filesystem::exists(path)) return path;
  if (progress) progress("meshing a box with TetGen, " + std::to_string(spec.points) + " points (cached in " + path + ")");
  const TetMesh m = tetgen_box_mesh(spec.points, spec.seed, {0, 0, 0}, {2, 1, 1});
  vtkNew<vtkUnstructuredGrid> g;
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(static_cast<vtkIdType>(m.points.size()));
  vtkNew<vtkDoubleArray> f;
  f->SetName("F");
  f->SetNumberOfValues(static_cast<vtkIdType>(m.points.size()));
  for (std::size_t p = 0; p < m.points.size(); ++p) {
    pts->SetPoint(static_cast<vtkIdType>(p), m.points[p].x, m.points[p].y, m.points[p].z);
    f->SetValue(static_cast<vtkIdType>(p), isosurface_field(m.points[p].x, m.points[p].y, m.points[p].z));
  }
  g->SetPoints(pts);
  g->GetPointData()->AddArray(f);
  g->Allocate(m.num_tets());
  for (std::int64_t t = 0; t < m.num_tets(); ++t) {
    const vtkIdType ids[4] = {m.tets[4 * t], m.tets[4 * t + 1], m.tets[4 * t + 2], m.tets[4 * t + 3]};
    g->InsertNextCell(VTK_TETRA, 4, ids);
  }
  std::filesystem::create_directories(dir);
  const std::string partial = path + ".partial";
  vtkNew<vtkXMLUnstructuredGridWriter> w;
  vtkNew<vtkZLibDataCompressor> zlib;
  w->SetFileName(partial.c_str());
  w->SetInputData(g);
  w->SetDataModeToAppended();
  w->EncodeAppendedDataOff();
  w->SetCompressor(zlib);
  if (w->Write() != 1) throw std::runtime_error("bench: cannot write " + partial);
  std::filesystem::rename(partial, path);
  return path;
}

// VTK's record at `value`, timed as `measure` times a slice (a warm-up, then `repeat`), like
// `like` (its mesh, plane, sizes) otherwise.
Record vtk_record(VtkContour& vtk, double value, int repeat, int threads, const Record& like) {
  std::int64_t triangles = vtk.contour(value);  // warm-up
  const Timing t = time_repeated(repeat, [&] { triangles = vtk.contour(value); });
  Record rv = like;
  rv.backend = "vtk";
  rv.device = "vtkContour3DLinearGrid (merged points, normals), " + VtkContour::backend();
  rv.threads = threads;
  rv.triangles = triangles;
  rv.active = 0;
  rv.median_ms = t.median_ms;
  rv.min_ms = t.min_ms;
  rv.max_ms = t.max_ms;
  rv.stages.clear();
  rv.peak_mib = peak_rss_mib();
  return rv;
}

}  // namespace

bool has_isosurface_records() { return true; }

bool vtk_plane_record(const TetComplex& c, const PlaneSpec& p, int repeat, int threads, const Record& like, Record& out,
                      Record* tree) {
  const Hyperplane h = Hyperplane::make(p.normal, p.offset);
  std::vector<glm::dvec3> points(c.num_vertices());
  std::vector<double> scalar(c.num_vertices());
  for (std::size_t v = 0; v < points.size(); ++v) {
    const glm::dvec4 x(c.position[v]);
    points[v] = {glm::dot(x, glm::dvec4(h.e1)), glm::dot(x, glm::dvec4(h.e2)), glm::dot(x, glm::dvec4(h.e3))};
    scalar[v] = glm::dot(x, glm::dvec4(h.normal));
  }
  const std::vector<std::int64_t> tets(c.tet_vertices.begin(), c.tet_vertices.end());
  VtkContour vtk(points, tets, scalar);
  out = vtk_record(vtk, h.offset, repeat, threads, like);
  out.read_bytes = 0;
  out.read_floor_ms = 0;
  out.ratio_to_serial = 0;
  out.ratio_to_vtk = 0;
  if (tree) {
    vtk.use_scalar_tree();
    Stopwatch build;
    vtk.contour(h.offset);  // builds the tree
    const double build_ms = 1e3 * build.seconds();
    *tree = vtk_record(vtk, h.offset, repeat, threads, out);
    tree->backend = "vtk-tree";
    tree->device = "vtkContour3DLinearGrid with vtkSpanSpace (merged points, normals), " + VtkContour::backend();
    tree->index_build_ms = build_ms;
  }
  return true;
}

void run_isosurface_records(const SuiteOptions& o, SuiteResult& result) {
  const IsoSpec spec = isosurface_mesh(o.quick);
  const std::string path = cached_vtu(o.cache, spec, o.progress);
  if (o.progress) o.progress("importing " + path);
  ImportOptions io;
  io.field = "F";
  ImportReport report;
  Stopwatch clock;
  const TetComplex c = import_complex(path, io, &report);
  result.import.file = path;
  result.import.seconds = clock.seconds();
  result.import.tets = c.num_tets();
  result.import.vertices = c.num_vertices();
  result.import.peak_mib = peak_rss_mib();
  for (const auto& st : report.stages) result.import.stages.emplace_back(st.name, st.seconds);
  // VTK on the file's own points and field.
  const TetMesh mesh = read_tet_mesh(path);
  VtkContour vtk(mesh.points, mesh.tets, mesh.array("F")->values);
  auto serial = make_engine(c, {Backend::Serial});
  auto opencl = make_engine(c, {Backend::OpenCL});
  const MeshSpec as_mesh{spec.points, spec.seed};
  const int threads = static_cast<int>(opencl->parallelism());
  for (double iso : isovalues()) {
    std::ostringstream name;
    name << "F=" << std::fixed << std::setprecision(2) << iso;
    const PlaneSpec p{name.str(), {0, 0, 0, 1}, iso};
    if (o.progress) o.progress("isosurface " + p.name);
    Record ro = measure(*opencl, c, as_mesh, p, o.repeat, result.bandwidth, threads);
    ro.stages = stages_of(c, Backend::OpenCL, p);
    Record rs = measure(*serial, c, as_mesh, p, o.repeat, result.bandwidth_one, 1);
    rs.stages = stages_of(c, Backend::Serial, p);
    Record rv = vtk_record(vtk, iso, o.repeat, threads, rs);
    ro.ratio_to_serial = rs.median_ms / ro.median_ms;
    ro.ratio_to_vtk = rv.median_ms / ro.median_ms;
    rs.ratio_to_vtk = rv.median_ms / rs.median_ms;
    for (Record* r : {&rs, &ro, &rv}) {
      r->mesh = "box";
      result.isosurfaces.push_back(*r);
    }
  }
}

}  // namespace hs::bench

#endif
