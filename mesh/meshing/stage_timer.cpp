#include "meshing/stage_timer.h"

#include <stdexcept>

#include "complex/normals.h"
#include "complex/validate.h"

namespace hs::detail {



Topology finish_complex(TetComplex& c, StageTimer& timer, MeshReport* report) {
  timer.start("normals");
  compute_vertex_normals(c);
  timer.start("validate", std::to_string(c.num_tets()) + " tetrahedra");
  const Validation v = validate(c);
  if (!v.ok) throw std::runtime_error("the meshed complex is invalid: " + v.error);
  if (report) report->topology = v.topology;
  timer.stop();
  return v.topology;
}

}  // namespace hs::detail
