// Perm: a permutation of the four local labels of a tetrahedron, stored in one byte.
//
// A thin C++ face over kernels/common/perm_code.h, so the host and the kernels read the same bits.
// Modelled on Regina's Perm<4>: value semantics, composition by operator*, exhaustive tests.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "common/perm_code.h"

namespace hs {

class Perm {
 public:
  constexpr Perm() : code_(HS_PERM_IDENTITY) {}
  // Images of 0, 1, 2, 3. Precondition: a, b, c, d are a permutation of 0..3.
  constexpr Perm(int a, int b, int c, int d)
      : code_(static_cast<std::uint8_t>(a | (b << 2) | (c << 4) | (d << 6))) {}

  // The permutation with this byte code. Precondition: is_valid_code(code).
  static constexpr Perm from_code(std::uint8_t code) { return Perm(code, 0); }
  static bool is_valid_code(std::uint8_t code) { return hs_perm_is_valid(code) != 0; }
  // The permutation with dense index 0..23. Precondition: index < 24.
  static Perm from_index(unsigned index) { return from_code(HS_PERM_BY_INDEX[index]); }
  // The transposition of labels a and b (identity when a == b).
  static Perm transposition(int a, int b);

  constexpr std::uint8_t code() const { return code_; }
  int operator[](int i) const { return static_cast<int>(hs_perm_image(code_, i)); }
  unsigned index() const { return hs_perm_index(code_); }
  int sign() const { return hs_perm_sign(code_); }
  Perm inverse() const { return from_code(static_cast<std::uint8_t>(hs_perm_inverse(code_))); }
  // (p * q)[i] == p[q[i]]
  Perm operator*(Perm q) const {
    return from_code(static_cast<std::uint8_t>(hs_perm_compose(code_, q.code_)));
  }
  friend bool operator==(Perm a, Perm b) { return a.code_ == b.code_; }
  friend bool operator!=(Perm a, Perm b) { return a.code_ != b.code_; }

  // "0123"-style image string, for messages.
  std::string str() const;

  // All 24 permutations in index order.
  static std::array<Perm, 24> all();

 private:
  constexpr Perm(std::uint8_t code, int) : code_(code) {}
  std::uint8_t code_;
};

static_assert(sizeof(Perm) == 1, "a permutation is one byte");

}  // namespace hs
