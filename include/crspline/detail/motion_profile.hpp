/// @file
/// @brief Motion profiles along arc length: the fastest constant-acceleration
/// profile under a speed envelope (forward and backward passes), its
/// jerk-limited smoothing (a moving average in time), and the lookups by time
/// and by distance.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "../concepts.hpp"
#include "../config.hpp"
#include "algorithm.hpp"
#include "memory.hpp"
#include "speed_envelope.hpp"

CRSPLINE_NAMESPACE_BEGIN
namespace detail {

// A piece of constant jerk j from (t0, s0, v0, a0) to (t1, s1): s(tau) =
// s0 + v0 tau + a0 tau^2 / 2 + j tau^3 / 6. Without a jerk limit j is zero.
template <scalar T>
struct MotionPiece {
  T t0, t1, s0, s1, v0, a0, j;
  [[nodiscard]] T distance(T tau) const noexcept {
    if (!(tau < t1 - t0)) {
      return s1;  // the end exactly: the next piece starts there
    }
    // Within [s0, s1]: the speed is never negative, and rounding must not
    // make the distance fall.
    return clamp(s0 + tau * (v0 + tau * (T(0.5) * a0 + tau * (j * (T(1) / T(6))))), s0, s1);
  }
  [[nodiscard]] T speed(T tau) const noexcept {
    return larger(v0 + tau * (a0 + T(0.5) * j * tau), T(0));
  }
  [[nodiscard]] T acceleration(T tau) const noexcept { return a0 + j * tau; }
  // The time after t0 at which distance d from s0 is reached, d in [0, s1 - s0].
  [[nodiscard]] T time_after(T d) const noexcept {
    T const span = t1 - t0;
    if (j == T(0)) {
      // d = v0 tau + a tau^2 / 2, solved without cancellation.
      T const v = std::sqrt(larger(v0 * v0 + T(2) * a0 * d, T(0)));
      T const sum = v0 + v;
      return sum > T(0) ? smaller(T(2) * d / sum, span) : T(0);
    }
    // Newton from the guess without the jerk, kept inside a shrinking
    // bracket (the distance grows with tau: the speed is never negative).
    // The jerk of a piece changes its speed little, so two or three steps
    // settle it.
    T lo = T(0);
    T hi = span;
    T const v = std::sqrt(larger(v0 * v0 + T(2) * a0 * d, T(0)));
    T tau = v0 + v > T(0) ? clamp(T(2) * d / (v0 + v), lo, hi) : T(0.5) * span;
    for (int k = 0; k < 30; ++k) {
      T const f = tau * (v0 + tau * (T(0.5) * a0 + tau * (j * (T(1) / T(6))))) - d;
      if (f == T(0)) {
        return tau;
      }
      (f > T(0) ? hi : lo) = tau;
      T const speed = v0 + tau * (a0 + T(0.5) * j * tau);
      T next = speed > T(0) ? tau - f / speed : T(0.5) * (lo + hi);
      if (!(next > lo && next < hi)) {
        next = T(0.5) * (lo + hi);
      }
      if (std::fabs(next - tau) <= T(4) * std::numeric_limits<T>::epsilon() * (tau + span) ||
          !(hi > lo)) {
        return next;
      }
      tau = next;
    }
    return tau;
  }
};

// O(1) lookup of the item holding x among items sorted by their start, item
// i holding [start_i, start_{i+1}): as many buckets as items over [lo, hi],
// each the first item that reaches into it, then a binary search between a
// bucket's first item and the next bucket's.
class BucketIndex {
 public:
  template <typename T, typename Start>
  void build(std::size_t n, T lo, T hi, Start const& start) {
    first_.assign(n + 1, 0);
    lo_ = static_cast<double>(lo);
    scale_ = hi > lo ? static_cast<double>(n) / static_cast<double>(hi - lo) : 0.0;
    // Bucket b's first item is the number of items after the first that
    // start before it: each item counted in the bucket after the one it
    // starts in, then summed (no branch an item; a start on a bucket's edge
    // is counted one bucket late, and find steps across).
    for (std::size_t item = 1; item < n; ++item) {
      double const f = (static_cast<double>(start(item)) - lo_) * scale_;
      ++first_[f > 0.0 ? (f < static_cast<double>(n) ? static_cast<std::size_t>(f) + 1 : n) : 1];
    }
    std::uint32_t sum = 0;
    for (std::uint32_t& b : first_) {
      sum += b;
      b = sum;
    }
  }
  // The first item x's bucket holds: the answer, or one just before it
  // (for a caller to ask for its record while find searches the keys).
  template <typename T>
  [[nodiscard]] std::size_t first_candidate(T x) const noexcept {
    return first_[bucket(x)];
  }
  // The item holding x (the first or the last outside them).
  template <typename T, typename Start>
  [[nodiscard]] std::size_t find(T x, Start const& start) const noexcept {
    std::size_t const n = first_.size() - 1;
    std::size_t const b = bucket(x);
    std::size_t lo = first_[b];
    std::size_t hi = b < n ? first_[b + 1] + 1 : n;  // one past the last candidate
    hi = smaller(hi, n);
    // The last item in [lo, hi) whose start is not above x. A bucket holds
    // one or two candidates as a rule: two steps without a branch (each
    // reads an item no further than the last candidate), then the search.
    std::size_t const last = hi - 1;
    for (int step = 0; step < 2; ++step) {
      std::size_t const next = smaller(lo + 1, last);
      bool const above = start(next) > x;
      hi = above ? smaller(hi, next) : hi;
      lo = above ? lo : next;
    }
    while (hi - lo > 1) {
      std::size_t const mid = lo + (hi - lo) / 2;
      (start(mid) > x ? hi : lo) = mid;
    }
    // x rounded into the bucket beside its own (at a bucket's edge, or
    // among items that start together): a step or two either way.
    while (lo + 1 < n && !(start(lo + 1) > x)) {
      ++lo;
    }
    while (lo > 0 && start(lo) > x) {
      --lo;
    }
    return lo;
  }
  // find for count keys x[k] at once, into item[k]: each step across all the
  // keys before the next (their reads do not wait on each other), two steps
  // without a branch from each bucket's first item, and find itself only
  // where they did not reach the answer (a bucket of more than three).
  template <typename T, typename Start>
  void find_each(T const* x, std::size_t* item, std::size_t count,
                 Start const& start) const noexcept {
    std::size_t const n = first_.size() - 1;
    for (std::size_t k = 0; k < count; ++k) {
      item[k] = first_[bucket(x[k])];
    }
    for (int step = 0; step < 2; ++step) {
      for (std::size_t k = 0; k < count; ++k) {
        std::size_t const next = smaller(item[k] + 1, n - 1);
        item[k] = start(next) > x[k] ? item[k] : next;
      }
    }
    for (std::size_t k = 0; k < count; ++k) {
      std::size_t const lo = item[k];
      bool const after = lo == 0 || !(start(lo) > x[k]);
      bool const before = lo + 1 >= n || start(lo + 1) > x[k];
      if (!(after && before)) {
        item[k] = find(x[k], start);
      }
    }
  }

