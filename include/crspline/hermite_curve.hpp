/// @file
/// @brief `crspline::HermiteCurve`: a piecewise cubic Hermite curve with the caller's
/// tangents, broken (in and out) or not, and glTF CUBICSPLINE samplers.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <optional>
#include <span>
#include <type_traits>
#include <utility>
#include <vector>

#include "concepts.hpp"
#include "config.hpp"
#include "cursor.hpp"
#include "detail/algorithm.hpp"
#include "detail/batch_evaluate.hpp"
#include "detail/flatten.hpp"
#include "detail/glm_vectors.hpp"
#include "detail/hermite_build.hpp"
#include "detail/hermite_evaluate.hpp"
#include "detail/memory.hpp"
#include "detail/piecewise_hermite.hpp"
#include "detail/validation.hpp"
#include "error.hpp"
#include "hermite_segment.hpp"
#include "options.hpp"

CRSPLINE_NAMESPACE_BEGIN

/// @brief A piecewise cubic Hermite curve on strictly increasing knots: the
/// evaluation core every crspline curve kind shares.
///
/// Segment j is the cubic Hermite piece from point j to point j + 1 over
/// [knots[j], knots[j + 1]), leaving point j with derivative
/// `out_tangents()[j]` and arriving at point j + 1 with `in_tangents()[j + 1]`,
/// both with respect to the curve parameter (on the segment's unit parameter
/// they are scaled by the knot interval, by the chain rule). The curve
/// kinds differ only in how they choose the tangents: `CatmullRomCurve` is a
/// `HermiteCurve` whose tangents come from the neighbouring points, and
/// `cubic_spline`, `pchip`, `akima` and `kochanek_bartels` return one.
///
/// A loop (`closed()`) takes points.size() + 1 knots: the last one is where
/// the curve is back at point 0, and the closing segment runs from the last
/// point to point 0. At a knot, derivatives are those of the segment that
/// starts there (at the last knot, of the last segment).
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
class HermiteCurve {
 public:
  /// @brief The GLM vector type of the points.
  using vec_type = glm::vec<L, T, Q>;
  /// @brief The scalar type.
  using value_type = T;
  /// @brief The type `segment(i)` returns.
  using segment_type = HermiteSegment<L, T, Q>;
  /// @brief The evaluation data a tangent rule builds (crspline's own rules
  /// hand it to the adopting constructor).
  using core_type = detail::PiecewiseHermite<L, T, Q>;

  /// @brief A C1 curve: one derivative with respect to the parameter per key.
  /// @pre knots finite and strictly increasing, as many as points (one more
  ///   for a loop); at least 2 points (3 for a loop), all finite; one finite
  ///   tangent per point
  /// @throws InvalidCurveError (a std::invalid_argument) naming the rule and the index
  HermiteCurve(std::span<T const> knots, std::span<vec_type const> points,
               std::span<vec_type const> tangents)
      : core_(build_or_raise(knots, points, tangents, tangents)) {}

  /// @brief A curve with broken tangents: segment j leaves point j with
  /// `out_tangents[j]` and arrives at point j + 1 with `in_tangents[j + 1]`.
  ///
  /// Both are derivatives with respect to the parameter. `in_tangents[0]` of
  /// an open curve and `out_tangents[last]` are stored but not used.
  /// @pre as for the C1 constructor, with one finite in- and out-tangent per point
  /// @throws InvalidCurveError (a std::invalid_argument) naming the rule and the index
  HermiteCurve(std::span<T const> knots, std::span<vec_type const> points,
               std::span<vec_type const> in_tangents, std::span<vec_type const> out_tangents)
      : core_(build_or_raise(knots, points, in_tangents, out_tangents)) {}

  /// @brief A curve with one interpolation mode per key: key j's mode shapes
  /// the segment from key j to key j + 1 (see `Interpolation`).
  ///
  /// A `cubic` segment is the Hermite segment of `out_tangents[j]` and
  /// `in_tangents[j + 1]`; a `linear` one joins the keys at constant slope
  /// and a `constant` one holds key j until knot j + 1, where the curve jumps
  /// to key j + 1 (right-continuous). The tangents of a segment that is not
  /// cubic are not used: `out_tangents()` and `in_tangents()` report the
  /// segment's own (the slope, or zero). The last key's mode of an open curve
  /// is checked but shapes nothing. At t_max() the curve is at the last key.
  /// @pre as for the broken-tangent constructor, with one valid mode per key
  /// @throws InvalidCurveError (a std::invalid_argument) naming the rule and the index
  HermiteCurve(std::span<T const> knots, std::span<vec_type const> points,
               std::span<vec_type const> in_tangents, std::span<vec_type const> out_tangents,
               std::span<Interpolation const> modes)
      : core_(build_moded_or_raise(knots, points, in_tangents, out_tangents, modes)) {}

