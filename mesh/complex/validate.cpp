// validate() as linear passes on the device form, on every hardware thread (docs/DESIGN.md,
// "Validation as linear passes"), and the engine's guard they start with,
// check_device_structure. The serial reference is complex/validate_reference.cpp.
#include "complex/validate.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "common/perm_code.h"
#include "common/ring.h"
#include "common/tnext.h"
#include "complex/device_form.h"
#include "complex/ring_pass.h"
#include "complex/validate_detail.h"
#include "files/huge_pages.h"
#include "files/threads.h"

namespace hs {

using validate_detail::search_orientation;
using validate_detail::set_failure;


namespace {

// The first problem among tetrahedra [lo, hi) (and, for lo == 0, the vertices), or ok.
struct DeviceProblem {
  std::int64_t tet = -1;
  int facet = -1;
  std::string what;
  std::int64_t boundary_facets = 0, even_gluings = 0;  // of the range, when no problem
};

bool finite4(const glm::vec4& x) {
  return std::isfinite(x.x) && std::isfinite(x.y) && std::isfinite(x.z) && std::isfinite(x.w);
}

DeviceProblem check_device_range(const DeviceArrays& d, std::int64_t lo, std::int64_t hi) {
  const std::int64_t V = d.vertices, T = d.tets;
  DeviceProblem counts;
  const std::int32_t* tv = d.tet_vertices;
  const std::uint32_t* glue = d.glue;
  for (std::int64_t t = lo; t < hi; ++t) {
    const std::int32_t* v = tv + 4 * t;
    for (int i = 0; i < 4; ++i) {
      if (v[i] < 0 || v[i] >= V) return {t, i, "vertex id " + std::to_string(v[i]) + " out of range"};
      for (int j = 0; j < i; ++j)
        if (v[j] == v[i])
          return {t, i, "repeats vertex " + std::to_string(v[i]) + " (labels " + std::to_string(j) + " and " +
                            std::to_string(i) + ")"};
    }
    for (int i = 0; i < 4; ++i) {
      const std::uint32_t w = glue[4 * t + i];
      if (w == HS_GLUE_BOUNDARY) {
        ++counts.boundary_facets;
        continue;
      }
      counts.even_gluings += hs_glue_is_even(w);
      const std::int64_t u = w >> 5;
      const hs_uint index = w & 31u;
      if (u >= T || index >= 24u) return {t, i, "gluing word " + std::to_string(w) + " names no tetrahedron and permutation"};
      const hs_uint s = HS_PERM_BY_INDEX[index];
      const int back = static_cast<int>(hs_perm_image(s, static_cast<hs_uint>(i)));
      const std::uint32_t expected = (static_cast<std::uint32_t>(t) << 5) | hs_perm_index(hs_perm_inverse(s));
      if (glue[4 * u + back] != expected) {
        if (hs_glue_tet(glue[4 * u + back]) != t)
          return {t, i, "adjacency is not reciprocal: facet " + std::to_string(back) + " of neighbour " +
                            std::to_string(u) + " points to " + std::to_string(hs_glue_tet(glue[4 * u + back]))};
        return {t, i, "gluing and the neighbour's are not inverse"};
      }
      const std::int32_t* x = tv + 4 * u;
      for (int j = 0; j < 4; ++j)
        if (j != i && x[hs_perm_image(s, static_cast<hs_uint>(j))] != v[j])
          return {t, i, "label " + std::to_string(j) + " (vertex " + std::to_string(v[j]) + ") meets label " +
                            std::to_string(hs_perm_image(s, static_cast<hs_uint>(j))) + " of neighbour " +
                            std::to_string(u) + " (vertex " + std::to_string(x[hs_perm_image(s, static_cast<hs_uint>(j))]) + ")"};
    }
  }
  return counts;
}

}  // namespace

Validation check_device_structure(const DeviceArrays& d, unsigned threads) {
  Validation r;
  r.topology.vertices = d.vertices;
  r.topology.tets = d.tets;
  auto fail = [&](std::int64_t t, int f, const std::string& what) { return set_failure(r, t, f, what); };
  if (d.tets <= 0) return fail(-1, -1, "the complex has no tetrahedra");
  if (d.tets > HS_GLUE_MAX_TETS) return fail(-1, -1, "more than 2^27 tetrahedra");
  if (d.vertices <= 0 || !d.position || !d.tet_vertices || !d.glue) return fail(-1, -1, "the complex has no vertices");
  if (threads == 0) threads = hardware_threads();
  const std::int64_t per = (d.tets + threads - 1) / threads;
  std::vector<DeviceProblem> found(threads);
  std::vector<std::int64_t> zero_normals(threads, 0);
  std::vector<std::int64_t> bad_vertex(threads, -1);
  std::vector<std::string> bad_what(threads);
  auto work = [&](unsigned k) {
    // Vertices are shared out the same way, then the tetrahedra.
    const std::int64_t vper = (d.vertices + threads - 1) / threads;
    for (std::int64_t v = k * vper; v < std::min<std::int64_t>(d.vertices, (k + 1) * vper); ++v) {
      if (!finite4(d.position[v])) {
        bad_vertex[k] = v, bad_what[k] = "position";
        break;
      }
      if (d.param && !(std::isfinite(d.param[v].x) && std::isfinite(d.param[v].y) && std::isfinite(d.param[v].z))) {
        bad_vertex[k] = v, bad_what[k] = "param";
        break;
      }
      if (d.normal4) {
        const glm::vec4& n = d.normal4[v];
        if (!finite4(n)) {
          bad_vertex[k] = v, bad_what[k] = "normal4";
          break;
        }
        if (n.x * n.x + n.y * n.y + n.z * n.z + n.w * n.w < 1e-12f) ++zero_normals[k];
      }
    }
    found[k] = check_device_range(d, k * per, std::min<std::int64_t>(d.tets, (k + 1) * per));
  };
  on_threads(threads, work);
  for (unsigned k = 0; k < threads; ++k)
    if (found[k].tet >= 0) return fail(found[k].tet, found[k].facet, found[k].what);
  for (unsigned k = 0; k < threads; ++k)
    if (bad_vertex[k] >= 0 && (d.nonfinite_param < 0 || bad_vertex[k] <= d.nonfinite_param))
      return fail(-1, -1, "vertex " + std::to_string(bad_vertex[k]) + ": " + bad_what[k] + " is not finite");
  if (d.nonfinite_param >= 0)
    return fail(-1, -1, "vertex " + std::to_string(d.nonfinite_param) + ": param is not finite");
  std::int64_t boundary = 0, even = 0;
  for (const DeviceProblem& f : found) boundary += f.boundary_facets, even += f.even_gluings;
  for (const std::int64_t z : zero_normals) r.topology.zero_normals += z;
  r.topology.oriented = even == 0;
  r.topology.boundary_facets = boundary;
  r.topology.closed = boundary == 0;
  r.topology.facets = (4 * d.tets + boundary) / 2;
  return r;
}

namespace {

// What one thread's share of the ring pass found.
struct RingTally {
  HugeArray<std::uint32_t> ends;  // per vertex: the edges (rings) that end there
  std::int64_t edges = 0, degree_sum = 0;
  int min_degree = 1 << 30, max_degree = 0;
  std::vector<std::int32_t> around;  // scratch: the third vertices of one ring's facets
  std::string problem;               // the first problem this thread saw (only a message)
};

// What one thread's share of the link pass found.
struct LinkTally {
  std::int64_t boundary_vertices = 0;
  std::string problem;
};

std::int32_t label_vertex(const std::int32_t* tv, RingFlag f, unsigned k) {
  return tv[4 * std::size_t(f.tet) + hs_perm_image(HS_PERM_BY_INDEX[f.labels], k)];
}

// The linear passes; `problem` is set to what the first failed check saw, and the result is
// then only partly filled (the caller has the reference name the failure).
Validation linear_passes(const DeviceArrays& d, unsigned threads, std::string& problem) {
  Validation r = check_device_structure(d, threads);
  if (!r.ok) {
    problem = r.error;
    return r;
  }
  Topology& top = r.topology;
  const std::int64_t T = d.tets, V = d.vertices;
  const std::int32_t* tv = d.tet_vertices;
  const std::uint32_t* glue = d.glue;
  // As the ring pass counts them (complex/ring_pass.h).
  if (threads == 0) threads = static_cast<unsigned>(std::clamp<std::int64_t>(T / 65536, 1, hardware_threads()));
  threads = static_cast<unsigned>(std::clamp<std::int64_t>(std::min(T, V), 1, threads));

  // Pass 1: every edge ring walked once (complex/ring_pass.h). Each ring must be a cycle or a
  // path of distinct flags, and the facets around it distinct.
  std::vector<RingTally> rings(threads);
  for (RingTally& k : rings) k.ends = HugeArray<std::uint32_t>(static_cast<std::size_t>(V), 0);
  std::vector<std::uint8_t> owners(static_cast<std::size_t>(T), 0);
  const bool walked = for_each_ring(T, glue, threads, [&](unsigned k, const Ring& ring) {
    RingTally& tally = rings[k];
    const RingFlag first = ring.flags[0];
    owners[first.tet] |= ring_pass::edge_bit(first);
    // The facets around the edge are (va, vb, x), x the vertex p2 of each flag (the facet its
    // tnext step crosses, opposite p3); an open ring has one more, the owner's other facet on
    // the edge (x its p3). Each other vertex of the ring's tetrahedra is in two of them by the
    // guard's matching facets, so distinct facets are distinct x.
    std::vector<std::int32_t>& around = tally.around;
    around.clear();
    for (std::size_t f = 0; f < ring.size; ++f) around.push_back(label_vertex(tv, ring.flags[f], 2));
    if (ring.open) around.push_back(label_vertex(tv, first, 3));
    bool repeated = false;
    if (around.size() <= 24) {
      for (std::size_t j = 1; j < around.size() && !repeated; ++j)
        for (std::size_t l = 0; l < j && !repeated; ++l) repeated = around[j] == around[l];
    } else {
      std::sort(around.begin(), around.end());
      repeated = std::adjacent_find(around.begin(), around.end()) != around.end();
    }
    const std::int32_t va = label_vertex(tv, first, 0), vb = label_vertex(tv, first, 1);
    if (repeated) {
      tally.problem = "two different facets share three vertices around edge " + std::to_string(va) + "-" +
                      std::to_string(vb);
      return false;
    }
    const int degree = static_cast<int>(ring.size);
    ++tally.edges;
    ++tally.ends[va];
    ++tally.ends[vb];
    tally.degree_sum += degree;
    tally.min_degree = std::min(tally.min_degree, degree);
    tally.max_degree = std::max(tally.max_degree, degree);
    return true;
  }, tv);
  if (!walked) {
    problem = "an edge ring does not close";
    for (const RingTally& k : rings)
      if (!k.problem.empty()) problem = k.problem;
    return r;
  }
  if (d.owner_mask && !std::equal(owners.begin(), owners.end(), d.owner_mask)) {
    problem = "owner masks do not name each ring's first tetrahedron";
    return r;
  }
  HugeArray<std::uint32_t>& ends = rings[0].ends;
  top.min_edge_degree = 1 << 30;
  for (RingTally& k : rings) {
    top.edges += k.edges;
    top.edge_degree_sum += k.degree_sum;
    top.min_edge_degree = std::min(top.min_edge_degree, k.min_degree);
    top.max_edge_degree = std::max(top.max_edge_degree, k.max_degree);
  }
  for (unsigned k = 1; k < threads; ++k)
    for (std::int64_t v = 0; v < V; ++v) ends[v] += rings[k].ends[v];
  for (unsigned k = 1; k < threads; ++k) rings[k].ends = HugeArray<std::uint32_t>();
  top.mean_edge_degree = top.edges > 0 ? double(top.edge_degree_sum) / double(top.edges) : 0.0;

  // Pass 2: the first corner (4t + i) of each vertex in tetrahedron order, where its link's
  // search starts.
  HugeArray<std::int32_t> first(static_cast<std::size_t>(V), -1);
  {
    std::vector<HugeArray<std::int32_t>> later(threads > 1 ? threads - 1 : 0);
    const std::int64_t per = (T + threads - 1) / threads;
    on_threads(threads, [&](unsigned k) {
      if (k > 0) later[k - 1] = HugeArray<std::int32_t>(static_cast<std::size_t>(V), -1);
      HugeArray<std::int32_t>& mine = k == 0 ? first : later[k - 1];
      for (std::int64_t c = 4 * k * per; c < 4 * std::min<std::int64_t>(T, (k + 1) * per); ++c)
        if (mine[tv[c]] < 0) mine[tv[c]] = static_cast<std::int32_t>(c);
    });
    for (const HugeArray<std::int32_t>& mine : later)
      for (std::int64_t v = 0; v < V; ++v)
        if (first[v] < 0) first[v] = mine[v];
  }

  // Pass 3: each vertex's link searched from its first corner across the facets at the vertex.
  // The search must list as many distinct other vertices as there are edges at the vertex: the
  // edges it meets are those of the link's component it searched, so fewer means a link in
  // pieces or two edges that join the same two vertices (a link's vertices are its vertex's
  // edges, each to a distinct vertex in a simplicial complex). That every link is a sphere, or
  // a disc on the boundary, then follows from the Euler characteristic checked last: with the
  // rings checked every link is a connected surface, and 2 chi(M) - chi(boundary) is the sum of
  // 2 - chi(link) over the interior vertices and of 1 - chi(link) over the boundary ones, each
  // term positive unless the link is a sphere or a disc. (The reference checks each of these
  // itself, and so names the vertex and the failure.) The vertices are shared out in ranges; a
  // corner belongs to one vertex, so a thread reads and writes only the marks of its own
  // vertices' corners.
  HugeArray<std::uint8_t> reached(4 * static_cast<std::size_t>(T), 0);
  std::vector<LinkTally> links(threads);
  const std::int64_t vper = (V + threads - 1) / threads;
  on_threads(threads, [&](unsigned k) {
    LinkTally& tally = links[k];
    // Locals, not the tally's members: plain arrays the compiler keeps in registers.
    HugeArray<std::int32_t> stamp_of(static_cast<std::size_t>(V), -1);  // the last vertex whose link listed it
    std::vector<std::int32_t> stack_of(4096);
    std::int32_t* stamp = stamp_of.data();
    std::uint8_t* mark = reached.data();
    std::int64_t boundary_vertices = 0;
    for (std::int64_t v = k * vper; v < std::min<std::int64_t>(V, (k + 1) * vper); ++v) {
      if (first[v] < 0) {
        tally.problem = "vertex " + std::to_string(v) + " is in no tetrahedron";
        return;
      }
      std::int64_t boundary_edges = 0, others = 0;
      std::int32_t* stack = stack_of.data();
      std::size_t top_of_stack = 0;
      stack[top_of_stack++] = first[v];
      mark[first[v]] = 1;
      while (top_of_stack > 0) {
        const std::uint32_t c = static_cast<std::uint32_t>(stack[--top_of_stack]);
        const std::size_t t = c >> 2;
        const unsigned i = c & 3u;
        for (unsigned j = (i + 1) & 3u; j != i; j = (j + 1) & 3u) {
          const std::int32_t x = tv[4 * t + j];
          if (stamp[x] != v) stamp[x] = static_cast<std::int32_t>(v), ++others;
          const std::uint32_t w = glue[4 * t + j];
          if (w == HS_GLUE_BOUNDARY) {
            ++boundary_edges;
            continue;
          }
          const std::uint32_t next = 4 * (w >> 5) + hs_perm_image(HS_PERM_BY_INDEX[w & 31u], i);
          if (mark[next]) continue;
          mark[next] = 1;
          if (top_of_stack == stack_of.size()) {  // a vertex in more than 4096 tetrahedra
            stack_of.resize(2 * stack_of.size());
            stack = stack_of.data();
          }
          stack[top_of_stack++] = static_cast<std::int32_t>(next);
          __builtin_prefetch(tv + 4 * (w >> 5));
          __builtin_prefetch(glue + 4 * (w >> 5));
        }
      }
      if (others != ends[v]) {
        tally.problem = "the link of vertex " + std::to_string(v) + " is in pieces, or two edges join it to one vertex";
        return;
      }
      boundary_vertices += boundary_edges > 0;
    }
    tally.boundary_vertices = boundary_vertices;
  });
  for (const LinkTally& k : links)
    if (!k.problem.empty()) {
      problem = k.problem;
      return r;
    }
  top.manifold = true;
  for (const LinkTally& k : links) top.boundary_vertices += k.boundary_vertices;

  // Orientation: with no even gluing the complex is oriented as stored, hence orientable.
  // Otherwise a search colours the tetrahedra (flipped or not) to make every gluing odd; the
  // gluing that cannot be made so closes a loop that reverses orientation.
  top.orientable = true;
  if (!top.oriented) {
    search_orientation(T, [&](std::int64_t t, int i, std::int64_t& u, bool& even) {
      const std::uint32_t w = glue[4 * t + i];
      if (w == HS_GLUE_BOUNDARY) return false;
      u = w >> 5;
      even = hs_glue_is_even(w) != 0;
      return true;
    }, top);
    if (top.orientable) {
      problem = "orientation is not consistent: some gluing is even";
      return r;
    }
  }

  // Euler characteristic: 0 for a closed 3-manifold, half its boundary's with boundary.
  top.euler = top.vertices - top.edges + top.facets - top.tets;
  if (top.closed && top.euler != 0) {
    problem = "Euler characteristic is " + std::to_string(top.euler) + ", a closed 3-manifold has 0";
    return r;
  }
  if (!top.closed) {
    top.boundary_euler = top.boundary_vertices - 3 * top.boundary_facets / 2 + top.boundary_facets;
    if (2 * top.euler != top.boundary_euler) {
      problem = "Euler characteristic is " + std::to_string(top.euler) + ", half its boundary's is not";
      return r;
    }
  }
  return r;
}

TetComplex complex_of(const DeviceArrays& d) {
  TetComplex c;
  const std::size_t V = static_cast<std::size_t>(d.vertices), T = static_cast<std::size_t>(d.tets);
  c.position.assign(d.position, d.position + V);
  if (d.normal4) c.normal4.assign(d.normal4, d.normal4 + V);
  if (d.param) c.param.assign(d.param, d.param + V);
  c.tet_vertices.assign(d.tet_vertices, d.tet_vertices + 4 * T);
  c.adj.resize(4 * T);
  c.pmt.resize(4 * T);
  for (std::size_t k = 0; k < 4 * T; ++k) {
    c.adj[k] = hs_glue_tet(d.glue[k]);
    c.pmt[k] = d.glue[k] == HS_GLUE_BOUNDARY ? Perm() : Perm::from_index(d.glue[k] & 31u);
  }
  if (d.owner_mask) c.owner_mask.assign(d.owner_mask, d.owner_mask + T);
  return c;
}

// A refusal of the passes named by the reference; should the reference pass what the passes
// refused (a defect: the tests hold them to agree), the passes' own words.
Validation refusal(const Validation& passes, const std::string& problem, const TetComplex& c) {
  Validation v = validate_reference(c);
  if (!v.ok) return v;
  v = passes;
  set_failure(v, -1, -1, problem + " (the reference validator did not refuse it: please report)");
  return v;
}

}  // namespace

Validation validate(const DeviceArrays& d, unsigned threads) {
  std::string problem;
  const Validation v = linear_passes(d, threads, problem);
  if (problem.empty()) return v;
  if (!v.ok) {
    // The guard's refusal: where the arrays still make a complex (every index in range), the
    // reference names the failure in its own order (ranges and repeats before facets);
    // otherwise the guard's words do.
    bool in_range = d.tets > 0 && d.tets <= HS_GLUE_MAX_TETS && d.vertices > 0 && d.position && d.tet_vertices && d.glue;
    for (std::int64_t k = 0; in_range && k < 4 * d.tets; ++k)
      in_range = d.tet_vertices[k] >= 0 && d.tet_vertices[k] < d.vertices &&
                 (d.glue[k] == HS_GLUE_BOUNDARY || ((d.glue[k] >> 5) < d.tets && (d.glue[k] & 31u) < 24u));
    if (!in_range) return v;
    TetComplex c = complex_of(d);
    const Validation named = validate_reference(c);
    return named.ok ? v : named;
  }
  return refusal(v, problem, complex_of(d));
}

Validation validate(const TetComplex& c) {
  // The device form needs what the guard checks first: sizes, index ranges and permutation
  // codes; a complex without them is the reference's to name.
  const std::int64_t T = c.num_tets(), V = c.num_vertices();
  bool packable = T > 0 && T <= HS_GLUE_MAX_TETS && c.tet_vertices.size() % 4 == 0 &&
                  c.adj.size() == c.tet_vertices.size() && c.pmt.size() == c.tet_vertices.size() &&
                  (c.param.empty() || c.num_vertices() == static_cast<std::int64_t>(c.param.size())) &&
                  (c.normal4.empty() || c.num_vertices() == static_cast<std::int64_t>(c.normal4.size())) &&
                  (c.owner_mask.empty() || static_cast<std::int64_t>(c.owner_mask.size()) == T);
  for (std::size_t k = 0; packable && k < c.adj.size(); ++k)
    packable = c.adj[k] >= -1 && c.adj[k] < T && Perm::is_valid_code(c.pmt[k].code()) && c.tet_vertices[k] >= 0 &&
               c.tet_vertices[k] < V;
  if (!packable) return validate_reference(c);
  const std::vector<std::uint32_t> glue = pack_gluings(c);
  const DeviceArrays d = device_arrays(c, glue);
  std::string problem;
  const Validation v = linear_passes(d, 0, problem);
  return problem.empty() ? v : refusal(v, problem, c);
}

}  // namespace hs
