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

#include "concepts.hpp"
#include "detail/curve_build.hpp"
#include "detail/power_form.hpp"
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
        T r = std::fmod(x - lo, period);
        if (r < T(0)) {
          r += period;
        }
        x = std::min(lo + r, hi);
      }
      return x;
    }
    return x < lo ? lo : (x > hi ? hi : x);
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
      return detail::inverse_power<Order>(h) *
             detail::evaluate_power<Order>(data_.power[j], (x - k0) / h);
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
