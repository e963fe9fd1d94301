// Every edge ring of a complex in the device form visited once, on several threads: the ring
// pass of the owner search and of validation (docs/DESIGN.md, "Validation as linear passes").
//
// Phase 1: the tetrahedra are shared out in ranges of their order; each thread walks the rings
// that lie wholly in its range, starting at each flag (tetrahedron, local edge) not yet seen,
// marking their flags as it goes. No atomics are needed: a thread reads and writes only the
// marks of its own range. A walk that leaves the range (a ring across two ranges, or across a
// seam, whose tetrahedra are far apart in the order) or grows past kPhaseOneCap takes its marks
// back and is left for phase 2, which walks what is left on one thread in tetrahedron order.
// Either way the first flag of each ring in tetrahedron order is where its walk starts: the
// ring's owner (complex/device_form.h).
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "common/ring.h"
#include "files/huge_pages.h"
#include "files/threads.h"

namespace hs {

// A flag of a ring: a tetrahedron and its labels (a permutation index) whose edge p0p1 is the
// ring's edge.
struct RingFlag {
  std::int32_t tet;
  std::uint8_t labels;
};

// One edge ring, in walk order from its owner, flags[0]. An open ring (on the boundary) is the
// path from its owner to one boundary facet, then from the owner's other side (its labels p2
// and p3 swapped) to the other: each flag's facet p3 is the one its step crossed to the next, or
// the boundary facet for the last flag of each way.
struct Ring {
  const RingFlag* flags = nullptr;
  std::size_t size = 0;
  bool open = false;
};

namespace ring_pass {

inline constexpr std::size_t kPhaseOneCap = 4096;

inline std::uint8_t edge_bit(RingFlag f) { return static_cast<std::uint8_t>(1u << HS_LABELS_EDGE[f.labels]); }

enum class Walk { done, left_range, too_long, revisit };

// The ring of local edge e of t into `ring` (its flags in `buf`), stepping only on
// tetrahedra of [lo, hi) and at most `cap` of them. Each flag is checked and marked in `seen`
// as the walk reaches it (a flag reached twice: revisit).
inline Walk walk(const std::uint32_t* glue, std::int32_t t, unsigned e, std::int64_t lo, std::int64_t hi,
                 std::size_t cap, std::uint8_t* seen, std::vector<RingFlag>& buf, Ring& ring, const void* rows) {
  buf.clear();
  ring.open = false;
  const std::uint8_t l0 = HS_EDGE_TUPLE_INDEX[e];
  auto take = [&](RingFlag f) {
    if (rows) __builtin_prefetch(static_cast<const char*>(rows) + 16 * std::size_t(f.tet));
    if (seen[f.tet] & edge_bit(f)) return Walk::revisit;
    seen[f.tet] |= edge_bit(f);
    buf.push_back(f);
    return buf.size() > cap ? Walk::too_long : Walk::done;
  };
  RingFlag cur{t, l0};
  if (const Walk w = take(cur); w != Walk::done) return w;
  for (;;) {
    const std::uint32_t word = glue[4 * std::size_t(cur.tet) + HS_LABELS_FACET[cur.labels]];
    if (word == HS_GLUE_BOUNDARY) {
      ring.open = true;
      break;
    }
    const RingFlag next{static_cast<std::int32_t>(word >> 5), HS_TNEXT_BY_INDEX[cur.labels][word & 31u]};
    if (next.tet == t && next.labels == l0) break;  // the ring closed
    if (next.tet < lo || next.tet >= hi) return Walk::left_range;
    if (const Walk w = take(next); w != Walk::done) return w;
    cur = next;
  }
  if (ring.open) {
    // The other way from the owner: its labels p2, p3 swapped, so tnext crosses its other facet
    // on the edge.
    cur = RingFlag{t, static_cast<std::uint8_t>(l0 ^ 1u)};
    for (;;) {
      const std::uint32_t word = glue[4 * std::size_t(cur.tet) + HS_LABELS_FACET[cur.labels]];
      if (word == HS_GLUE_BOUNDARY) break;
      cur = RingFlag{static_cast<std::int32_t>(word >> 5), HS_TNEXT_BY_INDEX[cur.labels][word & 31u]};
      if (cur.tet < lo || cur.tet >= hi) return Walk::left_range;
      if (const Walk w = take(cur); w != Walk::done) return w;
    }
  }
  ring.flags = buf.data();
  ring.size = buf.size();
  return Walk::done;
}

}  // namespace ring_pass

// Calls visit(k, ring) once for each edge ring of the T tetrahedra with these gluing words, k
// the thread (0 .. threads - 1; phase 2 calls it on thread 0, after phase 1). Visits on
// different threads run at once: `visit` may write per-thread state, and the owner's
// tetrahedron ring.flags[0].tet of the rings it is given (no other thread is given a ring of
// that tetrahedron at the same time). `visit` returns false to stop the pass.
// Precondition: the gluing words passed the structural check (check_device_structure).
// Returns false when `visit` did, or when a walk reached a flag twice (a ring that is not a
// cycle or path of distinct flags: the complex is not a manifold there).
// `rows`, where given, is an array of 16 bytes per tetrahedron that visit reads for each flag
// (the vertex ids): the walk prefetches each flag's row as it reaches it.
template <class Visit>
bool for_each_ring(std::int64_t T, const std::uint32_t* glue, unsigned threads, Visit&& visit,
                   const void* rows = nullptr) {
  using ring_pass::Walk;
  // Automatic: a thread per 64k tetrahedra, at most one per hardware thread; an explicit count
  // is kept (the tests share small complexes out), at most one per tetrahedron.
  if (threads == 0) threads = static_cast<unsigned>(std::clamp<std::int64_t>(T / 65536, 1, hardware_threads()));
  threads = static_cast<unsigned>(std::clamp<std::int64_t>(T, 1, threads));
  HugeArray<std::uint8_t> seen(static_cast<std::size_t>(T), 0);
  std::vector<std::vector<std::uint32_t>> deferred(threads);  // (t << 3) | e
  std::vector<char> stopped(threads, 0);
  const std::int64_t per = (T + threads - 1) / threads;
  on_threads(threads, [&](unsigned k) {
    const std::int64_t lo = k * per, hi = std::min<std::int64_t>(T, (k + 1) * per);
    std::vector<RingFlag> buf;
    buf.reserve(ring_pass::kPhaseOneCap + 1);
    Ring ring;
    for (std::int64_t t = lo; t < hi; ++t) {
      for (unsigned e = 0; e < 6; ++e) {
        if (seen[t] & (1u << e)) continue;
        const Walk w = ring_pass::walk(glue, static_cast<std::int32_t>(t), e, lo, hi, ring_pass::kPhaseOneCap,
                                       seen.data(), buf, ring, rows);
        if (w == Walk::revisit) {  // the walk came back to a flag of its own
          stopped[k] = 1;
          return;
        }
        if (w != Walk::done) {  // left for phase 2, unmarked again
          for (const RingFlag f : buf) seen[f.tet] &= static_cast<std::uint8_t>(~ring_pass::edge_bit(f));
          deferred[k].push_back(static_cast<std::uint32_t>(t << 3) | e);
          continue;
        }
        if (!visit(k, static_cast<const Ring&>(ring))) {
          stopped[k] = 1;
          return;
        }
      }
    }
  });
  if (std::find(stopped.begin(), stopped.end(), 1) != stopped.end()) return false;
  std::vector<RingFlag> buf;
  Ring ring;
  for (const std::vector<std::uint32_t>& list : deferred)
    for (const std::uint32_t te : list) {
      const std::int32_t t = static_cast<std::int32_t>(te >> 3);
      const unsigned e = te & 7u;
      if (seen[t] & (1u << e)) continue;
      if (ring_pass::walk(glue, t, e, 0, T, SIZE_MAX, seen.data(), buf, ring, rows) != Walk::done) return false;
      if (!visit(0u, static_cast<const Ring&>(ring))) return false;
    }
  return true;
}

}  // namespace hs
