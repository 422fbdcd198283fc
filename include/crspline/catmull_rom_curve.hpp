/// @file
/// @brief `crspline::CatmullRomCurve`: an interpolating cubic curve through points.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <initializer_list>
#include <limits>
#include <optional>
#include <ranges>
#include <span>
#include <type_traits>
#include <utility>
#include <vector>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "concepts.hpp"
#include "detail/curve_build.hpp"
#include "detail/differential.hpp"
#include "detail/geometry.hpp"
#include "detail/power_form.hpp"
#include "error.hpp"
#include "geometry.hpp"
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
    if (auto error = detail::build(points, options, data_)) {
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
    if (auto error = detail::build(knots, points, options, data_)) {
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
    if (auto e = detail::build(points, options, curve.data_)) {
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
    if (auto e = detail::build(knots, points, options, curve.data_)) {
      if (error != nullptr) {
        *error = *e;
      }
      return std::nullopt;
    }
    return curve;
  }

  /// @brief The first knot: where the curve starts (0 for the points-only constructor).
  [[nodiscard]] T t_min() const noexcept {
    return data_.knots.empty() ? quiet_nan() : data_.knots.front();
  }

  /// @brief The last knot: where the curve ends (for a loop, where it is back at point 0).
  [[nodiscard]] T t_max() const noexcept {
    return data_.knots.empty() ? quiet_nan() : data_.knots.back();
  }

  /// @brief Number of segments: points - 1 for an open curve, points for a loop.
  [[nodiscard]] std::size_t segment_count() const noexcept { return data_.segments.size(); }

  /// @brief The knots, one per point, plus the closing knot of a loop.
  [[nodiscard]] std::span<T const> knots() const noexcept { return data_.knots; }

  /// @brief The points, as given.
  [[nodiscard]] std::span<vec_type const> points() const noexcept { return data_.points; }

  /// @brief The derivative with respect to the curve parameter at each point.
  [[nodiscard]] std::span<vec_type const> tangents() const noexcept { return data_.tangents; }

  /// @brief The options the curve was built with.
  [[nodiscard]] options_type const& options() const noexcept { return options_; }

  /// @brief True for a loop.
  [[nodiscard]] bool closed() const noexcept { return options_.closed; }

  /// @brief Segment i on the unit parameter: its tangents are the curve-parameter
  /// derivatives times the knot interval.
  /// @pre i < segment_count(); a larger i gives the last segment (never out of bounds)
  [[nodiscard]] segment_type segment(std::size_t i) const noexcept {
    if (data_.segments.empty()) {
      vec_type const nan(quiet_nan());
      return segment_type{nan, nan, nan, nan};
    }
    return data_.segments[std::min(i, data_.segments.size() - 1)];
  }

  /// @brief The whole path as cubic Beziers, one per segment, each the four
  /// control points of `HermiteSegment::to_bezier` (exact, not a fit).
  [[nodiscard]] std::vector<std::array<vec_type, 4>> to_beziers() const {
    std::vector<std::array<vec_type, 4>> out;
    out.reserve(data_.segments.size());
    for (segment_type const& s : data_.segments) {
      out.push_back(s.to_bezier());
    }
    return out;
  }

  /// @name Geometry
  /// Arc length, constant-speed sampling, closest point, bounds and frames.
  /// @{

  /// @brief The whole curve's arc length, computed once at construction to a
  /// relative error of about `default_length_tolerance<T>`.
  [[nodiscard]] T length() const noexcept {
    return data_.arc.empty() ? quiet_nan() : data_.arc.back();
  }

  /// @brief The arc length between parameters x0 and x1 (clamped to the domain,
  /// no wrapping), negative when x1 < x0.
  /// @param x0 where to start
  /// @param x1 where to end
  /// @param tolerance relative error wanted; pieces of whole segments reuse the
  ///   construction-time lengths when it is not tighter than the default
  [[nodiscard]] T length(T x0, T x1, T tolerance = default_length_tolerance<T>) const noexcept {
    if (data_.segments.empty() || std::isnan(x0) || std::isnan(x1)) {
      return quiet_nan();
    }
    T sign(1);
    if (x1 < x0) {
      std::swap(x0, x1);
      sign = T(-1);
    }
    T const lo = data_.knots.front();
    T const hi = data_.knots.back();
    x0 = std::clamp(x0, lo, hi);
    x1 = std::clamp(x1, lo, hi);
    std::size_t const j0 = data_.index.find(data_.knots, x0);
    std::size_t const j1 = data_.index.find(data_.knots, x1);
    bool const reuse = tolerance >= default_length_tolerance<T>;
    T const scale = data_.arc.back() / T(data_.segments.size());
    auto const piece = [&](std::size_t j, T a, T b) {
      T const seg = data_.arc[j + 1] - data_.arc[j];
      if (reuse && a == T(0) && b == T(1)) {
        return seg;
      }
      return detail::segment_length(data_.power[j], data_.minima[j], a, b,
                                    tolerance * std::fmax(seg, scale));
    };
    if (j0 == j1) {
      return sign * piece(j0, local(j0, x0), local(j0, x1));
    }
    T total = piece(j0, local(j0, x0), T(1)) + piece(j1, T(0), local(j1, x1));
    if (reuse) {
      // The whole segments between are in the table: no loop over them.
      total += data_.arc[j1] - data_.arc[j0 + 1];
    } else {
      for (std::size_t j = j0 + 1; j < j1; ++j) {
        total += piece(j, T(0), T(1));
      }
    }
    return sign * total;
  }

  /// @brief The parameter at arc length s from the start: the inverse of
  /// `length(t_min(), x)`, s clamped to [0, length()] (the ends exactly), NaN for NaN.
  ///
  /// Safeguarded Newton on the exact speed inside the segment the
  /// construction-time length table points to.
  [[nodiscard]] T parameter_at_length(T s) const noexcept {
    if (data_.segments.empty() || std::isnan(s)) {
      return quiet_nan();
    }
    if (!(s > T(0))) {
      return t_min();
    }
    if (!(s < data_.arc.back())) {
      return t_max();
    }
    std::size_t const j = segment_at_length(s);
    std::array<T, 2> const found = detail::solve_length(
        data_.power[j], data_.minima[j], s - data_.arc[j], length_tolerance(j), T(0), T(0));
    return at_local(j, found[0]);
  }

  /// @brief Writes out.size() points evenly spaced by arc length, both ends
  /// included exactly (one point: the start). Allocation-free.
  ///
  /// Consecutive points are length() / (out.size() - 1) apart along the
  /// curve, to the default length tolerance.
  void sample_by_length(std::span<vec_type> out) const noexcept {
    std::size_t const n = out.size();
    if (n == 0) {
      return;
    }
    if (data_.segments.empty() || n == 1) {
      out[0] = position(t_min());
      std::fill(out.begin() + 1, out.end(), vec_type(quiet_nan()));
      return;
    }
    T const total = data_.arc.back();
    std::size_t const last = data_.segments.size() - 1;
    std::size_t j = 0;
    T t(0);  // where the previous point was found in segment j
    T g(0);  // the arc length from the start of segment j to t
    out[0] = position(t_min());
    for (std::size_t i = 1; i + 1 < n; ++i) {
      T const s = total * (T(i) / T(n - 1));
      while (j < last && s >= data_.arc[j + 1]) {
        ++j;
        t = T(0);
        g = T(0);
      }
      std::array<T, 2> const found = detail::solve_length(
          data_.power[j], data_.minima[j], s - data_.arc[j], length_tolerance(j), t, g);
      t = found[0];
      g = found[1];
      out[i] = evaluate_in<0>(j, at_local(j, t));
    }
    out[n - 1] = position(t_max());
  }

  /// @brief The point of the curve nearest q, exactly: per segment, the roots
  /// of (c(t) - q) . c'(t) (degree 5) and the ends, over the segments whose
  /// exact bounding box is nearer than the best point found so far, found
  /// through a tree of boxes over consecutive segments (O(log n) typical).
  ///
  /// NaN in q gives NaN members. Squared distances must fit in T (coordinates
  /// below about 1.8e19 in float, 1.3e154 in double) for the answer to be the
  /// nearest point; beyond that it is still finite, the distance saturating
  /// at the largest finite T.
  [[nodiscard]] ClosestPoint<L, T, Q> closest(vec_type const& q) const noexcept {
    if (data_.segments.empty() || !detail::all_finite(q)) {
      return {quiet_nan(), vec_type(quiet_nan()), quiet_nan()};
    }
    std::array<T, 2> best{T(0), std::numeric_limits<T>::infinity()};
    std::size_t best_j = 0;
    data_.boxes.query(
        data_.box_lo, data_.box_hi, q, [&] { return best[1]; },
        [&](std::size_t j) {
          std::array<T, 2> const candidate = detail::closest_on_segment(data_.power[j], q);
          if (candidate[1] < best[1]) {
            best = candidate;
            best_j = j;
          }
        });
    T const x = at_local(best_j, best[0]);
    vec_type const point = evaluate_in<0>(best_j, x);
    // A distance beyond T's range (coordinates near its maximum) saturates.
    return {x, point, std::fmin(detail::robust_length(point - q), std::numeric_limits<T>::max())};
  }

  /// @brief The exact axis-aligned bounding box of the whole curve (not of
  /// its points: Catmull-Rom curves overshoot them).
  [[nodiscard]] Box<L, T, Q> bounds() const noexcept {
    if (data_.segments.empty()) {
      return {vec_type(quiet_nan()), vec_type(quiet_nan())};
    }
    // The box tree's root already holds the union of the segments' boxes.
    return {data_.boxes.lo(), data_.boxes.hi()};
  }

  /// @brief The unit tangent at x, from the first derivative; at a point where
  /// the speed vanishes (a cusp), the direction of the first non-zero higher
  /// derivative; zero only on a constant curve. Never NaN for finite x.
  [[nodiscard]] vec_type unit_tangent(T x) const noexcept {
    return detail::unit_tangent(derivative<1>(x), derivative<2>(x), derivative<3>(x));
  }

  /// @brief The curvature vector d^2 c / ds^2 with respect to arc length: the
  /// second derivative without its tangential part, over the squared speed.
  /// Zero on straight pieces and where the speed vanishes.
  [[nodiscard]] vec_type curvature_vector(T x) const noexcept {
    return detail::curvature_vector(derivative<1>(x), derivative<2>(x));
  }

  /// @brief The curvature |d^2 c / ds^2|: 1 / radius of the osculating circle;
  /// 0 on straight pieces and where the speed vanishes; near a cusp it
  /// saturates at the largest finite T instead of overflowing.
  [[nodiscard]] T curvature(T x) const noexcept {
    T const k = detail::robust_length(curvature_vector(x));
    return std::isfinite(k) ? k : std::numeric_limits<T>::max();
  }

  /// @brief The torsion of a 3D curve at x; 0 where the curvature vanishes,
  /// saturated at the largest finite T where it would overflow.
  [[nodiscard]] T torsion(T x) const noexcept requires(L == 3) {
    return detail::torsion(derivative<1>(x), derivative<2>(x), derivative<3>(x));
  }

  /// @brief The Frenet frame at x: unit tangent, principal normal, binormal.
  ///
  /// Where the curvature vanishes (straight pieces, inflections) the normal is
  /// undefined; a fixed perpendicular of the tangent is used instead.
  [[nodiscard]] Frame<T, Q> frenet_frame(T x) const noexcept requires(L == 3) {
    vec_type const t = unit_tangent(x);
    vec_type n = detail::normalize_or_zero(curvature_vector(x));
    if (!(glm::dot(n, n) > T(0))) {
      n = detail::any_perpendicular(t);
    }
    return {t, n, glm::cross(t, n)};
  }

  /// @brief Rotation-minimizing frames at out.size() parameters evenly spaced
  /// from t_min() to t_max() (like `sample`), by double reflection.
  ///
  /// The first normal is the Frenet normal at t_min() (a fixed perpendicular
  /// where that is undefined). Between output frames the reflections take at
  /// least 32 steps per segment, so accuracy does not depend on out.size(). On
  /// a loop the twist left at the seam is spread evenly over arc length, so
  /// the last frame meets the first. Allocation-free.
  void rotation_minimizing_frames(std::span<Frame<T, Q>> out) const noexcept requires(L == 3) {
    std::size_t const n = out.size();
    if (n == 0) {
      return;
    }
    Frame<T, Q> const first = frenet_frame(t_min());
    out[0] = first;
    if (n == 1 || data_.segments.empty()) {
      return;
    }
    T const lo = t_min();
    T const hi = t_max();
    std::size_t const steps = std::max<std::size_t>(
        1, (32 * data_.segments.size() + (n - 2)) / (n - 1));  // per output interval
    T const dx = (hi - lo) / T(n - 1);
    vec_type x_prev = position(lo);
    vec_type t_prev = first.tangent;
    vec_type r = first.normal;
    for (std::size_t i = 1; i < n; ++i) {
      T const x0 = lo + T(i - 1) * dx;
      T const x1 = i + 1 == n ? hi : lo + T(i) * dx;
      for (std::size_t k = 1; k <= steps; ++k) {
        T const x = k == steps ? x1 : x0 + (x1 - x0) * (T(k) / T(steps));
        vec_type const p = position(x);
        vec_type const t = unit_tangent(x);
        r = detail::double_reflection(x_prev, t_prev, r, p, t);
        x_prev = p;
        t_prev = t;
      }
      out[i] = {t_prev, r, glm::cross(t_prev, r)};
    }
    if (!options_.closed) {
      return;
    }
    // The loop's last normal differs from the first by a rotation about the
    // (shared) tangent; undo it gradually, in proportion to arc length.
    vec_type const& r_end = out[n - 1].normal;
    T const angle = std::atan2(glm::dot(glm::cross(r_end, first.normal), first.tangent),
                               glm::dot(r_end, first.normal));
    T const total = length();
    for (std::size_t i = 1; i < n; ++i) {
      T const x = i + 1 == n ? hi : lo + T(i) * dx;
      T const fraction = total > T(0) ? length(lo, x) / total : T(i) / T(n - 1);
      T const a = angle * fraction;
      Frame<T, Q>& f = out[i];
      vec_type const normal = std::cos(a) * f.normal + std::sin(a) * f.binormal;
      f.normal = normal;
      f.binormal = glm::cross(f.tangent, normal);
    }
  }

  /// @}

  /// @brief The segment that parameter x falls in, after clamping (open) or
  /// wrapping (closed) it into [t_min(), t_max()].
  ///
  /// Segment j covers [x(j), x(j+1)); t_max() belongs to the last segment; NaN
  /// gives segment 0. Expected O(1): a bucket grid over the knots, with a
  /// binary search inside a bucket only where knots cluster.
  [[nodiscard]] std::size_t find_segment(T x) const noexcept {
    return data_.segments.empty() ? 0 : locate(x).index;
  }

  /// @brief The position at curve parameter x.
  ///
  /// An open curve clamps x to [t_min(), t_max()]; a loop wraps x with the
  /// period t_max() - t_min(). NaN in gives NaN out.
  [[nodiscard]] vec_type position(T x) const noexcept { return derivative<0>(x); }

  /// @brief The derivative d^Order c / dx^Order with respect to the curve parameter.
  ///
  /// The segment's unit-parameter derivative divided by h^Order, h the knot
  /// interval (the seed's chain rule). Past the ends of an open curve the
  /// parameter is clamped, so derivatives there are those at the end.
  /// @tparam Order 0 (the position), 1, 2 or 3; other orders do not compile
  template <int Order = 1>
  requires derivative_order<Order>
  [[nodiscard]] vec_type derivative(T x) const noexcept {
    if (data_.segments.empty()) {
      return vec_type(quiet_nan());
    }
    Location const at = locate(x);
    return evaluate_in<Order>(at.index, at.x);
  }

  /// @brief Writes out.size() values at parameters evenly spaced from t_min() to
  /// t_max(), both ends included (one value: at t_min()).
  ///
  /// The same values as `derivative<Order>` at those parameters, computed
  /// segment by segment without a lookup per sample. Allocation-free.
  /// @tparam Order 0 for positions (the default), 1 to 3 for derivatives
  template <int Order = 0>
  requires derivative_order<Order>
  void sample(std::span<vec_type> out) const noexcept {
    std::size_t const n = out.size();
    if (n == 0) {
      return;
    }
    if (data_.segments.empty() || n == 1) {
      out[0] = derivative<Order>(t_min());
      std::fill(out.begin() + 1, out.end(), vec_type(quiet_nan()));
      return;
    }
    std::span<T const> const k(data_.knots);
    T const lo = k.front();
    T const hi = k.back();
    T const step = (hi - lo) / T(n - 1);
    auto const at = [&](std::size_t i) { return lo + T(i) * step; };
    std::size_t const inner = n - 1;  // the last sample is set exactly at hi below
    std::size_t const last = data_.segments.size() - 1;
    std::size_t begin = 0;
    for (std::size_t j = 0; j <= last && begin < inner; ++j) {
      std::size_t end = inner;
      if (j < last) {
        // First sample at or past knot j + 1, from an estimate corrected
        // with the same arithmetic `at` uses.
        T const knot = k[j + 1];
        T const guess = std::ceil((knot - lo) / step);
        end = guess >= T(inner) ? inner : (guess > T(0) ? static_cast<std::size_t>(guess) : 0);
        end = std::max(end, begin);
        while (end > begin && at(end - 1) >= knot) {
          --end;
        }
        while (end < inner && at(end) < knot) {
          ++end;
        }
      }
      detail::evaluate_segment<Order>(data_.power[j], k[j], k[j + 1], lo, step, begin, end,
                                      out.data());
      begin = end;
    }
    out[n - 1] = evaluate_in<Order>(last, hi);
  }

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
      detail::raise_size_mismatch("evaluate", xs.size(), out.size());
    }
    if (data_.segments.empty()) {
      std::fill(out.begin(), out.end(), vec_type(quiet_nan()));
      return;
    }
    std::span<T const> const k(data_.knots);
    std::size_t const last = data_.segments.size() - 1;
    T const* const x_in = xs.data();
    std::size_t const n = xs.size();
    // Sorted input keeps a cursor on the current segment and evaluates each
    // run of parameters inside one segment with the vectorized kernel. On
    // scattered input a cursor only chains one lookup to the next, so a
    // running score of cursor misses switches to independent lookups.
    constexpr int threshold = 32;
    int misses = 0;
    std::size_t j = 0;
    std::size_t i = 0;
    while (i < n) {
      T const raw = x_in[i];
      T const x = into_domain(raw);
      std::size_t next = j;
      bool const scattered = misses > threshold;
      if (scattered) {
        next = data_.index.find(k, x);
      } else if (!(x >= k[j] && (x < k[j + 1] || j == last))) {
        bool const step = j < last && x >= k[j + 1] && (j + 1 == last || x < k[j + 2]);
        next = step ? j + 1 : data_.index.find(k, x);
      }
      bool const hit = next == j || next == j + 1;
      misses = hit ? std::max(misses - 1, 0) : std::min(misses + 1, 2 * threshold);
      j = next;
      // A run: parameters already in the domain, inside [k[j], end), where
      // end excludes t_max so that the end point stays exact.
      T const run_end = k[j + 1];
      std::size_t e = i;
      if (!scattered && x == raw && x < run_end) {
        e = detail::run_length(x_in, i, n, k[j], run_end);
      }
      if (e > i) {
        detail::evaluate_run<Order>(data_.power[j], k[j], run_end, x_in + i, e - i, out.data() + i);
        i = e;
      } else {
        out[i] = evaluate_in<Order>(j, x);
        ++i;
      }
    }
  }

 private:
  struct Location {
    std::size_t index;  // segment
    T x;                // the parameter, clamped or wrapped into the domain
  };

  static constexpr T quiet_nan() noexcept { return std::numeric_limits<T>::quiet_NaN(); }

  // Only try_create uses this: options set, data filled by the builder.
  explicit CatmullRomCurve(options_type const& options) : options_(options) {}

  // Clamps (open) or wraps (closed) x into [t_min, t_max]. Written so that
  // NaN passes through untouched.
  [[nodiscard]] T into_domain(T x) const noexcept {
    T const lo = data_.knots.front();
    T const hi = data_.knots.back();
    if (options_.closed) {
      if (!(x >= lo && x <= hi)) {
        T const period = hi - lo;
        T const offset = x - lo;
        // x - lo overflows for x and lo of opposite signs near T's limit;
        // both remainders are exact, and their difference lies in (-2P, 2P).
        T r = std::isfinite(offset) || !std::isfinite(x)
                  ? std::fmod(offset, period)
                  : std::fmod(x, period) - std::fmod(lo, period);
        while (r < T(0)) {
          r += period;
        }
        while (r >= period) {
          r -= period;
        }
        x = std::min(lo + r, hi);
      }
      return x;
    }
    return x < lo ? lo : (x > hi ? hi : x);
  }

  // The local parameter of x in segment j, and back.
  [[nodiscard]] T local(std::size_t j, T x) const noexcept {
    return (x - data_.knots[j]) / (data_.knots[j + 1] - data_.knots[j]);
  }
  [[nodiscard]] T at_local(std::size_t j, T t) const noexcept {
    T const k0 = data_.knots[j];
    T const k1 = data_.knots[j + 1];
    return t >= T(1) ? k1 : std::clamp(k0 + t * (k1 - k0), k0, k1);
  }

  // The segment holding arc length s in [0, length()]; the last for length().
  [[nodiscard]] std::size_t segment_at_length(T s) const noexcept {
    auto const first = data_.arc.begin() + 1;
    auto const last = data_.arc.end() - 1;
    return static_cast<std::size_t>(std::upper_bound(first, last, s) - first);
  }

  // The absolute tolerance of arc-length solves in segment j.
  [[nodiscard]] T length_tolerance(std::size_t j) const noexcept {
    T const seg = data_.arc[j + 1] - data_.arc[j];
    return default_length_tolerance<T> *
           std::fmax(seg, data_.arc.back() / T(data_.segments.size()));
  }

  [[nodiscard]] Location locate(T x) const noexcept {
    T const inside = into_domain(x);
    return Location{data_.index.find(data_.knots, inside), inside};
  }

  // Segment j's value at parameter x (already in the domain): the unit
  // derivative divided by h^Order, the seed's chain rule. Power form is
  // exact at t = 0; t = 1 only happens at t_max, where the end point is
  // returned as given so that the curve passes exactly through it.
  template <int Order>
  [[nodiscard]] vec_type evaluate_in(std::size_t j, T x) const noexcept {
    T const k0 = data_.knots[j];
    T const k1 = data_.knots[j + 1];
    T const h = k1 - k0;
    if constexpr (Order == 0) {
      if (x == k1) [[unlikely]] {
        return data_.segments[j].p1;
      }
      return detail::evaluate_power<0>(data_.power[j], (x - k0) / h);
    } else {
      return detail::chain_rule<Order>(detail::evaluate_power<Order>(data_.power[j], (x - k0) / h),
                                       h);
    }
  }

  detail::CurveData<L, T, Q> data_;
  options_type options_;
};

namespace detail {

template <typename V>
struct vec_traits;

template <glm::length_t L, typename T, glm::qualifier Q>
struct vec_traits<glm::vec<L, T, Q>> {
  static constexpr glm::length_t length = L;
  using value_type = T;
  static constexpr glm::qualifier qualifier = Q;
};

// The GLM vector type a range of points holds.
template <typename R>
using range_vec_traits = vec_traits<std::remove_cvref_t<std::ranges::range_value_t<R>>>;

}  // namespace detail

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
