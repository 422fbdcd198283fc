/// @file
/// @brief Per-segment geometry on the power form: speed, length, bounds, closest point.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>

#include <glm/geometric.hpp>

#include "../concepts.hpp"
#include "polynomial.hpp"
#include "power_form.hpp"
#include "quadrature.hpp"

namespace crspline::detail {

template <glm::length_t L, scalar T, glm::qualifier Q>
using Coefficients = std::array<glm::vec<L, T, Q>, 4>;

// |dc/dt| of the segment: the arc-length density, the same in any parameter
// once multiplied by the parameter's step.
template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] T speed(Coefficients<L, T, Q> const& a, T t) noexcept {
  glm::vec<L, T, Q> const d = a[1] + t * (T(2) * a[2] + t * (T(3) * a[3]));
  return std::sqrt(glm::dot(d, d));
}

// The local minima of the segment's speed in (0, 1), the roots of
// c' . c'' (a cubic), in increasing order; unused entries are 2. The speed
// is smooth except where it dips to zero (the curve stops and turns back:
// a kink of |c'|), so arc lengths are integrated piecewise between these.
template <scalar T>
using SpeedMinima = std::array<T, 3>;

template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] SpeedMinima<T> speed_minima(Coefficients<L, T, Q> const& a) noexcept {
  std::array<glm::vec<L, T, Q>, 3> const d1{a[1], T(2) * a[2], T(3) * a[3]};
  std::array<glm::vec<L, T, Q>, 2> const d2{T(2) * a[2], T(6) * a[3]};
  std::array<T, 4> turn{};
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < 2; ++j) {
      turn[i + j] += glm::dot(d1[i], d2[j]);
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
[[nodiscard]] T segment_length(Coefficients<L, T, Q> const& a, SpeedMinima<T> const& minima, T t0,
                               T t1, T tolerance) noexcept {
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
  auto const f = [&](T t) { return speed(a, t); };
  T total(0);
  for (std::size_t i = 0; i + 1 < count; ++i) {
    // 12 levels bound the work on what is left non-smooth.
    total += integrate<T>(f, cuts[i], cuts[i + 1], tolerance / T(count - 1), 12);
  }
  return total;
}

// The segment's exact axis-aligned box: the ends, and on each axis the
// extrema where that coordinate's derivative a1 + 2 a2 t + 3 a3 t^2 vanishes.
template <glm::length_t L, scalar T, glm::qualifier Q>
void segment_box(Coefficients<L, T, Q> const& a, glm::vec<L, T, Q>& lo,
                 glm::vec<L, T, Q>& hi) noexcept {
  for (glm::length_t c = 0; c < L; ++c) {
    std::array<T, 4> const p{a[0][c], a[1][c], a[2][c], a[3][c]};
    T low = std::fmin(p[0], horner(p, T(1)));
    T high = std::fmax(p[0], horner(p, T(1)));
    quadratic_roots(T(3) * p[3], T(2) * p[2], p[1], [&](T t) {
      if (t > T(0) && t < T(1)) {
        T const v = horner(p, t);
        low = std::fmin(low, v);
        high = std::fmax(high, v);
      }
    });
    lo[c] = low;
    hi[c] = high;
  }
}

// Squared distance from q to the box [lo, hi]: a lower bound for every
// point inside it.
template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] T box_distance2(glm::vec<L, T, Q> const& lo, glm::vec<L, T, Q> const& hi,
                              glm::vec<L, T, Q> const& q) noexcept {
  T sum(0);
  for (glm::length_t c = 0; c < L; ++c) {
    T const d = std::fmax(std::fmax(lo[c] - q[c], q[c] - hi[c]), T(0));
    sum += d * d;
  }
  return sum;
}

// The local parameter of the segment's point nearest q, and its squared
// distance: the ends, and every root in [0, 1] of the degree-5 polynomial
// (c(t) - q) . c'(t), the derivative of half the squared distance.
template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] std::array<T, 2> closest_on_segment(Coefficients<L, T, Q> const& a,
                                                  glm::vec<L, T, Q> const& q) noexcept {
  std::array<glm::vec<L, T, Q>, 4> c = a;
  c[0] -= q;
  std::array<glm::vec<L, T, Q>, 3> const d{a[1], T(2) * a[2], T(3) * a[3]};
  std::array<T, 6> f{};
  for (std::size_t i = 0; i < 4; ++i) {
    for (std::size_t j = 0; j < 3; ++j) {
      f[i + j] += glm::dot(c[i], d[j]);
    }
  }
  auto const distance2 = [&](T t) {
    glm::vec<L, T, Q> const r = ((c[3] * t + c[2]) * t + c[1]) * t + c[0];
    return glm::dot(r, r);
  };
  std::array<T, 2> best{T(0), distance2(T(0))};
  auto const consider = [&](T t) {
    T const d2 = distance2(t);
    if (d2 < best[1]) {
      best = {t, d2};
    }
  };
  consider(T(1));
  roots_in_unit_interval(f, consider);
  return best;
}

// The local parameter where the arc length from the segment start reaches
// target, starting from t0 whose length from the start is g0 <= target.
// Newton on the exact speed, kept inside a shrinking bracket and replaced by
// bisection whenever it would leave it or the speed vanishes.
template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] std::array<T, 2> solve_length(Coefficients<L, T, Q> const& a,
                                            SpeedMinima<T> const& minima, T target, T tolerance,
                                            T t0, T g0) noexcept {
  T lo = t0;
  T hi = T(1);
  T t = t0;
  T g = g0;
  for (int iteration = 0; iteration < 64; ++iteration) {
    T const error = g - target;
    if (std::fabs(error) <= tolerance) {
      break;
    }
    if (error > T(0)) {
      hi = t;
    } else {
      lo = t;
    }
    T const v = speed(a, t);
    T next = v > T(0) ? t - error / v : lo;
    if (!(next > lo && next < hi)) {
      next = lo + (hi - lo) / T(2);
    }
    if (!(next > lo && next < hi)) {
      break;  // the bracket is down to adjacent floating-point numbers
    }
    g += next > t ? segment_length(a, minima, t, next, tolerance / T(4))
                  : -segment_length(a, minima, next, t, tolerance / T(4));
    t = next;
  }
  return {t, g};
}

}  // namespace crspline::detail
