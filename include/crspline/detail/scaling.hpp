/// @file
/// @brief Exact power-of-two scaling, so that squared magnitudes neither overflow nor underflow.
#pragma once

#include <cmath>
#include <limits>

#include "../concepts.hpp"
#include "../config.hpp"
#include "algorithm.hpp"

CRSPLINE_NAMESPACE_BEGIN
namespace detail {

// A power of two 2^-e that brings magnitude m (finite) to about 1. The
// exponent is kept where 2^-e and 2^e are both normal numbers, so
// multiplying by the factor is exact for every normal input. Geometry
// computed on scaled coordinates is the unscaled result times the factor
// (or its square), bit for bit, wherever the unscaled one did not over- or
// underflow.
template <scalar T>
struct PowerOfTwo {
  T factor = T(1);   // 2^-e: multiply a coordinate by it to scale it
  T inverse = T(1);  // 2^e: multiply a scaled length by it to get the true one

  [[nodiscard]] static PowerOfTwo for_magnitude(T m) noexcept {
    // No scaling inside a wide band around 1, where squares of sums of a
    // few such numbers stay normal: the common case, kept cheap.
    if ((m >= T(0x1p-30) && m <= T(0x1p30)) || !(m > T(0)) || !std::isfinite(m)) {
      return {};
    }
    constexpr int lowest = std::numeric_limits<T>::min_exponent;   // 2^(lowest - 1): min normal
    constexpr int highest = std::numeric_limits<T>::max_exponent;  // 2^highest overflows
    int const e = detail::clamp(std::ilogb(m), lowest, highest - 2);
    return {std::ldexp(T(1), -e), std::ldexp(T(1), e)};
  }
};

}  // namespace detail
CRSPLINE_NAMESPACE_END
