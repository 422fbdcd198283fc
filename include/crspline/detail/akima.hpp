/// @file
/// @brief The Akima rule (Akima 1970, as scipy 1.10's `Akima1DInterpolator`): tangents
/// from the four nearest slopes, weighted by how much the slopes change.
#pragma once

#include <cmath>
#include <cstddef>
#include <span>

#include <glm/common.hpp>
#include "../concepts.hpp"
#include "../config.hpp"

#include "glm_vectors.hpp"

CRSPLINE_NAMESPACE_BEGIN
namespace detail {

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
  // The slopes go into out first (each division once); two passes then
  // slide a window of four slopes along: the largest denominator, then the
  // tangents, each written over the slope it no longer needs.
  for (std::size_t i = 0; i < slopes; ++i) {
    out[i] = (p[i + 1] - p[i]) / (x[i + 1] - x[i]);
  }
  vec const first = out[0];
  vec const second = slopes > 1 ? out[1] : first;
  vec const last = out[slopes - 1];
  vec const before_last = slopes > 1 ? out[slopes - 2] : last;
  vec const ext_m1 = T(2) * first - second;
  vec const ext_m2 = T(2) * ext_m1 - first;
  vec const ext_n = T(2) * last - before_last;  // m(n - 1)
  vec const ext_n1 = T(2) * ext_n - last;       // m(n)
  // m(i) for i in [-2, n], read before out[i] is overwritten.
  auto const slope = [&](std::size_t shifted) -> vec {  // shifted = i + 2
    if (shifted < 2) {
      return shifted == 0 ? ext_m2 : ext_m1;
    }
    std::size_t const i = shifted - 2;
    if (i < slopes) {
      return out[i];
    }
    return i == slopes ? ext_n : ext_n1;
  };
  T largest(0);
  {
    vec w0 = slope(0);  // m(i - 2)
    vec w1 = slope(1);  // m(i - 1)
    vec w2 = slope(2);  // m(i)
    for (std::size_t i = 0; i < n; ++i) {
      vec const w3 = slope(i + 3);  // m(i + 1)
      vec const f = glm::abs(w3 - w2) + glm::abs(w1 - w0);
      for (glm::length_t c = 0; c < L; ++c) {
        largest = f[c] > largest ? f[c] : largest;
      }
      w0 = w1;
      w1 = w2;
      w2 = w3;
    }
  }
  T const threshold = T(1e-9) * largest;
  vec w0 = slope(0);
  vec w1 = slope(1);
  vec w2 = slope(2);
  for (std::size_t i = 0; i < n; ++i) {
    vec const w3 = slope(i + 3);  // read before out[i] (m(i), in w2) is overwritten
    vec const f1 = glm::abs(w3 - w2);
    vec const f2 = glm::abs(w1 - w0);
    vec t;
    for (glm::length_t c = 0; c < L; ++c) {
      T const f12 = f1[c] + f2[c];
      t[c] = f12 > threshold ? (f1[c] * w1[c] + f2[c] * w2[c]) / f12 : T(0.5) * (w3[c] + w0[c]);
    }
    out[i] = t;
    w0 = w1;
    w1 = w2;
    w2 = w3;
  }
}

}  // namespace detail
CRSPLINE_NAMESPACE_END