  /// @brief Non-throwing construction of a curve with one interpolation mode per key.
  /// @param knots the knots, as for the throwing constructor
  /// @param points the points, as for the throwing constructor
  /// @param in_tangents the derivatives arriving at each point
  /// @param out_tangents the derivatives leaving each point
  /// @param modes one `Interpolation` per key
  /// @param error if not null, receives the error when construction is refused
  /// @return the curve, or an empty optional on invalid input
  [[nodiscard]] static std::optional<HermiteCurve> try_create(
      std::span<T const> knots, std::span<vec_type const> points,
      std::span<vec_type const> in_tangents, std::span<vec_type const> out_tangents,
      std::span<Interpolation const> modes, CurveError* error = nullptr) {
    core_type core;
    if (auto e =
            detail::from_source(build_moded(knots, points, in_tangents, out_tangents, modes, core),
                                "crspline::HermiteCurve")) {
      if (error != nullptr) {
        *error = *e;
      }
      return std::nullopt;
    }
    return HermiteCurve(std::move(core));
  }

  /// @brief Adopts the evaluation data a tangent rule built (`cubic_spline`,
  /// `pchip`, ...): not needed in user code. An empty core gives a curve that
  /// evaluates to NaN, like a moved-from one.
  explicit HermiteCurve(core_type&& core) noexcept : core_(std::move(core)) {}

  /// @brief Non-throwing construction of a C1 curve.
  /// @param knots the knots, as for the throwing constructor
  /// @param points the points, as for the throwing constructor
  /// @param tangents the tangents, as for the throwing constructor
  /// @param error if not null, receives the error when construction is refused
  /// @return the curve, or an empty optional on invalid input
  [[nodiscard]] static std::optional<HermiteCurve> try_create(std::span<T const> knots,
                                                              std::span<vec_type const> points,
                                                              std::span<vec_type const> tangents,
                                                              CurveError* error = nullptr) {
    return try_create(knots, points, tangents, tangents, error);
  }

  /// @brief Non-throwing construction of a curve with broken tangents.
  /// @param knots the knots, as for the throwing constructor
  /// @param points the points, as for the throwing constructor
  /// @param in_tangents the derivatives arriving at each point
  /// @param out_tangents the derivatives leaving each point
  /// @param error if not null, receives the error when construction is refused
  /// @return the curve, or an empty optional on invalid input
  [[nodiscard]] static std::optional<HermiteCurve> try_create(
      std::span<T const> knots, std::span<vec_type const> points,
      std::span<vec_type const> in_tangents, std::span<vec_type const> out_tangents,
      CurveError* error = nullptr) {
    core_type core;
    if (auto e = build(knots, points, in_tangents, out_tangents, core)) {
      if (error != nullptr) {
        *error = *e;
      }
      return std::nullopt;
    }
    return HermiteCurve(std::move(core));
  }

  /// @brief A glTF 2.0 CUBICSPLINE sampler: `values` holds three elements per
  /// key, in-tangent, value, out-tangent, as the glTF output accessor stores them.
  ///
  /// The curve equals the specification's interpolation: between keys k and
  /// k + 1, with td = times[k + 1] - times[k], the Hermite segment from
  /// value k with tangent td * out-tangent k to value k + 1 with tangent
  /// td * in-tangent k + 1. Outside [times.front(), times.back()] it holds the
  /// end values (glTF leaves that to the engine; clamping is the common choice).
  /// One key is a constant (see the three-argument form).
  /// @pre at least 1 key; times finite and strictly increasing; values.size()
  ///   == 3 * times.size(), all finite
  /// @throws InvalidCurveError (a std::invalid_argument) naming the rule and the index
  [[nodiscard]] static HermiteCurve from_gltf(std::span<T const> times,
                                              std::span<vec_type const> values) {
    return from_gltf(times, values, Interpolation::cubic);
  }

