/// @file
/// @brief The parameter domain (clamp or wrap) and the O(1)-expected lookup of the segment
/// that holds a parameter.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>

#include "../concepts.hpp"
#include "../config.hpp"
#include "algorithm.hpp"
#include "memory.hpp"

CRSPLINE_NAMESPACE_BEGIN
namespace detail {

// Clamps (open) or wraps (closed) x outside [lo, hi] into it; NaN passes
// through untouched. Kept out of line: it is the rare path.
template <scalar T>
[[nodiscard]] [[gnu::noinline]] T outside_domain(T x, T lo, T hi, bool closed) noexcept {
  if (closed) {
    T const period = hi - lo;
    T const offset = x - lo;
    // x - lo overflows for x and lo of opposite signs near T's limit;
    // both remainders are exact, and their difference lies in (-2P, 2P).
    T r = std::isfinite(offset) || !std::isfinite(x) ? std::fmod(offset, period)
                                                     : std::fmod(x, period) - std::fmod(lo, period);
    while (r < T(0)) {
      r += period;
    }
    while (r >= period) {
      r -= period;
    }
    return detail::smaller(lo + r, hi);
  }
  return x < lo ? lo : (x > hi ? hi : x);
}

// A finite offset as whole periods and the rest in [0, period): the lap
// arithmetic of the cycling extrapolation modes and of a loop's arc lengths.
template <scalar T>
struct Laps {
  T count;
  T rest;
};

template <scalar T>
[[nodiscard]] Laps<T> whole_laps(T offset, T period) noexcept {
  T rest = std::fmod(offset, period);
  if (rest < T(0)) {
    rest += period;
  }
  if (!(rest < period)) {
    rest = T(0);
  }
  return {std::round((offset - rest) / period), rest};
}

// x clamped (open) or wrapped (closed) into [lo, hi]; NaN stays NaN.
template <scalar T>
[[nodiscard]] T into_domain(T x, T lo, T hi, bool closed) noexcept {
  if (x >= lo && x <= hi) [[likely]] {
    return x;
  }
  return outside_domain(x, lo, hi, closed);
}

// A uniform grid of buckets over [k0, kn], two per segment. A parameter x
// falls in bucket floor((x - k0) * scale); interior knots are put in buckets
// by the same expression. That map is monotonic even after rounding, so
// every knot in an earlier bucket is below x and every knot in a later one
// above it: the bucket alone bounds the answer exactly. A bucket holding one
// knot (the common case) keeps a copy of it, and the lookup is one multiply,
// two adjacent loads and one comparison, without touching the knot array; a
// bucket holding several (clustered knots) binary-searches just those. A
// bucket's knot count is the difference of its and the next bucket's first
// segment (a sentinel ends the grid), so a bucket takes 8 bytes for float.
template <scalar T>
class KnotIndex {
 public:
  struct Bucket {
    T knot;               // the first interior knot in the bucket (+inf if none)
    std::uint32_t first;  // the segment just before the bucket's knots
  };

  // How many buckets an index over this many segments uses: two per
  // segment and the sentinel. The caller provides their storage.
  [[nodiscard]] static constexpr std::size_t bucket_count(std::size_t segments) noexcept {
    return 2 * segments + 1;
  }

  // How many entries the compact form (one first segment a bucket, no knot
  // copy: 4 bytes a segment) uses: a bucket per segment and the sentinel, less
  // 128 buckets on a large curve, whose 512 bytes pay for the alignment of its
  // storage's sections, so that a curve of vec3 float holds at most 32 bytes a
  // point (a bucket then holds a knot or two more in 8,000).
  [[nodiscard]] static constexpr std::size_t start_count(std::size_t segments) noexcept {
    return segments >= 16384 ? segments - 127 : segments + 1;
  }

  KnotIndex() = default;

  // Whether knots can be indexed (and a loop on them wrapped): their span
  // and the grid's scale, 2 segments / span, both finite. Each knot step
  // being finite does not make the span so.
  [[nodiscard]] static bool spans(std::span<T const> knots) noexcept {
    T const span = knots.back() - knots.front();
    return std::isfinite(span) && std::isfinite(T(2 * (knots.size() - 1)) / span);
  }

