/// @file
/// @brief The parameter domain (clamp or wrap) and the O(1)-expected lookup of the segment
/// that holds a parameter.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "../concepts.hpp"

namespace crspline::detail {

// Clamps (open) or wraps (closed) x into [lo, hi]. Written so that NaN
// passes through untouched.
template <scalar T>
[[nodiscard]] T into_domain(T x, T lo, T hi, bool closed) noexcept {
  if (closed) {
    if (!(x >= lo && x <= hi)) {
      T const period = hi - lo;
      T const offset = x - lo;
      // x - lo overflows for x and lo of opposite signs near T's limit;
      // both remainders are exact, and their difference lies in (-2P, 2P).
      T r = std::isfinite(offset) || !std::isfinite(x)
                ? std::fmod(offset, period)
                : std::fmod(x, period) - std::fmod(lo, period);
      while (r < T(0)) {
        r += period;
      }
      while (r >= period) {
        r -= period;
      }
      x = std::min(lo + r, hi);
    }
    return x;
  }
  return x < lo ? lo : (x > hi ? hi : x);
}

// A uniform grid of buckets over [k0, kn], two per segment. A parameter x
// falls in bucket floor((x - k0) * scale); interior knots are put in buckets
// by the same expression. That map is monotonic even after rounding, so
// every knot in an earlier bucket is below x and every knot in a later one
// above it: the bucket alone bounds the answer exactly. A bucket holding one
// knot (the common case) keeps a copy of it, and the lookup is one multiply,
// one load and one comparison, without touching the knot array; a bucket
// holding several (clustered knots) binary-searches just those.
template <scalar T>
class KnotIndex {
 public:
  KnotIndex() = default;

  explicit KnotIndex(std::span<T const> knots) {
    std::size_t const segments = knots.size() - 1;
    std::size_t const count = 2 * segments;
    lo_ = knots.front();
    scale_ = T(count) / (knots.back() - knots.front());
    buckets_.assign(count, Bucket{std::numeric_limits<T>::infinity(), 0, 0});
    // Interior knot i (1 <= i < segments) separates segments i - 1 and i.
    std::size_t i = 1;
    for (std::size_t b = 0; b < count; ++b) {
      buckets_[b].first = static_cast<std::uint32_t>(i - 1);
      std::size_t const start = i;
      while (i < segments && bucket_of(knots[i]) == b) {
        ++i;
      }
      buckets_[b].count = static_cast<std::uint32_t>(i - start);
      if (i > start) {
        buckets_[b].knot = knots[start];
      }
    }
  }

  // The segment j with knots[j] <= x < knots[j+1] for x in [k0, kn] (the last
  // one at kn), the first for NaN.
  [[nodiscard]] std::size_t find(std::span<T const> knots, T x) const noexcept {
    T const u = (x - lo_) * scale_;
    if (!(u >= T(0))) {
      return 0;
    }
    Bucket const& bucket = buckets_[bucket_index(u)];
    if (bucket.count <= 1) [[likely]] {
      return bucket.first + static_cast<std::size_t>(x >= bucket.knot);
    }
    auto const first = knots.begin() + static_cast<std::ptrdiff_t>(bucket.first) + 1;
    auto const last = first + static_cast<std::ptrdiff_t>(bucket.count);
    return bucket.first + static_cast<std::size_t>(std::upper_bound(first, last, x) - first);
  }

 private:
  struct Bucket {
    T knot;               // the first interior knot in the bucket (+inf if none)
    std::uint32_t first;  // the segment just before the bucket's knots
    std::uint32_t count;  // how many interior knots the bucket holds
  };

  [[nodiscard]] std::size_t bucket_index(T u) const noexcept {
    std::size_t const count = buckets_.size();
    return u < T(count) ? static_cast<std::size_t>(u) : count - 1;
  }

  [[nodiscard]] std::size_t bucket_of(T knot) const noexcept {
    return bucket_index((knot - lo_) * scale_);
  }

  std::vector<Bucket> buckets_;
  T lo_ = T(0);
  T scale_ = T(0);
};

}  // namespace crspline::detail
