/// @file
/// @brief O(1)-expected lookup of the segment that holds a parameter.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "../concepts.hpp"

namespace crspline::detail {

// A uniform grid of buckets over [k0, kn], two per segment. Each bucket
// remembers the segment its start falls in; with knots spread evenly enough
// that a bucket holds at most one knot, a lookup is one multiply, one load
// and one branch-free step. Buckets that hold more (clustered knots) fall
// back to a binary search inside the bucket, so the worst case is O(log n).
template <scalar T>
class KnotIndex {
 public:
  KnotIndex() = default;

  explicit KnotIndex(std::span<T const> knots) {
    std::size_t const segments = knots.size() - 1;
    std::size_t const buckets = 2 * segments;
    lo_ = knots.front();
    scale_ = T(buckets) / (knots.back() - knots.front());
    first_.resize(buckets + 1);
    for (std::size_t b = 0; b <= buckets; ++b) {
      T const start = lo_ + T(b) / scale_;
      first_[b] = static_cast<std::uint32_t>(search(knots, 0, segments - 1, start));
    }
  }

  // The segment j with knots[j] <= x < knots[j+1] (the last one for x at or
  // past the end, the first for x before the start or NaN).
  [[nodiscard]] std::size_t find(std::span<T const> knots, T x) const noexcept {
    std::size_t const last = knots.size() - 2;
    T const u = (x - lo_) * scale_;
    if (!(u >= T(0))) {
      return 0;
    }
    std::size_t const buckets = first_.size() - 1;
    std::size_t const b = u < T(buckets) ? static_cast<std::size_t>(u) : buckets - 1;
    std::size_t j = first_[b];
    // One step without a branch covers a bucket that holds one knot.
    j += static_cast<std::size_t>(j < last && x >= knots[j + 1]);
    bool const found = x >= knots[j] && (j == last || x < knots[j + 1]);
    if (found) [[likely]] {
      return j;
    }
    // Several knots in the bucket, or rounding put x one bucket off.
    std::size_t const lo = first_[b] > 0 ? first_[b] - 1U : 0;
    std::size_t const hi = std::min<std::size_t>(first_[b + 1] + 1U, last);
    return search(knots, lo, hi, x);
  }

 private:
  // The segment in [lo, hi] holding x, assuming the answer is in that range
  // (clamped to it otherwise).
  [[nodiscard]] static std::size_t search(std::span<T const> knots, std::size_t lo, std::size_t hi,
                                          T x) noexcept {
    if (hi - lo <= 4) {
      while (lo < hi && !(x < knots[lo + 1])) {
        ++lo;
      }
      return lo;
    }
    // Knots lo+1 .. hi separate the candidate segments.
    auto const first = knots.begin() + static_cast<std::ptrdiff_t>(lo + 1);
    auto const last = knots.begin() + static_cast<std::ptrdiff_t>(hi + 1);
    return lo + static_cast<std::size_t>(std::upper_bound(first, last, x) - first);
  }

  std::vector<std::uint32_t> first_;
  T lo_ = T(0);
  T scale_ = T(0);
};

}  // namespace crspline::detail
