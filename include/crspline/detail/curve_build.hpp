/// @file
/// @brief Validation of curve input and the construction of knots, tangents and segments.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <vector>

#include "../error.hpp"
#include "../geometry.hpp"
#include "../hermite_segment.hpp"
#include "../options.hpp"
#include "box_tree.hpp"
#include "geometry.hpp"
#include "knot_index.hpp"
#include "power_form.hpp"
#include "vec_math.hpp"

namespace crspline::detail {

// Everything a curve owns. Built completely into a local before the curve
// takes it, so a failed construction leaves nothing behind.
template <glm::length_t L, scalar T, glm::qualifier Q>
struct CurveData {
  std::vector<glm::vec<L, T, Q>> points;
  std::vector<T> knots;                           // points.size() (+1 when closed)
  std::vector<glm::vec<L, T, Q>> tangents;        // d/dx at each point
  std::vector<HermiteSegment<L, T, Q>> segments;  // what segment(i) returns
  std::vector<PowerSegment<L, T, Q>> power;       // what evaluation reads
  KnotIndex<T> index;                             // knots -> segment
  std::vector<T> arc;                             // arc length up to each knot
  std::vector<SpeedMinima<T>> minima;             // where each segment's speed dips
  std::vector<glm::vec<L, T, Q>> box_lo;          // exact box of each segment
  std::vector<glm::vec<L, T, Q>> box_hi;
  BoxTree<L, T, Q> boxes;  // over box_lo, box_hi
};

template <scalar T>
[[nodiscard]] std::optional<CurveError> check_options(CurveOptions<T> const& options,
                                                      bool explicit_knots) noexcept {
  if (!std::isfinite(options.kappa)) {
    return CurveError{ErrorCode::kappa_not_finite, 0, 0, static_cast<double>(options.kappa)};
  }
  if (!(options.alpha >= T(0) && options.alpha <= T(1))) {
    return CurveError{ErrorCode::alpha_out_of_range, 0, 0, static_cast<double>(options.alpha)};
  }
  if (explicit_knots && options.alpha != T(0)) {
    return CurveError{ErrorCode::alpha_with_knots, 0, 0, static_cast<double>(options.alpha)};
  }
  return std::nullopt;
}

template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] std::optional<CurveError> check_points(std::span<glm::vec<L, T, Q> const> points,
                                                     bool closed) noexcept {
  std::size_t const needed = closed ? 3 : 2;
  if (points.size() < needed) {
    return CurveError{ErrorCode::too_few_points, needed, points.size(), 0};
  }
  // The segment index stores 32-bit segment numbers.
  std::size_t const most = std::numeric_limits<std::uint32_t>::max() - 1;
  if (points.size() > most) {
    return CurveError{ErrorCode::too_many_points, most, points.size(), 0};
  }
  for (std::size_t i = 0; i < points.size(); ++i) {
    glm::length_t const c = first_non_finite(points[i]);
    if (c != L) {
      return CurveError{ErrorCode::point_not_finite, i, static_cast<std::size_t>(c),
                        static_cast<double>(points[i][c])};
    }
  }
  return std::nullopt;
}

template <scalar T>
[[nodiscard]] std::optional<CurveError> check_knots(std::span<T const> knots, std::size_t points,
                                                    bool closed) noexcept {
  std::size_t const expected = closed ? points + 1 : points;
  if (knots.size() != expected) {
    return CurveError{ErrorCode::knot_count_mismatch, expected, knots.size(), 0};
  }
  for (std::size_t i = 0; i < knots.size(); ++i) {
    if (!std::isfinite(knots[i])) {
      return CurveError{ErrorCode::knot_not_finite, i, 0, static_cast<double>(knots[i])};
    }
    if (i > 0) {
      if (!(knots[i] > knots[i - 1])) {
        return CurveError{ErrorCode::knots_not_increasing, i, 0, static_cast<double>(knots[i])};
      }
      if (!std::isfinite(knots[i] - knots[i - 1])) {
        return CurveError{ErrorCode::not_representable, i - 1, 0, 0};
      }
    }
  }
  return std::nullopt;
}