  // Fills `buckets` (bucket_count(knots.size() - 1) of them), which the
  // index then reads: it does not own them; not at all when the knots are
  // 0, 1, 2, ... (the caller may say so: `known_integers`, and then they must
  // be). Block by block of 1,024 buckets (8 KiB for float), three passes
  // without a branch on the data, while the block is in the L1 cache: every
  // bucket empty; each interior knot that falls in the block counted in its
  // bucket, from the last to the first so that the smallest one stays as the
  // bucket's knot; the counts summed into each bucket's first segment. (One
  // pass that walks buckets and knots together branches on the data and
  // mispredicts wherever the knots are uneven; three passes over the whole
  // grid, one after the other, read it from memory three times once it
  // outgrows the caches.)
  KnotIndex(std::span<T const> knots, std::span<Bucket> buckets,
            bool known_integers = false) noexcept
      : buckets_(buckets) {
    std::size_t const segments = knots.size() - 1;
    std::size_t const count = 2 * segments;
    if (known_integers || integers(knots)) {
      // Segment j is [j, j + 1): the lookup is a conversion, no buckets read.
      unit_segments_ = segments;
      return;
    }
    lo_ = knots.front();
    scale_ = T(count) / (knots.back() - knots.front());
    T const none = std::numeric_limits<T>::infinity();
    constexpr std::size_t block = 1024;
    // A grid larger than the caches is made block by block in a buffer and
    // streamed to memory (stream_copy): no read of each line before it is
    // written.
    bool const stream = count * sizeof(Bucket) >= stream_bytes;
    std::array<Bucket, block> buffer;
    std::uint32_t before = 0;  // interior knots in the buckets so far
    std::size_t next = 1;      // the first interior knot not yet in a bucket
    for (std::size_t b0 = 0; b0 < count; b0 += block) {
      std::size_t const b1 = detail::smaller(b0 + block, count);
      // Bucket b of this block is grid[b - b0].
      Bucket* const grid = stream ? buffer.data() : buckets_.data() + b0;
      for (std::size_t b = b0; b < b1; ++b) {
        grid[b - b0] = Bucket{none, 0};
      }
      // Interior knot i (1 <= i < segments) separates segments i - 1 and i;
      // bucket_of never decreases with i, so this block's knots follow on,
      // and a search finds where they end: galloping from the first, then
      // a binary search, so that it reads only knots near this block's (a
      // binary search over all the knots left misses the cache at each of
      // its steps on a large curve).
      std::size_t const from = next;
      auto const in_block = [&](T k) { return bucket_of(k) < b1; };
      std::size_t low = from;  // knots before `low` are in the block
      std::size_t step = 1;
      while (low + step < segments && in_block(knots[low + step - 1])) {
        low += step;
        step *= 2;
      }
      std::size_t const high = detail::smaller(low + step, segments);
      next = static_cast<std::size_t>(
          detail::partition_point(knots.begin() + static_cast<std::ptrdiff_t>(low),
                                  knots.begin() + static_cast<std::ptrdiff_t>(high), in_block) -
          knots.begin());
      for (std::size_t i = next; i-- > from;) {
        Bucket& bucket = grid[bucket_of(knots[i]) - b0];
        bucket.knot = knots[i];
        ++bucket.first;
      }
      for (std::size_t b = b0; b < b1; ++b) {
        std::uint32_t const held = grid[b - b0].first;
        grid[b - b0].first = before;
        before += held;
      }
      if (stream) {
        stream_copy(&buckets_[b0], buffer.data(), (b1 - b0) * sizeof(Bucket));
      }
    }
    stream_fence();
    buckets_[count] = Bucket{none, static_cast<std::uint32_t>(segments - 1)};
  }

  // The compact form over `starts` (start_count(knots.size() - 1) of them):
  // one bucket a segment, each holding only the segment just before its
  // knots; find then compares x with the knot itself, which the segment's
  // evaluation reads next anyway. For curves past the caches, where bytes
  // held decide the speed. One pass that walks the buckets and the knots
  // together.
  KnotIndex(std::span<T const> knots, std::span<std::uint32_t> starts,
            bool known_integers = false) noexcept
      : starts_(starts) {
    std::size_t const segments = knots.size() - 1;
    if (known_integers || integers(knots)) {
      unit_segments_ = segments;
      return;
    }
    std::size_t const count = starts_.size() - 1;
    lo_ = knots.front();
    scale_ = T(count) / (knots.back() - knots.front());
    std::size_t b = 0;
    for (std::size_t i = 1; i < segments; ++i) {
      std::size_t const at = bucket_of(knots[i]);
      for (; b <= at; ++b) {
        starts_[b] = static_cast<std::uint32_t>(i - 1);
      }
    }
    for (; b <= count; ++b) {
      starts_[b] = static_cast<std::uint32_t>(segments - 1);
    }
  }

