/// @file
/// @brief Differential geometry from exact derivatives, with no NaN where it is undefined.
#pragma once

#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

#include "../concepts.hpp"
#include "../config.hpp"
#include "glm_vectors.hpp"
#include "vec_math.hpp"

CRSPLINE_NAMESPACE_BEGIN
namespace detail {

// v / |v|, or zero for the zero vector; scaled first so that neither huge
// nor tiny components overflow or underflow when squared.
template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] glm::vec<L, T, Q> normalize_or_zero(glm::vec<L, T, Q> const& v) noexcept {
  T const n = robust_length(v);
  return n > T(0) && std::isfinite(n) ? v / n : glm::vec<L, T, Q>(T(0));
}

// The direction of the first non-zero derivative: the tangent, or at a
// stationary point (a cusp) the direction the curve leaves it in.
template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] glm::vec<L, T, Q> unit_tangent(glm::vec<L, T, Q> const& d1,
                                             glm::vec<L, T, Q> const& d2,
                                             glm::vec<L, T, Q> const& d3) noexcept {
  for (glm::vec<L, T, Q> const* d : {&d1, &d2, &d3}) {
    glm::vec<L, T, Q> const t = normalize_or_zero(*d);
    if (glm::dot(t, t) > T(0)) {
      return t;
    }
  }
  return glm::vec<L, T, Q>(T(0));
}

// Below this sine of the angle between d1 and d2 they are parallel up to
// rounding: the curve is straight there and has no principal normal.
template <scalar T>
inline constexpr T parallel_sine = T(64) * std::numeric_limits<T>::epsilon();

// d2 without its part along d1, over |d1|^2: the curvature vector with
// respect to arc length. Zero where the speed vanishes and where d2 is
// parallel to d1 up to rounding.
template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] glm::vec<L, T, Q> curvature_vector(glm::vec<L, T, Q> const& d1,
                                                 glm::vec<L, T, Q> const& d2) noexcept {
  T const speed = robust_length(d1);
  if (!(speed > T(0)) || !std::isfinite(speed)) {
    return glm::vec<L, T, Q>(T(0));
  }
  glm::vec<L, T, Q> const t = d1 / speed;
  glm::vec<L, T, Q> const across = d2 - glm::dot(d2, t) * t;
  if (!(robust_length(across) > parallel_sine<T> * robust_length(d2))) {
    return glm::vec<L, T, Q>(T(0));
  }
  glm::vec<L, T, Q> const k = (across / speed) / speed;
  // Near a cusp the curvature can exceed what T holds: saturate, keeping
  // the direction, rather than return infinity.
  return all_finite(k) ? k : std::numeric_limits<T>::max() * normalize_or_zero(across);
}

// (d1 x d2) . d3 / |d1 x d2|^2, from unit vectors so that nothing
// overflows; zero where the curvature vanishes.
template <scalar T, glm::qualifier Q>
[[nodiscard]] T torsion(glm::vec<3, T, Q> const& d1, glm::vec<3, T, Q> const& d2,
                        glm::vec<3, T, Q> const& d3) noexcept {
  T const n1 = robust_length(d1);
  T const n2 = robust_length(d2);
  if (!(n1 > T(0) && n2 > T(0)) || !std::isfinite(n1) || !std::isfinite(n2)) {
    return T(0);
  }
  glm::vec<3, T, Q> const b = glm::cross(d1 / n1, d2 / n2);  // |b| = sine of the angle
  T const b2 = glm::dot(b, b);
  if (!(b2 > parallel_sine<T> * parallel_sine<T>)) {
    return T(0);
  }
  T const tau = glm::dot(b, d3) / n1 / n2 / b2;
  return std::isfinite(tau) ? tau : std::copysign(std::numeric_limits<T>::max(), tau);
}

// A unit vector perpendicular to unit t, chosen from the axis t is least
// aligned with (so the choice is stable).
template <scalar T, glm::qualifier Q>
[[nodiscard]] glm::vec<3, T, Q> any_perpendicular(glm::vec<3, T, Q> const& t) noexcept {
  glm::vec<3, T, Q> axis(T(1), T(0), T(0));
  if (std::fabs(t.y) < std::fabs(t.x) && std::fabs(t.y) <= std::fabs(t.z)) {
    axis = glm::vec<3, T, Q>(T(0), T(1), T(0));
  } else if (std::fabs(t.z) < std::fabs(t.x) && std::fabs(t.z) < std::fabs(t.y)) {
    axis = glm::vec<3, T, Q>(T(0), T(0), T(1));
  }
  return normalize_or_zero(glm::cross(t, axis));
}

// One step of Wang, Juettler, Zheng and Liu's double reflection (2008): the
// normal r at point x with tangent t carried to point x1 with tangent t1,
// reflecting in the plane between the points, then in the plane that maps
// the reflected tangent onto t1.
template <scalar T, glm::qualifier Q>
[[nodiscard]] glm::vec<3, T, Q> double_reflection(glm::vec<3, T, Q> const& x,
                                                  glm::vec<3, T, Q> const& t,
                                                  glm::vec<3, T, Q> const& r,
                                                  glm::vec<3, T, Q> const& x1,
                                                  glm::vec<3, T, Q> const& t1) noexcept {
  glm::vec<3, T, Q> const v1 = x1 - x;
  T const c1 = glm::dot(v1, v1);
  glm::vec<3, T, Q> r_l = r;
  glm::vec<3, T, Q> t_l = t;
  if (c1 > T(0)) {
    r_l = r - (T(2) / c1) * glm::dot(v1, r) * v1;
    t_l = t - (T(2) / c1) * glm::dot(v1, t) * v1;
  }
  glm::vec<3, T, Q> const v2 = t1 - t_l;
  T const c2 = glm::dot(v2, v2);
  glm::vec<3, T, Q> r1 = c2 > T(0) ? r_l - (T(2) / c2) * glm::dot(v2, r_l) * v2 : r_l;
  // Keep it exactly perpendicular and unit despite rounding over many steps.
  r1 = normalize_or_zero(r1 - glm::dot(r1, t1) * t1);
  return glm::dot(r1, r1) > T(0) ? r1 : any_perpendicular(t1);
}

}  // namespace detail
CRSPLINE_NAMESPACE_END
