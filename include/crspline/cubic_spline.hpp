/// @file
/// @brief `crspline::cubic_spline`: the C2 interpolating cubic spline (scipy's
/// `CubicSpline`), with natural, not-a-knot, clamped, periodic or given end derivatives.
#pragma once

#include <optional>
#include <span>

#include "concepts.hpp"
#include "config.hpp"
#include "detail/cubic_spline.hpp"
#include "detail/glm_vectors.hpp"
#include "detail/hermite_build.hpp"
#include "detail/piecewise_hermite.hpp"
#include "detail/validation.hpp"
#include "error.hpp"
#include "hermite_curve.hpp"
#include "options.hpp"

CRSPLINE_NAMESPACE_BEGIN

namespace detail {

template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] std::optional<HermiteCurve<L, T, Q>> try_spline(
    std::span<T const> knots, std::span<glm::vec<L, T, Q> const> points, bool periodic,
    SplineEndCondition<L, T, Q> const& start, SplineEndCondition<L, T, Q> const& end,
    CurveError* error) {
  return curve_by_rule<L, T, Q>(
      "crspline::cubic_spline", error, [&](PiecewiseHermite<L, T, Q>& out) {
        for (int side = 0; side < 2; ++side) {
          glm::vec<L, T, Q> const& d = (side == 0 ? start : end).derivative;
          glm::length_t const c = first_non_finite(d);
          if (c != L) {
            return std::optional<CurveError>(
                CurveError{ErrorCode::end_derivative_not_finite, static_cast<std::size_t>(side),
                           static_cast<std::size_t>(c), static_cast<double>(d[c])});
          }
        }
        auto const rule = [&](TangentSlots<L, T, Q> const& slots) -> std::optional<CurveError> {
          if (periodic) {
            periodic_spline_tangents(slots.points, slots.knots, slots.tangents);
          } else {
            open_spline_tangents(slots.points, slots.knots, start, end, slots.tangents);
          }
          return std::nullopt;
        };
        return build_piecewise(points, periodic, false, given_knots(knots, points.size(), periodic),
                               rule, out);
      });
}

}  // namespace detail

/// @brief The C2 cubic spline through points at knots, with the end condition
/// `end` at both ends: the values of scipy's `CubicSpline` with the same `bc_type`.
///
/// Positions, first and second derivatives are continuous at every knot (and
/// across the seam of a periodic spline). `SplineEnd::natural` makes the
/// second derivative zero at the ends, `clamped` the first, `not_a_knot` the
/// third derivative continuous at the second and last-but-one knots (two
/// points: the straight line; three: the parabola through them), and
/// `periodic` closes the curve: knots then has points.size() + 1 entries, the
/// last where the curve is back at points[0]. O(n): one tridiagonal solve
/// (cyclic for periodic), allocating only at construction.
/// @param knots strictly increasing and finite: one per point (one more for periodic)
/// @param points at least 2 (3 for periodic), all finite
/// @param end the end condition at both ends
/// @param error if not null, receives the error when construction is refused
/// @return the curve, or an empty optional on invalid input
template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] std::optional<HermiteCurve<L, T, Q>> try_cubic_spline(
    std::span<T const> knots, std::span<glm::vec<L, T, Q> const> points, SplineEnd end,
    CurveError* error = nullptr) {
  using condition = detail::SplineEndCondition<L, T, Q>;
  condition side{detail::EndRule::derivative, glm::vec<L, T, Q>(T(0))};
  if (end == SplineEnd::natural) {
    side.rule = detail::EndRule::natural;
  } else if (end == SplineEnd::not_a_knot) {
    side.rule = detail::EndRule::not_a_knot;
  }
  return detail::try_spline(knots, points, end == SplineEnd::periodic, side, side, error);
}

/// @brief The C2 cubic spline whose first derivatives at the two ends are given
/// (scipy's `bc_type=((1, start_derivative), (1, end_derivative))`).
/// @param knots strictly increasing and finite, one per point
/// @param points at least 2, all finite
/// @param start_derivative the derivative with respect to the parameter at knots.front()
/// @param end_derivative the derivative with respect to the parameter at knots.back()
/// @param error if not null, receives the error when construction is refused
/// @return the curve, or an empty optional on invalid input
template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] std::optional<HermiteCurve<L, T, Q>> try_cubic_spline(
    std::span<T const> knots, std::span<glm::vec<L, T, Q> const> points,
    glm::vec<L, T, Q> const& start_derivative, glm::vec<L, T, Q> const& end_derivative,
    CurveError* error = nullptr) {
  using condition = detail::SplineEndCondition<L, T, Q>;
  return detail::try_spline(knots, points, false,
                            condition{detail::EndRule::derivative, start_derivative},
                            condition{detail::EndRule::derivative, end_derivative}, error);
}

/// @brief `try_cubic_spline` that throws.
/// @throws InvalidCurveError (a std::invalid_argument) naming the rule, the index and the value
template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] HermiteCurve<L, T, Q> cubic_spline(std::span<T const> knots,
                                                 std::span<glm::vec<L, T, Q> const> points,
                                                 SplineEnd end = SplineEnd::not_a_knot) {
  return detail::curve_or_raise<HermiteCurve<L, T, Q>>(
      [&](CurveError* e) { return try_cubic_spline(knots, points, end, e); });
}

/// @brief `try_cubic_spline` with given end derivatives, that throws.
/// @throws InvalidCurveError (a std::invalid_argument) naming the rule, the index and the value
template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] HermiteCurve<L, T, Q> cubic_spline(std::span<T const> knots,
                                                 std::span<glm::vec<L, T, Q> const> points,
                                                 glm::vec<L, T, Q> const& start_derivative,
                                                 glm::vec<L, T, Q> const& end_derivative) {
  return detail::curve_or_raise<HermiteCurve<L, T, Q>>([&](CurveError* e) {
    return try_cubic_spline(knots, points, start_derivative, end_derivative, e);
  });
}

/// @brief `cubic_spline` from any contiguous ranges (`std::vector`, `std::array`, ...).
template <detail::contiguous_points K, detail::contiguous_points R>
[[nodiscard]] auto cubic_spline(K const& knots, R const& points,
                                SplineEnd end = SplineEnd::not_a_knot) {
  return cubic_spline(detail::knots_span<R>(knots), detail::points_span(points), end);
}

/// @brief `cubic_spline` with given end derivatives from any contiguous ranges.
template <detail::contiguous_points K, detail::contiguous_points R>
[[nodiscard]] auto cubic_spline(K const& knots, R const& points,
                                detail::range_vec_t<R> const& start_derivative,
                                detail::range_vec_t<R> const& end_derivative) {
  return cubic_spline(detail::knots_span<R>(knots), detail::points_span(points), start_derivative,
                      end_derivative);
}

/// @brief `try_cubic_spline` from any contiguous ranges.
template <detail::contiguous_points K, detail::contiguous_points R>
[[nodiscard]] auto try_cubic_spline(K const& knots, R const& points, SplineEnd end,
                                    CurveError* error = nullptr) {
  return try_cubic_spline(detail::knots_span<R>(knots), detail::points_span(points), end, error);
}

CRSPLINE_NAMESPACE_END
