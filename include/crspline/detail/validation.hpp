/// @file
/// @brief Validation of curve input: options, point counts, finite points, increasing knots.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>

#include "../concepts.hpp"
#include "../config.hpp"
#include "../error.hpp"
#include "../options.hpp"
#include "glm_vectors.hpp"
#include "vec_math.hpp"

CRSPLINE_NAMESPACE_BEGIN
namespace detail {

// A loop wraps, so it has nothing to extrapolate.
[[nodiscard]] inline std::optional<CurveError> check_extrapolation(Extrapolation before,
                                                                   Extrapolation after,
                                                                   bool closed) noexcept {
  if (closed && (before != Extrapolation::clamp || after != Extrapolation::clamp)) {
    return CurveError{ErrorCode::extrapolation_on_loop, before != Extrapolation::clamp ? 0u : 1u, 0,
                      0};
  }
  return std::nullopt;
}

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
  return check_extrapolation(options.before, options.after, options.closed);
}

// Every coordinate finite: one branch-free pass first; only a failure looks
// for the vector and component to name, with the code `not_finite`.
template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] std::optional<CurveError> check_finite(std::span<glm::vec<L, T, Q> const> vectors,
                                                     ErrorCode not_finite) noexcept {
  static_assert(sizeof(glm::vec<L, T, Q>) == L * sizeof(T));
  if (vectors.empty() || std::isfinite(largest_magnitude(&vectors[0][0], vectors.size() * L))) {
    return std::nullopt;
  }
  for (std::size_t i = 0; i < vectors.size(); ++i) {
    glm::length_t const c = first_non_finite(vectors[i]);
    if (c != L) {
      return CurveError{not_finite, i, static_cast<std::size_t>(c),
                        static_cast<double>(vectors[i][c])};
    }
  }
  return std::nullopt;
}

// How many points a curve takes: at least 2 (3 for a loop), and few enough
// for the segment index's 32-bit segment numbers.
[[nodiscard]] inline std::optional<CurveError> check_point_count(std::size_t n,
                                                                 bool closed) noexcept {
  std::size_t const needed = closed ? 3 : 2;
  if (n < needed) {
    return CurveError{ErrorCode::too_few_points, needed, n, 0};
  }
  std::size_t const most = std::numeric_limits<std::uint32_t>::max() - 1;
  if (n > most) {
    return CurveError{ErrorCode::too_many_points, most, n, 0};
  }
  return std::nullopt;
}

template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] std::optional<CurveError> check_points(std::span<glm::vec<L, T, Q> const> points,
                                                     bool closed) noexcept {
  if (auto e = check_point_count(points.size(), closed)) {
    return e;
  }
  return check_finite(points, ErrorCode::point_not_finite);
}

template <scalar T>
[[nodiscard]] std::optional<CurveError> check_knots(std::span<T const> knots, std::size_t points,
                                                    bool closed) noexcept {
  std::size_t const expected = closed ? points + 1 : points;
  if (knots.size() != expected) {
    return CurveError{ErrorCode::knot_count_mismatch, expected, knots.size(), 0};
  }
  // One branch-free pass first: every step positive and finite (which makes
  // every knot after the first finite too); only a failure looks for the
  // knot to name.
  bool fine = knots.empty() || std::isfinite(knots[0]);
  for (std::size_t i = 1; i < knots.size(); ++i) {
    T const step = knots[i] - knots[i - 1];
    fine &= step > T(0) && step <= std::numeric_limits<T>::max();
  }
  if (fine) {
    return std::nullopt;
  }
  for (std::size_t i = 0; i < knots.size(); ++i) {
    if (!std::isfinite(knots[i])) {
      return CurveError{ErrorCode::knot_not_finite, i, 0, static_cast<double>(knots[i])};
    }
    if (i > 0) {
      if (!(knots[i] > knots[i - 1])) {
        CurveError e{ErrorCode::knots_not_increasing, i, 0, static_cast<double>(knots[i])};
        e.lower = static_cast<double>(knots[i - 1]);
        return e;
      }
      if (!std::isfinite(knots[i] - knots[i - 1])) {
        return CurveError{ErrorCode::not_representable, i - 1, 0, 0};
      }
    }
  }
  return std::nullopt;
}

// Explicit tangents: one per point, all finite; `not_finite` is the code
// that names which list failed.
template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] std::optional<CurveError> check_tangents(std::span<glm::vec<L, T, Q> const> tangents,
                                                       std::size_t points,
                                                       ErrorCode not_finite) noexcept {
  if (tangents.size() != points) {
    return CurveError{ErrorCode::tangent_count_mismatch, points, tangents.size(), 0};
  }
  return check_finite(tangents, not_finite);
}

// Names what refused the input in the error's message.
[[nodiscard]] inline std::optional<CurveError> from_source(std::optional<CurveError> error,
                                                           char const* source) noexcept {
  if (error) {
    error->source = source;
  }
  return error;
}

}  // namespace detail
CRSPLINE_NAMESPACE_END
