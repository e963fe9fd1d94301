#include "meshing/delaunay2d.h"

#include <map>
#include <stdexcept>
#include <utility>

namespace hs {

namespace {

double orient(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

// > 0 when d is inside the circumcircle of the counter-clockwise triangle abc.
double incircle(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c, const glm::dvec2& d) {
  const double adx = a.x - d.x, ady = a.y - d.y, bdx = b.x - d.x, bdy = b.y - d.y,
               cdx = c.x - d.x, cdy = c.y - d.y;
  const double ad = adx * adx + ady * ady, bd = bdx * bdx + bdy * bdy, cd = cdx * cdx + cdy * cdy;
  return adx * (bdy * cd - bd * cdy) - ady * (bdx * cd - bd * cdx) + ad * (bdx * cdy - bdy * cdx);
}

struct Tri {
  int v[3];
  int n[3];  // n[i]: triangle across the edge opposite v[i], -1 on the boundary
};

class Triangulator {
 public:
  explicit Triangulator(const std::vector<glm::dvec2>& p) : p_(p) {}

  void fan(const std::vector<int>& corners) {
    for (std::size_t k = 1; k + 1 < corners.size(); ++k)
      tris_.push_back({{corners[0], corners[k], corners[k + 1]}, {-1, -1, -1}});
    std::map<std::pair<int, int>, std::pair<int, int>> edges;  // directed edge -> (tri, slot)
    for (int t = 0; t < int(tris_.size()); ++t)
      for (int i = 0; i < 3; ++i) edges[{tris_[t].v[(i + 1) % 3], tris_[t].v[(i + 2) % 3]}] = {t, i};
    for (int t = 0; t < int(tris_.size()); ++t)
      for (int i = 0; i < 3; ++i) {
        auto it = edges.find({tris_[t].v[(i + 2) % 3], tris_[t].v[(i + 1) % 3]});
        if (it != edges.end()) tris_[t].n[i] = it->second.first;
      }
  }

  // Inserts p on the boundary side a -> b (an edge of the current triangulation).
  void split_boundary(int a, int b, int p) {
    for (int t = 0; t < int(tris_.size()); ++t)
      for (int i = 0; i < 3; ++i) {
        Tri& tr = tris_[t];
        if (tr.n[i] >= 0 || tr.v[(i + 1) % 3] != a || tr.v[(i + 2) % 3] != b) continue;
        const int x = tr.v[i];
        const int n_xa = tr.n[(i + 2) % 3];  // across x-a (opposite b)
        const int n_bx = tr.n[(i + 1) % 3];  // across b-x (opposite a)
        const int t1 = int(tris_.size());
        tris_[t] = {{x, a, p}, {-1, t1, n_xa}};
        tris_.push_back({{x, p, b}, {-1, n_bx, t}});
        repoint(n_bx, t, t1);
        legalize(t, 2);
        legalize(t1, 1);
        return;
      }
    throw std::logic_error("boundary side not found");
  }

  // Inserts an interior point; false if it lies exactly on an edge (left out).
  bool insert_interior(int p) {
    int t = last_;
    for (std::size_t steps = 0;; ++steps) {
      if (steps > 4 * tris_.size() + 16) throw std::runtime_error("point location did not end");
      const Tri& tr = tris_[t];
      int next = -1;
      bool on_edge = false;
      for (int k = 0; k < 3; ++k) {
        const int i = (k + int(steps)) % 3;
        const double o = orient(p_[tr.v[(i + 1) % 3]], p_[tr.v[(i + 2) % 3]], p_[p]);
        if (o < 0.0) { next = i; break; }
        if (o == 0.0) on_edge = true;
      }
      if (next >= 0) {
        if (tr.n[next] < 0) throw std::runtime_error("a facet site lies outside its facet");
        t = tr.n[next];
        continue;
      }
      if (on_edge) return false;
      split_inside(t, p);
      return true;
    }
  }

  std::vector<std::array<int, 3>> triangles() const {
    std::vector<std::array<int, 3>> out;
    out.reserve(tris_.size());
    for (const Tri& t : tris_) out.push_back({t.v[0], t.v[1], t.v[2]});
    return out;
  }

 private:
  void repoint(int tri, int from, int to) {
    if (tri < 0) return;
    for (int& n : tris_[tri].n)
      if (n == from) n = to;
  }

  void split_inside(int t, int p) {
    const Tri old = tris_[t];
    const int a = old.v[0], b = old.v[1], c = old.v[2];
    const int t1 = int(tris_.size()), t2 = t1 + 1;
    tris_[t] = {{p, b, c}, {old.n[0], t1, t2}};
    tris_.push_back({{p, c, a}, {old.n[1], t2, t}});
    tris_.push_back({{p, a, b}, {old.n[2], t, t1}});
    repoint(old.n[1], t, t1);
    repoint(old.n[2], t, t2);
    last_ = t;
    legalize(t, 0);
    legalize(t1, 0);
    legalize(t2, 0);
  }

  // Restores the Delaunay condition on the edge opposite slot i of triangle t, recursively.
  void legalize(int t0, int i0) {
    std::vector<std::pair<int, int>> stack{{t0, i0}};
    while (!stack.empty()) {
      auto [t, i] = stack.back();
      stack.pop_back();
      const int u = tris_[t].n[i];
      if (u < 0) continue;
      int j = 0;
      while (tris_[u].n[j] != t) ++j;
      const int pp = tris_[t].v[i], a = tris_[t].v[(i + 1) % 3], b = tris_[t].v[(i + 2) % 3];
      const int q = tris_[u].v[j];
      if (incircle(p_[pp], p_[a], p_[b], p_[q]) <= 0.0) continue;
      // t = (p, a, b), u = (q, b, a)  ->  t = (p, a, q), u = (p, q, b).
      const int n2 = tris_[t].n[(i + 2) % 3];  // across p-a
      const int n1 = tris_[t].n[(i + 1) % 3];  // across b-p
      // u = (q, b, a) with q at slot j: slot j+1 holds b, opposite edge a-q; slot j+2 holds
      // a, opposite edge q-b.
      const int n3 = tris_[u].n[(j + 1) % 3];  // across a-q
      const int n4 = tris_[u].n[(j + 2) % 3];  // across q-b
      tris_[t] = {{pp, a, q}, {n3, u, n2}};
      tris_[u] = {{pp, q, b}, {n4, n1, t}};
      repoint(n3, u, t);
      repoint(n1, t, u);
      stack.push_back({t, 0});
      stack.push_back({u, 0});
    }
  }

  const std::vector<glm::dvec2>& p_;
  std::vector<Tri> tris_;
  int last_ = 0;
};

}  // namespace

PolygonTriangulation triangulate_convex_polygon(const std::vector<glm::dvec2>& points,
                                                const std::vector<int>& corners,
                                                const std::vector<std::vector<int>>& side_points,
                                                const std::vector<int>& interior) {
  if (corners.size() < 3) throw std::invalid_argument("a polygon needs three corners");
  Triangulator tr(points);
  tr.fan(corners);
  const std::size_t m = corners.size();
  for (std::size_t k = 0; k < m; ++k) {
    int prev = corners[k];
    const int end = corners[(k + 1) % m];
    for (int p : side_points[k]) {
      tr.split_boundary(prev, end, p);
      prev = p;
    }
  }
  PolygonTriangulation out;
  for (int p : interior)
    if (!tr.insert_interior(p)) out.dropped.push_back(p);
  out.triangles = tr.triangles();
  return out;
}

}  // namespace hs
