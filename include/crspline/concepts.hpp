/// @file
/// @brief The concepts that constrain crspline's templates, written against GLM's interface.
#pragma once

#include <concepts>

#include <glm/fwd.hpp>

namespace crspline {

/// @brief A scalar type crspline can interpolate with: `float`, `double` or `long double`.
///
/// Integer scalars are rejected because the Hermite basis and the knot
/// intervals need division and fractional parameters.
template <typename T>
concept scalar = std::floating_point<T>;

/// @brief A GLM vector dimension crspline supports: 1, 2, 3 or 4 (`glm::vec<L, T, Q>`).
template <glm::length_t L>
concept dimension = L >= 1 && L <= 4;

/// @brief A derivative order the evaluation functions accept: 0 (the position) to 3.
///
/// A cubic has no non-zero derivative past the third, so higher orders are
/// rejected at compile time instead of returning a silent zero.
template <int Order>
concept derivative_order = Order >= 0 && Order <= 3;

}  // namespace crspline
