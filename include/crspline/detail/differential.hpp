/// @file
/// @brief Differential geometry from exact derivatives, with no NaN where it is undefined.
#pragma once

#include <cmath>

#include <glm/geometric.hpp>

#include "../concepts.hpp"
#include "glm_vectors.hpp"

namespace crspline::detail {

// v / |v|, or zero for the zero vector.
template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] glm::vec<L, T, Q> normalize_or_zero(glm::vec<L, T, Q> const& v) noexcept {
  T const n2 = glm::dot(v, v);
  return n2 > T(0) ? v / std::sqrt(n2) : glm::vec<L, T, Q>(T(0));
}

// The direction of the first non-zero derivative: the tangent, or at a
// stationary point (a cusp) the direction the curve leaves it in.
template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] glm::vec<L, T, Q> unit_tangent(glm::vec<L, T, Q> const& d1,
                                             glm::vec<L, T, Q> const& d2,
                                             glm::vec<L, T, Q> const& d3) noexcept {
  if (glm::dot(d1, d1) > T(0)) {
    return normalize_or_zero(d1);
  }
  if (glm::dot(d2, d2) > T(0)) {
    return normalize_or_zero(d2);
  }
  return normalize_or_zero(d3);
}

// d2 without its part along d1, over |d1|^2: the curvature vector with
// respect to arc length. Zero where the speed vanishes.
template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] glm::vec<L, T, Q> curvature_vector(glm::vec<L, T, Q> const& d1,
                                                 glm::vec<L, T, Q> const& d2) noexcept {
  T const speed2 = glm::dot(d1, d1);
  if (!(speed2 > T(0))) {
    return glm::vec<L, T, Q>(T(0));
  }
  return (d2 - (glm::dot(d2, d1) / speed2) * d1) / speed2;
}

// (d1 x d2) . d3 / |d1 x d2|^2; zero where the curvature vanishes.
template <scalar T, glm::qualifier Q>
[[nodiscard]] T torsion(glm::vec<3, T, Q> const& d1, glm::vec<3, T, Q> const& d2,
                        glm::vec<3, T, Q> const& d3) noexcept {
  glm::vec<3, T, Q> const b = glm::cross(d1, d2);
  T const b2 = glm::dot(b, b);
  return b2 > T(0) ? glm::dot(b, d3) / b2 : T(0);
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

}  // namespace crspline::detail
