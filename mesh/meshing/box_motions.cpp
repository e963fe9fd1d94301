#include "meshing/box_motions.h"

#include <algorithm>
#include <cmath>

namespace hs {

glm::dvec3 Motion::apply(const BoxFaces& box, const glm::dvec3& p) const {
  glm::dvec3 q;
  for (int k = 0; k < 3; ++k) {
    const double extent = box.hi[k] - box.lo[k];
    // u' = shift + sign u, written on p so that a translation adds the extent exactly once.
    q[k] = sign[k] > 0 ? p[k] + shift[k] * extent : 2.0 * box.lo[k] + shift[k] * extent - p[k];
  }
  return q;
}

Motion Motion::then(const Motion& outer) const {
  Motion m;
  for (int k = 0; k < 3; ++k) {
    m.sign[k] = outer.sign[k] * sign[k];
    m.shift[k] = outer.sign[k] * shift[k] + outer.shift[k];
  }
  return m;
}

Motion Motion::inverse() const {
  Motion m;
  for (int k = 0; k < 3; ++k) {
    m.sign[k] = sign[k];
    m.shift[k] = -sign[k] * shift[k];
  }
  return m;
}

namespace {

// The face pairing of an identified axis: its faces' translation, with a flip's reflection.
Motion pairing(const BoxFaces& box, int axis) {
  Motion m;
  m.shift[axis] = 1;
  if (box.rules[axis].kind == FaceRule::Flip) {
    m.sign[box.rules[axis].flip_axis] = -1;
    m.shift[box.rules[axis].flip_axis] = 1;
  }
  return m;
}

Motion power(const Motion& m, int n) { return n == 0 ? Motion{} : n > 0 ? m : m.inverse(); }

}  // namespace

std::vector<Motion> neighbour_motions(const BoxFaces& box) {
  std::vector<Motion> out;
  auto range = [&](int axis) { return box.identified(axis) ? 1 : 0; };
  for (int i = -range(0); i <= range(0); ++i)
    for (int j = -range(1); j <= range(1); ++j)
      for (int k = -range(2); k <= range(2); ++k) {
        const Motion m =
            power(pairing(box, 2), k).then(power(pairing(box, 1), j)).then(power(pairing(box, 0), i));
        if (!m.identity()) out.push_back(m);
      }
  return out;
}

glm::dvec3 wrap_into(const BoxFaces& box, const glm::dvec3& p, Motion* moved) {
  glm::dvec3 q = p;
  Motion total;
  // Each pass moves q one copy nearer along one axis; a flip can push another axis out, which
  // a later pass brings back. Three axes, one copy out each: a few passes suffice.
  for (int pass = 0; pass < 8; ++pass) {
    bool inside = true;
    for (int a = 0; a < 3; ++a) {
      if (!box.identified(a)) continue;
      int step = 0;
      if (q[a] < box.lo[a]) step = 1;
      else if (q[a] >= box.hi[a]) step = -1;
      if (step == 0) continue;
      inside = false;
      const Motion m = power(pairing(box, a), step);
      q = m.apply(box, q);
      total = total.then(m);
    }
    if (inside) break;
  }
  for (int a = 0; a < 3; ++a) {
    if (box.identified(a) && q[a] >= box.lo[a] && q[a] < box.hi[a]) continue;
    q[a] = std::clamp(q[a], box.lo[a], box.identified(a) ? std::nextafter(box.hi[a], box.lo[a]) : box.hi[a]);
  }
  if (moved) *moved = total;
  return q;
}

}  // namespace hs
