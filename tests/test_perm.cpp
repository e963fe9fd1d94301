// The permutation type, exhaustively: all 24 x 24 products, all inverses, signs, indices.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <set>

#include "complex/perm.h"

namespace hs {
namespace {

using Images = std::array<int, 4>;

Images images(Perm p) { return {p[0], p[1], p[2], p[3]}; }

// Sign by cycle decomposition, independent of the inversion count the library uses.
int sign_by_cycles(const Images& a) {
  bool seen[4] = {false, false, false, false};
  int transpositions = 0;
  for (int i = 0; i < 4; ++i) {
    int len = 0;
    for (int j = i; !seen[j]; j = a[j]) seen[j] = true, ++len;
    if (len > 0) transpositions += len - 1;
  }
  return transpositions % 2 ? -1 : 1;
}

std::vector<Images> all_images() {
  std::vector<Images> out;
  Images a{0, 1, 2, 3};
  do out.push_back(a);
  while (std::next_permutation(a.begin(), a.end()));
  return out;
}

TEST(Perm, IsOneByteWithTheDesignLayout) {
  EXPECT_EQ(sizeof(Perm), 1u);
  EXPECT_EQ(Perm().code(), 0xE4);  // 0 | 1 << 2 | 2 << 4 | 3 << 6
  EXPECT_EQ(Perm(1, 0, 3, 2).code(), 1 | 0 << 2 | 3 << 4 | 2 << 6);
}

TEST(Perm, ExactlyTwentyFourBytesArePermutations) {
  int valid = 0;
  for (int b = 0; b < 256; ++b) valid += Perm::is_valid_code(static_cast<std::uint8_t>(b));
  EXPECT_EQ(valid, 24);
}

TEST(Perm, IndexIsLexicographicRankAndRoundTrips) {
  const auto ref = all_images();
  ASSERT_EQ(ref.size(), 24u);
  for (unsigned k = 0; k < 24; ++k) {
    const Perm p = Perm::from_index(k);
    EXPECT_EQ(images(p), ref[k]) << k;
    EXPECT_EQ(p.index(), k);
    EXPECT_EQ(Perm(ref[k][0], ref[k][1], ref[k][2], ref[k][3]), p);
  }
}

TEST(Perm, AllProductsMatchComposition) {
  for (const Images& a : all_images())
    for (const Images& b : all_images()) {
      const Perm pa(a[0], a[1], a[2], a[3]), pb(b[0], b[1], b[2], b[3]);
      const Perm prod = pa * pb;
      for (int i = 0; i < 4; ++i) ASSERT_EQ(prod[i], a[b[i]]);
      ASSERT_TRUE(Perm::is_valid_code(prod.code()));
      ASSERT_EQ(prod.sign(), pa.sign() * pb.sign());
    }
}

TEST(Perm, AllInversesAndSigns) {
  std::set<std::uint8_t> codes;
  for (const Images& a : all_images()) {
    const Perm p(a[0], a[1], a[2], a[3]);
    EXPECT_EQ(p * p.inverse(), Perm());
    EXPECT_EQ(p.inverse() * p, Perm());
    EXPECT_EQ(p.inverse().inverse(), p);
    EXPECT_EQ(p.sign(), sign_by_cycles(a));
    codes.insert(p.code());
  }
  EXPECT_EQ(codes.size(), 24u);
}

TEST(Perm, Transpositions) {
  for (int a = 0; a < 4; ++a)
    for (int b = 0; b < 4; ++b) {
      const Perm t = Perm::transposition(a, b);
      EXPECT_EQ(t[a], b);
      EXPECT_EQ(t[b], a);
      EXPECT_EQ(t * t, Perm());
      EXPECT_EQ(t.sign(), a == b ? 1 : -1);
    }
  EXPECT_EQ(Perm(2, 0, 1, 3).str(), "2013");
}

}  // namespace
}  // namespace hs
