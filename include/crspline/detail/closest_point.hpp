/// @file
/// @brief The point of one segment nearest a query: the roots of a quintic.
#pragma once

#include <array>
#include <cstddef>

#include <glm/geometric.hpp>

#include "../concepts.hpp"
#include "polynomial_roots.hpp"
#include "power_form.hpp"

namespace crspline::detail {

// The local parameter of the segment's point nearest q, and its squared
// distance: the ends, and every root in [0, 1] of the degree-5 polynomial
// (c(t) - q) . c'(t), the derivative of half the squared distance. Both the
// segment and q are multiplied by the power of two s first, so that the
// products neither overflow nor underflow; the distance is in those units.
template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] std::array<T, 2> closest_on_segment(PowerSegment<L, T, Q> const& a,
                                                  glm::vec<L, T, Q> const& q, T s) noexcept {
  std::array<glm::vec<L, T, Q>, 4> c{a[0] * s - q * s, a[1] * s, a[2] * s, a[3] * s};
  std::array<glm::vec<L, T, Q>, 3> const d{c[1], T(2) * c[2], T(3) * c[3]};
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

}  // namespace crspline::detail
