/// @file
/// @brief `crspline::CatmullRomCurve`: an interpolating cubic curve through points.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <initializer_list>
#include <optional>
#include <ranges>
#include <span>
#include <type_traits>
#include <utility>
#include <vector>

#include "concepts.hpp"
#include "detail/catmull_rom.hpp"
#include "detail/piecewise_hermite.hpp"
#include "detail/validation.hpp"
#include "error.hpp"
#include "hermite_segment.hpp"
#include "options.hpp"

namespace crspline {

/// @brief A Catmull-Rom (cardinal) curve through a sequence of points.
///
/// Segment j is the cubic Hermite piece from point j to point j + 1 over the
/// knot interval [x(j), x(j+1)). Its tangents come from the neighbouring
/// points: 2 kappa (p(j+1) - p(j-1)) / (x(j+1) - x(j-1)) on given or uniform
/// knots, the slope of the parabola through p(j-1), p(j), p(j+1) (times
/// 2 kappa) on centripetal and chordal knots, and kappa (p1 - p0) / (x1 - x0)
/// at the ends of an open curve.
///
/// Everything is validated and computed once, at construction. Evaluation is
/// `noexcept`, allocation-free and safe to call from many threads on a const
/// curve. A moved-from curve may be assigned or destroyed; evaluating it
/// returns NaN.
///
/// @tparam L dimension of the GLM vectors (1 to 4)
/// @tparam T floating-point scalar type of points, knots and parameters
/// @tparam Q GLM qualifier (precision and alignment)
template <glm::length_t L, scalar T = float, glm::qualifier Q = glm::defaultp>
requires dimension<L>
class CatmullRomCurve {
 public:
  /// @brief The GLM vector type of the points.
  using vec_type = glm::vec<L, T, Q>;
  /// @brief The scalar type.
  using value_type = T;
  /// @brief The type `segment(i)` returns.
  using segment_type = HermiteSegment<L, T, Q>;
  /// @brief The options type.
  using options_type = CurveOptions<T>;

  /// @brief A curve through `points` with knots chosen by `options.alpha`.
  ///
  /// Knots are t0 = 0 and t(j+1) = t(j) + |p(j+1) - p(j)|^alpha (0, 1, 2, ...
  /// for the default alpha = 0). The points are copied.
  /// @pre at least 2 points (3 when closed), all finite; kappa finite;
  ///   alpha in [0, 1]; with alpha > 0, no two consecutive points coincide
  /// @throws InvalidCurveError (a std::invalid_argument) naming the rule and the index
  explicit CatmullRomCurve(std::span<vec_type const> points, options_type options = {})
      : options_(options) {
    if (auto error = build(points, options, core_)) {
      detail::raise(*error);
    }
  }

  /// @brief The same as the span constructor, from a braced list of points.
  CatmullRomCurve(std::initializer_list<vec_type> points, options_type options = {})
      : CatmullRomCurve(std::span<vec_type const>(points.begin(), points.size()), options) {}

  /// @brief A key-frame curve: point j is reached at parameter `knots[j]`.
  ///
  /// Derivatives are with respect to this parameter (units per second when
  /// the knots are times in seconds). A closed curve takes points.size() + 1
  /// knots: the last one is where the loop returns to the first point.
  /// @pre knots finite and strictly increasing, as many as points (+1 when
  ///   closed); options.alpha == 0; the point rules of the other constructor
  /// @throws InvalidCurveError (a std::invalid_argument) naming the rule and the index
  CatmullRomCurve(std::span<T const> knots, std::span<vec_type const> points,
                  options_type options = {})
      : options_(options) {
    if (auto error = build(knots, points, options, core_)) {
      detail::raise(*error);
    }
  }

  /// @brief The same as the key-frame span constructor, from braced lists.
  CatmullRomCurve(std::initializer_list<T> knots, std::initializer_list<vec_type> points,
                  options_type options = {})
      : CatmullRomCurve(std::span<T const>(knots.begin(), knots.size()),
                        std::span<vec_type const>(points.begin(), points.size()), options) {}

  /// @brief Non-throwing construction from points, for builds without exceptions.
  /// @param points the points, as for the throwing constructor
  /// @param options the options, as for the throwing constructor
  /// @param error if not null, receives the error when construction is refused
  /// @return the curve, or an empty optional on invalid input
  [[nodiscard]] static std::optional<CatmullRomCurve> try_create(std::span<vec_type const> points,
                                                                 options_type options = {},
                                                                 CurveError* error = nullptr) {
    CatmullRomCurve curve(options);
    if (auto e = build(points, options, curve.core_)) {
      if (error != nullptr) {
        *error = *e;
      }
      return std::nullopt;
    }
    return curve;
  }

