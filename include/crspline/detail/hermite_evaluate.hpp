/// @file
/// @brief Single-point evaluation of a piecewise cubic Hermite curve, as free functions over
/// `HermiteView`, the read-only view of what evaluation reads.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <span>

#include "../concepts.hpp"
#include "../config.hpp"
#include "../options.hpp"
#include "algorithm.hpp"
#include "glm_vectors.hpp"
#include "memory.hpp"
#include "power_form.hpp"
#include "segment_lookup.hpp"

CRSPLINE_NAMESPACE_BEGIN
namespace detail {

// What evaluation reads: segment j runs from points[j] to points[j + 1] (to
// points[0] for the closing segment of a loop) over [knots[j], knots[j + 1]],
// with derivatives tangents[j] at its start and in_tangents[j + 1] at its end
// with respect to the curve parameter. `power` holds each segment's power
// coefficients a1..a3 (a0 is its point) in the in-cache layout and is empty
// in the compact one, where evaluation makes them from the Hermite data.
// `modes` holds each segment's interpolation on a curve with per-key
// interpolation and is empty otherwise (every segment cubic). Empty spans
// (no knots) evaluate to NaN.
template <glm::length_t L, scalar T, glm::qualifier Q>
struct HermiteView {
  using vec_type = glm::vec<L, T, Q>;
  using Power = std::array<vec_type, 3>;

  std::span<vec_type const> points;
  std::span<vec_type const> tangents;
  std::span<vec_type const> in_tangents;
  std::span<Power const> power;
  std::span<T const> knots;
  std::span<Interpolation const> modes;
  KnotIndex<T> index;
  bool closed = false;
  Extrapolation before = Extrapolation::clamp;  // open curves only: a loop wraps
  Extrapolation after = Extrapolation::clamp;
  // Where the tangents are the uniform Catmull-Rom rule's on the knots 0, 1,
  // 2, ... (kappa (p(i+1) - p(i-1)), and kappa (p1 - p0) at an open curve's
  // ends), its kappa: the compact layout then makes a segment's tangents from
  // its four points (rule_tangent) instead of reading them, which is the same
  // value and half the bytes. NaN: the tangents are read.
  T neighbour_kappa = std::numeric_limits<T>::quiet_NaN();

  [[nodiscard]] std::size_t segment_count() const noexcept {
    return knots.empty() ? 0 : knots.size() - 1;
  }
  // The point segment j ends at.
  [[nodiscard]] std::size_t next(std::size_t j) const noexcept {
    return j + 1 == points.size() ? 0 : j + 1;
  }
  // Knot j, without reading it on the knots 0, 1, 2, ...: one cache miss
  // fewer for a random parameter on a long uniform curve.
  [[nodiscard]] T knot(std::size_t j) const noexcept { return index.unit() ? T(j) : knots[j]; }
  [[nodiscard]] Interpolation mode(std::size_t j) const noexcept {
    return modes.empty() ? Interpolation::cubic : modes[j];
  }
  // A compact curve of the uniform rule: its values are made from its
  // points alone (no power form stored, the tangents not read).
  [[nodiscard]] bool from_points() const noexcept {
    return power.empty() && !std::isnan(neighbour_kappa);
  }
};

template <scalar T>
[[nodiscard]] constexpr T quiet_nan() noexcept {
  return std::numeric_limits<T>::quiet_NaN();
}

// Tangent i by the rule neighbour_kappa names, written as the rule writes it
// on the knots 0, 1, 2, ... (2 kappa / 2 and kappa / 1 are kappa exactly), so
// that it is the stored tangent, bit for bit.
template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] CRSPLINE_DETAIL_INLINE glm::vec<L, T, Q> rule_tangent(HermiteView<L, T, Q> const& v,
                                                                    std::size_t i) noexcept {
  std::span<glm::vec<L, T, Q> const> const p = v.points;
  std::size_t const n = p.size();
  T const kappa = v.neighbour_kappa;
  if (!v.closed && i == 0) {
    return kappa * (p[1] - p[0]);
  }
  if (!v.closed && i + 1 == n) {
    return kappa * (p[n - 1] - p[n - 2]);
  }
  return kappa * (p[i + 1 == n ? 0 : i + 1] - p[i == 0 ? n - 1 : i - 1]);
}

// The tangents leaving point j and arriving at point next: read, or made by
// the view's rule.
template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] CRSPLINE_DETAIL_INLINE std::array<glm::vec<L, T, Q>, 2> segment_tangents(
    HermiteView<L, T, Q> const& v, std::size_t j, std::size_t next) noexcept {
  if (!std::isnan(v.neighbour_kappa)) {
    return {rule_tangent(v, j), rule_tangent(v, next)};
  }
  return {v.tangents[j], v.in_tangents[next]};
}

