// What the two validators share (complex/validate.cpp's linear passes and
// complex/validate_reference.cpp's reference): the failure's form and the orientation witness.
#pragma once

#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "complex/validate.h"

namespace hs::validate_detail {

// A failed check: ok false, the tetrahedron and facet, and the message "tetrahedron T, facet
// F: what" (either part left out when -1).
inline Validation& set_failure(Validation& v, std::int64_t t, int f, const std::string& what) {
  v.ok = false;
  v.tet = t;
  v.facet = f;
  std::ostringstream s;
  if (t >= 0) s << "tetrahedron " << t;
  if (f >= 0) s << ", facet " << f;
  if (t >= 0) s << ": ";
  s << what;
  v.error = s.str();
  return v;
}

inline std::string format_half(std::int64_t twice) {
  return std::to_string(twice / 2) + (twice % 2 ? ".5" : "");
}

// The loop root .. t, u .. root of the search tree, through the gluing t-u that closed it.
inline std::vector<std::int64_t> loop_through(const std::vector<std::int64_t>& parent, std::int64_t t, std::int64_t u) {
  std::vector<std::int64_t> up_t, up_u;
  for (std::int64_t x = t; x >= 0; x = parent[x]) up_t.push_back(x);
  for (std::int64_t x = u; x >= 0; x = parent[x]) up_u.push_back(x);
  // Drop the common ancestors but the last.
  while (up_t.size() > 1 && up_u.size() > 1 && up_t[up_t.size() - 2] == up_u[up_u.size() - 2]) {
    up_t.pop_back();
    up_u.pop_back();
  }
  std::vector<std::int64_t> loop(up_t.rbegin(), up_t.rend());  // ancestor .. t
  for (std::size_t k = 0; k + 1 < up_u.size(); ++k) loop.push_back(up_u[k]);  // u .. below the ancestor
  return loop;
}

// Orientable: a search colours the tetrahedra (flipped or not) to make every gluing odd; the
// gluing that cannot be made so closes a loop that reverses orientation, which goes to
// top.orientation_loop (top.orientable false). glued(t, i, u, even) gives the neighbour across
// facet i of t and whether that gluing is even, false on a boundary facet.
template <class Glued>
void search_orientation(std::int64_t tets, Glued&& glued, Topology& top) {
  std::vector<std::int8_t> flip(static_cast<std::size_t>(tets), -1);
  std::vector<std::int64_t> parent(static_cast<std::size_t>(tets), -1), queue;
  top.orientable = true;
  for (std::int64_t root = 0; root < tets && top.orientable; ++root) {
    if (flip[root] >= 0) continue;
    flip[root] = 0;
    queue.assign(1, root);
    for (std::size_t head = 0; head < queue.size() && top.orientable; ++head) {
      const std::int64_t t = queue[head];
      for (int i = 0; i < 4 && top.orientable; ++i) {
        std::int64_t u = -1;
        bool even = false;
        if (!glued(t, i, u, even)) continue;
        const std::int8_t want = static_cast<std::int8_t>(flip[t] ^ (even ? 1 : 0));
        if (flip[u] < 0) {
          flip[u] = want;
          parent[u] = t;
          queue.push_back(u);
        } else if (flip[u] != want) {
          top.orientable = false;
          top.orientation_loop = loop_through(parent, t, u);
        }
      }
    }
  }
}

}  // namespace hs::validate_detail
