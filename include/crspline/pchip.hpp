/// @file
/// @brief `crspline::pchip`: a monotone, non-overshooting C1 curve through key values
/// (scipy's `PchipInterpolator`, MATLAB's `pchip`).
#pragma once

#include <cstddef>
#include <optional>
#include <span>

#include "concepts.hpp"
#include "config.hpp"
#include "detail/glm_vectors.hpp"
#include "detail/pchip.hpp"
#include "error.hpp"
#include "hermite_curve.hpp"

CRSPLINE_NAMESPACE_BEGIN

/// @brief The piecewise cubic Hermite interpolating polynomial (Fritsch-Carlson
/// tangents, as scipy's `PchipInterpolator`), component by component.
///
/// Where the data rise (or fall) the curve rises (or falls) too, and between
/// two keys it stays within their values: no overshoot, a flat hold stays
/// flat. The tangent is 0 at a key where the neighbouring slopes differ in
/// sign or either is 0, otherwise their weighted harmonic mean; the ends use
/// the three-point formula, limited so that it keeps the sign of the end
/// slope. Two points give the straight line. C1, not C2.
/// @param knots strictly increasing and finite, one per point
/// @param points at least 2, all finite
/// @param error if not null, receives the error when construction is refused
/// @return the curve, or an empty optional on invalid input
template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] std::optional<HermiteCurve<L, T, Q>> try_pchip(
    std::span<T const> knots, std::span<glm::vec<L, T, Q> const> points,
    CurveError* error = nullptr) {
  return detail::curve_by_open_rule<L, T, Q>(
      "crspline::pchip", knots, points,
      [](auto p, auto x, auto out, std::size_t first, std::size_t last) {
        detail::pchip_tangents(p, x, out, first, last);
      },
      error);
}

/// @brief `try_pchip` that throws: the PCHIP curve through points at knots.
/// @throws InvalidCurveError (a std::invalid_argument) naming the rule, the index and the value
template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] HermiteCurve<L, T, Q> pchip(std::span<T const> knots,
                                          std::span<glm::vec<L, T, Q> const> points) {
  return detail::curve_or_raise<HermiteCurve<L, T, Q>>(
      [&](CurveError* e) { return try_pchip(knots, points, e); });
}

/// @brief `pchip` from any contiguous ranges (`std::vector`, `std::array`, ...).
template <detail::contiguous_points K, detail::contiguous_points R>
[[nodiscard]] auto pchip(K const& knots, R const& points) {
  return pchip(detail::knots_span<R>(knots), detail::points_span(points));
}

/// @brief `try_pchip` from any contiguous ranges.
template <detail::contiguous_points K, detail::contiguous_points R>
[[nodiscard]] auto try_pchip(K const& knots, R const& points, CurveError* error = nullptr) {
  return try_pchip(detail::knots_span<R>(knots), detail::points_span(points), error);
}

CRSPLINE_NAMESPACE_END
