#include "complex/gluing.h"

#include "files/huge_pages.h"
#include "files/threads.h"

#include <algorithm>
#include <deque>
#include <memory>
#include <stdexcept>
#include <string>

namespace hs {

std::size_t FacetKeyHash::operator()(const FacetKey& k) const {
  std::uint64_t h = static_cast<std::uint32_t>(k.a);
  h = h * 0x9E3779B97F4A7C15ull ^ static_cast<std::uint32_t>(k.b);
  h = h * 0x9E3779B97F4A7C15ull ^ static_cast<std::uint32_t>(k.c);
  return static_cast<std::size_t>(h ^ (h >> 29));
}

FacetKey sorted_facet_key(std::int32_t a, std::int32_t b, std::int32_t c) {
  if (a > b) std::swap(a, b);
  if (b > c) std::swap(b, c);
  if (a > b) std::swap(a, b);
  return {a, b, c};
}

namespace {

FacetKey facet_key(const std::int32_t* v, int i) {
  std::int32_t f[3];
  int n = 0;
  for (int j = 0; j < 4; ++j)
    if (j != i) f[n++] = v[j];
  return sorted_facet_key(f[0], f[1], f[2]);
}

int label_of(const std::int32_t* v, std::int32_t id) {
  for (int k = 0; k < 4; ++k)
    if (v[k] == id) return k;
  return -1;
}

}  // namespace

std::vector<std::int32_t> neighbours_by_points(const std::vector<std::int32_t>& tet_points) {
  const std::int64_t T = static_cast<std::int64_t>(tet_points.size() / 4);
  std::int64_t V = 0;
  for (std::int64_t t = 0; t < T; ++t) {
    const std::int32_t* v = &tet_points[4 * t];
    for (int i = 0; i < 4; ++i) {
      if (v[i] < 0) throw GluingError(GluingError::NegativeId, "tetrahedron " + std::to_string(t) + " has a negative vertex id", t);
      V = std::max<std::int64_t>(V, v[i] + 1);
      for (int j = i + 1; j < 4; ++j)
        if (v[i] == v[j])
          throw GluingError(GluingError::RepeatedVertex, "tetrahedron " + std::to_string(t) + " repeats vertex " + std::to_string(v[i]), t);
    }
  }
  // Facets bucketed by their smallest id (counting sort), each entry the other two ids packed
  // in 64 bits with the facet (4t+i fits in 32 bits: a complex holds at most 2^29
  // tetrahedra), so that each bucket sorts in place without indirection.
  struct Entry {
    std::uint64_t bc;
    std::uint32_t facet;
    bool operator<(const Entry& o) const { return bc != o.bc ? bc < o.bc : facet < o.facet; }
  };
  std::vector<std::uint32_t> start(static_cast<std::size_t>(V) + 1, 0);
  for (std::int64_t f = 0; f < 4 * T; ++f) ++start[facet_key(&tet_points[4 * (f / 4)], static_cast<int>(f % 4)).a + 1];
  for (std::int64_t v = 0; v < V; ++v) start[v + 1] += start[v];
  // 16 bytes per facet (340 MB at five million tetrahedra), written in scattered order.
  HugeArray<Entry> entries(static_cast<std::size_t>(4 * T), Entry{});
  {
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::int64_t f = 0; f < 4 * T; ++f) {
      const FacetKey k = facet_key(&tet_points[4 * (f / 4)], static_cast<int>(f % 4));
      entries[fill[k.a]++] = {(static_cast<std::uint64_t>(k.b) << 32) | static_cast<std::uint32_t>(k.c),
                              static_cast<std::uint32_t>(f)};
    }
  }
  // The buckets on every thread: each writes only its own facets' neighbours, and the first
  // refusal of the lowest range is the one a serial pass would meet first.
  std::vector<std::int32_t> nb(tet_points.size(), -1);
  const unsigned threads = static_cast<unsigned>(std::clamp<std::int64_t>(T / 65536, 1, hardware_threads()));
  std::vector<std::unique_ptr<GluingError>> refused(threads);
  on_threads(threads, [&](unsigned k) {
    for (std::int64_t v = V * k / threads; v < V * (k + 1) / threads; ++v) {
      Entry* const first = entries.data() + start[v];
      Entry* const last = entries.data() + start[v + 1];
      std::sort(first, last);
      for (Entry* it = first; it != last;) {
        Entry* run = it + 1;
        while (run != last && run->bc == it->bc) ++run;
        if (run - it > 2) {
          refused[k] = std::make_unique<GluingError>(
              GluingError::NonManifoldFacet,
              "facet " + std::to_string(it[2].facet % 4) + " of tetrahedron " + std::to_string(it[2].facet / 4) +
                  " is shared by more than two tetrahedra (vertices " + std::to_string(v) + ", " +
                  std::to_string(it->bc >> 32) + ", " + std::to_string(it->bc & 0xFFFFFFFFu) + ")",
              it[2].facet / 4);
          return;
        }
        if (run - it == 2) {
          nb[it[0].facet] = static_cast<std::int32_t>(it[1].facet / 4);
          nb[it[1].facet] = static_cast<std::int32_t>(it[0].facet / 4);
        }
        it = run;
      }
    }
  });
  for (const auto& e : refused)
    if (e) throw *e;
  return nb;
}

