/// @file
/// @brief Arc length of one segment: its speed, where the speed dips, the length between two
/// parameters, and the parameter at a given length.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>

#include <glm/geometric.hpp>

#include "../concepts.hpp"
#include "../config.hpp"
#include "polynomial_roots.hpp"
#include "power_form.hpp"
#include "quadrature.hpp"
#include "scaling.hpp"
#include "vec_math.hpp"

CRSPLINE_NAMESPACE_BEGIN
namespace detail {

// The velocity c'(t) = d[0] + d[1] t + d[2] t^2 of one segment, scaled by a
// power of two so that |c'|^2 neither overflows (huge curves) nor
// underflows (tiny ones). Lengths computed from it are scaled back; where
// the unscaled computation did not over- or underflow they are the same,
// bit for bit.
template <glm::length_t L, scalar T, glm::qualifier Q>
struct Velocity {
  std::array<glm::vec<L, T, Q>, 3> d;
  PowerOfTwo<T> scale;

  explicit Velocity(PowerSegment<L, T, Q> const& a) noexcept : d{a[1], T(2) * a[2], T(3) * a[3]} {
    T largest(0);
    for (glm::vec<L, T, Q> const& v : d) {
      for (glm::length_t c = 0; c < L; ++c) {
        largest = larger(largest, std::fabs(v[c]));
      }
    }
    scale = PowerOfTwo<T>::for_magnitude(largest);
    for (glm::vec<L, T, Q>& v : d) {
      v *= scale.factor;
    }
  }

  // The scaled speed |c'(t)| times scale.factor.
  [[nodiscard]] T scaled_speed(T t) const noexcept {
    glm::vec<L, T, Q> const v = d[0] + t * (d[1] + t * d[2]);
    return std::sqrt(glm::dot(v, v));
  }

  // The same at t[0 .. n-1], into out: the squared speeds in a loop
  // without calls, which the compiler vectorizes, then their roots, also
  // several at a time.
  void scaled_speeds(T const* t, T* out, std::size_t n) const noexcept {
    // Axis by axis over all parameters: each pass is one plain loop with
    // its three coefficients broadcast.
    for (std::size_t i = 0; i < n; ++i) {
      out[i] = T(0);
    }
    for (glm::length_t c = 0; c < L; ++c) {
      T const d0 = d[0][c];
      T const d1 = d[1][c];
      T const d2 = d[2][c];
      for (std::size_t i = 0; i < n; ++i) {
        T const v = d0 + t[i] * (d1 + t[i] * d2);
        out[i] += v * v;
      }
    }
    sqrt_each(out, n);
  }
};

// The speed as quadrature reads it: one parameter, or many at once.
template <glm::length_t L, scalar T, glm::qualifier Q>
struct SpeedOf {
  Velocity<L, T, Q> const& velocity;
  [[nodiscard]] T operator()(T t) const noexcept { return velocity.scaled_speed(t); }
  void many(T const* t, T* out, std::size_t n) const noexcept { velocity.scaled_speeds(t, out, n); }
};

// The local minima of the segment's speed in (0, 1), the roots of
// c' . c'' (a cubic), in increasing order; unused entries are 2 (all of
// them where the speed stays well above zero: see speed_stays_up). The speed
// is smooth except where it dips to zero (the curve stops and turns back:
// a kink of |c'|), so arc lengths are integrated piecewise between these.
template <scalar T>
using SpeedMinima = std::array<T, 3>;

// True when the speed is bounded away from zero over the whole segment:
// |c'|^2 (degree 4) in Bernstein form lies within the hull of its
// coefficients, so a smallest coefficient above 1/64 of the largest bounds
// the speed below by 1/8 of its largest value. The speed is then smooth
// enough that arc lengths need no split, and no roots are sought.
template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] bool speed_stays_up(Velocity<L, T, Q> const& v) noexcept {
  std::array<T, 5> q{};
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < 3; ++j) {
      q[i + j] += glm::dot(v.d[i], v.d[j]);
    }
  }
  std::array<T, 5> const b = to_bernstein(q);
  T low = b[0];
  T high = b[0];
  for (T c : b) {
    low = smaller(low, c);
    high = larger(high, c);
  }
  return low > high / T(64);
}