  /// @brief A glTF 2.0 sampler of any interpolation: `constant` for STEP,
  /// `linear` for LINEAR (one value per key), `cubic` for CUBICSPLINE (three
  /// per key: in-tangent, value, out-tangent), read in place from the accessors.
  ///
  /// STEP holds key k over [times[k], times[k + 1]); LINEAR is (1 - u) v_k +
  /// u v_(k+1); CUBICSPLINE as the two-argument form. Outside the key range
  /// the end values hold. A single key (a static channel) gives a curve that
  /// is that value everywhere, on the knots times[0] and times[0] + 1 (a
  /// curve needs a segment: t_max() is one past the key).
  /// @pre at least 1 key; times finite and strictly increasing; the values
  ///   the mode needs per key, all finite
  /// @throws InvalidCurveError (a std::invalid_argument) naming the rule and the index
  [[nodiscard]] static HermiteCurve from_gltf(std::span<T const> times,
                                              std::span<vec_type const> values,
                                              Interpolation mode) {
    CurveError error;
    std::optional<HermiteCurve> curve = try_from_gltf(times, values, mode, &error);
    if (!curve) {
      detail::raise(error);
    }
    return std::move(*curve);
  }

  /// @brief Non-throwing CUBICSPLINE `from_gltf`.
  /// @param times the sampler's input accessor (key times)
  /// @param values the sampler's output accessor: in-tangent, value, out-tangent per key
  /// @param error if not null, receives the error when construction is refused
  /// @return the curve, or an empty optional on invalid input
  [[nodiscard]] static std::optional<HermiteCurve> try_from_gltf(std::span<T const> times,
                                                                 std::span<vec_type const> values,
                                                                 CurveError* error = nullptr) {
    return try_from_gltf(times, values, Interpolation::cubic, error);
  }

  /// @brief Non-throwing `from_gltf` of any interpolation.
  /// @param times the sampler's input accessor (key times)
  /// @param values the sampler's output accessor
  /// @param mode `constant` (STEP), `linear` (LINEAR) or `cubic` (CUBICSPLINE)
  /// @param error if not null, receives the error when construction is refused
  /// @return the curve, or an empty optional on invalid input
  [[nodiscard]] static std::optional<HermiteCurve> try_from_gltf(std::span<T const> times,
                                                                 std::span<vec_type const> values,
                                                                 Interpolation mode,
                                                                 CurveError* error = nullptr) {
    core_type core;
    if (auto e =
            detail::from_source(build_gltf(times, values, mode, core), "crspline::from_gltf")) {
      if (error != nullptr) {
        *error = *e;
      }
      return std::nullopt;
    }
    return HermiteCurve(std::move(core));
  }

  /// @brief The first knot: where the curve starts.
  [[nodiscard]] T t_min() const noexcept { return core_.t_min(); }

  /// @brief The last knot: where the curve ends (for a loop, where it is back at point 0).
  [[nodiscard]] T t_max() const noexcept { return core_.t_max(); }

  /// @brief Number of segments: points - 1 for an open curve, points for a loop.
  [[nodiscard]] std::size_t segment_count() const noexcept { return core_.segment_count(); }

  /// @brief The knots, one per point, plus the closing knot of a loop.
  [[nodiscard]] std::span<T const> knots() const noexcept { return core_.knots(); }

  /// @brief The points, as given.
  [[nodiscard]] std::span<vec_type const> points() const noexcept { return core_.points(); }

  /// @brief The derivative with respect to the curve parameter leaving each
  /// point: the one tangent per point of a C1 curve, `out_tangents()` of a broken one.
  [[nodiscard]] std::span<vec_type const> tangents() const noexcept { return core_.tangents(); }

  /// @brief The derivative leaving each point (the same as `tangents()`).
  [[nodiscard]] std::span<vec_type const> out_tangents() const noexcept { return core_.tangents(); }

  /// @brief The derivative arriving at each point: `tangents()` itself unless
  /// the curve has broken tangents.
  [[nodiscard]] std::span<vec_type const> in_tangents() const noexcept {
    return core_.in_tangents();
  }

  /// @brief True for a loop.
  [[nodiscard]] bool closed() const noexcept { return core_.closed(); }

  /// @brief How segment j is interpolated: `Interpolation::cubic` unless the
  /// curve was built with per-key modes.
  /// @pre j < segment_count(); a larger j gives the last segment's mode
  [[nodiscard]] Interpolation interpolation(std::size_t j) const noexcept {
    std::span<Interpolation const> const modes = core_.modes();
    return modes.empty() ? Interpolation::cubic : modes[detail::smaller(j, modes.size() - 1)];
  }

