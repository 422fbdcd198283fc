/// @file
/// @brief The Akima rule (Akima 1970, as scipy 1.10's `Akima1DInterpolator`): tangents
/// from the four nearest slopes, weighted by how much the slopes change.
#pragma once

#include <cmath>
#include <cstddef>
#include <span>

#include "../concepts.hpp"
#include <glm/common.hpp>

#include "glm_vectors.hpp"

namespace crspline::detail {

// Akima tangents of an open curve, every component on its own. Slope i is
// that of interval i; two more are extended linearly past each end
// (m(-1) = 2 m(0) - m(1), m(-2) = 2 m(-1) - m(0)). At point i, with
// f1 = |m(i+1) - m(i)| and f2 = |m(i-1) - m(i-2)|, the tangent is
// (f1 m(i-1) + f2 m(i)) / (f1 + f2). Where f1 + f2 is not above 1e-9 of
// its largest value over the whole curve (all components, as scipy compares
// it), the slopes pair up, m(i-2) ~ m(i-1) and m(i) ~ m(i+1), and the
// tangent is the mean of m(i-2) and m(i+1), as scipy writes it (with f1 +
// f2 = 0 exactly, the mean of m(i-1) and m(i)). Two points give the
// straight line.
template <glm::length_t L, scalar T, glm::qualifier Q>
void akima_tangents(std::span<glm::vec<L, T, Q> const> p, std::span<T const> x,
                    std::span<glm::vec<L, T, Q>> out) noexcept {
  using vec = glm::vec<L, T, Q>;
  std::size_t const n = p.size();
  std::size_t const slopes = n - 1;
  // m(i) for i in [-2, n]: the n - 1 slopes and the extensions.
  auto const inner = [&](std::size_t i) { return (p[i + 1] - p[i]) / (x[i + 1] - x[i]); };
  vec const first = inner(0);
  vec const second = slopes > 1 ? inner(1) : first;
  vec const last = inner(slopes - 1);
  vec const before_last = slopes > 1 ? inner(slopes - 2) : last;
  vec const ext_m1 = T(2) * first - second;
  vec const ext_m2 = T(2) * ext_m1 - first;
  vec const ext_n = T(2) * last - before_last;       // m(n - 1)
  vec const ext_n1 = T(2) * ext_n - last;            // m(n)
  auto const slope = [&](std::ptrdiff_t i) -> vec {
    if (i == -2) {
      return ext_m2;
    }
    if (i == -1) {
      return ext_m1;
    }
    auto const u = static_cast<std::size_t>(i);
    if (u < slopes) {
      return inner(u);
    }
    return u == slopes ? ext_n : ext_n1;
  };
  // First pass: the weights' denominators into out, and their largest value.
  T largest(0);
  for (std::size_t i = 0; i < n; ++i) {
    auto const k = static_cast<std::ptrdiff_t>(i);
    vec const f = glm::abs(slope(k + 1) - slope(k)) + glm::abs(slope(k - 1) - slope(k - 2));
    for (glm::length_t c = 0; c < L; ++c) {
      largest = f[c] > largest ? f[c] : largest;
    }
    out[i] = f;
  }
  T const threshold = T(1e-9) * largest;
  for (std::size_t i = 0; i < n; ++i) {
    auto const k = static_cast<std::ptrdiff_t>(i);
    vec const m_2 = slope(k - 2);
    vec const m_1 = slope(k - 1);
    vec const m0 = slope(k);
    vec const m1 = slope(k + 1);
    vec const f1 = glm::abs(m1 - m0);
    vec const f2 = glm::abs(m_1 - m_2);
    vec t;
    for (glm::length_t c = 0; c < L; ++c) {
      T const f12 = out[i][c];
      t[c] = f12 > threshold ? (f1[c] * m_1[c] + f2[c] * m0[c]) / f12
                             : T(0.5) * (m1[c] + m_2[c]);
    }
    out[i] = t;
  }
}

}  // namespace crspline::detail