  /// @brief Non-throwing construction of a key-frame curve.
  /// @param knots the key-frame parameters, as for the throwing constructor
  /// @param points the points, as for the throwing constructor
  /// @param options the options (alpha must be 0)
  /// @param error if not null, receives the error when construction is refused
  /// @return the curve, or an empty optional on invalid input
  [[nodiscard]] static std::optional<CatmullRomCurve> try_create(std::span<T const> knots,
                                                                 std::span<vec_type const> points,
                                                                 options_type options = {},
                                                                 CurveError* error = nullptr) {
    CatmullRomCurve curve(options);
    if (auto e = build(knots, points, options, curve.core_)) {
      if (error != nullptr) {
        *error = *e;
      }
      return std::nullopt;
    }
    return curve;
  }

  /// @brief The first knot: where the curve starts (0 for the points-only constructor).
  [[nodiscard]] T t_min() const noexcept { return core_.t_min(); }

  /// @brief The last knot: where the curve ends (for a loop, where it is back at point 0).
  [[nodiscard]] T t_max() const noexcept { return core_.t_max(); }

  /// @brief Number of segments: points - 1 for an open curve, points for a loop.
  [[nodiscard]] std::size_t segment_count() const noexcept { return core_.segment_count(); }

  /// @brief The knots, one per point, plus the closing knot of a loop.
  [[nodiscard]] std::span<T const> knots() const noexcept { return core_.knots; }

  /// @brief The points, as given.
  [[nodiscard]] std::span<vec_type const> points() const noexcept { return core_.points; }

  /// @brief The derivative with respect to the curve parameter at each point.
  [[nodiscard]] std::span<vec_type const> tangents() const noexcept { return core_.tangents; }

  /// @brief The options the curve was built with.
  [[nodiscard]] options_type const& options() const noexcept { return options_; }

  /// @brief True for a loop.
  [[nodiscard]] bool closed() const noexcept { return options_.closed; }

  /// @brief Segment i on the unit parameter: its tangents are the curve-parameter
  /// derivatives times the knot interval.
  /// @pre i < segment_count(); a larger i gives the last segment (never out of bounds)
  [[nodiscard]] segment_type segment(std::size_t i) const noexcept {
    if (core_.knots.empty()) {
      vec_type const nan(core_.quiet_nan());
      return segment_type{nan, nan, nan, nan};
    }
    std::array<vec_type, 4> const c = core_.controls(i);
    return segment_type{c[0], c[1], c[2], c[3]};
  }

  /// @brief The whole path as cubic Beziers, one per segment, each the four
  /// control points of `HermiteSegment::to_bezier` (exact, not a fit).
  [[nodiscard]] std::vector<std::array<vec_type, 4>> to_beziers() const {
    std::vector<std::array<vec_type, 4>> out;
    out.reserve(segment_count());
    for (std::size_t j = 0; j < segment_count(); ++j) {
      out.push_back(segment(j).to_bezier());
    }
    return out;
  }

  /// @brief The segment that parameter x falls in, after clamping (open) or
  /// wrapping (closed) it into [t_min(), t_max()].
  ///
  /// Segment j covers [x(j), x(j+1)); t_max() belongs to the last segment; NaN
  /// gives segment 0. Expected O(1): a bucket grid over the knots, with a
  /// binary search inside a bucket only where knots cluster.
  [[nodiscard]] std::size_t find_segment(T x) const noexcept {
    return core_.knots.empty() ? 0 : core_.locate(x).index;
  }

  /// @brief The position at curve parameter x.
  ///
  /// An open curve clamps x to [t_min(), t_max()]; a loop wraps x with the
  /// period t_max() - t_min(). NaN in gives NaN out.
  [[nodiscard]] vec_type position(T x) const noexcept { return core_.template derivative<0>(x); }

  /// @brief The derivative d^Order c / dx^Order with respect to the curve parameter.
  ///
  /// The segment's unit-parameter derivative divided by h^Order, h the knot
  /// interval (the seed's chain rule). Past the ends of an open curve the
  /// parameter is clamped, so derivatives there are those at the end. NaN in
  /// gives NaN out, for every order.
  /// @tparam Order 0 (the position), 1, 2 or 3; other orders do not compile
  template <int Order = 1>
  requires derivative_order<Order>
  [[nodiscard]] vec_type derivative(T x) const noexcept {
    return core_.template derivative<Order>(x);
  }

  /// @brief The position and the derivatives of orders 1 to 3 at x, from one
  /// segment lookup: the same values as `derivative<0..3>(x)`.
  [[nodiscard]] std::array<vec_type, 4> derivatives(T x) const noexcept {
    return core_.derivatives(x);
  }

