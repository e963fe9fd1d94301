#include "import/tetgen_box.h"

#include <stdexcept>
#include <string>

#define TETLIBRARY
#include <tetgen.h>

#include "meshing/rng.h"

namespace hs {

TetMesh tetgen_box_mesh(std::int64_t points, std::uint64_t seed, const glm::dvec3& lo, const glm::dvec3& hi) {
  if (!(hi.x > lo.x && hi.y > lo.y && hi.z > lo.z)) throw std::invalid_argument("tetgen_box_mesh: an empty box");
  if (points < 0 || points > 50000000) throw std::invalid_argument("tetgen_box_mesh: 0..50000000 points");
  tetgenio in, out;
  in.firstnumber = 0;
  in.numberofpoints = static_cast<int>(points + 8);
  in.pointlist = new REAL[3 * static_cast<std::size_t>(in.numberofpoints)];
  Rng rng(seed);
  for (int c = 0; c < 8; ++c) {
    in.pointlist[3 * c] = (c & 1) ? hi.x : lo.x;
    in.pointlist[3 * c + 1] = (c & 2) ? hi.y : lo.y;
    in.pointlist[3 * c + 2] = (c & 4) ? hi.z : lo.z;
  }
  for (std::int64_t p = 8; p < points + 8; ++p)
    for (int k = 0; k < 3; ++k) in.pointlist[3 * p + k] = rng.uniform(lo[k], hi[k]);
  char switches[] = "zQ";  // Delaunay of the points, numbered from 0, quiet
  try {
    tetrahedralize(switches, &in, &out);
  } catch (int code) {
    throw std::runtime_error("TetGen failed with code " + std::to_string(code));
  }
  TetMesh m;
  m.file = "TetGen box (" + std::to_string(points) + " points, seed " + std::to_string(seed) + ")";
  m.format = "TetGen";
  m.points.resize(static_cast<std::size_t>(out.numberofpoints));
  for (int p = 0; p < out.numberofpoints; ++p)
    m.points[p] = {out.pointlist[3 * p], out.pointlist[3 * p + 1], out.pointlist[3 * p + 2]};
  m.tets.assign(out.tetrahedronlist, out.tetrahedronlist + 4 * static_cast<std::size_t>(out.numberoftetrahedra));
  m.cell_ids.resize(static_cast<std::size_t>(out.numberoftetrahedra));
  for (int t = 0; t < out.numberoftetrahedra; ++t) m.cell_ids[t] = t;
  return m;
}

}  // namespace hs
