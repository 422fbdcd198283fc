/// @file
/// @brief `crspline::HermiteSegment`: one cubic Hermite piece on the unit parameter.
#pragma once

#include <array>


#include "detail/glm_vectors.hpp"
#include "concepts.hpp"
#include "config.hpp"
#include "detail/hermite_basis.hpp"

namespace crspline {

/// @brief A cubic Hermite segment: end points and end tangents on t in [0, 1].
///
/// The curve is c(t) = h00(t) p0 + h10(t) m0 + h01(t) p1 + h11(t) m1 with the
/// Hermite basis of the seed lecture, evaluated from compile-time coefficients.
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
    std::array<T, 4> const w = detail::basis_weights<T, Order>(t);
    return w[0] * p0 + w[1] * m0 + w[2] * p1 + w[3] * m1;
  }

  /// @brief Memberwise equality (exact comparison of every component).
  [[nodiscard]] friend constexpr bool operator==(HermiteSegment const&,
                                                 HermiteSegment const&) noexcept = default;
};

}  // namespace crspline