  /// @brief Writes out.size() values at parameters evenly spaced from t_min() to
  /// t_max(), both ends included (one value: at t_min()).
  ///
  /// The same values as `derivative<Order>` at those parameters, computed
  /// segment by segment without a lookup per sample. Allocation-free.
  /// @tparam Order 0 for positions (the default), 1 to 3 for derivatives
  template <int Order = 0>
  requires derivative_order<Order>
  void sample(std::span<vec_type> out) const noexcept { core_.template sample<Order>(out); }

  /// @brief Writes the value at each parameter of xs into out.
  ///
  /// Any order is correct; sorted parameters are fastest, because a cursor
  /// stays on the current segment. Parameters are clamped or wrapped as in
  /// `position`. Allocation-free.
  /// @tparam Order 0 for positions (the default), 1 to 3 for derivatives
  /// @throws std::invalid_argument if xs and out differ in size, before writing anything
  template <int Order = 0>
  requires derivative_order<Order>
  void evaluate(std::span<T const> xs, std::span<vec_type> out) const {
    if (xs.size() != out.size()) {
      detail::raise_size_mismatch("CatmullRomCurve::evaluate", xs.size(), out.size());
    }
    core_.template evaluate<Order>(xs, out);
  }

 private:
  using core_type = detail::PiecewiseHermite<L, T, Q>;

  // Only try_create uses this: options set, the core filled by build().
  explicit CatmullRomCurve(options_type const& options) : options_(options) {}

  // The points-only construction: checks, then knots from the points, then
  // tangents. Built into a local, so a refusal leaves nothing behind.
  [[nodiscard]] static std::optional<CurveError> build(std::span<vec_type const> points,
                                                       options_type const& options,
                                                       core_type& out) {
    if (auto e = detail::check_options(options, false)) {
      return e;
    }
    if (auto e = detail::check_points(points, options.closed)) {
      return e;
    }
    core_type core;
    core.allocate(points.size(), options.closed ? points.size() : points.size() - 1);
    if (auto e = detail::make_knots(points, options, core.knots)) {
      return e;
    }
    return finish(points, options, core, out);
  }

  // The key-frame construction: the caller's knots, checked, then tangents.
  [[nodiscard]] static std::optional<CurveError> build(std::span<T const> knots,
                                                       std::span<vec_type const> points,
                                                       options_type const& options,
                                                       core_type& out) {
    if (auto e = detail::check_options(options, true)) {
      return e;
    }
    if (auto e = detail::check_points(points, options.closed)) {
      return e;
    }
    if (auto e = detail::check_knots(knots, points.size(), options.closed)) {
      return e;
    }
    core_type core;
    core.allocate(points.size(), knots.size() - 1);
    std::copy(knots.begin(), knots.end(), core.knots.begin());
    return finish(points, options, core, out);
  }

  [[nodiscard]] static std::optional<CurveError> finish(std::span<vec_type const> points,
                                                        options_type const& options,
                                                        core_type& core, core_type& out) {
    std::copy(points.begin(), points.end(), core.points.begin());
    core.closed = options.closed;
    detail::catmull_rom_tangents(points, std::span<T const>(core.knots), options, core.tangents);
    if (auto e = core.finish()) {
      return e;
    }
    out = std::move(core);
    return std::nullopt;
  }

  core_type core_;
  options_type options_;
};

/// @brief Deduces the curve type from a contiguous range of GLM vectors:
/// `CatmullRomCurve curve(std::vector<glm::vec3>{...})`.
template <std::ranges::contiguous_range R>
CatmullRomCurve(R&&) -> CatmullRomCurve<detail::range_vec_traits<R>::length,
                                        typename detail::range_vec_traits<R>::value_type,
                                        detail::range_vec_traits<R>::qualifier>;

/// @brief Deduces the curve type from points and options.
template <std::ranges::contiguous_range R, typename T>
CatmullRomCurve(R&&, CurveOptions<T>)
    -> CatmullRomCurve<detail::range_vec_traits<R>::length,
                       typename detail::range_vec_traits<R>::value_type,
                       detail::range_vec_traits<R>::qualifier>;

/// @brief Deduces the curve type from key-frame knots and points.
template <std::ranges::contiguous_range K, std::ranges::contiguous_range R>
CatmullRomCurve(K&&, R&&) -> CatmullRomCurve<detail::range_vec_traits<R>::length,
                                             typename detail::range_vec_traits<R>::value_type,
                                             detail::range_vec_traits<R>::qualifier>;

/// @brief Deduces the curve type from key-frame knots, points and options.
template <std::ranges::contiguous_range K, std::ranges::contiguous_range R, typename T>
CatmullRomCurve(K&&, R&&, CurveOptions<T>)
    -> CatmullRomCurve<detail::range_vec_traits<R>::length,
                       typename detail::range_vec_traits<R>::value_type,
                       detail::range_vec_traits<R>::qualifier>;

}  // namespace crspline
