/// @file
/// @brief The PCHIP rule (Fritsch-Carlson, as scipy's `PchipInterpolator`): monotone
/// tangents, component by component, that never overshoot the data.
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>
#include <span>

#include "../concepts.hpp"
#include "../config.hpp"
#include "algorithm.hpp"
#include "glm_vectors.hpp"

CRSPLINE_NAMESPACE_BEGIN
namespace detail {

template <scalar T>
[[nodiscard]] constexpr int sign_of(T v) noexcept {
  return (v > T(0)) - (v < T(0));
}

// The end derivative from the two nearest intervals (h0 and slope m0 at the
// end, h1 and m1 next in): the non-centred three-point formula, then kept
// from changing sign and, where the slopes change sign, from exceeding
// 3 |m0| (Moler's pchipend, scipy's _edge_case).
template <scalar T>
[[nodiscard]] T pchip_end(T h0, T h1, T m0, T m1) noexcept {
  T const d = ((T(2) * h0 + h1) * m0 - h0 * m1) / (h0 + h1);
  if (sign_of(d) != sign_of(m0)) {
    return T(0);
  }
  if (sign_of(m0) != sign_of(m1) && std::fabs(d) > T(3) * std::fabs(m0)) {
    return T(3) * m0;
  }
  return d;
}

// Interior derivative between slopes m0 (interval h0 before) and m1 (h1
// after): zero at a local extremum or a flat neighbour, otherwise the
// weighted harmonic mean with w1 = 2 h1 + h0, w2 = h1 + 2 h0.
template <scalar T>
[[nodiscard]] T pchip_interior(T h0, T h1, T m0, T m1) noexcept {
  T const w1 = T(2) * h1 + h0;
  T const w2 = h1 + T(2) * h0;
  // scipy's 1 / ((w1 / m0 + w2 / m1) / (w1 + w2)) with one division fewer,
  // kept only where both slopes are non-zero with one sign (a select, not
  // a branch: which keys are extrema is data).
  T const mean = (w1 + w2) / (w1 / m0 + w2 / m1);
  bool const same_sign = (m0 > T(0) && m1 > T(0)) | (m0 < T(0) && m1 < T(0));
  return same_sign ? mean : T(0);
}

// PCHIP tangents of an open curve, every component on its own, of points
// first..last-1 (all of them by default): two points give the straight line.
template <glm::length_t L, scalar T, glm::qualifier Q>
void pchip_tangents(std::span<glm::vec<L, T, Q> const> p, std::span<T const> x,
                    std::span<glm::vec<L, T, Q>> out, std::size_t first = 0,
                    std::size_t last = std::numeric_limits<std::size_t>::max()) noexcept {
  std::size_t const n = p.size();
  last = detail::smaller(last, n);
  auto const h = [&](std::size_t i) { return x[i + 1] - x[i]; };
  auto const m = [&](std::size_t i) { return (p[i + 1] - p[i]) / h(i); };
  if (n == 2) {
    for (std::size_t i = first; i < last; ++i) {
      out[i] = m(0);
    }
    return;
  }
  // Each slope is computed once and carried to the next point.
  std::size_t const begin = detail::larger(first, std::size_t(1));
  std::size_t const end = detail::smaller(last, n - 1);
  if (begin < end) {
    glm::vec<L, T, Q> m0 = m(begin - 1);
    for (std::size_t i = begin; i < end; ++i) {
      glm::vec<L, T, Q> const m1 = m(i);
      for (glm::length_t c = 0; c < L; ++c) {
        out[i][c] = pchip_interior(h(i - 1), h(i), m0[c], m1[c]);
      }
      m0 = m1;
    }
  }
  if (first == 0) {
    glm::vec<L, T, Q> const first0 = m(0);
    glm::vec<L, T, Q> const first1 = m(1);
    for (glm::length_t c = 0; c < L; ++c) {
      out[0][c] = pchip_end(h(0), h(1), first0[c], first1[c]);
    }
  }
  if (first < n && last == n) {
    glm::vec<L, T, Q> const last0 = m(n - 2);
    glm::vec<L, T, Q> const last1 = m(n - 3);
    for (glm::length_t c = 0; c < L; ++c) {
      out[n - 1][c] = pchip_end(h(n - 2), h(n - 3), last0[c], last1[c]);
    }
  }
}

}  // namespace detail
CRSPLINE_NAMESPACE_END
