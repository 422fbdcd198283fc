/// @file
/// @brief `crspline::HermiteSegment`: one cubic Hermite piece on the unit parameter.
#pragma once

#include <array>
#include <cstddef>
#include <limits>

#include "concepts.hpp"
#include "config.hpp"
#include "detail/glm_vectors.hpp"
#include "detail/hermite_basis.hpp"
#include "detail/power_form.hpp"

CRSPLINE_NAMESPACE_BEGIN

/// @brief A cubic Hermite segment: end points and end tangents on t in [0, 1].
///
/// The curve is c(t) = h00(t) p0 + h10(t) m0 + h01(t) p1 + h11(t) m1 with the
/// cubic Hermite basis, evaluated from compile-time coefficients.
/// The tangents are derivatives with respect to the local parameter t; a
/// segment over a knot interval of length h therefore carries tangents that
/// are the curve-parameter derivatives times h.
///
/// It is an aggregate: `HermiteSegment<3, float>{p0, m0, p1, m1}`.
///
/// @tparam L dimension of the GLM vectors (1 to 4)
/// @tparam T floating-point scalar type
/// @tparam Q GLM qualifier (precision and alignment)
template <glm::length_t L, scalar T = float, glm::qualifier Q = glm::defaultp>
requires dimension<L>
struct HermiteSegment {
  /// @brief The GLM vector type of the points and tangents.
  using vec_type = glm::vec<L, T, Q>;
  /// @brief The scalar type.
  using value_type = T;

  vec_type p0;  ///< position at t = 0
  vec_type m0;  ///< derivative dc/dt at t = 0
  vec_type p1;  ///< position at t = 1
  vec_type m1;  ///< derivative dc/dt at t = 1

  /// @brief Where the segment's parameter starts: 0.
  [[nodiscard]] CRSPLINE_FUNC constexpr T t_min() const noexcept { return T(0); }

  /// @brief Where the segment's parameter ends: 1.
  [[nodiscard]] CRSPLINE_FUNC constexpr T t_max() const noexcept { return T(1); }

  /// @brief The position c(t).
  /// @param t local parameter; the cubic is defined for any t, the segment is [0, 1]
  /// @return p0 exactly at t = 0 and p1 exactly at t = 1
  [[nodiscard]] CRSPLINE_FUNC constexpr vec_type position(T t) const noexcept {
    return derivative<0>(t);
  }

  /// @brief The derivative d^Order c / dt^Order with respect to the local parameter.
  /// @tparam Order 0 (the position), 1, 2 or 3; other orders do not compile
  /// @param t local parameter
  template <int Order = 1>
  requires derivative_order<Order>
  [[nodiscard]] CRSPLINE_FUNC constexpr vec_type derivative(T t) const noexcept {
    if constexpr (Order == 3) {
      // The third derivative does not depend on t: pass NaN on by hand.
      if (t != t) {  // NOLINT(misc-redundant-expression): constexpr NaN test (isnan is not)
        return vec_type(std::numeric_limits<T>::quiet_NaN());
      }
    }
    std::array<T, 4> const w = detail::basis_weights<T, Order>(t);
    if constexpr (Order == 0) {
      return w[0] * p0 + w[1] * m0 + w[2] * p1 + w[3] * m1;
    } else {
      // The weights of p0 and p1 cancel (w0 = -w2): use the difference,
      // which is exact for nearby points, instead of cancelling two large
      // products far from the origin.
      return w[2] * (p1 - p0) + w[1] * m0 + w[3] * m1;
    }
  }

  /// @brief The position and the derivatives of orders 1 to 3 at t: the same
  /// values as `derivative<0..3>(t)`.
  [[nodiscard]] CRSPLINE_FUNC constexpr std::array<vec_type, 4> derivatives(T t) const noexcept {
    return {derivative<0>(t), derivative<1>(t), derivative<2>(t), derivative<3>(t)};
  }

  /// @brief The four control points of the same curve as a cubic Bezier:
  /// p0, p0 + m0 / 3, p1 - m1 / 3, p1 (what SVG, Skia and Cairo paths take).
  [[nodiscard]] CRSPLINE_FUNC constexpr std::array<vec_type, 4> to_bezier() const noexcept {
    T const third = T(1) / T(3);
    return {p0, p0 + third * m0, p1 - third * m1, p1};
  }

  /// @brief The power-form coefficients a0..a3 of c(t) = a0 + a1 t + a2 t^2 + a3 t^3,
  /// the inverse Hermite matrix M^-1 applied to (p0, m0, p1, m1). a0 is p0 exactly.
  ///
  /// Rows 1 to 3 of M^-1 weigh p0 and p1 oppositely, so they are applied to
  /// p1 - p0: far from the origin that difference is exact where the two
  /// products would cancel.
  [[nodiscard]] CRSPLINE_FUNC constexpr std::array<vec_type, 4> to_power() const noexcept {
    return detail::hermite_to_power(p0, m0, p1, m1);
  }

  /// @brief The piece of this curve between t0 and t1, re-parametrized on [0, 1]:
  /// its tangents are the derivatives at t0 and t1 times (t1 - t0).
  /// @param t0 where the piece starts (t1 < t0 gives the piece reversed)
  /// @param t1 where the piece ends
  [[nodiscard]] CRSPLINE_FUNC constexpr HermiteSegment subsegment(T t0, T t1) const noexcept {
    T const span = t1 - t0;
    return {position(t0), span * derivative<1>(t0), position(t1), span * derivative<1>(t1)};
  }

  /// @brief Memberwise equality (exact comparison of every component).
  [[nodiscard]] friend constexpr bool operator==(HermiteSegment const&,
                                                 HermiteSegment const&) noexcept = default;
};

CRSPLINE_NAMESPACE_END
