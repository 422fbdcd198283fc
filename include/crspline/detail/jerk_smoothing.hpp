/// @file
/// @brief A jerk-limited motion from a constant-acceleration one: its moving
/// average over a window in time, and where that average runs above the
/// speed envelope.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <span>
#include <type_traits>

#include "../concepts.hpp"
#include "../config.hpp"
#include "algorithm.hpp"
#include "memory.hpp"
#include "motion_profile.hpp"
#include "speed_envelope.hpp"

CRSPLINE_NAMESPACE_BEGIN
namespace detail {

// A profile of constant-acceleration pieces over [0, D] extended to every
// time: before the start and after the end at the boundary speeds (open), or
// lap after lap (periodic). at(t) gives s, v, a and the integral of s from 0
// to t (in W, at least double: moving averages difference it).
template <scalar T>
class ExtendedProfile {
 public:
  using W = std::conditional_t<(sizeof(T) < sizeof(double)), double, T>;
  struct At {
    W s, v, a, integral;
  };

  ExtendedProfile(std::span<MotionPiece<T> const> p, bool periodic, T length)
      : p_(p), periodic_(periodic), length_(length), duration_(W(p.back().t1)) {
    integral_.resize(p.size() + 1);
    integral_[0] = W(0);
    for (std::size_t k = 0; k < p.size(); ++k) {
      W const tau = W(p[k].t1) - W(p[k].t0);
      integral_[k + 1] = integral_[k] + piece_integral(p[k], tau);
    }
  }

  [[nodiscard]] W duration() const noexcept { return duration_; }

  // hint: the piece the last call found, for calls whose times mostly grow.
  [[nodiscard]] At at(W t, std::size_t& hint) const noexcept {
    W const d = duration_;
    if (!periodic_) {
      if (t <= W(0)) {
        W const v = W(p_.front().v0);
        return {v * t, v, W(0), v * t * t / W(2)};
      }
      if (t >= d) {
        MotionPiece<T> const& last = p_.back();
        W const v = W(last.speed(last.t1 - last.t0));
        W const r = t - d;
        return {W(length_) + v * r, v, W(0), integral_.back() + W(length_) * r + v * r * r / W(2)};
      }
      return inside(t, hint);
    }
    W const k = std::floor(t / d);
    W const r = clamp(t - k * d, W(0), d);
    At const in = inside(r, hint);
    W const l = W(length_);
    return {in.s + k * l, in.v, in.a,
            k * integral_.back() + l * d * k * (k - W(1)) / W(2) + in.integral + k * l * r};
  }

 private:
  [[nodiscard]] static W piece_integral(MotionPiece<T> const& q, W tau) noexcept {
    return tau * (W(q.s0) + tau * (W(q.v0) / W(2) + tau * W(q.a0) / W(6)));
  }
  [[nodiscard]] At inside(W t, std::size_t& hint) const noexcept {
    // The last piece starting at or before t: the hint or a few after it,
    // else a binary search.
    std::size_t const n = p_.size();
    std::size_t lo = hint < n ? hint : 0;
    if (!(W(p_[lo].t0) <= t)) {
      lo = 0;
    }
    for (int step = 0; step < 4 && lo + 1 < n && !(W(p_[lo + 1].t0) > t); ++step) {
      ++lo;
    }
    if (lo + 1 < n && !(W(p_[lo + 1].t0) > t)) {
      std::size_t hi = n;
      while (hi - lo > 1) {
        std::size_t const mid = lo + (hi - lo) / 2;
        (W(p_[mid].t0) > t ? hi : lo) = mid;
      }
    }
    hint = lo;
    MotionPiece<T> const& q = p_[lo];
    W const tau = clamp(t - W(q.t0), W(0), W(q.t1) - W(q.t0));
    W const v = W(q.v0) + W(q.a0) * tau;
    return {W(q.s0) + tau * (W(q.v0) + tau * W(q.a0) / W(2)), v, W(q.a0),
            integral_[lo] + piece_integral(q, tau)};
  }