  /// @brief What the curve does before t_min() (`Extrapolation::clamp` unless set).
  [[nodiscard]] Extrapolation before() const noexcept { return core_.before(); }

  /// @brief What the curve does after t_max() (`Extrapolation::clamp` unless set).
  [[nodiscard]] Extrapolation after() const noexcept { return core_.after(); }

  /// @brief Chooses what an open curve does outside [t_min(), t_max()]: see
  /// `Extrapolation` for the definitions. Nothing is recomputed.
  /// @pre the curve is open, or both modes are `Extrapolation::clamp` (a loop wraps)
  /// @throws InvalidCurveError (`extrapolation_on_loop`), leaving the curve unchanged
  void set_extrapolation(Extrapolation before, Extrapolation after) {
    if (auto e = detail::check_extrapolation(before, after, core_.closed())) {
      detail::raise(*e);
    }
    core_.set_extrapolation(before, after);
  }

  /// @brief Segment i on the unit parameter: its tangents are the curve-parameter
  /// derivatives times the knot interval.
  /// @pre i < segment_count(); a larger i gives the last segment (never out of bounds)
  [[nodiscard]] segment_type segment(std::size_t i) const noexcept {
    if (core_.knots().empty()) {
      vec_type const nan(detail::quiet_nan<T>());
      return segment_type{nan, nan, nan, nan};
    }
    std::array<vec_type, 4> const c = detail::controls(core_.view(), i);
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
  [[nodiscard]] std::size_t find_segment(T x) const noexcept { return core_.find_segment(x); }

  /// @brief `find_segment(x)` from a cursor: O(1) when x falls in the
  /// cursor's segment or a neighbouring one, which the cursor is left on.
  [[nodiscard]] std::size_t find_segment(T x, Cursor& cursor) const noexcept {
    detail::HermiteView<L, T, Q> const& v = core_.view();
    if (v.knots.empty()) {
      return 0;
    }
    T const inside = detail::into_domain(x, v.knots.front(), v.knots.back(), v.closed);
    return detail::find_near(v.knots, v.index, inside, cursor.segment);
  }

  /// @brief The position at curve parameter x.
  ///
  /// Outside [t_min(), t_max()] a loop wraps x with the period t_max() -
  /// t_min(), and an open curve follows `before()` and `after()` (by default
  /// it holds its end points). NaN in gives NaN out.
  [[nodiscard]] vec_type position(T x) const noexcept {
    return detail::derivative<0>(core_.view(), x);
  }

  /// @brief The derivative d^Order c / dx^Order with respect to the curve parameter.
  ///
  /// The segment's unit-parameter derivative divided by h^Order, h the knot
  /// interval (the chain rule). Outside [t_min(), t_max()] they follow the
  /// extrapolation: zero beyond a clamped end, the end tangent (and zero
  /// higher orders) beyond a linear one, the repeated curve's otherwise. NaN
  /// in gives NaN out, for every order.
  /// @tparam Order 0 (the position), 1, 2 or 3; other orders do not compile
  template <int Order = 1>
  requires derivative_order<Order>
  [[nodiscard]] vec_type derivative(T x) const noexcept {
    return detail::derivative<Order>(core_.view(), x);
  }

  /// @brief `position(x)` from a cursor: O(1) when x falls in the cursor's
  /// segment or a neighbouring one (playback), the lookup otherwise; the same
  /// values as without the cursor, which is left on x's segment.
  [[nodiscard]] vec_type position(T x, Cursor& cursor) const noexcept {
    return detail::derivative<0>(core_.view(), x, cursor.segment);
  }

  /// @brief `derivative<Order>(x)` from a cursor, as `position(x, cursor)`.
  template <int Order = 1>
  requires derivative_order<Order>
  [[nodiscard]] vec_type derivative(T x, Cursor& cursor) const noexcept {
    return detail::derivative<Order>(core_.view(), x, cursor.segment);
  }

  /// @brief The position and the derivatives of orders 1 to 3 at x, from one
  /// segment lookup: the same values as `derivative<0..3>(x)`.
  [[nodiscard]] std::array<vec_type, 4> derivatives(T x) const noexcept {
    return detail::derivatives(core_.view(), x);
  }

  /// @brief Writes out.size() values at parameters evenly spaced from t_min() to
  /// t_max(), both ends included (one value: at t_min()).
  ///
  /// The same values as `derivative<Order>` at those parameters, computed
  /// segment by segment without a lookup per sample. Allocation-free.
  /// @tparam Order 0 for positions (the default), 1 to 3 for derivatives
  template <int Order = 0>
  requires derivative_order<Order>
  void sample(std::span<vec_type> out) const noexcept { detail::sample<Order>(core_.view(), out); }

  /// @brief Writes out.size() values at parameters evenly spaced from x0 to
  /// x1, both included (one value: at x0), through the extrapolation rules
  /// outside [t_min(), t_max()].
  ///
  /// 60 frames a second from t0 is `sample(out, t0, t0 + (out.size() - 1) / 60.0)`.
  /// The same values as `derivative<Order>` at x0 + i (x1 - x0) / (out.size() - 1);
  /// the samples inside the domain are computed segment by segment, as by
  /// `sample(out)`. Allocation-free.
  /// @tparam Order 0 for positions (the default), 1 to 3 for derivatives
  template <int Order = 0>
  requires derivative_order<Order>
  void sample(std::span<vec_type> out, T x0, T x1) const noexcept {
    detail::sample<Order>(core_.view(), out, x0, x1);
  }

  /// @brief Writes the value at each parameter of xs into out.
  ///
  /// Any order is correct; sorted parameters are fastest, because a cursor
  /// stays on the current segment. Parameters outside the domain are wrapped
  /// or extrapolated as in `position`. Allocation-free.
  /// @tparam Order 0 for positions (the default), 1 to 3 for derivatives
  /// @throws std::invalid_argument if xs and out differ in size, before writing anything
  template <int Order = 0>
  requires derivative_order<Order>
  void evaluate(std::span<T const> xs, std::span<vec_type> out) const {
    if (xs.size() != out.size()) {
      detail::raise_size_mismatch("evaluate", xs.size(), out.size());
    }
    detail::evaluate<Order>(core_.view(), xs, out);
  }

  /// @brief A polyline from the first point to the last (round a loop, back
  /// to the first) that no point of the curve is farther than `tolerance` from.
  ///
  /// Adaptive: each segment is split where it bends, greedily into the
  /// longest pieces whose chord is provably within the tolerance (the convex
  /// hull of the piece's Bezier controls, or Wang's bound). Never more points
  /// than Wang's formula gives for uniform subdivision of each segment's
  /// Bezier, ceil(sqrt(3 M / (4 tolerance))) pieces with M its larger second
  /// difference (in practice far fewer), plus the first point. The curve's
  /// points are vertices, exactly. Segments are capped at 2^24 pieces. A
  /// held (`constant`) segment is its key twice, and its jump to the next key
  /// one line of the polyline.
  /// @throws std::invalid_argument if tolerance is not positive and finite
  [[nodiscard]] std::vector<vec_type> flatten(T tolerance) const {
    std::vector<vec_type> out;
    flatten(tolerance, detail::Appender<std::vector<vec_type>>(out));
    return out;
  }

  /// @brief `flatten(tolerance)` written to `out`, allocating nothing itself.
  /// @return the iterator past the last point written
  /// @throws std::invalid_argument if tolerance is not positive and finite, before writing
  template <detail::point_output<vec_type> Out>
  Out flatten(T tolerance, Out out) const {
    if (!(tolerance > T(0)) || !std::isfinite(tolerance)) {
      detail::raise_argument("flatten: the tolerance must be positive and finite",
                             static_cast<double>(tolerance));
    }
    if (core_.knots().empty()) {
      return out;
    }
    *out++ = core_.points()[0];
    for (std::size_t j = 0; j < segment_count(); ++j) {
      out = detail::flatten_segment(detail::controls(core_.view(), j), tolerance, std::move(out));
      if (interpolation(j) == Interpolation::constant) {
        *out++ = core_.points()[core_.view().next(j)];  // the step's jump, as one line
      }
    }
    return out;
  }

 protected:
  /// @brief The evaluation data, for a derived curve's edits.
  [[nodiscard]] core_type& core() noexcept { return core_; }

 private:
  [[nodiscard]] static core_type build_or_raise(std::span<T const> knots,
                                                std::span<vec_type const> points,
                                                std::span<vec_type const> in_tangents,
                                                std::span<vec_type const> out_tangents) {
    core_type core;
    if (auto e = build(knots, points, in_tangents, out_tangents, core)) {
      detail::raise(*e);
    }
    return core;
  }

  // A loop is told by its closing knot. The tangents are broken only when
  // the caller gave two different lists.
  [[nodiscard]] static std::optional<CurveError> build(std::span<T const> knots,
                                                       std::span<vec_type const> points,
                                                       std::span<vec_type const> in_tangents,
                                                       std::span<vec_type const> out_tangents,
                                                       core_type& out) {
    bool const closed = knots.size() == points.size() + 1;
    bool const broken =
        in_tangents.data() != out_tangents.data() || in_tangents.size() != out_tangents.size();
    auto const rule = [&](detail::TangentSlots<L, T, Q> const& slots) -> std::optional<CurveError> {
      std::size_t const n = slots.points.size();
      if (auto e = detail::check_tangents(out_tangents, n, ErrorCode::tangent_not_finite)) {
        return e;
      }
      detail::copy(out_tangents.begin(), out_tangents.end(), slots.tangents.begin());
      if (broken) {
        if (auto e = detail::check_tangents(in_tangents, n, ErrorCode::in_tangent_not_finite)) {
          return e;
        }
        detail::copy(in_tangents.begin(), in_tangents.end(), slots.in_tangents.begin());
      }
      return std::nullopt;
    };
    return detail::from_source(
        detail::build_piecewise(points, closed, broken,
                                detail::given_knots(knots, points.size(), closed), rule, out),
        "crspline::HermiteCurve");
  }

  [[nodiscard]] static core_type build_moded_or_raise(std::span<T const> knots,
                                                      std::span<vec_type const> points,
                                                      std::span<vec_type const> in_tangents,
                                                      std::span<vec_type const> out_tangents,
                                                      std::span<Interpolation const> modes) {
    core_type core;
    if (auto e =
            detail::from_source(build_moded(knots, points, in_tangents, out_tangents, modes, core),
                                "crspline::HermiteCurve")) {
      detail::raise(*e);
    }
    return core;
  }

  // Per-key modes: checked, stored per segment, and the tangents of the
  // segments that are not cubic replaced by their own (slope or zero).
  [[nodiscard]] static std::optional<CurveError> build_moded(std::span<T const> knots,
                                                             std::span<vec_type const> points,
                                                             std::span<vec_type const> in_tangents,
                                                             std::span<vec_type const> out_tangents,
                                                             std::span<Interpolation const> modes,
                                                             core_type& out) {
    bool const closed = knots.size() == points.size() + 1;
    std::size_t const n = points.size();
    if (modes.size() != n) {
      return CurveError{ErrorCode::mode_count_mismatch, n, modes.size(), 0};
    }
    for (std::size_t k = 0; k < n; ++k) {
      auto const raw = static_cast<unsigned>(modes[k]);
      if (raw > static_cast<unsigned>(Interpolation::cubic)) {
        return CurveError{ErrorCode::mode_not_valid, k, 0, static_cast<double>(raw)};
      }
    }
    auto const rule = [&](detail::TangentSlots<L, T, Q> const& slots) -> std::optional<CurveError> {
      if (auto e = detail::check_tangents(out_tangents, n, ErrorCode::tangent_not_finite)) {
        return e;
      }
      if (auto e = detail::check_tangents(in_tangents, n, ErrorCode::in_tangent_not_finite)) {
        return e;
      }
      detail::copy(out_tangents.begin(), out_tangents.end(), slots.tangents.begin());
      detail::copy(in_tangents.begin(), in_tangents.end(), slots.in_tangents.begin());
      std::size_t const segments = slots.modes.size();
      for (std::size_t j = 0; j < segments; ++j) {
        slots.modes[j] = modes[j];
        std::size_t const next = j + 1 == n ? 0 : j + 1;
        if (modes[j] == Interpolation::cubic) {
          continue;
        }
        vec_type slope(T(0));
        if (modes[j] == Interpolation::linear) {
          slope = (slots.points[next] - slots.points[j]) / (slots.knots[j + 1] - slots.knots[j]);
        }
        slots.tangents[j] = slope;
        slots.in_tangents[next] = slope;
      }
      return std::nullopt;
    };
    return detail::build_piecewise(points, closed, true,
                                   detail::given_knots(knots, points.size(), closed), rule, out,
                                   std::nullopt, true);
  }

  // glTF's layouts, read in place: v_k at k (STEP, LINEAR), or a_k, v_k, b_k
  // at 3k, 3k + 1, 3k + 2 (CUBICSPLINE). One key holds its value on one
  // segment.
  [[nodiscard]] static std::optional<CurveError> build_gltf(std::span<T const> times,
                                                            std::span<vec_type const> values,
                                                            Interpolation mode, core_type& out) {
    std::size_t const keys = times.size();
    auto const raw = static_cast<unsigned>(mode);
    if (raw > static_cast<unsigned>(Interpolation::cubic)) {
      return CurveError{ErrorCode::mode_not_valid, 0, 0, static_cast<double>(raw)};
    }
    std::size_t const per_key = mode == Interpolation::cubic ? 3 : 1;
    if (values.size() != per_key * keys || keys == 0) {
      return CurveError{ErrorCode::value_count_mismatch, per_key * keys, values.size(),
                        static_cast<double>(per_key)};
    }
    std::size_t const value_at = mode == Interpolation::cubic ? 1 : 0;
    if (keys == 1) {
      if (auto e = detail::check_knots(times, 1, false)) {
        return e;
      }
      T const once[2] = {times[0], times[0] + T(1)};
      vec_type const point[2] = {values[value_at], values[value_at]};
      vec_type const zero[2] = {vec_type(T(0)), vec_type(T(0))};
      Interpolation const held[2] = {Interpolation::constant, Interpolation::constant};
      return build_moded(once, point, zero, zero, held, out);
    }
    detail::Buffer<vec_type> points(keys);
    for (std::size_t k = 0; k < keys; ++k) {
      points[k] = values[per_key * k + value_at];
    }
    if (mode != Interpolation::cubic) {
      detail::Buffer<vec_type> zero(keys);
      detail::fill(zero.begin(), zero.end(), vec_type(T(0)));
      detail::Buffer<Interpolation> modes(keys);
      detail::fill(modes.begin(), modes.end(), mode);
      return build_moded(times, std::span<vec_type const>(points), std::span<vec_type const>(zero),
                         std::span<vec_type const>(zero), std::span<Interpolation const>(modes),
                         out);
    }
    auto const rule = [&](detail::TangentSlots<L, T, Q> const& slots) -> std::optional<CurveError> {
      for (std::size_t k = 0; k < keys; ++k) {
        slots.in_tangents[k] = values[3 * k];
        slots.tangents[k] = values[3 * k + 2];
      }
      std::span<vec_type const> const in(slots.in_tangents);
      std::span<vec_type const> const out_tangents(slots.tangents);
      if (auto e = detail::check_tangents(in, keys, ErrorCode::in_tangent_not_finite)) {
        return e;
      }
      return detail::check_tangents(out_tangents, keys, ErrorCode::tangent_not_finite);
    };
    return detail::build_piecewise(std::span<vec_type const>(points), false, true,
                                   detail::given_knots(times, keys, false), rule, out);
  }

  core_type core_;
};

/// @brief Deduces the curve type from knots, points and tangents.
template <detail::contiguous_points K, detail::contiguous_points R, detail::contiguous_points D>
HermiteCurve(K&&, R&&, D&&) -> HermiteCurve<detail::range_vec_traits<R>::length,
                                            typename detail::range_vec_traits<R>::value_type,
                                            detail::range_vec_traits<R>::qualifier>;

/// @brief Deduces the curve type from knots, points and in- and out-tangents.
template <detail::contiguous_points K, detail::contiguous_points R, detail::contiguous_points D,
          detail::contiguous_points E>
HermiteCurve(K&&, R&&, D&&, E&&) -> HermiteCurve<detail::range_vec_traits<R>::length,
                                                 typename detail::range_vec_traits<R>::value_type,
                                                 detail::range_vec_traits<R>::qualifier>;

/// @brief Deduces the curve type from knots, points, in- and out-tangents and modes.
template <detail::contiguous_points K, detail::contiguous_points R, detail::contiguous_points D,
          detail::contiguous_points E, detail::contiguous_points M>
HermiteCurve(K&&, R&&, D&&, E&&, M&&)
    -> HermiteCurve<detail::range_vec_traits<R>::length,
                    typename detail::range_vec_traits<R>::value_type,
                    detail::range_vec_traits<R>::qualifier>;

namespace detail {

// A tangent rule's curve: `build` fills a core (through build_piecewise) or
// refuses, and the refusal names the rule.
template <glm::length_t L, scalar T, glm::qualifier Q, typename Build>
[[nodiscard]] std::optional<HermiteCurve<L, T, Q>> curve_by_rule(char const* rule,
                                                                 CurveError* error, Build&& build) {
  PiecewiseHermite<L, T, Q> core;
  if (auto e = from_source(build(core), rule)) {
    if (error != nullptr) {
      *error = *e;
    }
    return std::nullopt;
  }
  return HermiteCurve<L, T, Q>(std::move(core));
}

// A curve by an open tangent rule that reads only the points and knots:
// rule(points, knots, tangents) writes one tangent per point, and a local
// rule(points, knots, tangents, first, last) those of points first..last-1.
template <glm::length_t L, scalar T, glm::qualifier Q, typename Rule>
[[nodiscard]] std::optional<HermiteCurve<L, T, Q>> curve_by_open_rule(
    char const* name, std::span<T const> knots, std::span<glm::vec<L, T, Q> const> points,
    Rule const& rule, CurveError* error) {
  using Points = std::span<glm::vec<L, T, Q> const>;
  return curve_by_rule<L, T, Q>(name, error, [&](PiecewiseHermite<L, T, Q>& out) {
    if constexpr (std::is_invocable_v<Rule const&, Points, std::span<T const>,
                                      std::span<glm::vec<L, T, Q>>, std::size_t, std::size_t>) {
      // A local rule, which writes the tangents of points a..b-1: block by block.
      auto const fill = [&](TangentSlots<L, T, Q> const& slots, Points from, std::size_t a,
                            std::size_t b) { rule(from, slots.knots, slots.tangents, a, b); };
      return build_piecewise(points, false, false, given_knots(knots, points.size(), false), fill,
                             out);
    } else {
      auto const fill = [&](TangentSlots<L, T, Q> const& slots) -> std::optional<CurveError> {
        rule(slots.points, slots.knots, slots.tangents);
        return std::nullopt;
      };
      return build_piecewise(points, false, false, given_knots(knots, points.size(), false), fill,
                             out);
    }
  });
}

// The same curve (points, tangents, knots, extrapolation) in the given
// layout, which the point count would otherwise choose: for tests and
// benchmarks that compare the two layouts at one size.
template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] HermiteCurve<L, T, Q> with_layout(HermiteCurve<L, T, Q> const& curve, Layout layout) {
  std::span<glm::vec<L, T, Q> const> const in = curve.in_tangents();
  std::span<glm::vec<L, T, Q> const> const out = curve.out_tangents();
  bool const broken = in.data() != out.data();
  bool moded = false;
  for (std::size_t j = 0; j < curve.segment_count(); ++j) {
    moded = moded || curve.interpolation(j) != Interpolation::cubic;
  }
  auto const rule = [&](TangentSlots<L, T, Q> const& slots) -> std::optional<CurveError> {
    detail::copy(out.begin(), out.end(), slots.tangents.begin());
    if (broken) {
      detail::copy(in.begin(), in.end(), slots.in_tangents.begin());
    }
    for (std::size_t j = 0; j < slots.modes.size(); ++j) {
      slots.modes[j] = curve.interpolation(j);
    }
    return std::nullopt;
  };
  PiecewiseHermite<L, T, Q> core;
  if (auto e = build_piecewise(curve.points(), curve.closed(), broken,
                               given_knots(curve.knots(), curve.points().size(), curve.closed()),
                               rule, core, layout, moded)) {
    raise(*e);
  }
  core.set_extrapolation(curve.before(), curve.after());
  // The tangent rule the curve's evaluation may use, read through the core
  // a derived curve may see.
  struct Rule : HermiteCurve<L, T, Q> {
    explicit Rule(HermiteCurve<L, T, Q> const& c) : HermiteCurve<L, T, Q>(c) {}
    [[nodiscard]] T kappa() noexcept { return this->core().view().neighbour_kappa; }
  };
  core.set_neighbour_rule(Rule(curve).kappa());
  return HermiteCurve<L, T, Q>(std::move(core));
}

// The throwing form of a rule from its non-throwing one.
template <typename Curve, typename TryBuild>
[[nodiscard]] Curve curve_or_raise(TryBuild&& try_build) {
  CurveError error;
  std::optional<Curve> curve = try_build(&error);
  if (!curve) {
    raise(error);
  }
  return std::move(*curve);
}

// Spans over the caller's contiguous ranges of knots and points.
template <typename R>
[[nodiscard]] std::span<range_vec_t<R> const> points_span(R const& points) noexcept {
  return {std::data(points), std::size(points)};
}
template <typename R, typename K>
[[nodiscard]] std::span<typename range_vec_traits<R>::value_type const> knots_span(
    K const& knots) noexcept {
  return {std::data(knots), std::size(knots)};
}

}  // namespace detail

CRSPLINE_NAMESPACE_END
