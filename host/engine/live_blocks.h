// The culling of blocks for one slice, on the host (the front end, as on the Connection
// Machine): which blocks of HS_SCAN_BLOCK tetrahedra straddle H, in block order. Both paths
// use it, so they classify the same blocks.
//
// A slice tests every block's box (hs_block_straddles). A run of slices with the same normal
// (a sweep, the benchmark's repeats, the viewer moving the offset) builds, on its second slice,
// an interval index for that normal: the blocks sorted by the low end of n.x over their boxes,
// with their high ends and the largest high end of each chunk of kChunk, 12 bytes per block
// (0.05 per tetrahedron). A slice then examines only the blocks whose interval can hold d
// (the prefix whose low ends are at most d, skipping chunks that end below it) with the same
// test, so the live list is the same whichever way it is found.
#pragma once

#include <vector>

#include "common/plane.h"
#include "common/portable.h"

namespace hs {

class LiveBlocks {
 public:
  // boxes: lo, hi per block (ResidentComplex::block_box).
  explicit LiveBlocks(std::vector<hs_float4> boxes);

  // The live blocks of H in increasing order. The reference stays valid until the next call.
  const std::vector<hs_uint>& find(const hs_plane& H);
  // The same, for a slice about to be made (Backend::Auto looks before it picks a path): the
  // slice's own find(H) that follows returns this answer without counting as another slice.
  const std::vector<hs_uint>& look_ahead(const hs_plane& H);

  // Whether the last find used the interval index, and the block boxes (or index entries) it
  // examined.
  bool used_index() const { return used_index_; }
  std::size_t examined() const { return examined_; }

 private:
  void build_index(hs_float4 n);
  std::vector<hs_float4> box_;
  std::vector<hs_uint> live_;
  // The index for normal index_n_: block ids by increasing low end, the low and high ends, and
  // each chunk's largest high end.
  static constexpr std::size_t kChunk = 32;
  hs_float4 index_n_{0, 0, 0, 0}, last_n_{0, 0, 0, 0};
  float last_d_ = 0.0f;
  bool has_index_ = false, has_last_ = false, used_index_ = false, ahead_ = false;
  std::vector<hs_uint> order_;
  std::vector<float> low_, high_, chunk_high_;
  std::vector<hs_uchar> mark_;  // per block: live (the index's answer, listed in block order)
  double reach_ = 0.0;  // a bound on |n.c| + r over the blocks
  std::size_t examined_ = 0;
};

}  // namespace hs