  std::span<MotionPiece<T> const> p_;
  bool periodic_;
  T length_;
  W duration_;
  LargeBuffer<W> integral_;
};

// The moving average of profile p over windows of width `window` in time,
// each centred on its time: speed, acceleration and jerk are averages of p's
// speed, acceleration and acceleration's change, so the average keeps p's
// speed and acceleration limits and its jerk is at most (largest minus
// smallest acceleration) / window. Acceleration is continuous and piecewise
// linear, so each piece between two of p's breakpoints moved by half a
// window either way has constant jerk. The smoothed motion runs from the
// time its window is still at the start (from rest: half a window before p
// starts; at start_speed: where its distance is zero) to the matching time
// at the end, or one lap, starting where its distance is zero. Returns false where
// such a start or end is not found within a window of p's.
template <scalar T>
[[nodiscard]] bool smooth_profile(ExtendedProfile<T> const& p,
                                  std::span<MotionPiece<T> const> pieces, T window, bool periodic,
                                  T start_speed, T end_speed, T length,
                                  LargeBuffer<MotionPiece<T>>& out,
                                  typename ExtendedProfile<T>::W& start_time) {
  using W = typename ExtendedProfile<T>::W;
  W const h = W(window) / W(2);
  W const wid = W(window);
  W const d = p.duration();
  W const l = W(length);
  std::size_t behind = 0;  // hints for the window's two ends, and its middle's
  std::size_t ahead = 0;
  std::size_t mid_behind = 0;
  std::size_t mid_ahead = 0;
  auto const average = [&](W t) {
    auto const a = p.at(t - h, behind);
    auto const b = p.at(t + h, ahead);
    return std::array<W, 3>{(b.integral - a.integral) / wid, (b.s - a.s) / wid, (b.v - a.v) / wid};
  };
  // Where the average's distance reaches `target` in [lo, hi], by bisection
  // (the distance never falls).
  auto const reach = [&](W target, W lo, W hi) {
    for (int k = 0; k < 200 && hi - lo > W(0); ++k) {
      W const mid = lo + (hi - lo) / W(2);
      if (!(mid > lo && mid < hi)) {
        break;
      }
      (average(mid)[0] < target ? lo : hi) = mid;
    }
    return lo + (hi - lo) / W(2);
  };
  W start = -h;
  W end = d + h;
  if (periodic) {
    start = reach(W(0), -h, h);
    end = start + d;
  } else {
    if (start_speed > T(0)) {
      start = reach(W(0), -h, h);
    }
    if (end_speed > T(0)) {
      end = reach(l, d - h, d + h);
    }
  }
  if (!(end > start)) {
    return false;
  }
  start_time = start;
  // The breakpoints: p's, moved by half a window either way (and by a lap
  // either way, periodic), merged in order, inside (start, end).
  std::size_t const n = pieces.size();
  std::size_t const laps = periodic ? 3 : 1;
  auto const breakpoint = [&](std::size_t side, std::size_t i) {
    std::size_t const lap = i / (n + 1);
    std::size_t const k = i % (n + 1);
    W const t = k < n ? W(pieces[k].t0) : d;
    W const shift = periodic ? (W(lap) - W(1)) * d : W(0);
    return t + shift + (side == 0 ? -h : h);
  };
  std::size_t const count = laps * (n + 1);
  out.clear();
  out.reserve(2 * n + 8);
  W at = start;
  std::array<W, 3> here = average(at);
  W travelled = W(0);
  std::size_t i0 = 0;
  std::size_t i1 = 0;
  while (at < end) {
    while (i0 < count && !(breakpoint(0, i0) > at)) {
      ++i0;
    }
    while (i1 < count && !(breakpoint(1, i1) > at)) {
      ++i1;
    }
    W next = end;
    if (i0 < count) {
      next = smaller(next, breakpoint(0, i0));
    }
    if (i1 < count) {
      next = smaller(next, breakpoint(1, i1));
    }
    W const mid = at + (next - at) / W(2);
    W const jerk = (p.at(mid + h, mid_ahead).a - p.at(mid - h, mid_behind).a) / wid;
    std::array<W, 3> const there = average(next);
    // The distance by integrating the average's speed over its own pieces
    // from zero at the start: a window's mean of s would difference two
    // integrals of s that grow with the motion's length and duration.
    W const tau = next - at;
    W const v0 = larger(here[1], W(0));
    W const ahead_s =
        smaller(travelled + tau * (v0 + tau * (here[2] / W(2) + tau * jerk / W(6))), l);
    MotionPiece<T> const piece{
        T(at - start), T(next - start), T(travelled), T(larger(ahead_s, travelled)),
        T(v0),         T(here[2]),      T(jerk)};
    travelled = larger(ahead_s, travelled);
    out.push_back(piece);
    here = there;
    at = next;
  }
  if (out.empty()) {
    return false;
  }
  out.front().s0 = T(0);
  out.back().s1 = length;
  return true;
}

// Where the motion `f` runs above the envelope's caps: at each interval's
// start and middle and at the path's end, the speed against the cap there
// (where two intervals meet, the lower of their caps; on a lap the last
// meets the first). Calls over(t, speed, cap) with the time, the speed and
// the cap's speed, and returns how many it found.
template <scalar T, typename Over>
std::size_t cap_excess(std::span<EnvelopeInterval<T> const> grid, std::span<MotionPiece<T> const> f,
                       bool periodic, Over const& over) {
  std::size_t found = 0;
  std::size_t p = 0;
  auto const check = [&](T s, T cap) {
    while (p + 1 < f.size() && !(s < f[p].s1)) {
      ++p;
    }
    MotionPiece<T> const& q = f[p];
    T const tau = q.time_after(clamp(s, q.s0, q.s1) - q.s0);
    T const v = q.speed(tau);
    T const top = std::sqrt(larger(cap, T(0)));
    if (v > top * (T(1) + T(1e-7))) {
      ++found;
      over(q.t0 + tau, v, top);
    }
  };
  std::size_t const m = grid.size();
  for (std::size_t i = 0; i < m; ++i) {
    EnvelopeInterval<T> const& e = grid[i];
    // Before the first interval: the last one's end on a lap, nothing on an
    // open path.
    T const before = i > 0 ? grid[i - 1].c1 : (periodic ? grid[m - 1].c1 : e.c0);
    check(e.s0, smaller(before, e.c0));
    check(e.s0 + (e.s1 - e.s0) / T(2), (e.c0 + e.c1) / T(2));
  }
  check(grid[m - 1].s1, periodic ? smaller(grid[m - 1].c1, grid[0].c0) : grid[m - 1].c1);
  return found;
}

}  // namespace detail
CRSPLINE_NAMESPACE_END
