/// @file
/// @brief Small vector helpers shared by the construction code.
#pragma once

#include <cmath>

#include "../concepts.hpp"
#include "glm_vectors.hpp"

namespace crspline::detail {

// The index of the first non-finite component, or L when all are finite.
template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] constexpr glm::length_t first_non_finite(glm::vec<L, T, Q> const& v) noexcept {
  for (glm::length_t i = 0; i < L; ++i) {
    if (!std::isfinite(v[i])) {
      return i;
    }
  }
  return L;
}

template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] constexpr bool all_finite(glm::vec<L, T, Q> const& v) noexcept {
  return first_non_finite(v) == L;
}

// Euclidean length scaled by the largest component, so that neither squaring
// huge coordinates overflows nor squaring tiny ones underflows to zero
// (glm::length does both).
template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] T robust_length(glm::vec<L, T, Q> const& v) noexcept {
  T largest(0);
  for (glm::length_t i = 0; i < L; ++i) {
    largest = std::fmax(largest, std::fabs(v[i]));
  }
  if (largest == T(0) || !std::isfinite(largest)) {
    return largest;
  }
  T sum(0);
  for (glm::length_t i = 0; i < L; ++i) {
    T const scaled = v[i] / largest;
    sum += scaled * scaled;
  }
  return largest * std::sqrt(sum);
}

}  // namespace crspline::detail
