/// @file
/// @brief Dual numbers a + b e (e^2 = 0): forward-mode derivatives, exact to rounding, of
/// the few functions the orientation curves are made of. Nested, they give second derivatives.
#pragma once

#include <cmath>

#include "../config.hpp"

CRSPLINE_NAMESPACE_BEGIN
namespace detail {

template <typename S>
struct Dual {
  S value{};  // f(t)
  S slope{};  // f'(t)
};

// The value part, through any nesting.
template <typename S>
[[nodiscard]] constexpr auto real(S const& s) noexcept {
  return s;
}
template <typename S>
[[nodiscard]] constexpr auto real(Dual<S> const& d) noexcept {
  return real(d.value);
}

// A constant of the same nesting as S.
template <typename S, typename T>
[[nodiscard]] constexpr S constant(T c) noexcept {
  if constexpr (requires(S s) { s.slope; }) {
    using Inner = decltype(S{}.value);
    return S{constant<Inner>(c), constant<Inner>(0)};
  } else {
    return S(c);
  }
}

template <typename S>
[[nodiscard]] constexpr Dual<S> operator+(Dual<S> const& a, Dual<S> const& b) noexcept {
  return {a.value + b.value, a.slope + b.slope};
}
template <typename S>
[[nodiscard]] constexpr Dual<S> operator-(Dual<S> const& a, Dual<S> const& b) noexcept {
  return {a.value - b.value, a.slope - b.slope};
}
template <typename S>
[[nodiscard]] constexpr Dual<S> operator-(Dual<S> const& a) noexcept {
  return {-a.value, -a.slope};
}
template <typename S>
[[nodiscard]] constexpr Dual<S> operator*(Dual<S> const& a, Dual<S> const& b) noexcept {
  return {a.value * b.value, a.slope * b.value + a.value * b.slope};
}
template <typename S>
[[nodiscard]] constexpr Dual<S> operator/(Dual<S> const& a, Dual<S> const& b) noexcept {
  S const inverse = constant<S>(1) / b.value;
  S const q = a.value * inverse;
  return {q, (a.slope - q * b.slope) * inverse};
}

template <typename S>
[[nodiscard]] Dual<S> sqrt(Dual<S> const& a) noexcept {
  using std::sqrt;
  S const r = sqrt(a.value);
  return {r, a.slope / (r + r)};
}
template <typename S>
[[nodiscard]] Dual<S> sin(Dual<S> const& a) noexcept {
  using std::cos;
  using std::sin;
  return {sin(a.value), a.slope * cos(a.value)};
}
template <typename S>
[[nodiscard]] Dual<S> cos(Dual<S> const& a) noexcept {
  using std::cos;
  using std::sin;
  return {cos(a.value), -(a.slope * sin(a.value))};
}
template <typename S>
[[nodiscard]] Dual<S> atan2(Dual<S> const& y, Dual<S> const& x) noexcept {
  using std::atan2;
  return {atan2(y.value, x.value),
          (x.value * y.slope - y.value * x.slope) / (x.value * x.value + y.value * y.value)};
}

}  // namespace detail
CRSPLINE_NAMESPACE_END
