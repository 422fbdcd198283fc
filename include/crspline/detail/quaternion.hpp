/// @file
/// @brief Unit-quaternion arithmetic on any scalar (plain, or dual numbers for exact
/// derivatives): products, the logarithm and exponential, and squad's spherical blend.
#pragma once

#include <cmath>

#include "../config.hpp"
#include "dual.hpp"

CRSPLINE_NAMESPACE_BEGIN
namespace detail {

// w + x i + y j + z k. A pure quaternion (w = 0) holds half a rotation
// vector: log of the rotation by angle a about unit n is (a / 2) n.
template <typename S>
struct Quat {
  S w{}, x{}, y{}, z{};
};

template <typename S>
[[nodiscard]] constexpr Quat<S> operator*(Quat<S> const& a, Quat<S> const& b) noexcept {
  return {
      a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
      a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}

template <typename S>
[[nodiscard]] constexpr Quat<S> conjugate(Quat<S> const& q) noexcept {
  return {q.w, -q.x, -q.y, -q.z};
}

template <typename S>
[[nodiscard]] constexpr Quat<S> scaled(Quat<S> const& q, S const& s) noexcept {
  return {q.w * s, q.x * s, q.y * s, q.z * s};
}

template <typename S>
[[nodiscard]] constexpr Quat<S> operator+(Quat<S> const& a, Quat<S> const& b) noexcept {
  return {a.w + b.w, a.x + b.x, a.y + b.y, a.z + b.z};
}

template <typename S>
[[nodiscard]] constexpr Quat<S> operator-(Quat<S> const& a, Quat<S> const& b) noexcept {
  return {a.w - b.w, a.x - b.x, a.y - b.y, a.z - b.z};
}

template <typename S>
[[nodiscard]] constexpr S dot(Quat<S> const& a, Quat<S> const& b) noexcept {
  return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
}

// Below this squared size the series are used: their next terms are below
// the scalar's rounding there, and they keep derivatives finite at zero
// (the square root's is not).
template <typename S>
[[nodiscard]] constexpr auto series_below() noexcept {
  using Real = decltype(real(S{}));
  return Real(1e-6);
}

// The logarithm of a unit quaternion, a pure quaternion: (atan2(|v|, w) / |v|) v.
template <typename S>
[[nodiscard]] Quat<S> log_unit(Quat<S> const& q) noexcept {
  using std::atan2;
  using std::sqrt;
  S const s2 = q.x * q.x + q.y * q.y + q.z * q.z;
  S factor;
  if (real(s2) < series_below<S>() * real(q.w * q.w) && real(q.w) > 0) {
    // atan(r) / r with r = |v| / w, as a series in r^2, divided by w.
    S const r2 = s2 / (q.w * q.w);
    factor = (constant<S>(1) - r2 * (constant<S>(1.0 / 3) - r2 * constant<S>(1.0 / 5))) / q.w;
  } else if (real(s2) == 0) {
    // -1: a half turn about any axis; x is as good as another, and finite.
    return {constant<S>(0), constant<S>(3.14159265358979323846), constant<S>(0), constant<S>(0)};
  } else {
    S const s = sqrt(s2);
    factor = atan2(s, q.w) / s;
  }
  return {constant<S>(0), q.x * factor, q.y * factor, q.z * factor};
}

// The exponential of a pure quaternion u: (cos |u|, (sin |u| / |u|) u).
template <typename S>
[[nodiscard]] Quat<S> exp_pure(Quat<S> const& u) noexcept {
  using std::cos;
  using std::sin;
  using std::sqrt;
  S const a2 = u.x * u.x + u.y * u.y + u.z * u.z;
  S c;
  S sinc;
  if (real(a2) < series_below<S>()) {
    c = constant<S>(1) -
        a2 * (constant<S>(0.5) - a2 * (constant<S>(1.0 / 24) - a2 * constant<S>(1.0 / 720)));
    sinc = constant<S>(1) - a2 * (constant<S>(1.0 / 6) -
                                  a2 * (constant<S>(1.0 / 120) - a2 * constant<S>(1.0 / 5040)));
  } else {
    S const a = sqrt(a2);
    c = cos(a);
    sinc = sin(a) / a;
  }
  return {c, u.x * sinc, u.y * sinc, u.z * sinc};
}

// a (a^-1 b)^h: the oriented slerp from a to b (not flipped to the short
// way), as glm::mix computes it.
template <typename S>
[[nodiscard]] Quat<S> slerp_oriented(Quat<S> const& a, Quat<S> const& b, S const& h) noexcept {
  return a * exp_pure(scaled(log_unit(conjugate(a) * b), h));
}

}  // namespace detail
CRSPLINE_NAMESPACE_END
