/// @file
/// @brief The C2 cubic spline rule: tangents from a tridiagonal (or, for a loop, cyclic
/// tridiagonal) system with natural, not-a-knot, clamped, given or periodic ends.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "../concepts.hpp"
#include "../config.hpp"
#include "../error.hpp"
#include "glm_vectors.hpp"
#include "memory.hpp"

CRSPLINE_NAMESPACE_BEGIN
namespace detail {

// One end of an open spline: the derivative given (clamped is a given zero),
// the second derivative zero (natural), or the third derivative continuous
// one knot in (not-a-knot).
enum class EndRule { derivative, natural, not_a_knot };

template <glm::length_t L, scalar T, glm::qualifier Q>
struct SplineEndCondition {
  EndRule rule = EndRule::natural;
  glm::vec<L, T, Q> derivative{};  // for EndRule::derivative
};

// The tangents s of the C2 spline through points on knots: with intervals
// h(i) and slopes m(i), every interior row is
//   h(i) s(i-1) + 2 (h(i-1) + h(i)) s(i) + h(i-1) s(i+1) = 3 (h(i) m(i-1) + h(i-1) m(i)),
// the continuity of the second derivative at knot i, and the ends close the
// system (the rows scipy's CubicSpline writes, so that the two agree). The
// Thomas algorithm, with the right-hand sides stored in out; the rows are
// diagonally dominant except not-a-knot's first, whose elimination leaves
// the pivot h0 + h1.
template <glm::length_t L, scalar T, glm::qualifier Q>
void open_spline_tangents(std::span<glm::vec<L, T, Q> const> p, std::span<T const> x,
                          SplineEndCondition<L, T, Q> const& start,
                          SplineEndCondition<L, T, Q> const& end,
                          std::span<glm::vec<L, T, Q>> out) {
  using vec = glm::vec<L, T, Q>;
  std::size_t const n = p.size();
  auto const h = [&](std::size_t i) { return x[i + 1] - x[i]; };
  auto const m = [&](std::size_t i) { return (p[i + 1] - p[i]) / h(i); };
  if (n == 3 && start.rule == EndRule::not_a_knot && end.rule == EndRule::not_a_knot) {
    // Not-a-knot on three points is the parabola through them (scipy's case too).
    vec const s1 = (h(1) * m(0) + h(0) * m(1)) / (h(0) + h(1));
    out[0] = T(2) * m(0) - s1;
    out[1] = s1;
    out[2] = T(2) * m(1) - s1;
    return;
  }
  // Row i: a s(i-1) + b s(i) + c s(i+1) = r.
  Buffer<T> c_prime(n);
  auto const solve_row = [&](std::size_t i, T a, T b, T c, vec const& r) {
    T const pivot = i == 0 ? b : b - a * c_prime[i - 1];
    c_prime[i] = c / pivot;
    out[i] = (i == 0 ? r : r - a * out[i - 1]) / pivot;
  };
  // On two points not-a-knot takes the chord's slope (a straight line), as scipy does.
  EndRule const first =
      n == 2 && start.rule == EndRule::not_a_knot ? EndRule::derivative : start.rule;
  EndRule const last = n == 2 && end.rule == EndRule::not_a_knot ? EndRule::derivative : end.rule;
  switch (first) {
    case EndRule::derivative:
      solve_row(0, T(0), T(1), T(0), start.rule == EndRule::not_a_knot ? m(0) : start.derivative);
      break;
    case EndRule::natural:
      solve_row(0, T(0), T(2), T(1), T(3) * m(0));
      break;
    case EndRule::not_a_knot: {
      T const d = x[2] - x[0];
      solve_row(0, T(0), h(1), d, ((h(0) + T(2) * d) * h(1) * m(0) + h(0) * h(0) * m(1)) / d);
      break;
    }
  }
  for (std::size_t i = 1; i + 1 < n; ++i) {
    solve_row(i, h(i), T(2) * (h(i - 1) + h(i)), h(i - 1),
              T(3) * (h(i) * m(i - 1) + h(i - 1) * m(i)));
  }
  std::size_t const k = n - 1;
  switch (last) {
    case EndRule::derivative:
      solve_row(k, T(0), T(1), T(0), end.rule == EndRule::not_a_knot ? m(k - 1) : end.derivative);
      break;
    case EndRule::natural:
      solve_row(k, T(1), T(2), T(0), T(3) * m(k - 1));
      break;
    case EndRule::not_a_knot: {
      T const d = x[k] - x[k - 2];
      solve_row(k, d, h(k - 2), T(0),
                (h(k - 1) * h(k - 1) * m(k - 2) + (T(2) * d + h(k - 1)) * h(k - 2) * m(k - 1)) / d);
      break;
    }
  }
  for (std::size_t i = k; i-- > 0;) {
    out[i] = out[i] - c_prime[i] * out[i + 1];
  }
}

// The periodic spline of a loop: n points, n + 1 knots, the same row at
// every point with cyclic neighbours. The two corners of the cyclic
// tridiagonal matrix are removed by Sherman-Morrison: two Thomas solves of
// the tridiagonal part, one for the right-hand sides and one for the
// correction.
template <glm::length_t L, scalar T, glm::qualifier Q>
void periodic_spline_tangents(std::span<glm::vec<L, T, Q> const> p, std::span<T const> x,
                              std::span<glm::vec<L, T, Q>> out) {
  using vec = glm::vec<L, T, Q>;
  std::size_t const n = p.size();
  auto const h = [&](std::size_t i) { return x[i + 1] - x[i]; };  // i = n - 1: the closing one
  auto const m = [&](std::size_t i) { return (p[i + 1 == n ? 0 : i + 1] - p[i]) / h(i); };
  // Row i: h(i) s(i-1) + 2 (h(i-1) + h(i)) s(i) + h(i-1) s(i+1), cyclically.
  auto const below = [&](std::size_t i) { return h(i); };
  auto const diagonal = [&](std::size_t i) { return T(2) * (h(i == 0 ? n - 1 : i - 1) + h(i)); };
  auto const above = [&](std::size_t i) { return h(i == 0 ? n - 1 : i - 1); };
  auto const rhs = [&](std::size_t i) {
    std::size_t const before = i == 0 ? n - 1 : i - 1;
    return T(3) * (h(i) * m(before) + h(before) * m(i));
  };
  T const alpha = below(0);     // row 0's coefficient of s(n-1)
  T const beta = above(n - 1);  // row n-1's coefficient of s(0)
  T const gamma = -diagonal(0);
  Buffer<T> scratch(2 * n);
  std::span<T> const c_prime(scratch.data(), n);
  std::span<T> const z(scratch.data() + n, n);
  for (std::size_t i = 0; i < n; ++i) {
    T b = diagonal(i);
    if (i == 0) {
      b -= gamma;
    } else if (i == n - 1) {
      b -= alpha * beta / gamma;
    }
    T const a = i == 0 ? T(0) : below(i);
    T const c = i == n - 1 ? T(0) : above(i);
    T const pivot = i == 0 ? b : b - a * c_prime[i - 1];
    c_prime[i] = c / pivot;
    vec const r = rhs(i);
    T const u = i == 0 ? gamma : (i == n - 1 ? beta : T(0));
    out[i] = (i == 0 ? r : r - a * out[i - 1]) / pivot;
    z[i] = (i == 0 ? u : u - a * z[i - 1]) / pivot;
  }
  for (std::size_t i = n - 1; i-- > 0;) {
    out[i] = out[i] - c_prime[i] * out[i + 1];
    z[i] = z[i] - c_prime[i] * z[i + 1];
  }
  // x = y - (v . y) / (1 + v . z) z with v = (1, 0, ..., 0, alpha / gamma).
  vec const vy = out[0] + (alpha / gamma) * out[n - 1];
  T const vz = z[0] + (alpha / gamma) * z[n - 1];
  vec const factor = vy / (T(1) + vz);
  for (std::size_t i = 0; i < n; ++i) {
    out[i] = out[i] - z[i] * factor;
  }
}

}  // namespace detail
CRSPLINE_NAMESPACE_END
