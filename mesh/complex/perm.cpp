#include "complex/perm.h"

namespace hs {

Perm Perm::transposition(int a, int b) {
  int img[4] = {0, 1, 2, 3};
  img[a] = b;
  img[b] = a;
  return Perm(img[0], img[1], img[2], img[3]);
}

std::string Perm::str() const {
  std::string s(4, '0');
  for (int i = 0; i < 4; ++i) s[i] = static_cast<char>('0' + (*this)[i]);
  return s;
}

std::array<Perm, 24> Perm::all() {
  std::array<Perm, 24> perms;
  for (unsigned k = 0; k < 24; ++k) perms[k] = from_index(k);
  return perms;
}

}  // namespace hs