  // True for the knots 0, 1, 2, ... (uniform points-only curves, and key
  // frames at whole seconds): exact in T, so floor(x) is the segment. One
  // counting pass without early exit, which vectorizes.
  [[nodiscard]] static bool integers(std::span<T const> knots) noexcept {
    if (knots.front() != T(0) || knots.back() != T(knots.size() - 1) ||
        knots.size() >= (std::size_t(1) << std::numeric_limits<T>::digits)) {
      return false;
    }
    std::size_t equal = 0;
    for (std::size_t i = 0; i < knots.size(); ++i) {
      equal += static_cast<std::size_t>(knots[i] == T(i));
    }
    return equal == knots.size();
  }

  // Updates the grid in place after interior knot i (0 < i < segments, the
  // ends unchanged) was inserted into `knots`: one more knot in its bucket,
  // every later bucket's first segment one further on. False (nothing
  // changed) when the grid must be rebuilt instead: knots 0, 1, 2, ..., or
  // fewer buckets than segments.
  [[nodiscard]] bool insert_interior(std::span<T const> knots, std::size_t i) noexcept {
    std::size_t const count = bucket_total() - 1;
    if (!same_grid(knots) || count < knots.size() - 1) {
      return false;
    }
    std::size_t const b = bucket_of(knots[i]);
    if (!starts_.empty()) {
      for (std::size_t c = b + 1; c <= count; ++c) {
        ++starts_[c];
      }
      return true;
    }
    for (std::size_t c = b + 1; c <= count; ++c) {
      ++buckets_[c].first;
    }
    if (knots[i] < buckets_[b].knot) {
      buckets_[b].knot = knots[i];
    }
    return true;
  }

  // The same after the interior knot `removed` was erased from `knots`;
  // false when the grid must be rebuilt (it has grown to over four buckets a segment).
  [[nodiscard]] bool erase_interior(std::span<T const> knots, T removed) noexcept {
    std::size_t const count = bucket_total() - 1;
    if (!same_grid(knots) || count > 4 * (knots.size() - 1)) {
      return false;
    }
    std::size_t const b = bucket_of(removed);
    if (!starts_.empty()) {
      for (std::size_t c = b + 1; c <= count; ++c) {
        --starts_[c];
      }
      return true;
    }
    for (std::size_t c = b + 1; c <= count; ++c) {
      --buckets_[c].first;
    }
    if (buckets_[b].knot == removed) {
      std::uint32_t const held = buckets_[b + 1].first - buckets_[b].first;
      buckets_[b].knot =
          held > 0 ? knots[buckets_[b].first + 1] : std::numeric_limits<T>::infinity();
    }
    return true;
  }

  // True on the knots 0, 1, 2, ...: segment j is [j, j + 1), and find reads
  // no memory.
  [[nodiscard]] bool unit() const noexcept { return unit_segments_ != 0; }

  // The same index reading buckets copied elsewhere (by a curve's copy).
  void rebind(std::span<Bucket> buckets) noexcept { buckets_ = buckets; }
  // The same index reading its buckets from a copy or a larger block that
  // starts at grid or starts (whichever its form uses), its count unchanged.
  void rebind(Bucket* grid, std::uint32_t* starts) noexcept {
    buckets_ = std::span<Bucket>(grid, grid != nullptr ? buckets_.size() : 0);
    starts_ = std::span<std::uint32_t>(starts, starts != nullptr ? starts_.size() : 0);
  }

  // How many buckets the index reads (its grid's or its compact form's).
  [[nodiscard]] std::size_t bucket_total() const noexcept {
    return starts_.empty() ? buckets_.size() : starts_.size();
  }

  // For prefetching ahead of find, for x in [k0, kn]: the bucket x falls in
  // (null on the knots 0, 1, 2, ..., where find reads no memory), and, read
  // from that bucket, the first segment x can be in (find's answer is it or
  // one of the next few: their data lies on the same or the next lines).
  [[nodiscard]] CRSPLINE_DETAIL_INLINE void const* bucket_address(T x) const noexcept {
    if (unit_segments_ != 0) {
      return nullptr;
    }
    std::size_t const b = bucket_at(x);
    return starts_.empty() ? static_cast<void const*>(&buckets_[b])
                           : static_cast<void const*>(&starts_[b]);
  }
  [[nodiscard]] CRSPLINE_DETAIL_INLINE std::size_t first_candidate(T x) const noexcept {
    if (unit_segments_ != 0) {
      return x >= T(0) && x < T(unit_segments_) ? static_cast<std::size_t>(x) : 0;
    }
    std::size_t const b = bucket_at(x);
    return starts_.empty() ? buckets_[b].first : starts_[b];
  }

