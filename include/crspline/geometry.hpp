/// @file
/// @brief The result types of the geometry queries of `CatmullRomCurve`.
#pragma once

#include <type_traits>

#include "concepts.hpp"
#include "detail/glm_vectors.hpp"

namespace crspline {

/// @brief What `CatmullRomCurve::closest` returns.
/// @tparam L dimension of the GLM vectors (1 to 4)
/// @tparam T floating-point scalar type
/// @tparam Q GLM qualifier
template <glm::length_t L, scalar T, glm::qualifier Q = glm::defaultp>
struct ClosestPoint {
  T parameter;              ///< the curve parameter of the closest point
  glm::vec<L, T, Q> point;  ///< the closest point, `position(parameter)`
  T distance;               ///< its Euclidean distance from the query
};

/// @brief An axis-aligned box, as `CatmullRomCurve::bounds` returns it.
/// @tparam L dimension of the GLM vectors (1 to 4)
/// @tparam T floating-point scalar type
/// @tparam Q GLM qualifier
template <glm::length_t L, scalar T, glm::qualifier Q = glm::defaultp>
struct Box {
  glm::vec<L, T, Q> min;  ///< the smallest coordinate on each axis
  glm::vec<L, T, Q> max;  ///< the largest coordinate on each axis
};

/// @brief An orthonormal frame on a 3D curve: tangent, normal, binormal = tangent x normal.
/// @tparam T floating-point scalar type
/// @tparam Q GLM qualifier
template <scalar T, glm::qualifier Q = glm::defaultp>
struct Frame {
  glm::vec<3, T, Q> tangent;   ///< unit tangent, the direction of motion
  glm::vec<3, T, Q> normal;    ///< unit normal, perpendicular to the tangent
  glm::vec<3, T, Q> binormal;  ///< tangent x normal
};

/// @brief The default relative tolerance of arc lengths: 1e-6 for float, 1e-10 otherwise.
/// @tparam T floating-point scalar type
template <scalar T>
inline constexpr T default_length_tolerance = std::is_same_v<T, float> ? T(1e-6) : T(1e-10);

}  // namespace crspline