// Knots t0 = 0, t(j+1) = t(j) + |p(j+1) - p(j)|^alpha, with the closing
// interval appended for a loop.
template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] std::optional<CurveError> make_knots(std::span<glm::vec<L, T, Q> const> points,
                                                   CurveOptions<T> const& options,
                                                   std::vector<T>& knots) {
  std::size_t const n = points.size();
  std::size_t const intervals = options.closed ? n : n - 1;
  knots.resize(intervals + 1);
  knots[0] = T(0);
  for (std::size_t j = 0; j < intervals; ++j) {
    std::size_t const next = j + 1 == n ? 0 : j + 1;
    T step(1);
    if (options.alpha != T(0)) {
      T const distance = robust_length(points[next] - points[j]);
      if (!std::isfinite(distance)) {
        return CurveError{ErrorCode::not_representable, j, 0, 0};
      }
      step = std::pow(distance, options.alpha);
      if (!(step > T(0))) {
        return CurveError{ErrorCode::zero_knot_interval, j, next, static_cast<double>(distance)};
      }
    }
    knots[j + 1] = knots[j] + step;
    if (!std::isfinite(knots[j + 1])) {
      return CurveError{ErrorCode::not_representable, j, 0, 0};
    }
    if (!(knots[j + 1] > knots[j])) {
      // The step is positive but lost against the size of the knot so far.
      return CurveError{ErrorCode::zero_knot_interval, j, next,
                        static_cast<double>(robust_length(points[next] - points[j]))};
    }
  }
  return std::nullopt;
}

// Derivative with respect to the curve parameter at point j. Interior points
// (every point of a loop) use neighbours a, c at intervals h0 before and h1
// after; the open ends use the seed's end rule kappa (p1 - p0) / (x1 - x0).
template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] glm::vec<L, T, Q> tangent_at(std::span<glm::vec<L, T, Q> const> points,
                                           std::span<T const> knots, std::size_t j,
                                           CurveOptions<T> const& options) noexcept {
  std::size_t const n = points.size();
  T const kappa = options.kappa;
  if (!options.closed && j == 0) {
    return (kappa / (knots[1] - knots[0])) * (points[1] - points[0]);
  }
  if (!options.closed && j == n - 1) {
    return (kappa / (knots[n - 1] - knots[n - 2])) * (points[n - 1] - points[n - 2]);
  }
  std::size_t const prev = j == 0 ? n - 1 : j - 1;
  std::size_t const next = j + 1 == n ? 0 : j + 1;
  // For a loop the interval before point 0 is the closing one, knots[n-1]..knots[n].
  T const h0 = j == 0 ? knots[n] - knots[n - 1] : knots[j] - knots[j - 1];
  T const h1 = knots[j + 1] - knots[j];
  glm::vec<L, T, Q> const& a = points[prev];
  glm::vec<L, T, Q> const& b = points[j];
  glm::vec<L, T, Q> const& c = points[next];
  if (options.alpha == T(0)) {
    // The seed's 2 kappa (p(j+1) - p(j-1)) / (x(j+1) - x(j-1)).
    return (T(2) * kappa / (h0 + h1)) * (c - a);
  }
  // Barry-Goldman / Yuksel: slope at t(j) of the parabola through a, b, c.
  glm::vec<L, T, Q> const slope =
      (h1 / (h0 + h1)) * ((b - a) / h0) + (h0 / (h0 + h1)) * ((c - b) / h1);
  return (T(2) * kappa) * slope;
}

// True when no evaluation of the segment can overflow: for every derivative
// order, the sum of the coefficients' magnitudes (a bound for every t in
// [0, 1] and for every Horner step) stays finite after the chain rule.
template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] bool derivatives_representable(PowerSegment<L, T, Q> const& a, T h) noexcept {
  for (glm::length_t c = 0; c < L; ++c) {
    T const m0 = std::fabs(a[0][c]);
    T const m1 = std::fabs(a[1][c]);
    T const m2 = std::fabs(a[2][c]);
    T const m3 = std::fabs(a[3][c]);
    T const bounds[4] = {m0 + m1 + m2 + m3, m1 + T(2) * m2 + T(3) * m3,
                         chain_rule<2>(T(2) * m2 + T(6) * m3, h), chain_rule<3>(T(6) * m3, h)};
    if (!std::isfinite(bounds[0]) || !std::isfinite(chain_rule<1>(bounds[1], h)) ||
        !std::isfinite(bounds[2]) || !std::isfinite(bounds[3])) {
      return false;
    }
  }
  return true;
}

