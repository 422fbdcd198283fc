/// @file
/// @brief Compile-time Hermite basis coefficients and their derivatives.
#pragma once

#include <array>

#include "../concepts.hpp"
#include "../config.hpp"

CRSPLINE_NAMESPACE_BEGIN
namespace detail {

// Rows are powers of t (1, t, t^2, t^3); columns are the controls (p0, m0, p1, m1).
template <scalar T>
using basis_matrix = std::array<std::array<T, 4>, 4>;

// The inverse Hermite matrix M^-1: the power coefficients of a Hermite cubic from its controls.
template <scalar T>
inline constexpr basis_matrix<T> hermite_matrix{{
    {T(1), T(0), T(0), T(0)},
    {T(0), T(1), T(0), T(0)},
    {T(-3), T(-2), T(3), T(-1)},
    {T(2), T(1), T(-2), T(1)},
}};

// Differentiating t^p Order times gives p!/(p-Order)! t^(p-Order): shift the
// rows up and scale them, so no derivative coefficient is typed in by hand.
template <scalar T, int Order>
requires derivative_order<Order>
consteval basis_matrix<T> differentiate(basis_matrix<T> const& m) {
  basis_matrix<T> out{};
  for (int power = Order; power < 4; ++power) {
    T factor(1);
    for (int k = 0; k < Order; ++k) {
      factor *= T(power - k);
    }
    for (int c = 0; c < 4; ++c) {
      out[static_cast<std::size_t>(power - Order)][static_cast<std::size_t>(c)] =
          m[static_cast<std::size_t>(power)][static_cast<std::size_t>(c)] * factor;
    }
  }
  return out;
}

template <scalar T, int Order>
requires derivative_order<Order>
inline constexpr basis_matrix<T> hermite_basis = differentiate<T, Order>(hermite_matrix<T>);

// The four control weights at t. Horner over the rows that can be non-zero
// only: multiplying by a zero coefficient is not free under IEEE rules.
template <scalar T, int Order>
requires derivative_order<Order>
[[nodiscard]] CRSPLINE_FUNC constexpr std::array<T, 4> basis_weights(T t) noexcept {
  constexpr basis_matrix<T> const& b = hermite_basis<T, Order>;
  constexpr std::size_t top = 3 - Order;
  std::array<T, 4> w{};
  for (std::size_t c = 0; c < 4; ++c) {
    T acc = b[top][c];
    for (std::size_t p = top; p-- > 0;) {
      acc = acc * t + b[p][c];
    }
    w[c] = acc;
  }
  return w;
}

}  // namespace detail
CRSPLINE_NAMESPACE_END
