/// @file
/// @brief The inner loops of the batch evaluation functions.
#pragma once

#include <array>
#include <cstddef>

#include "../concepts.hpp"
#include "../hermite_segment.hpp"
#include "hermite_basis.hpp"

namespace crspline::detail {

// (1 / h)^Order: the chain-rule factor of an Order-th derivative on an
// interval of length h. One division, then multiplications.
template <int Order, scalar T>
[[nodiscard]] constexpr T inverse_power(T h) noexcept {
  T const inverse = T(1) / h;
  T scale = inverse;
  for (int k = 1; k < Order; ++k) {
    scale *= inverse;
  }
  return scale;
}

// Samples begin..end-1 at parameters lo + i * step, all inside segment s on
// [k0, k1). The segment is turned into power form once per call (from the
// same compile-time basis) so that each sample costs one Horner pass per
// component; the loop has no branches and no lookups, so the compiler
// vectorizes it. t = 0 gives p0 exactly, as in the single-point path.
template <int Order, glm::length_t L, scalar T, glm::qualifier Q>
void evaluate_segment(HermiteSegment<L, T, Q> const& s, T k0, T k1, T lo, T step,
                      std::size_t begin, std::size_t end, glm::vec<L, T, Q>* out) noexcept {
  constexpr basis_matrix<T> const& b = hermite_basis<T, Order>;
  constexpr auto top = static_cast<std::size_t>(3 - Order);
  T const h = k1 - k0;
  T const inv_h = T(1) / h;
  T scale(1);
  if constexpr (Order > 0) {
    scale = inverse_power<Order>(h);
  }
  // a[p][c]: coefficient of t^p in component c, the chain-rule factor folded in.
  std::array<std::array<T, static_cast<std::size_t>(L)>, 4> a{};
  for (std::size_t p = 0; p <= top; ++p) {
    for (glm::length_t c = 0; c < L; ++c) {
      a[p][static_cast<std::size_t>(c)] =
          scale * (b[p][0] * s.p0[c] + b[p][1] * s.m0[c] + b[p][2] * s.p1[c] + b[p][3] * s.m1[c]);
    }
  }
  for (std::size_t i = begin; i < end; ++i) {
    T const t = ((lo + T(i) * step) - k0) * inv_h;
    for (glm::length_t c = 0; c < L; ++c) {
      auto const cc = static_cast<std::size_t>(c);
      T v = a[top][cc];
      for (std::size_t p = top; p-- > 0;) {
        v = v * t + a[p][cc];
      }
      out[i][c] = v;
    }
  }
}

}  // namespace crspline::detail
