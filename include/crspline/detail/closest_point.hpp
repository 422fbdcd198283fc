/// @file
/// @brief The point of one segment nearest a query: the roots of a quintic.
#pragma once

#include <array>
#include <cstddef>
#include <type_traits>

#include <glm/geometric.hpp>

#include "../concepts.hpp"
#include "../config.hpp"
#include "algorithm.hpp"
#include "polynomial_roots.hpp"
#include "power_form.hpp"

CRSPLINE_NAMESPACE_BEGIN
namespace detail {

// The local parameter of the segment's point nearest q, and its squared
// distance: the ends, and every root in [0, 1] of the degree-5 polynomial
// (c(t) - q) . c'(t), the derivative of half the squared distance. Both the
// segment and q are multiplied by the power of two s first, so that the
// products neither overflow nor underflow; the distance is in those units.
// Float segments are solved in double: the quintic's coefficients cancel
// heavily where tangents are long against the points, and float's rounding
// of them moves the root far more than float's rounding of the answer.
template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] std::array<T, 2> closest_on_segment(PowerSegment<L, T, Q> const& a,
                                                  glm::vec<L, T, Q> const& q, T s) noexcept {
  using W = std::conditional_t<std::is_same_v<T, float>, double, T>;
  using V = glm::vec<L, W, Q>;
  std::array<V, 4> const c{V(a[0] * s - q * s), V(a[1] * s), V(a[2] * s), V(a[3] * s)};
  std::array<V, 3> const d{c[1], W(2) * c[2], W(3) * c[3]};
  std::array<W, 6> f{};
  for (std::size_t i = 0; i < 4; ++i) {
    for (std::size_t j = 0; j < 3; ++j) {
      f[i + j] += glm::dot(c[i], d[j]);
    }
  }
  auto const distance2 = [&](W t) {
    V const r = ((c[3] * t + c[2]) * t + c[1]) * t + c[0];
    return glm::dot(r, r);
  };
  std::array<W, 2> best{W(0), distance2(W(0))};
  auto const consider = [&](W t) {
    W const d2 = distance2(t);
    if (d2 < best[1]) {
      best = {t, d2};
    }
  };
  consider(W(1));
  // The expanded quintic's rounding bounds how well its root is found:
  // its terms are products of the coefficients, and cancel where the curve
  // crosses q at speed (a 1-D curve through q, where the distance is zero).
  // One Newton step on the unexpanded (c(t) - q) . c'(t), kept only if
  // nearer, brings the root to the rounding of the curve itself (from 1e-10
  // off, quadratic convergence needs no second).
  auto const polish = [&](W t) {
    consider(t);
    V const r = ((c[3] * t + c[2]) * t + c[1]) * t + c[0];
    V const r1 = (d[2] * t + d[1]) * t + d[0];
    V const r2 = W(6) * c[3] * t + W(2) * c[2];
    W const slope = glm::dot(r1, r1) + glm::dot(r, r2);
    if (slope > W(0)) {  // a minimum's basin
      consider(clamp(t - glm::dot(r, r1) / slope, W(0), W(1)));
    }
  };
  roots_in_unit_interval(f, polish);
  return {static_cast<T>(best[0]), static_cast<T>(best[1])};
}

}  // namespace detail
CRSPLINE_NAMESPACE_END
