/// @file
/// @brief The few standard algorithms crspline's headers use, written out: <algorithm>
/// costs every file that includes crspline some 20,000 lines of templates to parse.
#pragma once

#include <cstddef>

#include "../config.hpp"

CRSPLINE_NAMESPACE_BEGIN
namespace detail {

// The smaller and the larger of two values, and x held to [lo, hi]: the
// comparisons of std::min, std::max and std::clamp, so the same results
// (with a NaN: one of the arguments). One instruction each for floating
// point, where std::fmin and std::fmax are library calls.
template <typename T>
[[nodiscard]] constexpr T smaller(T a, T b) noexcept {
  return b < a ? b : a;
}
template <typename T>
[[nodiscard]] constexpr T larger(T a, T b) noexcept {
  return a < b ? b : a;
}
template <typename T>
[[nodiscard]] constexpr T clamp(T x, T lo, T hi) noexcept {
  return x < lo ? lo : (hi < x ? hi : x);
}

// [first, last) copied to out, front to back (so out may overlap the range
// if it starts before first); the end of what was written.
template <typename In, typename Out>
constexpr Out copy(In first, In last, Out out) {
  for (; first != last; ++first, ++out) {
    *out = *first;
  }
  return out;
}

// The same back to front, ending at out_end (which may overlap the range if
// it lies after last); the start of what was written.
template <typename In, typename Out>
constexpr Out copy_backward(In first, In last, Out out_end) {
  while (last != first) {
    *--out_end = *--last;
  }
  return out_end;
}

template <typename It, typename T>
constexpr void fill(It first, It last, T const& value) {
  for (; first != last; ++first) {
    *first = value;
  }
}

// The first element of [first, last) for which pred is false, where pred is
// true for a prefix of the range and false after it (a binary search).
template <typename It, typename Pred>
[[nodiscard]] constexpr It partition_point(It first, It last, Pred pred) {
  auto count = last - first;
  while (count > 0) {
    auto const half = count / 2;
    It const middle = first + half;
    if (pred(*middle)) {
      first = middle + 1;
      count -= half + 1;
    } else {
      count = half;
    }
  }
  return first;
}

// The first element not below value, and the first above it, of a sorted range.
template <typename It, typename T>
[[nodiscard]] constexpr It lower_bound(It first, It last, T const& value) {
  return detail::partition_point(first, last, [&value](auto const& e) { return e < value; });
}
template <typename It, typename T>
[[nodiscard]] constexpr It upper_bound(It first, It last, T const& value) {
  return detail::partition_point(first, last, [&value](auto const& e) { return !(value < e); });
}

// The first element equal to value, or last.
template <typename It, typename T>
[[nodiscard]] constexpr It find(It first, It last, T const& value) {
  while (first != last && !(*first == value)) {
    ++first;
  }
  return first;
}

}  // namespace detail
CRSPLINE_NAMESPACE_END
