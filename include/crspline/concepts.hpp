/// @file
/// @brief The concepts that constrain crspline's templates, written against GLM's interface.
#pragma once

#include <array>
#include <concepts>
#include <cstddef>
#include <span>

#include <glm/fwd.hpp>

#include "config.hpp"

CRSPLINE_NAMESPACE_BEGIN

/// @brief A scalar type crspline can interpolate with: `float`, `double` or `long double`.
///
/// Integer scalars are rejected because the Hermite basis and the knot
/// intervals need division and fractional parameters.
template <typename T>
concept scalar = std::floating_point<T>;

/// @brief A GLM vector dimension crspline supports: 1, 2, 3 or 4 (`glm::vec<L, T, Q>`).
template <glm::length_t L>
concept dimension = L >= 1 && L <= 4;

/// @brief A derivative order the evaluation functions accept: 0 (the position) to 3.
///
/// A cubic has no non-zero derivative past the third, so higher orders are
/// rejected at compile time instead of returning a silent zero.
template <int Order>
concept derivative_order = Order >= 0 && Order <= 3;

/// @brief A parametric curve crspline's free functions work on (`unit_tangent`,
/// `curvature`, `frenet_frame`, `rotation_minimizing_frames`, ...):
/// `HermiteSegment` (on its unit parameter), `CatmullRomCurve` and `Measured`.
///
/// It names its scalar and GLM vector types, its parameter range, and the
/// derivatives of orders 0 to 3 with respect to its parameter.
template <typename C>
concept curve = requires(C const& c, typename C::value_type x) {
  typename C::value_type;
  typename C::vec_type;
  requires scalar<typename C::value_type>;
  { c.t_min() } -> std::convertible_to<typename C::value_type>;
  { c.t_max() } -> std::convertible_to<typename C::value_type>;
  { c.template derivative<0>(x) } -> std::convertible_to<typename C::vec_type>;
  { c.template derivative<1>(x) } -> std::convertible_to<typename C::vec_type>;
  { c.template derivative<2>(x) } -> std::convertible_to<typename C::vec_type>;
  { c.template derivative<3>(x) } -> std::convertible_to<typename C::vec_type>;
};

/// @brief A curve made of cubic Hermite segments on knots, what `Measured`
/// builds its arc-length table and box tree over: every curve class of
/// crspline (`CatmullRomCurve` and the curve kinds that share its core).
///
/// Besides the `curve` requirements: `segment_count()`, `segment(i)` (a
/// segment on its unit parameter with `to_power()`), `knots()` (segment i
/// spans knots()[i] to knots()[i + 1]), `find_segment(x)` and `closed()`.
template <typename C>
concept piecewise_curve = curve<C> &&
    requires(C const& c, typename C::value_type x, std::size_t i) {
  { c.segment_count() } -> std::convertible_to<std::size_t>;
  { c.segment(i).to_power() } -> std::convertible_to<std::array<typename C::vec_type, 4>>;
  { c.knots() } -> std::convertible_to<std::span<typename C::value_type const>>;
  { c.find_segment(x) } -> std::convertible_to<std::size_t>;
  { c.closed() } -> std::convertible_to<bool>;
};

CRSPLINE_NAMESPACE_END
