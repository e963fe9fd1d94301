#include "vtkpeer/contour.h"

#include <stdexcept>
#include <string>

#include <vtkCellArray.h>
#include <vtkCellType.h>
#include <vtkContour3DLinearGrid.h>
#include <vtkDoubleArray.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSMPTools.h>
#include <vtkSpanSpace.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>

namespace hs {

struct VtkContour::Impl {
  vtkNew<vtkUnstructuredGrid> grid;
  vtkNew<vtkContour3DLinearGrid> filter;
  vtkNew<vtkSpanSpace> tree;
};

VtkContour::VtkContour(const std::vector<glm::dvec3>& points, const std::vector<std::int64_t>& tets,
                       const std::vector<double>& scalar)
    : impl_(std::make_unique<Impl>()) {
  const vtkIdType V = static_cast<vtkIdType>(points.size()), T = static_cast<vtkIdType>(tets.size() / 4);
  if (scalar.size() != points.size() || tets.size() % 4 != 0)
    throw std::invalid_argument("VtkContour: " + std::to_string(scalar.size()) + " scalars for " +
                                std::to_string(points.size()) + " points, " + std::to_string(tets.size()) + " tet ids");
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(V);
  vtkNew<vtkDoubleArray> s;
  s->SetName("scalar");
  s->SetNumberOfValues(V);
  for (vtkIdType v = 0; v < V; ++v) {
    pts->SetPoint(v, points[v].x, points[v].y, points[v].z);
    s->SetValue(v, scalar[v]);
  }
  vtkNew<vtkIdTypeArray> conn, offsets;
  conn->SetNumberOfValues(4 * T);
  offsets->SetNumberOfValues(T + 1);
  for (vtkIdType k = 0; k < 4 * T; ++k) {
    if (tets[k] < 0 || tets[k] >= V) throw std::invalid_argument("VtkContour: point id out of range");
    conn->SetValue(k, tets[k]);
  }
  for (vtkIdType t = 0; t <= T; ++t) offsets->SetValue(t, 4 * t);
  vtkNew<vtkCellArray> cells;
  cells->SetData(offsets, conn);
  vtkNew<vtkUnsignedCharArray> types;
  types->SetNumberOfValues(T);
  for (vtkIdType t = 0; t < T; ++t) types->SetValue(t, VTK_TETRA);
  impl_->grid->SetPoints(pts);
  impl_->grid->SetCells(types, cells);
  impl_->grid->GetPointData()->SetScalars(s);
  impl_->filter->SetInputData(impl_->grid);
  impl_->filter->MergePointsOn();
  impl_->filter->ComputeNormalsOn();
  impl_->filter->ComputeScalarsOff();
  impl_->filter->SequentialProcessingOff();
}

VtkContour::~VtkContour() = default;

void VtkContour::use_scalar_tree() {
  impl_->filter->SetScalarTree(impl_->tree);
  impl_->filter->UseScalarTreeOn();
  impl_->filter->Modified();
}

std::int64_t VtkContour::contour(double value) {
  impl_->filter->SetValue(0, value);
  impl_->filter->Modified();
  impl_->filter->Update();
  return vtkPolyData::SafeDownCast(impl_->filter->GetOutputDataObject(0))->GetNumberOfCells();
}

std::vector<glm::dvec3> VtkContour::points() const {
  vtkPolyData* out = vtkPolyData::SafeDownCast(impl_->filter->GetOutputDataObject(0));
  std::vector<glm::dvec3> p(static_cast<std::size_t>(out->GetNumberOfPoints()));
  for (vtkIdType k = 0; k < out->GetNumberOfPoints(); ++k) out->GetPoint(k, &p[k].x);
  return p;
}

std::vector<std::int64_t> VtkContour::triangles() const {
  vtkPolyData* out = vtkPolyData::SafeDownCast(impl_->filter->GetOutputDataObject(0));
  std::vector<std::int64_t> t;
  vtkCellArray* polys = out->GetPolys();
  t.reserve(static_cast<std::size_t>(3 * polys->GetNumberOfCells()));
  for (vtkIdType k = 0; k < polys->GetNumberOfCells(); ++k) {
    vtkIdType n = 0;
    const vtkIdType* ids = nullptr;
    polys->GetCellAtId(k, n, ids);
    for (vtkIdType i = 0; i < n; ++i) t.push_back(ids[i]);
  }
  return t;
}

std::string VtkContour::backend() {
  return std::string(vtkSMPTools::GetBackend()) + ", " + std::to_string(vtkSMPTools::GetEstimatedNumberOfThreads()) +
         " threads";
}

}  // namespace hs
