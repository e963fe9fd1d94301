// Disjoint sets over 0..n-1 with path halving; the representative of a set is its smallest
// element, so results do not depend on the order of unions.
#pragma once

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <vector>

namespace hs {

class DisjointSets {
 public:
  explicit DisjointSets(std::int64_t n) : parent_(static_cast<std::size_t>(n)) {
    std::iota(parent_.begin(), parent_.end(), 0);
  }
  std::int64_t find(std::int64_t x) {
    while (parent_[x] != x) x = parent_[x] = parent_[parent_[x]];
    return x;
  }
  void unite(std::int64_t a, std::int64_t b) {
    a = find(a);
    b = find(b);
    if (a != b) parent_[std::max(a, b)] = std::min(a, b);
  }
  // Number of sets (elements that are their own representative).
  std::int64_t count() {
    std::int64_t n = 0;
    for (std::size_t x = 0; x < parent_.size(); ++x) n += find(static_cast<std::int64_t>(x)) == static_cast<std::int64_t>(x);
    return n;
  }

 private:
  std::vector<std::int64_t> parent_;
};

}  // namespace hs