// Segment j's Hermite controls on its unit parameter, p0, m0, p1, m1: the
// tangents times the knot interval (the chain rule). A held segment is the
// segment from p0 to p0 with zero tangents, a linear one has the chord as
// both tangents. j is clamped to the last segment; there must be one.
template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] std::array<glm::vec<L, T, Q>, 4> controls(HermiteView<L, T, Q> const& v,
                                                        std::size_t j) noexcept {
  j = detail::smaller(j, v.knots.size() - 2);
  std::size_t const next = v.next(j);
  switch (v.mode(j)) {
    case Interpolation::constant:
      return {v.points[j], glm::vec<L, T, Q>(T(0)), v.points[j], glm::vec<L, T, Q>(T(0))};
    case Interpolation::linear: {
      glm::vec<L, T, Q> const chord = v.points[next] - v.points[j];
      return {v.points[j], chord, v.points[next], chord};
    }
    case Interpolation::cubic:
    default: {
      T const h = v.knots[j + 1] - v.knots[j];
      return {v.points[j], h * v.tangents[j], v.points[next], h * v.in_tangents[next]};
    }
  }
}

// The a1..a3 of segment j when it is not cubic, on the points `points` (the
// view's, or a build's source before they are copied): zero (held), the
// chord and zeros (linear), so that a linear segment is p0 + t (p1 - p0)
// exactly as written.
template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] std::array<glm::vec<L, T, Q>, 3> moded_power(
    HermiteView<L, T, Q> const& v, std::span<glm::vec<L, T, Q> const> points,
    std::size_t j) noexcept {
  glm::vec<L, T, Q> const zero(T(0));
  if (v.mode(j) == Interpolation::constant) {
    return {zero, zero, zero};
  }
  return {points[v.next(j)] - points[j], zero, zero};
}

// Segment j's a1..a3, of interval h: read back in the in-cache layout, made
// by the same arithmetic (hermite_to_power) in the compact one, so both
// layouts give the same values.
template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] CRSPLINE_DETAIL_INLINE std::array<glm::vec<L, T, Q>, 3> upper_power(
    HermiteView<L, T, Q> const& v, std::size_t j, T h) noexcept {
  if (!v.power.empty()) {
    return v.power[j];
  }
  if (v.mode(j) != Interpolation::cubic) [[unlikely]] {
    return moded_power(v, v.points, j);
  }
  std::size_t const next = v.next(j);
  std::array<glm::vec<L, T, Q>, 2> const m = segment_tangents(v, j, next);
  PowerSegment<L, T, Q> const a = hermite_to_power(v.points[j], h * m[0], v.points[next], h * m[1]);
  return {a[1], a[2], a[3]};
}

// The same coefficients written axis by axis into `upper`, each value stored
// as it is made: for the batch kernels, which load them from memory, and whose
// wide loads wait on the narrow stores of a copy made from whole vectors
// (store forwarding fails). For single values the whole-vector form above
// stays in registers.
template <glm::length_t L, scalar T, glm::qualifier Q>
CRSPLINE_DETAIL_INLINE void write_upper_power(HermiteView<L, T, Q> const& v, std::size_t j, T h,
                                              std::array<glm::vec<L, T, Q>, 3>& upper) noexcept {
  if (v.mode(j) != Interpolation::cubic) [[unlikely]] {
    upper = moded_power(v, v.points, j);
    return;
  }
  using axis = glm::vec<1, T, Q>;
  std::size_t const next = v.next(j);
  std::array<glm::vec<L, T, Q>, 2> const m = segment_tangents(v, j, next);
  for (glm::length_t c = 0; c < L; ++c) {
    PowerSegment<1, T, Q> const a = hermite_to_power(axis(v.points[j][c]), axis(h * m[0][c]),
                                                     axis(v.points[next][c]), axis(h * m[1][c]));
    for (std::size_t k = 0; k < 3; ++k) {
      upper[k][c] = a[k + 1].x;
    }
  }
}

// The weights of the four points at t (neighbour_position's).
template <scalar T>
[[nodiscard]] CRSPLINE_DETAIL_INLINE std::array<T, 4> neighbour_weights(T t, T kappa) noexcept {
  T const t2 = t * t;
  T const t3 = t2 * t;
  T const h00 = T(2) * t3 - T(3) * t2 + T(1);
  T const h10 = t3 - T(2) * t2 + t;
  T const h01 = T(3) * t2 - T(2) * t3;
  T const h11 = t3 - t2;
  return {-kappa * h10, h00 - kappa * h11, h01 + kappa * h10, kappa * h11};
}