  // The compact form's grid as a batch's vector lookup reads it: x falls in
  // bucket min(floor((x - lo) * scale), buckets - 1), whose knots are those
  // after starts[b] up to starts[b + 1]. Empty for the grid form and on the
  // knots 0, 1, 2, ....
  struct Compact {
    T lo;
    T scale;
    std::uint32_t const* starts;
    std::size_t buckets;
  };
  [[nodiscard]] Compact compact() const noexcept {
    return {lo_, scale_, starts_.data(), unit() || starts_.empty() ? 0 : starts_.size() - 1};
  }

  // The segment j with knots[j] <= x < knots[j+1] for x in [k0, kn] (the last
  // one at kn), the first for NaN.
  [[nodiscard]] CRSPLINE_DETAIL_INLINE std::size_t find(std::span<T const> knots,
                                                        T x) const noexcept {
    if (unit_segments_ != 0) {
      if (!(x >= T(0))) {
        return 0;
      }
      return x < T(unit_segments_) ? static_cast<std::size_t>(x) : unit_segments_ - 1;
    }
    T const u = (x - lo_) * scale_;
    if (!(u >= T(0))) {
      return 0;
    }
    std::size_t const b = bucket_index(u);
    if (!starts_.empty()) {
      return find_compact(knots, b, x);
    }
    Bucket const& bucket = buckets_[b];
    std::uint32_t const held = buckets_[b + 1].first - bucket.first;
    if (held <= 1) [[likely]] {
      return bucket.first + static_cast<std::size_t>(x >= bucket.knot);
    }
    auto const first = knots.begin() + static_cast<std::ptrdiff_t>(bucket.first) + 1;
    auto const last = first + static_cast<std::ptrdiff_t>(held);
    return bucket.first + static_cast<std::size_t>(detail::upper_bound(first, last, x) - first);
  }

 private:
  // The compact form's find in bucket b: its knots are knots[first + 1 ..
  // first + held], every earlier knot below x and every later one above it.
  // An empty bucket's next knot lies in a later bucket, so the one
  // comparison is right for it too, except at the last knot itself.
  [[nodiscard]] std::size_t find_compact(std::span<T const> knots, std::size_t b,
                                         T x) const noexcept {
    std::size_t const first = starts_[b];
    std::uint32_t const held = starts_[b + 1] - starts_[b];
    if (held <= 1) [[likely]] {
      std::size_t const j = first + static_cast<std::size_t>(x >= knots[first + 1]);
      return detail::smaller(j, knots.size() - 2);
    }
    auto const from = knots.begin() + static_cast<std::ptrdiff_t>(first) + 1;
    auto const to = from + static_cast<std::ptrdiff_t>(held);
    return first + static_cast<std::size_t>(detail::upper_bound(from, to, x) - from);
  }

  [[nodiscard]] std::size_t bucket_at(T x) const noexcept {
    T const u = (x - lo_) * scale_;
    return u >= T(0) ? bucket_index(u) : 0;
  }

  [[nodiscard]] std::size_t bucket_index(T u) const noexcept {
    std::size_t const count = bucket_total() - 1;
    return u < T(count) ? static_cast<std::size_t>(u) : count - 1;
  }

  // True when the bucket grid still spans knots: built over the same ends.
  [[nodiscard]] bool same_grid(std::span<T const> knots) const noexcept {
    return unit_segments_ == 0 && bucket_total() > 0 && knots.front() == lo_ &&
           T(bucket_total() - 1) / (knots.back() - knots.front()) == scale_;
  }

  [[nodiscard]] std::size_t bucket_of(T knot) const noexcept {
    return bucket_index((knot - lo_) * scale_);
  }

  std::span<Bucket> buckets_;        // the grid form's
  std::span<std::uint32_t> starts_;  // the compact form's
  T lo_ = T(0);
  T scale_ = T(0);
  std::size_t unit_segments_ = 0;  // segments on the knots 0, 1, 2, ...; 0 for the buckets
};

// The segment of x in [knots.front(), knots.back()] as index.find gives it,
// from `at`, the segment of a query before: that one or a neighbour, told by
// its knots, or else the lookup. `at` becomes the answer.
template <scalar T>
[[nodiscard]] CRSPLINE_DETAIL_INLINE std::size_t find_near(std::span<T const> knots,
                                                           KnotIndex<T> const& index, T x,
                                                           std::size_t& at) noexcept {
  std::size_t const last = knots.size() - 2;
  std::size_t j = detail::smaller(at, last);
  if (x >= knots[j]) {
    if (!(j == last || x < knots[j + 1])) {
      j = j + 1 == last || x < knots[j + 2] ? j + 1 : index.find(knots, x);
    }
  } else {
    j = j > 0 && x >= knots[j - 1] ? j - 1 : index.find(knots, x);
  }
  at = j;
  return j;
}

}  // namespace detail
CRSPLINE_NAMESPACE_END
