// VTK's isosurface filter on a tetrahedral mesh with a point scalar: the independent oracle of
// the isosurface tests and the peer that `hyperslice bench` measures against (built with
// -DHS_WITH_VTK=ON).
//
// vtkContour3DLinearGrid with merged points and normals, VTK's fastest full path to a welded,
// shaded isosurface of a linear grid (SMP threads as VTK configures them).
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include <glm/vec3.hpp>

namespace hs {

class VtkContour {
 public:
  // The mesh: points, four point ids per tetrahedron, one scalar per point. The data is copied
  // into VTK arrays once. Throws std::invalid_argument on mismatched sizes or ids out of range.
  VtkContour(const std::vector<glm::dvec3>& points, const std::vector<std::int64_t>& tets,
             const std::vector<double>& scalar);
  ~VtkContour();
  VtkContour(const VtkContour&) = delete;
  VtkContour& operator=(const VtkContour&) = delete;

  // Runs the filter at `value` (merged points, normals on). Returns the triangle count.
  std::int64_t contour(double value);
  // From the next contour on, the filter visits only the cells that a scalar tree (VTK's
  // vtkSpanSpace) names for the value, the tree being built on that first contour and kept
  // while the data is unchanged: VTK's answer to many isovalues on one field.
  void use_scalar_tree();
  // The last contour's points and triangles (three point ids each).
  std::vector<glm::dvec3> points() const;
  std::vector<std::int64_t> triangles() const;
  // "sequential" or VTK's SMP backend and thread count, for reports.
  static std::string backend();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hs