// The position at t in [0, 1) on segment j of a compact curve whose tangents
// are the uniform rule's (neighbour_kappa), j not at an open curve's end:
// the Hermite basis on the segment's four points, each point weighted once
// (the tangents kappa (p2 - p0) and kappa (p3 - p1) folded in), which reads
// those 48 bytes and no more.
template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] CRSPLINE_DETAIL_INLINE glm::vec<L, T, Q> neighbour_position(
    HermiteView<L, T, Q> const& v, std::size_t j, T t) noexcept {
  std::span<glm::vec<L, T, Q> const> const p = v.points;
  std::size_t const n = p.size();
  std::size_t const i0 = j == 0 ? n - 1 : j - 1;
  std::size_t const i2 = j + 1 == n ? 0 : j + 1;
  std::size_t const i3 = i2 + 1 == n ? 0 : i2 + 1;
  std::array<T, 4> const w = neighbour_weights(t, v.neighbour_kappa);
  return w[0] * p[i0] + w[1] * p[j] + w[2] * p[i2] + w[3] * p[i3];
}

// Segment j's value at parameter x (already in the domain): the unit
// derivative divided by h^Order, the chain rule. Power form is exact at
// t = 0; t = 1 only happens at t_max, where the end point is returned as
// given so that the curve passes exactly through it. The third derivative
// does not depend on x, so NaN is passed on by hand. On the knots 0, 1, 2,
// ... the interval is 1 and divides nothing.
template <int Order, glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] CRSPLINE_DETAIL_INLINE glm::vec<L, T, Q> evaluate_in(HermiteView<L, T, Q> const& v,
                                                                   std::size_t j, T x) noexcept {
  bool const unit = v.index.unit();
  T const k0 = v.knot(j);
  T const k1 = v.knot(j + 1);
  T const h = k1 - k0;
  if constexpr (Order == 0) {
    if (x == k1) [[unlikely]] {
      return v.points[v.next(j)];
    }
    if (v.from_points() && (v.closed || (j > 0 && j + 2 < v.points.size()))) {
      return neighbour_position(v, j, x - k0);
    }
  }
  if constexpr (Order == 3) {
    if (std::isnan(x)) [[unlikely]] {
      return glm::vec<L, T, Q>(quiet_nan<T>());
    }
  }
  T const t = unit ? x - k0 : (x - k0) / h;
  glm::vec<L, T, Q> const value = evaluate_power<Order>(v.points[j], upper_power(v, j, h), t);
  if constexpr (Order == 0) {
    return value;
  } else {
    return unit ? value : chain_rule<Order>(value, h);
  }
}

// p + s d, where a zero component of d stays p's even when s is infinite.
template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] glm::vec<L, T, Q> along_tangent(glm::vec<L, T, Q> const& p,
                                              glm::vec<L, T, Q> const& d, T s) noexcept {
  glm::vec<L, T, Q> out = p;
  for (glm::length_t c = 0; c < L; ++c) {
    if (d[c] != T(0)) {
      out[c] += s * d[c];
    }
  }
  return out;
}

// The cycling modes: x = a + k P + r with r in [0, P), read at a + r
// (cycle, cycle_offset, and oscillate on even laps) or at b - r
// (oscillate on odd laps, where odd derivatives change sign).
// An infinite x has no lap and gives NaN.
template <int Order, glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] glm::vec<L, T, Q> repeated(HermiteView<L, T, Q> const& v, T x,
                                         Extrapolation mode) noexcept {
  T const lo = v.knots.front();
  T const hi = v.knots.back();
  T const offset = x - lo;
  if (!std::isfinite(offset)) {
    return glm::vec<L, T, Q>(quiet_nan<T>());
  }
  auto const [laps, r] = whole_laps(offset, hi - lo);
  bool const backwards = mode == Extrapolation::oscillate && std::fmod(laps, T(2)) != T(0);
  T const at = backwards ? hi - r : detail::smaller(lo + r, hi);
  glm::vec<L, T, Q> value = evaluate_in<Order>(v, v.index.find(v.knots, at), at);
  if (backwards && Order % 2 == 1) {
    value = -value;
  }
  if constexpr (Order == 0) {
    if (mode == Extrapolation::cycle_offset) {
      value += laps * (v.points[v.points.size() - 1] - v.points[0]);
    }
  }
  return value;
}