// Fills data from input the caller has already checked. Only overflow in
// the derived quantities can still fail here.
template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] std::optional<CurveError> build_segments(CurveOptions<T> const& options,
                                                       CurveData<L, T, Q>& data) {
  std::span<glm::vec<L, T, Q> const> const points(data.points);
  std::span<T const> const knots(data.knots);
  std::size_t const n = points.size();
  data.tangents.resize(n);
  for (std::size_t j = 0; j < n; ++j) {
    data.tangents[j] = tangent_at(points, knots, j, options);
  }
  std::size_t const count = knots.size() - 1;
  // The span sets the period of a loop and the scale of the knot index.
  if (!std::isfinite(knots.back() - knots.front()) ||
      !std::isfinite(T(2 * count) / (knots.back() - knots.front()))) {
    return CurveError{ErrorCode::not_representable, count - 1, 0, 0};
  }
  data.segments.resize(count);
  data.power.resize(count);
  for (std::size_t j = 0; j < count; ++j) {
    std::size_t const next = j + 1 == n ? 0 : j + 1;
    T const h = knots[j + 1] - knots[j];
    HermiteSegment<L, T, Q> const s{points[j], h * data.tangents[j], points[next],
                                    h * data.tangents[next]};
    if (!all_finite(s.m0) || !all_finite(s.m1) || !all_finite(data.tangents[j])) {
      return CurveError{ErrorCode::not_representable, j, 0, 0};
    }
    data.segments[j] = s;
    data.power[j] = s.to_power();
    if (!derivatives_representable(data.power[j], h)) {
      return CurveError{ErrorCode::not_representable, j, 0, 0};
    }
  }
  data.index = KnotIndex<T>(knots);
  data.box_lo.resize(count);
  data.box_hi.resize(count);
  for (std::size_t j = 0; j < count; ++j) {
    segment_box(data.power[j], data.box_lo[j], data.box_hi[j]);
  }
  data.boxes = BoxTree<L, T, Q>(data.box_lo, data.box_hi);
  // Arc lengths to the default tolerance, relative to each segment's chord
  // (or to the mean chord, for segments much shorter than it).
  data.minima.resize(count);
  for (std::size_t j = 0; j < count; ++j) {
    data.minima[j] = speed_minima(data.power[j]);
  }
  // The chords give the scale of each segment's length cheaply.
  std::vector<T> estimate(count);
  T total(0);
  for (std::size_t j = 0; j < count; ++j) {
    estimate[j] = robust_length(data.segments[j].p1 - data.segments[j].p0);
    total += estimate[j];
  }
  T const tolerance = default_length_tolerance<T>;
  data.arc.resize(count + 1);
  data.arc[0] = T(0);
  for (std::size_t j = 0; j < count; ++j) {
    T const scale = std::fmax(estimate[j], total / T(count));
    data.arc[j + 1] =
        data.arc[j] + segment_length(data.power[j], data.minima[j], T(0), T(1), tolerance * scale);
  }
  if (!std::isfinite(data.arc[count])) {
    return CurveError{ErrorCode::not_representable, count - 1, 0, 0};
  }
  return std::nullopt;
}

// The points-only construction: checks, then chord-length knots, then segments.
template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] std::optional<CurveError> build(std::span<glm::vec<L, T, Q> const> points,
                                              CurveOptions<T> const& options,
                                              CurveData<L, T, Q>& out) {
  if (auto e = check_options(options, false)) {
    return e;
  }
  if (auto e = check_points(points, options.closed)) {
    return e;
  }
  CurveData<L, T, Q> data;
  if (auto e = make_knots(points, options, data.knots)) {
    return e;
  }
  data.points.assign(points.begin(), points.end());
  if (auto e = build_segments(options, data)) {
    return e;
  }
  out = std::move(data);
  return std::nullopt;
}

// The key-frame construction: the caller's knots, checked, then segments.
template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] std::optional<CurveError> build(std::span<T const> knots,
                                              std::span<glm::vec<L, T, Q> const> points,
                                              CurveOptions<T> const& options,
                                              CurveData<L, T, Q>& out) {
  if (auto e = check_options(options, true)) {
    return e;
  }
  if (auto e = check_points(points, options.closed)) {
    return e;
  }
  if (auto e = check_knots(knots, points.size(), options.closed)) {
    return e;
  }
  CurveData<L, T, Q> data;
  data.knots.assign(knots.begin(), knots.end());
  data.points.assign(points.begin(), points.end());
  if (auto e = build_segments(options, data)) {
    return e;
  }
  out = std::move(data);
  return std::nullopt;
}

}  // namespace crspline::detail
