/// @file
/// @brief Adaptive Gauss-Kronrod (10, 21) quadrature for arc lengths.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>

#include "../concepts.hpp"
#include "../config.hpp"

CRSPLINE_NAMESPACE_BEGIN
namespace detail {

// The 21-point Kronrod extension of the 10-point Gauss rule on [-1, 1]:
// nodes 0, +-kronrod_nodes[0..9]; the Gauss rule uses the odd entries.
// Kronrod is exact for polynomials of degree 31, Gauss for degree 19. The
// values were computed for this file: the Stieltjes polynomial E11 from its
// orthogonality to P10 in exact rational arithmetic, the nodes by Newton and
// the weights from the moment equations in 70-digit decimals.
inline constexpr std::array<double, 10> kronrod_nodes{
    0.995657163025808080735527280689003, 0.973906528517171720077964012084452,
    0.930157491355708226001207180059508, 0.865063366688984510732096688423493,
    0.780817726586416897063717578345042, 0.679409568299024406234327365114874,
    0.562757134668604683339000099272694, 0.433395394129247190799265943165784,
    0.294392862701460198131126603103866, 0.148874338981631210884826001129720};
inline constexpr std::array<double, 11> kronrod_weights{
    0.011694638867371874278064396062192, 0.032558162307964727478818972459390,
    0.054755896574351996031381300244580, 0.075039674810919952767043140916190,
    0.093125454583697605535065465083366, 0.109387158802297641899210590325805,
    0.123491976262065851077958109831074, 0.134709217311473325928054001771707,
    0.142775938577060080797094273138717, 0.147739104901338491374841515972068,
    0.149445554002916905664936468389821};
inline constexpr std::array<double, 5> gauss_weights{
    0.066671344308688137593568809893332, 0.149451349150580593145776339657697,
    0.219086362515982043995534934228163, 0.269266719309996355091226921569469,
    0.295524224714752870173892994651338};

template <scalar T>
struct RuleResult {
  T kronrod;  // the 21-point estimate
  T gauss;    // the embedded 10-point estimate; |kronrod - gauss| bounds the error
};

// The rules laid out for gauss_kronrod's loops: 24 nodes on [-1, 1] (the
// centre, then each node's mirror image and itself, then three more copies
// of the centre, so that vectors of 4 or 8 cover them with no remainder),
// and each rule's weight for each of them (zero for the copies, and for the
// nodes the Gauss rule does not use).
template <scalar T>
struct KronrodLayout {
  std::array<T, 24> node{};
  std::array<T, 24> kronrod{};
  std::array<T, 24> gauss{};
};

template <scalar T>
inline constexpr KronrodLayout<T> kronrod_layout = [] {
  KronrodLayout<T> r;
  r.kronrod[0] = T(kronrod_weights[10]);
  for (std::size_t i = 0; i < 10; ++i) {
    r.node[2 * i + 1] = -T(kronrod_nodes[i]);
    r.node[2 * i + 2] = T(kronrod_nodes[i]);
    r.kronrod[2 * i + 1] = T(kronrod_weights[i]);
    r.kronrod[2 * i + 2] = T(kronrod_weights[i]);
    if (i % 2 == 1) {
      r.gauss[2 * i + 1] = T(gauss_weights[i / 2]);
      r.gauss[2 * i + 2] = T(gauss_weights[i / 2]);
    }
  }
  return r;
}();

// Both rules over [a, b] for f, with 21 evaluations: all abscissae first,
// then f at all of them (in one call to f.many where f has it, a loop the
// compiler can vectorize), then both weighted sums in eight running sums
// each, lane by lane, added up at the end: one long chain of additions
// would wait on every one before it.
template <scalar T, typename F>
[[nodiscard]] RuleResult<T> gauss_kronrod(F const& f, T a, T b) noexcept {
  KronrodLayout<T> const& rule = kronrod_layout<T>;
  T const half = (b - a) / T(2);
  T const mid = a + half;
  std::array<T, 24> x{};
  for (std::size_t k = 0; k < x.size(); ++k) {
    x[k] = mid + half * rule.node[k];
  }
  std::array<T, 24> y{};
  if constexpr (requires { f.many(x.data(), y.data(), x.size()); }) {
    f.many(x.data(), y.data(), x.size());
  } else {
    for (std::size_t k = 0; k < 21; ++k) {
      y[k] = f(x[k]);
    }
    y[21] = y[22] = y[23] = y[0];  // weight zero; finite where the rest is
  }
  constexpr std::size_t lanes = 8;
  std::array<T, lanes> kronrod{};
  std::array<T, lanes> gauss{};
  // Two loops: in one, GCC paired each Kronrod term with its Gauss term
  // and spent more shuffling them than adding.
  for (std::size_t k = 0; k < y.size(); k += lanes) {
    for (std::size_t l = 0; l < lanes; ++l) {
      kronrod[l] += rule.kronrod[k + l] * y[k + l];
    }
  }
  for (std::size_t k = 0; k < y.size(); k += lanes) {
    for (std::size_t l = 0; l < lanes; ++l) {
      gauss[l] += rule.gauss[k + l] * y[k + l];
    }
  }
  auto const total = [](std::array<T, lanes> const& v) {
    return ((v[0] + v[4]) + (v[1] + v[5])) + ((v[2] + v[6]) + (v[3] + v[7]));
  };
  return {total(kronrod) * half, total(gauss) * half};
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

}  // namespace detail
CRSPLINE_NAMESPACE_END