// The value at x outside [t_min, t_max] (or NaN): a loop wraps, an open
// curve follows its extrapolation on that side. Out of line: the rare path.
template <int Order, glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] [[gnu::noinline]] glm::vec<L, T, Q> outside(HermiteView<L, T, Q> const& v,
                                                          T x) noexcept {
  using vec_type = glm::vec<L, T, Q>;
  T const lo = v.knots.front();
  T const hi = v.knots.back();
  if (std::isnan(x)) {
    return vec_type(quiet_nan<T>());
  }
  if (v.closed) {
    T const w = outside_domain(x, lo, hi, true);
    return evaluate_in<Order>(v, v.index.find(v.knots, w), w);
  }
  bool const low = x < lo;
  T const end = low ? lo : hi;
  std::size_t const end_segment = low ? 0 : v.segment_count() - 1;
  switch (low ? v.before : v.after) {
    case Extrapolation::linear:
      if constexpr (Order == 0) {
        return along_tangent(evaluate_in<0>(v, end_segment, end),
                             evaluate_in<1>(v, end_segment, end), x - end);
      } else if constexpr (Order == 1) {
        return evaluate_in<1>(v, end_segment, end);
      } else {
        return vec_type(T(0));
      }
    case Extrapolation::cycle:
    case Extrapolation::cycle_offset:
    case Extrapolation::oscillate:
      return repeated<Order>(v, x, low ? v.before : v.after);
    case Extrapolation::clamp:
    default:
      if constexpr (Order == 0) {
        return v.points[low ? 0 : v.points.size() - 1];
      } else {
        return vec_type(T(0));
      }
  }
}

// The Order-th derivative at any x: one lookup inside the domain.
template <int Order, glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] CRSPLINE_DETAIL_INLINE glm::vec<L, T, Q> derivative(HermiteView<L, T, Q> const& v,
                                                                  T x) noexcept {
  if (v.knots.empty()) {
    return glm::vec<L, T, Q>(quiet_nan<T>());
  }
  if constexpr (Order == 0) {
    // A compact curve made from its points alone: an interior segment's
    // value at once (the knots are 0, 1, 2, ...; evaluate_in's value).
    if (v.from_points() && x >= T(1) && x < T(v.points.size()) - T(2)) {
      auto const j = static_cast<std::size_t>(x);
      return neighbour_position(v, j, x - T(j));
    }
  }
  if (x >= v.knots.front() && x <= v.knots.back()) [[likely]] {
    if (v.power.empty() && !v.index.unit()) {
      // The compact lookup reads a knot before it knows the segment: the
      // segment's points and tangents are asked for meanwhile, from the
      // first segment the bucket allows (the answer's, or the line before).
      std::size_t const guess = v.index.first_candidate(x);
      prefetch(v.points.data() + guess);
      prefetch(v.tangents.data() + guess);
    }
    return evaluate_in<Order>(v, v.index.find(v.knots, x), x);
  }
  return outside<Order>(v, x);
}

// The same from a cursor's segment (find_near): the same values.
template <int Order, glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] CRSPLINE_DETAIL_INLINE glm::vec<L, T, Q> derivative(HermiteView<L, T, Q> const& v,
                                                                  T x, std::size_t& at) noexcept {
  if (v.knots.empty()) {
    return glm::vec<L, T, Q>(quiet_nan<T>());
  }
  if (x >= v.knots.front() && x <= v.knots.back()) [[likely]] {
    return evaluate_in<Order>(v, find_near(v.knots, v.index, x, at), x);
  }
  return outside<Order>(v, x);
}

// Position and derivatives 1 to 3 at x from one lookup.
template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] std::array<glm::vec<L, T, Q>, 4> derivatives(HermiteView<L, T, Q> const& v,
                                                           T x) noexcept {
  if (v.knots.empty() || std::isnan(x)) {
    glm::vec<L, T, Q> const nan(quiet_nan<T>());
    return {nan, nan, nan, nan};
  }
  if (!(x >= v.knots.front() && x <= v.knots.back())) [[unlikely]] {
    return {outside<0>(v, x), outside<1>(v, x), outside<2>(v, x), outside<3>(v, x)};
  }
  std::size_t const j = v.index.find(v.knots, x);
  return {evaluate_in<0>(v, j, x), evaluate_in<1>(v, j, x), evaluate_in<2>(v, j, x),
          evaluate_in<3>(v, j, x)};
}

}  // namespace detail
CRSPLINE_NAMESPACE_END
