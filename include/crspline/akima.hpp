/// @file
/// @brief `crspline::akima`: a C1 curve through key values whose tangents follow the
/// local trend, with little overshoot (Akima 1970, scipy's `Akima1DInterpolator`).
#pragma once

#include <optional>
#include <span>

#include "concepts.hpp"
#include "config.hpp"
#include "detail/akima.hpp"
#include "detail/glm_vectors.hpp"
#include "error.hpp"
#include "hermite_curve.hpp"

CRSPLINE_NAMESPACE_BEGIN

/// @brief Akima's curve (Akima 1970, as scipy 1.10's `Akima1DInterpolator`),
/// component by component.
///
/// The tangent at a key weights the slopes on either side by how much the
/// slopes change on the far side, so an outlier moves only the keys next to
/// it and a straight run stays straight: far less overshoot than a cubic
/// spline, without PCHIP's flattening at every extremum. Two slopes are
/// extended linearly past each end. Two points give the straight line. C1.
/// @param knots strictly increasing and finite, one per point
/// @param points at least 2, all finite
/// @param error if not null, receives the error when construction is refused
/// @return the curve, or an empty optional on invalid input
template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] std::optional<HermiteCurve<L, T, Q>> try_akima(
    std::span<T const> knots, std::span<glm::vec<L, T, Q> const> points,
    CurveError* error = nullptr) {
  return detail::curve_by_open_rule<L, T, Q>(
      "crspline::akima", knots, points,
      [](auto p, auto x, auto out) { detail::akima_tangents(p, x, out); }, error);
}

/// @brief `try_akima` that throws: Akima's curve through points at knots.
/// @throws InvalidCurveError (a std::invalid_argument) naming the rule, the index and the value
template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] HermiteCurve<L, T, Q> akima(std::span<T const> knots,
                                          std::span<glm::vec<L, T, Q> const> points) {
  return detail::curve_or_raise<HermiteCurve<L, T, Q>>(
      [&](CurveError* e) { return try_akima(knots, points, e); });
}

/// @brief `akima` from any contiguous ranges (`std::vector`, `std::array`, ...).
template <detail::contiguous_points K, detail::contiguous_points R>
[[nodiscard]] auto akima(K const& knots, R const& points) {
  return akima(detail::knots_span<R>(knots), detail::points_span(points));
}

/// @brief `try_akima` from any contiguous ranges.
template <detail::contiguous_points K, detail::contiguous_points R>
[[nodiscard]] auto try_akima(K const& knots, R const& points, CurveError* error = nullptr) {
  return try_akima(detail::knots_span<R>(knots), detail::points_span(points), error);
}

CRSPLINE_NAMESPACE_END
