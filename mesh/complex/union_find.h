// Disjoint sets over 0..n-1 with path halving; the representative of a set is its smallest
// element, so results do not depend on the order of unions.
#pragma once

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <vector>

namespace hs {

// Index is the element type: std::int32_t halves the memory (and the first-touch cost of it)
// where n < 2^31.
template <class Index = std::int64_t>
class BasicDisjointSets {
 public:
  explicit BasicDisjointSets(std::int64_t n) : parent_(static_cast<std::size_t>(n)) {
    std::iota(parent_.begin(), parent_.end(), Index(0));
  }
  std::int64_t find(std::int64_t x) {
    while (parent_[x] != x) x = parent_[x] = parent_[parent_[x]];
    return x;
  }
  void unite(std::int64_t a, std::int64_t b) {
    a = find(a);
    b = find(b);
    if (a != b) parent_[std::max(a, b)] = static_cast<Index>(std::min(a, b));
  }
  // Number of sets (elements that are their own representative).
  std::int64_t count() {
    std::int64_t n = 0;
    for (std::size_t x = 0; x < parent_.size(); ++x) n += find(static_cast<std::int64_t>(x)) == static_cast<std::int64_t>(x);
    return n;
  }

 private:
  std::vector<Index> parent_;
};

using DisjointSets = BasicDisjointSets<std::int64_t>;

}  // namespace hs
