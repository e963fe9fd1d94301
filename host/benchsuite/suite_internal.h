// The suite's shared steps (internal to hyperslice_benchsuite): one record, stage times, and
// the isosurface records (benchsuite/isosurfaces.cpp, or its stub without VTK).
#pragma once

#include "benchsuite/suite.h"

namespace hs::bench {

// Times `repeat` slices of `p` on `e` after a warm-up, into a record of mesh m.
Record measure(Engine& e, const TetComplex& c, const MeshSpec& m, const PlaneSpec& p, int repeat, double bandwidth,
               int threads);
// Per-stage times: the minimum over five profiled slices (after a warm-up).
std::vector<StageTime> stages_of(const TetComplex& c, Backend b, const PlaneSpec& p);
// VTK's record for one plane of a torus3 mesh, like `like` (its mesh, sizes): vtkContour3DLinearGrid
// (merged points, normals) on the complex's points in H's coordinates with s = n.x as point
// data, contoured at d, timed as `measure` times a slice. False without VTK.
bool vtk_plane_record(const TetComplex& c, const PlaneSpec& p, int repeat, int threads, const Record& like, Record& out,
                      Record* tree = nullptr);
// Appends the isosurface records and the import figure to `result` (nothing without VTK).
void run_isosurface_records(const SuiteOptions& o, SuiteResult& result);

}  // namespace hs::bench
