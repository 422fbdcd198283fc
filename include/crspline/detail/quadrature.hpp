/// @file
/// @brief Adaptive Gauss-Kronrod (7, 15) quadrature for arc lengths.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>

#include "../concepts.hpp"

namespace crspline::detail {

// The 15-point Kronrod extension of the 7-point Gauss rule on [-1, 1]:
// nodes 0, ±kronrod_nodes[0..6]; the Gauss rule uses the odd entries and 0.
// Kronrod is exact for polynomials of degree 22, Gauss for degree 13.
inline constexpr std::array<double, 7> kronrod_nodes{
    0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
    0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
    0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
    0.207784955007898467600689403773245};
inline constexpr std::array<double, 8> kronrod_weights{
    0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
    0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
    0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
    0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
inline constexpr std::array<double, 4> gauss_weights{
    0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
    0.381830050505118944950369775488975, 0.417959183673469387755102040816327};

template <scalar T>
struct RuleResult {
  T kronrod;  // the 15-point estimate
  T gauss;    // the embedded 7-point estimate; |kronrod - gauss| bounds the error
};

// Both rules over [a, b] for f, with 15 evaluations.
template <scalar T, typename F>
[[nodiscard]] RuleResult<T> gauss_kronrod(F const& f, T a, T b) noexcept {
  T const half = (b - a) / T(2);
  T const mid = a + half;
  T const centre = f(mid);
  T kronrod = T(kronrod_weights[7]) * centre;
  T gauss = T(gauss_weights[3]) * centre;
  for (std::size_t i = 0; i < 7; ++i) {
    T const offset = half * T(kronrod_nodes[i]);
    T const sum = f(mid - offset) + f(mid + offset);
    kronrod += T(kronrod_weights[i]) * sum;
    if (i % 2 == 1) {
      gauss += T(gauss_weights[i / 2]) * sum;
    }
  }
  return {kronrod * half, gauss * half};
}

// The integral of f over [a, b] to an absolute error of about tolerance, by
// recursive bisection wherever the two rules disagree. The depth is bounded,
// so a non-smooth integrand (a cusp) costs at most 2^depth panels.
template <scalar T, typename F>
[[nodiscard]] T integrate(F const& f, T a, T b, T tolerance, int depth = 24) noexcept {
  RuleResult<T> const r = gauss_kronrod<T>(f, a, b);
  // The Gauss-Kronrod difference overstates the Kronrod error by orders of
  // magnitude on smooth integrands; it is the usual safe criterion.
  if (!(std::fabs(r.kronrod - r.gauss) > tolerance) || depth == 0) {
    return r.kronrod;
  }
  T const mid = a + (b - a) / T(2);
  return integrate(f, a, mid, tolerance / T(2), depth - 1) +
         integrate(f, mid, b, tolerance / T(2), depth - 1);
}

}  // namespace crspline::detail
