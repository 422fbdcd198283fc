/// @file
/// @brief Small vector helpers shared by the construction code.
#pragma once

#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <type_traits>

#include "../concepts.hpp"
#include "../config.hpp"
#include "algorithm.hpp"
#include "glm_vectors.hpp"

#if CRSPLINE_DETAIL_AVX
#  include <immintrin.h>
#elif CRSPLINE_DETAIL_SSE2
#  include <emmintrin.h>
#elif CRSPLINE_DETAIL_NEON
#  include <arm_neon.h>
#endif

CRSPLINE_NAMESPACE_BEGIN
namespace detail {

// x[i] = sqrt(x[i]) for i < n, several at a time. Compilers keep
// std::sqrt scalar inside a loop unless told that errno need not be set
// (-fno-math-errno), so the vector instructions are written out here: they
// round exactly as std::sqrt does, and give NaN for NaN and negatives.
template <scalar T>
void sqrt_each(T* x, std::size_t n) noexcept {
  // How many lanes the instructions below take at once; 1 where there are none.
  constexpr std::size_t lanes = [] {
#if CRSPLINE_DETAIL_AVX
    return std::size_t(32 / sizeof(T));
#elif CRSPLINE_DETAIL_SSE2 || CRSPLINE_DETAIL_NEON
    return std::size_t(16 / sizeof(T));
#else
    return std::size_t(1);
#endif
  }();
  constexpr bool vector = lanes > 1 && (std::is_same_v<T, float> || std::is_same_v<T, double>);
  std::size_t start = 0;
#if CRSPLINE_DETAIL_AVX512
  // Eight doubles or sixteen floats at a time first, as far as they go
  // (the masked forms: GCC 12's unmasked ones start from an undefined vector
  // that its own warnings call uninitialized).
  if constexpr (vector) {
    constexpr std::size_t wide = 2 * lanes;
    for (; start + wide <= n; start += wide) {
      if constexpr (std::is_same_v<T, float>) {
        _mm512_storeu_ps(x + start,
                         _mm512_maskz_sqrt_ps(__mmask16(0xFFFF), _mm512_loadu_ps(x + start)));
      } else {
        _mm512_storeu_pd(x + start,
                         _mm512_maskz_sqrt_pd(__mmask8(0xFF), _mm512_loadu_pd(x + start)));
      }
    }
  }
#endif
  std::size_t const whole = vector ? n - (n - start) % lanes : 0;
  for (std::size_t i = start; i < whole; i += lanes) {
#if CRSPLINE_DETAIL_AVX
    if constexpr (std::is_same_v<T, float>) {
      _mm256_storeu_ps(x + i, _mm256_sqrt_ps(_mm256_loadu_ps(x + i)));
    } else if constexpr (std::is_same_v<T, double>) {
      _mm256_storeu_pd(x + i, _mm256_sqrt_pd(_mm256_loadu_pd(x + i)));
    }
#elif CRSPLINE_DETAIL_SSE2
    if constexpr (std::is_same_v<T, float>) {
      _mm_storeu_ps(x + i, _mm_sqrt_ps(_mm_loadu_ps(x + i)));
    } else if constexpr (std::is_same_v<T, double>) {
      _mm_storeu_pd(x + i, _mm_sqrt_pd(_mm_loadu_pd(x + i)));
    }
#elif CRSPLINE_DETAIL_NEON
    if constexpr (std::is_same_v<T, float>) {
      vst1q_f32(x + i, vsqrtq_f32(vld1q_f32(x + i)));
    } else if constexpr (std::is_same_v<T, double>) {
      vst1q_f64(x + i, vsqrtq_f64(vld1q_f64(x + i)));
    }
#endif
  }
  for (std::size_t i = whole; i < n; ++i) {
    x[i] = std::sqrt(x[i]);
  }
}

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

// The largest magnitude among count scalars: infinity or NaN when one of
// them is not finite, so one isfinite() on the result checks them all. For
// float and double it compares the bits with the sign cleared, which orders
// like the magnitudes (and puts infinities and NaNs above every finite
// value): an integer maximum, which vectorizes where a floating-point one
// may not.
template <scalar T>
[[nodiscard]] T largest_magnitude(T const* v, std::size_t count) noexcept {
  if constexpr (std::is_same_v<T, float> || std::is_same_v<T, double>) {
    using Bits = std::conditional_t<std::is_same_v<T, float>, std::uint32_t, std::uint64_t>;
    constexpr Bits magnitude = ~Bits(0) >> 1;
    Bits largest = 0;
    for (std::size_t i = 0; i < count; ++i) {
      Bits const b = std::bit_cast<Bits>(v[i]) & magnitude;
      largest = b > largest ? b : largest;
    }
    return std::bit_cast<T>(largest);
  } else {
    T largest(0);
    for (std::size_t i = 0; i < count; ++i) {
      if (!std::isfinite(v[i])) {
        return std::numeric_limits<T>::infinity();
      }
      T const a = std::fabs(v[i]);
      largest = a > largest ? a : largest;
    }
    return largest;
  }
}

// Euclidean length scaled by the largest component, so that neither squaring
// huge coordinates overflows nor squaring tiny ones underflows to zero
// (glm::length does both).
template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] T robust_length(glm::vec<L, T, Q> const& v) noexcept {
  T largest(0);
  for (glm::length_t i = 0; i < L; ++i) {
    // Not std::fmax, which is a library call; NaN components are skipped alike.
    T const a = std::fabs(v[i]);
    largest = a > largest ? a : largest;
  }
  if (largest == T(0) || !std::isfinite(largest)) {
    // Zero, infinity, or NaN when a component is NaN (the loop skipped it).
    return all_finite(v) || !std::isfinite(largest) ? largest : std::numeric_limits<T>::quiet_NaN();
  }
  T sum(0);
  for (glm::length_t i = 0; i < L; ++i) {
    T const scaled = v[i] / largest;
    sum += scaled * scaled;
  }
  return largest * std::sqrt(sum);
}

}  // namespace detail
CRSPLINE_NAMESPACE_END
