/// @file
/// @brief The Catmull-Rom rules: knots from the points (uniform, centripetal, chordal) and
/// tangents from the neighbours.
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <span>

#include <glm/geometric.hpp>

#include "../concepts.hpp"
#include "../config.hpp"
#include "../error.hpp"
#include "../options.hpp"
#include "algorithm.hpp"
#include "glm_vectors.hpp"
#include "vec_math.hpp"

CRSPLINE_NAMESPACE_BEGIN
namespace detail {

// |d|^alpha, the knot step from a point to the next. From the squared
// distance where that is a normal number: two square roots for centripetal
// knots, one for chordal ones (each correctly rounded, and several times
// cheaper than pow), pow(d . d, alpha / 2) otherwise. From the scaled
// length where squaring would overflow or underflow.
template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] T knot_step(glm::vec<L, T, Q> const& d, T alpha) noexcept {
  T const d2 = glm::dot(d, d);
  if (d2 >= std::numeric_limits<T>::min() && d2 <= std::numeric_limits<T>::max()) [[likely]] {
    if (alpha == T(0.5)) {
      return std::sqrt(std::sqrt(d2));
    }
    if (alpha == T(1)) {
      return std::sqrt(d2);
    }
    return std::pow(d2, alpha / T(2));
  }
  return std::pow(robust_length(d), alpha);
}

// The knot step |p(next) - p(j)|^alpha (alpha > 0) from point j into step,
// or why there is none: the points coincide (or are too close to give a
// representable step), or are too far apart for T.
template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] std::optional<CurveError> checked_knot_step(std::span<glm::vec<L, T, Q> const> points,
                                                          std::size_t j, std::size_t next, T alpha,
                                                          T& step) noexcept {
  step = knot_step(points[next] - points[j], alpha);
  if (step > T(0) && std::isfinite(step)) {
    return std::nullopt;
  }
  T const distance = robust_length(points[next] - points[j]);
  if (!std::isfinite(distance)) {
    return CurveError{ErrorCode::not_representable, j, 0, 0};
  }
  return CurveError{ErrorCode::zero_knot_interval, j, next, static_cast<double>(distance)};
}

// knots[j + 1] = knots[j] + step, or why it cannot be: the sum overflows, or
// the positive step is lost against the size of the knot so far (uniform
// knots past 2^digits; otherwise points j and next too close for it).
template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] std::optional<CurveError> append_knot(std::span<glm::vec<L, T, Q> const> points,
                                                    std::span<T> knots, std::size_t j,
                                                    std::size_t next, T step,
                                                    bool uniform) noexcept {
  knots[j + 1] = knots[j] + step;
  if (!std::isfinite(knots[j + 1])) {
    return CurveError{ErrorCode::not_representable, j, 0, 0};
  }
  if (knots[j + 1] > knots[j]) {
    return std::nullopt;
  }
  if (uniform) {
    return CurveError{ErrorCode::knot_precision_lost, j + 1,
                      static_cast<std::size_t>(std::numeric_limits<T>::digits),
                      static_cast<double>(knots[j])};
  }
  return CurveError{ErrorCode::zero_knot_interval, j, next,
                    static_cast<double>(robust_length(points[next] - points[j]))};
}

// make_knots for alpha 0.5 and 1, the same values without a branch on the
// data: blocks of 256 steps, each the squared distances, their roots
// several at a time (sqrt_each), and the running sum, while the block is
// in the L1 cache. False, with knots to be overwritten, where a squared
// distance is not a normal number or a sum does not grow: the step by step
// loop then finds which and says why.
template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] bool fast_knots(std::span<glm::vec<L, T, Q> const> points, T alpha,
                              std::span<T> knots) noexcept {
  std::size_t const n = points.size();
  std::size_t const intervals = knots.size() - 1;
  constexpr std::size_t block = 256;
  T low = std::numeric_limits<T>::infinity();
  T high(0);
  bool grows = true;
  knots[0] = T(0);
  for (std::size_t first = 0; first < intervals; first += block) {
    std::size_t const last = detail::smaller(first + block, intervals);
    std::span<T> const steps = knots.subspan(first + 1, last - first);
    for (std::size_t j = first; j < detail::smaller(last, n - 1); ++j) {
      glm::vec<L, T, Q> const d = points[j + 1] - points[j];
      steps[j - first] = glm::dot(d, d);
    }
    if (last == n) {
      glm::vec<L, T, Q> const d = points[0] - points[n - 1];  // a loop's closing step
      steps[n - 1 - first] = glm::dot(d, d);
    }
    for (T const d2 : steps) {
      low = smaller(low, d2);
      high = larger(high, d2);
    }
    sqrt_each(steps.data(), steps.size());
    if (alpha == T(0.5)) {
      sqrt_each(steps.data(), steps.size());
    }
    for (std::size_t j = first; j < last; ++j) {
      T const next = knots[j] + knots[j + 1];
      grows &= next > knots[j];
      knots[j + 1] = next;
    }
  }
  // NaN fails both tests.
  bool const normal = low >= std::numeric_limits<T>::min() && high <= std::numeric_limits<T>::max();
  return normal && grows && std::isfinite(knots[intervals]);
}