void glue_by_points(TetComplex& c, const std::vector<std::int32_t>& tet_points,
                    const std::vector<std::int32_t>& neighbours) {
  const std::int64_t T = c.num_tets();
  c.adj.assign(4 * T, -1);
  c.pmt.assign(4 * T, Perm());
  // On every thread, each its own tetrahedra; the lowest range's refusal is the serial one.
  const unsigned threads = static_cast<unsigned>(std::clamp<std::int64_t>(T / 65536, 1, hardware_threads()));
  std::vector<std::string> refused(threads);
  on_threads(threads, [&](unsigned k) {
    for (std::int64_t t = T * k / threads; t < T * (k + 1) / threads; ++t) {
      const std::int32_t* v = &tet_points[4 * t];
      for (int i = 0; i < 4; ++i) {
        std::int32_t u = neighbours[4 * t + i];
        if (u < 0) continue;
        const std::int32_t* w = &tet_points[4 * static_cast<std::int64_t>(u)];
        int img[4];
        int used = 0;
        for (int j = 0; j < 4; ++j) {
          if (j == i) continue;
          img[j] = label_of(w, v[j]);
          if (img[j] < 0) {
            refused[k] = "tetrahedron " + std::to_string(u) + " is given as the neighbour across facet " +
                         std::to_string(i) + " of tetrahedron " + std::to_string(t) + " but does not share that facet";
            return;
          }
          used |= 1 << img[j];
        }
        img[i] = 0;
        while (used & (1 << img[i])) ++img[i];
        c.adj[4 * t + i] = u;
        c.pmt[4 * t + i] = Perm(img[0], img[1], img[2], img[3]);
      }
    }
  });
  for (const std::string& e : refused)
    if (!e.empty()) throw std::runtime_error(e);
}

void glue_facets(TetComplex& c, std::int32_t ta, int fa, std::int32_t tb, int fb, Perm s) {
  if (s[fa] != fb) throw std::logic_error("glue_facets: s[fa] != fb");
  if (c.adj[4 * ta + fa] >= 0 || c.adj[4 * tb + fb] >= 0)
    throw std::runtime_error("facet " + std::to_string(fa) + " of tetrahedron " +
                             std::to_string(ta) + " or facet " + std::to_string(fb) +
                             " of tetrahedron " + std::to_string(tb) + " is glued twice");
  c.adj[4 * ta + fa] = tb;
  c.pmt[4 * ta + fa] = s;
  c.adj[4 * tb + fb] = ta;
  c.pmt[4 * tb + fb] = s.inverse();
}

void orient_by_search(TetComplex& c) {
  const std::int64_t T = c.num_tets();
  std::vector<std::int8_t> flip(T, -1);
  std::deque<std::int64_t> queue;
  for (std::int64_t root = 0; root < T; ++root) {
    if (flip[root] >= 0) continue;
    flip[root] = 0;
    queue.push_back(root);
    while (!queue.empty()) {
      std::int64_t t = queue.front();
      queue.pop_front();
      for (int i = 0; i < 4; ++i) {
        std::int32_t u = c.adj[4 * t + i];
        if (u < 0) continue;
        // Consistent when the gluing is odd after both flips.
        std::int8_t want = static_cast<std::int8_t>(flip[t] ^ (c.pmt[4 * t + i].sign() > 0 ? 1 : 0));
        if (flip[u] < 0) {
          flip[u] = want;
          queue.push_back(u);
        } else if (flip[u] != want) {
          throw std::runtime_error("the complex is not orientable: the gluing across facet " +
                                   std::to_string(i) + " of tetrahedron " + std::to_string(t) +
                                   " reverses an orientation fixed around a loop");
        }
      }
    }
  }
  for (std::int64_t t = 0; t < T; ++t)
    if (flip[t]) std::swap(c.tet_vertices[4 * t + 2], c.tet_vertices[4 * t + 3]);
  std::vector<std::int32_t> neighbours = neighbours_by_points(c.tet_vertices);
  glue_by_points(c, c.tet_vertices, neighbours);
}

}  // namespace hs
