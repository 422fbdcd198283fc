/// @file
/// @brief `crspline::kochanek_bartels`: key-frame curves with tension, continuity and
/// bias per key (Kochanek and Bartels 1984; TCB splines in 3ds Max and LightWave).
#pragma once

#include <optional>
#include <span>

#include "concepts.hpp"
#include "config.hpp"
#include "detail/glm_vectors.hpp"
#include "detail/hermite_build.hpp"
#include "detail/kochanek_bartels.hpp"
#include "detail/piecewise_hermite.hpp"
#include "error.hpp"
#include "hermite_curve.hpp"
#include "options.hpp"

CRSPLINE_NAMESPACE_BEGIN

/// @brief The Kochanek-Bartels curve through points at knots, shaped by one
/// `Tcb` per key.
///
/// At interior key i, with chords d- = p(i) - p(i-1), d+ = p(i+1) - p(i) and
/// knot intervals h-, h+, the tangent leaving the key is
/// 2 [(1-t)(1+b)(1+c)/2 d- + (1-t)(1-b)(1-c)/2 d+] / (h- + h+) and the one
/// arriving 2 [(1-t)(1+b)(1-c)/2 d- + (1-t)(1-b)(1+c)/2 d+] / (h- + h+):
/// Kochanek and Bartels' rule with their adjustment for unevenly spaced
/// keys, as derivatives with respect to the parameter. All zero gives the
/// key-frame `CatmullRomCurve`'s tangents. The ends of an open curve take
/// (1 - t) times the Catmull-Rom end rule p'(0) = (p1 - p0) / (2 (x1 - x0)).
/// A loop (`closed`) uses
/// cyclic neighbours and takes points.size() + 1 knots.
/// @param knots strictly increasing and finite, one per point (one more when closed)
/// @param points at least 2 (3 when closed), all finite
/// @param params one per point, each tension, continuity and bias in [-1, 1]
/// @param closed true for a loop
/// @param error if not null, receives the error when construction is refused
/// @return the curve (with broken tangents), or an empty optional on invalid input
template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] std::optional<HermiteCurve<L, T, Q>> try_kochanek_bartels(
    std::span<T const> knots, std::span<glm::vec<L, T, Q> const> points,
    std::span<Tcb<T> const> params, bool closed = false, CurveError* error = nullptr) {
  return detail::curve_by_rule<L, T, Q>(
      "crspline::kochanek_bartels", error, [&](detail::PiecewiseHermite<L, T, Q>& out) {
        auto const rule = [&](detail::TangentSlots<L, T, Q> const& slots) {
          if (auto e = detail::check_tcb(params, points.size())) {
            return e;
          }
          detail::kochanek_bartels_tangents(slots.points, slots.knots, params, closed,
                                            slots.in_tangents, slots.tangents);
          return std::optional<CurveError>();
        };
        return detail::build_piecewise(
            points, closed, true, detail::given_knots(knots, points.size(), closed), rule, out);
      });
}

/// @brief `try_kochanek_bartels` that throws.
/// @throws InvalidCurveError (a std::invalid_argument) naming the rule, the index and the value
template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] HermiteCurve<L, T, Q> kochanek_bartels(std::span<T const> knots,
                                                     std::span<glm::vec<L, T, Q> const> points,
                                                     std::span<Tcb<T> const> params,
                                                     bool closed = false) {
  return detail::curve_or_raise<HermiteCurve<L, T, Q>>(
      [&](CurveError* e) { return try_kochanek_bartels(knots, points, params, closed, e); });
}

/// @brief `kochanek_bartels` from any contiguous ranges (`std::vector`, `std::array`, ...).
template <detail::contiguous_points K, detail::contiguous_points R, detail::contiguous_points P>
[[nodiscard]] auto kochanek_bartels(K const& knots, R const& points, P const& params,
                                    bool closed = false) {
  using T = typename detail::range_vec_traits<R>::value_type;
  return kochanek_bartels(detail::knots_span<R>(knots), detail::points_span(points),
                          std::span<Tcb<T> const>(std::data(params), std::size(params)), closed);
}

/// @brief `try_kochanek_bartels` from any contiguous ranges.
template <detail::contiguous_points K, detail::contiguous_points R, detail::contiguous_points P>
[[nodiscard]] auto try_kochanek_bartels(K const& knots, R const& points, P const& params,
                                        bool closed = false, CurveError* error = nullptr) {
  using T = typename detail::range_vec_traits<R>::value_type;
  return try_kochanek_bartels(detail::knots_span<R>(knots), detail::points_span(points),
                              std::span<Tcb<T> const>(std::data(params), std::size(params)), closed,
                              error);
}

CRSPLINE_NAMESPACE_END