template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] SpeedMinima<T> speed_minima(Velocity<L, T, Q> const& v) noexcept {
  if (speed_stays_up(v)) {
    return {T(2), T(2), T(2)};
  }
  std::array<glm::vec<L, T, Q>, 2> const d2{v.d[1], T(2) * v.d[2]};
  std::array<T, 4> turn{};
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < 2; ++j) {
      turn[i + j] += glm::dot(v.d[i], d2[j]);
    }
  }
  SpeedMinima<T> out{T(2), T(2), T(2)};
  std::size_t count = 0;
  // A root on a subdivision point is reported from both sides, a few ulps
  // apart: keep it once, or the copies crowd out a later root.
  T const same = T(1024) * std::numeric_limits<T>::epsilon();
  roots_in_unit_interval(turn, [&](T t) {
    bool const repeat = count > 0 && t <= out[count - 1] + same;
    if (count < out.size() && t > T(0) && t < T(1) && !repeat) {
      out[count++] = t;
    }
  });
  return out;
}

// Arc length of the segment between local parameters t0 <= t1, to an
// absolute error of about tolerance: adaptive quadrature on each piece
// between the speed minima, where the integrand is smooth and the
// quadrature's error estimate reliable.
template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] T segment_length(Velocity<L, T, Q> const& v, SpeedMinima<T> const& minima, T t0, T t1,
                               T tolerance) noexcept {
  if (!(t1 > t0)) {
    return T(0);
  }
  std::array<T, 5> cuts{};
  std::size_t count = 0;
  cuts[count++] = t0;
  for (T t : minima) {
    if (t > t0 && t < t1) {
      cuts[count++] = t;
    }
  }
  cuts[count++] = t1;
  SpeedOf<L, T, Q> const f{v};
  T const scaled_tolerance = tolerance * v.scale.factor;
  T total(0);
  for (std::size_t i = 0; i + 1 < count; ++i) {
    // 12 levels bound the work on what is left non-smooth.
    total += integrate<T>(f, cuts[i], cuts[i + 1], scaled_tolerance / T(count - 1), 12);
  }
  return total * v.scale.inverse;
}

// The local parameter where the arc length from the segment start reaches
// target, starting from t whose length from the start is g, knowing that
// the answer is no lower than `lo` (a parameter whose length is at most
// target: 0, or an earlier answer). Newton on the exact speed inside a
// shrinking bracket, replaced by bisection whenever its step would leave the
// bracket or would not at least halve the step before last (rtsafe's rule:
// where the speed is low at one end, plain Newton can leap from end to end of
// the bracket without shrinking it, dozens of times). Lengths of the steps
// are added up to tolerance / 8 each.
template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] std::array<T, 2> solve_length(Velocity<L, T, Q> const& velocity,
                                            SpeedMinima<T> const& minima, T target, T tolerance,
                                            T t, T g, T lo) noexcept {
  T hi = T(1);
  T step = hi - lo;  // the last step, and the one before it
  T before = step;
  // Bisection alone halves the bracket to adjacent floating-point numbers
  // within digits + exponent range steps; Newton's are fewer.
  for (int iteration = 0; iteration < 200; ++iteration) {
    T const error = g - target;
    if (std::fabs(error) <= tolerance) {
      break;
    }
    if (error > T(0)) {
      hi = t;
    } else {
      lo = t;
    }
    // Newton in scaled units: both the error and the speed carry the factor.
    T const v = velocity.scaled_speed(t);
    T next = v > T(0) ? t - (error * velocity.scale.factor) / v : lo;
    if (!(next > lo && next < hi) || !(T(2) * std::fabs(next - t) <= before)) {
      next = lo + (hi - lo) / T(2);
    }
    if (!(next > lo && next < hi)) {
      break;  // the bracket is down to adjacent floating-point numbers
    }
    before = step;
    step = std::fabs(next - t);
    g += next > t ? segment_length(velocity, minima, t, next, tolerance / T(8))
                  : -segment_length(velocity, minima, next, t, tolerance / T(8));
    t = next;
  }
  return {t, g};
}

}  // namespace detail
CRSPLINE_NAMESPACE_END
