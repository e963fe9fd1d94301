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

}  // namespace hs::validate_detail
