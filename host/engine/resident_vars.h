// The resident complex as a path's parallel variables: on the host path views of the one
// host-resident copy (engine/resident.h), on the OpenCL path buffers made from it once (on a
// device that shares the host's memory, that same memory). The programs hold them const, so
// no kernel argument that is written can be one of them: that does not compile.
#pragma once

#include "engine/resident.h"

namespace hs {

template <class Path>
struct ResidentVars {
  template <class T>
  using Var = typename Path::template var<T>;

  ResidentVars(Path& path, const ResidentComplex& r) {
    path.resident(pos, r.position);
    path.resident(vn4, r.vertex_normal4);
    path.resident(tets, r.tets);
    path.resident(glue, r.glue);
    path.resident(owner, r.owner_mask);
    path.resident(sub_box, r.sub_box);
  }

  Var<hs_float4> pos, vn4, sub_box;
  Var<hs_int4> tets;
  Var<hs_uint> glue;
  Var<hs_uchar> owner;
};

}  // namespace hs
