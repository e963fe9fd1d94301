#include "engine/live_blocks.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "common/slice.h"

namespace hs {

namespace {

// The interval of n.x over a box, in double: centre n.c and half-width sum |n_i| e_i.
void interval(hs_float4 lo, hs_float4 hi, hs_float4 n, double& m, double& r) {
  m = 0.0;
  r = 0.0;
  for (int i = 0; i < 4; ++i) {
    const double c = 0.5 * (double(lo[i]) + double(hi[i])), e = 0.5 * (double(hi[i]) - double(lo[i]));
    m += double(n[i]) * c;
    r += std::fabs(double(n[i])) * e;
  }
}

bool same(hs_float4 a, hs_float4 b) { return a.x == b.x && a.y == b.y && a.z == b.z && a.w == b.w; }

}  // namespace

LiveBlocks::LiveBlocks(std::vector<hs_float4> boxes) : box_(std::move(boxes)) { live_.reserve(box_.size() / 2); }

void LiveBlocks::build_index(hs_float4 n) {
  const std::size_t nb = box_.size() / 2;
  std::vector<double> lo(nb), hi(nb);
  reach_ = 0.0;
  for (std::size_t b = 0; b < nb; ++b) {
    double m, r;
    interval(box_[2 * b], box_[2 * b + 1], n, m, r);
    lo[b] = m - r;
    hi[b] = m + r;
    reach_ = std::max(reach_, std::fabs(m) + r);
  }
  order_.resize(nb);
  std::iota(order_.begin(), order_.end(), 0u);
  std::sort(order_.begin(), order_.end(), [&](hs_uint a, hs_uint b) { return lo[a] < lo[b] || (lo[a] == lo[b] && a < b); });
  low_.resize(nb);
  high_.resize(nb);
  chunk_high_.assign((nb + kChunk - 1) / kChunk, -INFINITY);
  for (std::size_t k = 0; k < nb; ++k) {
    low_[k] = static_cast<float>(lo[order_[k]]);
    high_[k] = static_cast<float>(hi[order_[k]]);
    chunk_high_[k / kChunk] = std::max(chunk_high_[k / kChunk], high_[k]);
  }
  index_n_ = n;
  has_index_ = true;
}

const std::vector<hs_uint>& LiveBlocks::look_ahead(const hs_plane& H) {
  find(H);
  ahead_ = true;
  return live_;
}

const std::vector<hs_uint>& LiveBlocks::find(const hs_plane& H) {
  const auto nb = static_cast<hs_uint>(box_.size() / 2);
  // The slice that look_ahead announced: its answer, already made.
  const bool announced = ahead_ && same(last_n_, H.n) && last_d_ == H.d;
  ahead_ = false;
  if (announced) return live_;
  live_.clear();
  used_index_ = false;
  if (!(has_index_ && same(index_n_, H.n)) && has_last_ && same(last_n_, H.n)) build_index(H.n);
  last_n_ = H.n;
  last_d_ = H.d;
  has_last_ = true;
  if (has_index_ && same(index_n_, H.n)) {
    // A block can straddle only if its interval, widened by more than hs_block_straddles'
    // margin (1e-5 of |m| + |d| + r) and float rounding, holds d: low end at most d + slack
    // (a prefix of the sorted blocks), high end at least d - slack (skipped a chunk at a time).
    const double d = H.d, slack = 1e-4 * (reach_ + std::fabs(d)) + 1e-30;
    const float top = static_cast<float>(d + slack), bottom = static_cast<float>(d - slack);
    const auto k = static_cast<std::size_t>(std::upper_bound(low_.begin(), low_.end(), top) - low_.begin());
    examined_ = (k + kChunk - 1) / kChunk;  // chunk maxima read
    mark_.assign(nb, 0);
    for (std::size_t c = 0; c * kChunk < k; ++c) {
      if (chunk_high_[c] < bottom) continue;
      for (std::size_t j = c * kChunk; j < std::min(k, (c + 1) * kChunk); ++j) {
        if (high_[j] < bottom) continue;
        ++examined_;
        const hs_uint b = order_[j];
        mark_[b] = static_cast<hs_uchar>(hs_block_straddles(box_[2 * b], box_[2 * b + 1], H.n, H.d));
      }
    }
    // Block order, as the scan finds them (a pass over a byte per block, not a sort).
    for (hs_uint b = 0; b < nb; ++b)
      if (mark_[b]) live_.push_back(b);
    used_index_ = true;
    return live_;
  }
  examined_ = nb;
  for (hs_uint b = 0; b < nb; ++b)
    if (hs_block_straddles(box_[2 * b], box_[2 * b + 1], H.n, H.d)) live_.push_back(b);
  return live_;
}

}  // namespace hs
