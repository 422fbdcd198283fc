/// @file
/// @brief The GLM vector templates crspline uses, for every supported dimension, and the
/// parts of a GLM vector type.
#pragma once

#include <ranges>
#include <type_traits>

// GLM has no <glm/vec1.hpp>: the one-component vector comes from ext/.
#include <glm/ext/vector_double1.hpp>
#include <glm/ext/vector_float1.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace crspline::detail {

// The dimension, scalar and qualifier of glm::vec<L, T, Q>.
template <typename V>
struct vec_traits;

template <glm::length_t L, typename T, glm::qualifier Q>
struct vec_traits<glm::vec<L, T, Q>> {
  static constexpr glm::length_t length = L;
  using value_type = T;
  static constexpr glm::qualifier qualifier = Q;
};

// The GLM vector type a range of points holds.
template <typename R>
using range_vec_traits = vec_traits<std::remove_cvref_t<std::ranges::range_value_t<R>>>;

// That vector type itself.
template <typename R>
using range_vec_t = glm::vec<range_vec_traits<R>::length, typename range_vec_traits<R>::value_type,
                             range_vec_traits<R>::qualifier>;

}  // namespace crspline::detail