 private:
  template <typename T>
  [[nodiscard]] std::size_t bucket(T x) const noexcept {
    std::size_t const n = first_.size() - 1;
    double const f = (static_cast<double>(x) - lo_) * scale_;
    return f > 0.0 ? (f < static_cast<double>(n) ? static_cast<std::size_t>(f) : n) : 0;
  }

  LargeBuffer<std::uint32_t> first_;
  double lo_ = 0.0;
  double scale_ = 0.0;
};

// What refused a profile: an end speed above what the limits allow there.
template <scalar T>
struct ProfileRefusal {
  std::size_t end;    // 0 start, 1 end
  std::size_t count;  // 0 the speed limit, 1 the lateral limit, 2 braking or accelerating in time
  T upper;            // the largest speed allowed at that end
};

// The envelope's caps squared at both ends of interval i, as given or
// lowered: the cap's speed times scale[i], and at most ceiling[i] (either
// span empty: none).
template <scalar T>
[[nodiscard]] std::array<T, 2> lowered_caps(EnvelopeInterval<T> const& e, std::span<T const> scale,
                                            std::span<T const> ceiling, std::size_t i) noexcept {
  std::array<T, 2> c{e.c0, e.c1};
  if (!scale.empty()) {
    T const f = scale[i] * scale[i];
    c[0] *= f;
    c[1] *= f;
  }
  if (!ceiling.empty()) {
    T const top = ceiling[i] * ceiling[i];
    c[0] = smaller(c[0], top);
    c[1] = smaller(c[1], top);
  }
  return c;
}

// The fastest profile under the envelope's caps (lowered_caps), the
// tangential acceleration in [-deceleration, acceleration], from start_speed
// to end_speed or, periodic, a lap that ends at the speed it starts with.
// Node speeds squared first: at most the caps on both sides, then an
// acceleration pass forward and a braking pass backward. Then each interval
// is the lowest of three lines in v^2 against s (the acceleration line from
// its start, the braking line to its end, the cap): at most three pieces,
// each of constant acceleration (half the line's slope), found without a
// search: where the cap runs below the other two lines' corner, and where it
// meets them.
template <scalar T>
[[nodiscard]] std::optional<ProfileRefusal<T>> fastest_profile(
    std::span<EnvelopeInterval<T> const> grid, std::span<T const> scale, std::span<T const> ceiling,
    T acceleration, T deceleration, T start_speed, T end_speed, bool periodic, LargeBuffer<T>& w,
    LargeBuffer<MotionPiece<T>>& pieces) {
  std::size_t const m = grid.size();
  w.resize(m + 1);
  auto const caps = [&](std::size_t i) { return lowered_caps(grid[i], scale, ceiling, i); };
  for (std::size_t j = 0; j <= m; ++j) {
    T const before = j > 0 ? caps(j - 1)[1] : (periodic ? caps(m - 1)[1] : caps(0)[0]);
    T const after = j < m ? caps(j)[0] : (periodic ? caps(0)[0] : caps(m - 1)[1]);
    w[j] = smaller(before, after);
  }
  auto const ds = [&](std::size_t j) { return grid[j].s1 - grid[j].s0; };
  T const a2 = T(2) * acceleration;
  T const d2 = T(2) * deceleration;
  if (periodic) {
    // The node of the smallest cap moves at its cap in the periodic optimum
    // (nothing can force it lower): both passes start there and go once
    // round, node m being node 0.
    std::size_t first = 0;
    for (std::size_t k = 1; k + 1 < w.size(); ++k) {
      first = w[k] < w[first] ? k : first;
    }
    for (std::size_t step = 0; step < m; ++step) {
      std::size_t const k = (first + step) % m;
      std::size_t const next = (k + 1) % m;
      w[next] = smaller(w[next], w[k] + a2 * ds(k));
    }
    for (std::size_t step = 0; step < m; ++step) {
      std::size_t const k = (first + 2 * m - 1 - step) % m;
      w[k] = smaller(w[k], w[(k + 1) % m] + d2 * ds(k));
    }
    w[m] = w[0];
  } else {
    T const start = start_speed * start_speed;
    T const end = end_speed * end_speed;
    for (std::size_t k = 0; k < 2; ++k) {
      T const want = k == 0 ? start : end;
      T const cap = k == 0 ? w[0] : w[m];
      if (want > cap * (T(1) + T(1e-12))) {
        return ProfileRefusal<T>{k, 1, std::sqrt(cap)};  // which limit: the caller says
      }
    }
    w[0] = start;
    w[m] = end;
    for (std::size_t j = 0; j < m; ++j) {
      w[j + 1] = smaller(w[j + 1], w[j] + a2 * ds(j));
    }
    for (std::size_t j = m; j-- > 0;) {
      w[j] = smaller(w[j], w[j + 1] + d2 * ds(j));
    }
    for (std::size_t k = 0; k < 2; ++k) {
      T const want = k == 0 ? start : end;
      T const got = k == 0 ? w[0] : w[m];
      if (got < want * (T(1) - T(1e-9))) {
        return ProfileRefusal<T>{k, 2, std::sqrt(got)};
      }
    }
  }
  pieces.clear();
  pieces.reserve(2 * m + 8);
  T t = T(0);
  T root_of = T(-1);  // the last square add took the root of, and its root
  T root = T(0);
  auto const speed_of = [&](T v2) {
    if (v2 != root_of) {
      root_of = v2;
      root = std::sqrt(larger(v2, T(0)));
    }
    return root;
  };
  // A piece from v0^2 to v1^2 over [s0, s1] on a line of slope 2 a in v^2
  // against s: its time from the mean speed, its acceleration the line's,
  // held within the limits (which the lines keep but for rounding). Pieces
  // of one acceleration in a row stay apart: a piece then lies within one
  // interval, which the lookups by time find from the piece's own
  // (bench/README.md, "Time laws").
  auto const add = [&](T s0, T s1, T v0sq, T v1sq, T a) {
    if (!(s1 > s0)) {
      return;
    }
    T const v0 = speed_of(v0sq);  // mostly the last piece's end
    T const v1 = speed_of(v1sq);
    T const dt = T(2) * (s1 - s0) / (v0 + v1);
    pieces.push_back({t, t + dt, s0, s1, v0, clamp(a, -deceleration, acceleration), T(0)});
    t += dt;
  };
  // Each interval is the lowest of three lines in v^2 against u, the
  // distance from its start: the acceleration line from w[j], the braking
  // line to w[j + 1], the cap. The passes leave the acceleration line lowest
  // at the start (w[j]) and the braking line lowest at the end (w[j + 1]);
  // between them the cap takes over where it runs below their corner. The
  // lowest of lines is concave, so that the pieces are at most three:
  // accelerating, on the cap, braking, each of constant acceleration.
  for (std::size_t j = 0; j < m; ++j) {
    EnvelopeInterval<T> const& in = grid[j];
    T const length = in.s1 - in.s0;
    if (!(length > T(0))) {
      continue;
    }
    std::array<T, 2> const c = caps(j);
    T const w0 = w[j];
    T const w1 = w[j + 1];
    T const brake0 = w1 + d2 * length;  // the braking line at the start
    T const corner = clamp((brake0 - w0) / (a2 + d2), T(0), length);
    T const at_corner = corner < length ? w0 + a2 * corner : w1;
    // The distance at u, the interval's end exactly at its length.
    auto const at = [&](T u) { return u < length ? in.s0 + u : in.s1; };
    T const slope = (c[1] - c[0]) / length;
    if (!(c[0] + slope * corner < at_corner)) {
      add(in.s0, at(corner), w0, at_corner, acceleration);
      add(at(corner), in.s1, at_corner, w1, -deceleration);
      continue;
    }
    // The cap starts at or above w[j] and ends at or above w[j + 1] (w is
    // at most the caps), so that it meets the acceleration line before the
    // corner and the braking line after it.
    T const x1 = clamp((c[0] - w0) / (a2 - slope), T(0), corner);
    T const rise = slope + d2;
    T const x2 = rise > T(0) ? clamp((brake0 - c[0]) / rise, corner, length) : length;
    T const cap1 = x1 > T(0) ? c[0] + slope * x1 : w0;
    T const cap2 = x2 < length ? c[0] + slope * x2 : w1;
    add(in.s0, at(x1), w0, cap1, acceleration);
    add(at(x1), at(x2), cap1, cap2, T(0.5) * slope);
    add(at(x2), in.s1, cap2, w1, -deceleration);
  }
  return std::nullopt;
}

}  // namespace detail
CRSPLINE_NAMESPACE_END