// Knots t0 = 0, t(j+1) = t(j) + |p(j+1) - p(j)|^alpha into knots (one per
// point, and the closing knot of a loop).
template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] std::optional<CurveError> make_knots(std::span<glm::vec<L, T, Q> const> points,
                                                   CurveOptions<T> const& options,
                                                   std::span<T> knots) noexcept {
  std::size_t const n = points.size();
  std::size_t const intervals = knots.size() - 1;  // n - 1, or n for a loop
  knots[0] = T(0);
  bool const uniform = options.alpha == T(0);
  if (uniform && intervals < (std::size_t(1) << (std::numeric_limits<T>::digits - 1))) {
    // Uniform knots 0, 1, 2, ...: exact integers in T this far, as the sums below give.
    for (std::size_t j = 1; j <= intervals; ++j) {
      knots[j] = T(j);
    }
    return std::nullopt;
  }
  if ((options.alpha == T(0.5) || options.alpha == T(1)) &&
      fast_knots(points, options.alpha, knots)) {
    return std::nullopt;
  }
  for (std::size_t j = 0; j < intervals; ++j) {
    std::size_t const next = j + 1 == n ? 0 : j + 1;
    T step(1);
    if (!uniform) {
      if (auto e = checked_knot_step(points, j, next, options.alpha, step)) {
        return e;
      }
    }
    if (auto e = append_knot(points, knots, j, next, step, uniform)) {
      return e;
    }
  }
  return std::nullopt;
}

// The Catmull-Rom tangent rule: the derivative with respect to the curve
// parameter at point j. Interior points (every point of a loop) use
// neighbours a, c at intervals h0 before and h1 after; the open ends use the
// Catmull-Rom end rule kappa (p1 - p0) / (x1 - x0).
template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] glm::vec<L, T, Q> catmull_rom_tangent(std::span<glm::vec<L, T, Q> const> points,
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
    // The key-frame rule 2 kappa (p(j+1) - p(j-1)) / (x(j+1) - x(j-1)).
    return (T(2) * kappa / (h0 + h1)) * (c - a);
  }
  // Barry-Goldman / Yuksel: slope at t(j) of the parabola through a, b, c.
  glm::vec<L, T, Q> const slope =
      (h1 / (h0 + h1)) * ((b - a) / h0) + (h0 / (h0 + h1)) * ((c - b) / h1);
  return (T(2) * kappa) * slope;
}

// The tangents of points first..last-1 by the rule above (all of them by
// default). The interior loop repeats the rule's arithmetic operation for
// operation (the values are the same) without its branches for the ends and
// the seam of a loop, which the rule itself computes.
template <glm::length_t L, scalar T, glm::qualifier Q>
void catmull_rom_tangents(std::span<glm::vec<L, T, Q> const> points, std::span<T const> knots,
                          CurveOptions<T> const& options, std::span<glm::vec<L, T, Q>> out,
                          std::size_t first = 0,
                          std::size_t last = std::numeric_limits<std::size_t>::max()) noexcept {
  std::size_t const n = points.size();
  last = detail::smaller(last, n);
  T const kappa = options.kappa;
  std::size_t const begin = detail::larger(first, std::size_t(1));
  std::size_t const end = detail::smaller(last, n - 1);
  if (options.alpha == T(0)) {
    for (std::size_t j = begin; j < end; ++j) {
      T const h0 = knots[j] - knots[j - 1];
      T const h1 = knots[j + 1] - knots[j];
      out[j] = (T(2) * kappa / (h0 + h1)) * (points[j + 1] - points[j - 1]);
    }
  } else {
    for (std::size_t j = begin; j < end; ++j) {
      T const h0 = knots[j] - knots[j - 1];
      T const h1 = knots[j + 1] - knots[j];
      glm::vec<L, T, Q> const& a = points[j - 1];
      glm::vec<L, T, Q> const& b = points[j];
      glm::vec<L, T, Q> const& c = points[j + 1];
      glm::vec<L, T, Q> const slope =
          (h1 / (h0 + h1)) * ((b - a) / h0) + (h0 / (h0 + h1)) * ((c - b) / h1);
      out[j] = (T(2) * kappa) * slope;
    }
  }
  if (first == 0) {
    out[0] = catmull_rom_tangent(points, knots, 0, options);
  }
  if (first < n && last == n) {
    out[n - 1] = catmull_rom_tangent(points, knots, n - 1, options);
  }
}

}  // namespace detail
CRSPLINE_NAMESPACE_END
