/// @file
/// @brief Cubic segments in power form: from Hermite controls, and evaluated by Horner.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>

#include "../concepts.hpp"
#include "../config.hpp"
#include "glm_vectors.hpp"
#include "hermite_basis.hpp"

CRSPLINE_NAMESPACE_BEGIN
namespace detail {

// v times (1 / h)^Order, the chain-rule factor of an Order-th derivative on
// an interval of length h, applied one factor at a time: (1 / h)^3 alone
// overflows for intervals below about 1e-13 in float even where the scaled
// value is small.
template <int Order, typename V, scalar T>
[[nodiscard]] constexpr V chain_rule(V v, T h) noexcept {
  T const inverse = T(1) / h;
  for (int k = 0; k < Order; ++k) {
    v = inverse * v;
  }
  return v;
}

// The coefficients of 1, t, t^2, t^3 of one segment.
template <glm::length_t L, scalar T, glm::qualifier Q>
using PowerSegment = std::array<glm::vec<L, T, Q>, 4>;

// Row p of hermite_to_power: m[p][2] chord + m[p][1] m0 + m[p][3] m1, in
// that order, with the matrix's zero entries left out at compile time (a
// product with 0 is not 0 to the compiler, which must allow for
// infinities), starting from -0, which adding leaves any value as it is.
template <std::size_t P, glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] CRSPLINE_FUNC constexpr glm::vec<L, T, Q> power_row(
    glm::vec<L, T, Q> const& chord, glm::vec<L, T, Q> const& m0,
    glm::vec<L, T, Q> const& m1) noexcept {
  constexpr basis_matrix<T> const& m = hermite_matrix<T>;
  constexpr T of_chord = m[P][2];
  constexpr T of_m0 = m[P][1];
  constexpr T of_m1 = m[P][3];
  glm::vec<L, T, Q> sum(T(-0.0));
  if constexpr (of_chord != T(0)) {
    sum = sum + of_chord * chord;
  }
  if constexpr (of_m0 != T(0)) {
    sum = sum + of_m0 * m0;
  }
  if constexpr (of_m1 != T(0)) {
    sum = sum + of_m1 * m1;
  }
  return sum;
}

// The inverse Hermite matrix M^-1 applied to the Hermite controls (p0, m0, p1, m1) on the
// unit parameter. Rows 1 to 3 weigh p0 and p1 oppositely, so they are
// applied to p1 - p0: far from the origin that difference is exact where the
// two products would cancel. a0 is p0 exactly.
template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] CRSPLINE_FUNC constexpr PowerSegment<L, T, Q> hermite_to_power(
    glm::vec<L, T, Q> const& p0, glm::vec<L, T, Q> const& m0, glm::vec<L, T, Q> const& p1,
    glm::vec<L, T, Q> const& m1) noexcept {
  constexpr basis_matrix<T> const& m = hermite_matrix<T>;
  static_assert(m[1][0] == -m[1][2] && m[2][0] == -m[2][2] && m[3][0] == -m[3][2]);
  glm::vec<L, T, Q> const chord = p1 - p0;
  return {p0, power_row<1>(chord, m0, m1), power_row<2>(chord, m0, m1),
          power_row<3>(chord, m0, m1)};
}

// p! / (p - Order)!: what differentiating t^p Order times leaves in front.
template <int Order>
[[nodiscard]] constexpr int falling_factorial(int p) noexcept {
  int f = 1;
  for (int k = 0; k < Order; ++k) {
    f *= p - k;
  }
  return f;
}

// d^Order/dt^Order of the power form at t, by Horner. The loops have
// constant bounds and unroll; the factors are integers, exact in T.
template <int Order, glm::length_t L, scalar T, glm::qualifier Q>
requires derivative_order<Order>
[[nodiscard]] constexpr glm::vec<L, T, Q> evaluate_power(PowerSegment<L, T, Q> const& a,
                                                         T t) noexcept {
  constexpr auto top = static_cast<std::size_t>(3 - Order);
  glm::vec<L, T, Q> v = T(falling_factorial<Order>(3)) * a[3];
  for (std::size_t p = top; p-- > 0;) {
    v = v * t + T(falling_factorial<Order>(static_cast<int>(p) + Order)) * a[p + Order];
  }
  return v;
}

// The same, with a0 and a1..a3 stored apart (a curve keeps a0 as its
// point): the same operations on the same values, without assembling a copy.
template <int Order, glm::length_t L, scalar T, glm::qualifier Q>
requires derivative_order<Order>
[[nodiscard]] constexpr glm::vec<L, T, Q> evaluate_power(
    glm::vec<L, T, Q> const& a0, std::array<glm::vec<L, T, Q>, 3> const& upper, T t) noexcept {
  constexpr auto top = static_cast<std::size_t>(3 - Order);
  glm::vec<L, T, Q> v = T(falling_factorial<Order>(3)) * upper[2];
  for (std::size_t p = top; p-- > 0;) {
    std::size_t const k = p + Order;
    v = v * t + T(falling_factorial<Order>(static_cast<int>(k))) * (k == 0 ? a0 : upper[k - 1]);
  }
  return v;
}

// True when no evaluation of the segment can overflow: for every derivative
// order, the sum of the coefficients' magnitudes (a bound for every t in
// [0, 1] and for every Horner step) stays finite after the chain rule.
template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] bool derivatives_representable(PowerSegment<L, T, Q> const& a, T h) noexcept {
  for (glm::length_t c = 0; c < L; ++c) {
    T const m0 = std::fabs(a[0][c]);
    T const m1 = std::fabs(a[1][c]);
    T const m2 = std::fabs(a[2][c]);
    T const m3 = std::fabs(a[3][c]);
    T const bounds[4] = {m0 + m1 + m2 + m3, m1 + T(2) * m2 + T(3) * m3,
                         chain_rule<2>(T(2) * m2 + T(6) * m3, h), chain_rule<3>(T(6) * m3, h)};
    if (!std::isfinite(bounds[0]) || !std::isfinite(chain_rule<1>(bounds[1], h)) ||
        !std::isfinite(bounds[2]) || !std::isfinite(bounds[3])) {
      return false;
    }
  }
  return true;
}

}  // namespace detail
CRSPLINE_NAMESPACE_END
