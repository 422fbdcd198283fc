/// @file
/// @brief The GLM vector templates crspline uses, for every supported dimension, and the
/// parts of a GLM vector type.
#pragma once

#include <span>  // std::data and std::size, without all of <ranges>
#include <type_traits>
#include <utility>

// GLM has no <glm/vec1.hpp>: the one-component vector comes from ext/.
#include <glm/ext/vector_double1.hpp>
#include <glm/ext/vector_float1.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "../config.hpp"

CRSPLINE_NAMESPACE_BEGIN
namespace detail {

// The dimension, scalar and qualifier of glm::vec<L, T, Q>.
template <typename V>
struct vec_traits;

template <glm::length_t L, typename T, glm::qualifier Q>
struct vec_traits<glm::vec<L, T, Q>> {
  static constexpr glm::length_t length = L;
  using value_type = T;
  static constexpr glm::qualifier qualifier = Q;
};

// A range whose elements lie one after the other in memory, as std::span takes
// it: std::vector, std::array, std::span, a built-in array, an initializer list.
template <typename R>
concept contiguous_points = requires(R& r) {
  std::data(r);
  std::size(r);
};

// The type of a contiguous range's elements.
template <contiguous_points R>
using range_value_t = std::remove_cvref_t<decltype(*std::data(std::declval<R&>()))>;

// The GLM vector type a range of points holds.
template <typename R>
using range_vec_traits = vec_traits<range_value_t<R>>;

// That vector type itself.
template <typename R>
using range_vec_t = glm::vec<range_vec_traits<R>::length, typename range_vec_traits<R>::value_type,
                             range_vec_traits<R>::qualifier>;

}  // namespace detail
CRSPLINE_NAMESPACE_END
