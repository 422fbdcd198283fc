/// @file
/// @brief The smoothing-spline rule: Reinsch's banded solve for the natural cubic
/// spline that minimizes sum w (y - f)^2 + lambda int f''^2, and its GCV score.
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>
#include <span>

#include "../concepts.hpp"
#include "../config.hpp"
#include "memory.hpp"

CRSPLINE_NAMESPACE_BEGIN
namespace detail {

// The natural cubic smoothing spline on knots x (n >= 3, strictly
// increasing) with weights w > 0, in Green and Silverman's formulation
// ("Nonparametric Regression and Generalized Linear Models", 2.3): the
// values g at the knots and the second derivatives gamma at the interior
// knots solve
//   (R + lambda Q^T W^-1 Q) gamma = Q^T y,   g = y - lambda W^-1 Q gamma,
// where Q (n x n-2) holds the second divided differences' weights and R
// (n-2 x n-2) the integrals of the hat functions' products. That matrix is
// symmetric, pentadiagonal and positive definite: an LDL^T factorization in
// O(n). scipy's make_smoothing_spline solves the same problem (the same
// lambda, unscaled) in a B-spline basis.
//
// The GCV score (Wahba; scipy 1.10's `_gcv`) is
//   V(lambda) = (1/n) sum (y_i - g_i)^2 / (1 - tr A / n)^2
// with the residuals unweighted even when weights are given, as scipy
// computes it, and A the weighted problem's hat matrix. Its trace needs only
// the five central bands of the inverse of the factored matrix
// (Hutchinson and de Hoog, 1985): 1 - tr A / n = lambda tr(B P) / n with
// B that inverse and P = Q^T W^-1 Q.
template <scalar W>
class SmoothingSystem {
 public:
  // x: n >= 3 knots, w: their weights (all positive); both copied.
  SmoothingSystem(std::span<W const> x, std::span<W const> w)
      : n_(x.size()),
        h_(n_ - 1),
        inv_w_(n_),
        r0_(n_ - 2),
        r1_(n_ - 2),
        p0_(n_ - 2),
        p1_(n_ - 2),
        p2_(n_ - 2),
        d_(n_ - 2),
        l1_(n_ - 2),
        l2_(n_ - 2) {
    for (std::size_t i = 0; i + 1 < n_; ++i) {
      h_[i] = x[i + 1] - x[i];
    }
    for (std::size_t i = 0; i < n_; ++i) {
      inv_w_[i] = W(1) / w[i];
    }
    std::size_t const m = n_ - 2;
    // Column j of Q, for interior knot j + 1, has entries at rows j, j+1, j+2.
    for (std::size_t j = 0; j < m; ++j) {
      W const a = q_top(j);
      W const b = q_mid(j);
      W const c = q_low(j);
      r0_[j] = (h_[j] + h_[j + 1]) / W(3);
      r1_[j] = j + 1 < m ? h_[j + 1] / W(6) : W(0);
      p0_[j] = a * a * inv_w_[j] + b * b * inv_w_[j + 1] + c * c * inv_w_[j + 2];
      p1_[j] =
          j + 1 < m ? b * q_top(j + 1) * inv_w_[j + 1] + c * q_mid(j + 1) * inv_w_[j + 2] : W(0);
      p2_[j] = j + 2 < m ? c * q_top(j + 2) * inv_w_[j + 2] : W(0);
    }
  }

  [[nodiscard]] std::size_t size() const noexcept { return n_; }

  // The ratio that balances the two parts of the matrix: lambda near it
  // smooths at about the knot spacing, so GCV's search is centred there.
  [[nodiscard]] W balance() const noexcept {
    W r(0);
    W p(0);
    for (std::size_t j = 0; j < n_ - 2; ++j) {
      r += r0_[j];
      p += p0_[j];
    }
    return r / p;
  }

  // Factors R + lambda P = L D L^T (L unit lower, two subdiagonals).
  void factor(W lambda) noexcept {
    lambda_ = lambda;
    std::size_t const m = n_ - 2;
    for (std::size_t i = 0; i < m; ++i) {
      W const a0 = r0_[i] + lambda * p0_[i];
      W l2 = W(0);
      W l1 = W(0);
      if (i >= 2) {
        l2 = lambda * p2_[i - 2] / d_[i - 2];
      }
      if (i >= 1) {
        W const a1 = r1_[i - 1] + lambda * p1_[i - 1];
        l1 = (a1 - (i >= 2 ? l2 * l1_[i - 1] * d_[i - 2] : W(0))) / d_[i - 1];
      }
      l1_[i] = l1;
      l2_[i] = l2;
      d_[i] = a0 - l1 * l1 * (i >= 1 ? d_[i - 1] : W(0)) - l2 * l2 * (i >= 2 ? d_[i - 2] : W(0));
    }
  }

  // With the system factored: the smoothed values g (n) and second
  // derivatives (n, zero at both ends) of one component y. Returns the sum
  // of the squared unweighted residuals.
  W solve(W const* y, W* g, W* second) const noexcept {
    std::size_t const m = n_ - 2;
    W* const z = second + 1;  // gamma in place, at the interior knots
    auto Z = [&](std::size_t j) -> W& { return z[j]; };
    for (std::size_t j = 0; j < m; ++j) {
      W const y0 = y[j];
      W const y1 = y[j + 1];
      W const y2 = y[j + 2];
      W v = (y2 - y1) / h_[j + 1] - (y1 - y0) / h_[j];
      if (j >= 1) {
        v -= l1_[j] * Z(j - 1);
      }
      if (j >= 2) {
        v -= l2_[j] * Z(j - 2);
      }
      Z(j) = v;
    }
    for (std::size_t j = m; j-- > 0;) {
      W v = Z(j) / d_[j];
      if (j + 1 < m) {
        v -= l1_[j + 1] * Z(j + 1);
      }
      if (j + 2 < m) {
        v -= l2_[j + 2] * Z(j + 2);
      }
      Z(j) = v;
    }
    second[0] = W(0);
    second[n_ - 1] = W(0);
    W residual2(0);
    for (std::size_t i = 0; i < n_; ++i) {
      // (Q gamma)_i from the columns j = i - 2, i - 1, i that reach row i.
      W qg(0);
      if (i >= 2) {
        qg += q_low(i - 2) * Z(i - 2);
      }
      if (i >= 1 && i - 1 < m) {
        qg += q_mid(i - 1) * Z(i - 1);
      }
      if (i < m) {
        qg += q_top(i) * Z(i);
      }
      W const r = lambda_ * inv_w_[i] * qg;
      g[i] = y[i] - r;
      residual2 += r * r;
    }
    return residual2;
  }

  // With the system factored: lambda tr(B P) / n, that is 1 - tr A / n.
  [[nodiscard]] W one_minus_trace_fraction() const noexcept {
    std::size_t const m = n_ - 2;
    // B's bands from the bottom right (Hutchinson and de Hoog): with U = L^T,
    // B[i][j] = delta_ij / d_i - U[i][i+1] B[i+1][j] - U[i][i+2] B[i+2][j], j >= i.
    W b0_next2(0);  // B[i+2][i+2]
    W b0_next(0);   // B[i+1][i+1]
    W b1_next(0);   // B[i+1][i+2]
    W trace(0);
    for (std::size_t i = m; i-- > 0;) {
      W const u1 = i + 1 < m ? l1_[i + 1] : W(0);
      W const u2 = i + 2 < m ? l2_[i + 2] : W(0);
      W const b2 = -u1 * b1_next - u2 * b0_next2;  // B[i][i+2]
      W const b1 = -u1 * b0_next - u2 * b1_next;   // B[i][i+1]
      W const b0 = W(1) / d_[i] - u1 * b1 - u2 * b2;
      trace += b0 * p0_[i] + W(2) * (b1 * p1_[i] + b2 * p2_[i]);
      b0_next2 = b0_next;
      b0_next = b0;
      b1_next = b1;
    }
    return lambda_ * trace / static_cast<W>(n_);
  }

  // The GCV score of one component at the factored lambda.
  [[nodiscard]] W gcv(W const* y, W* g, W* second) const noexcept {
    W const residual2 = solve(y, g, second);
    W const denominator = one_minus_trace_fraction();
    return residual2 / static_cast<W>(n_) / (denominator * denominator);
  }

 private:
  // Q's column j: rows j, j + 1 and j + 2.
  [[nodiscard]] W q_top(std::size_t j) const noexcept { return W(1) / h_[j]; }
  [[nodiscard]] W q_mid(std::size_t j) const noexcept { return -W(1) / h_[j] - W(1) / h_[j + 1]; }
  [[nodiscard]] W q_low(std::size_t j) const noexcept { return W(1) / h_[j + 1]; }

  std::size_t n_;
  W lambda_ = W(0);
  Buffer<W> h_, inv_w_;
  Buffer<W> r0_, r1_;       // R's diagonal and first superdiagonal
  Buffer<W> p0_, p1_, p2_;  // P = Q^T W^-1 Q: diagonal and two superdiagonals
  Buffer<W> d_, l1_, l2_;   // the factorization
};

// The lambda in (0, n] that minimizes one component's GCV score: scores on
// a grid of ratios of 10 from the balance down to 1e-10 of it and up to n,
// then golden sections in log lambda around the best. Leaves the system
// factored at an unspecified lambda.
template <scalar W>
[[nodiscard]] W gcv_lambda(SmoothingSystem<W>& system, W const* y, W* g, W* second) {
  W const top = static_cast<W>(system.size());
  auto score = [&](W log_lambda) {
    system.factor(std::exp(log_lambda));
    W const v = system.gcv(y, g, second);
    return std::isnan(v) ? std::numeric_limits<W>::infinity() : v;
  };
  W const hi = std::log(top);
  W const lo = std::fmin(std::log(system.balance()) - W(10) * std::log(W(10)), hi - W(1));
  W const step = std::log(W(10));
  std::size_t const count = static_cast<std::size_t>(std::ceil((hi - lo) / step)) + 1;
  W best_at = hi;
  W best = score(hi);
  for (std::size_t k = 0; k + 1 < count; ++k) {
    W const at = lo + static_cast<W>(k) * step;
    W const v = score(at);
    if (v < best) {
      best = v;
      best_at = at;
    }
  }
  W a = std::fmax(best_at - step, lo);
  W b = std::fmin(best_at + step, hi);
  W const ratio = (std::sqrt(W(5)) - W(1)) / W(2);
  W c = b - ratio * (b - a);
  W d = a + ratio * (b - a);
  W fc = score(c);
  W fd = score(d);
  for (int k = 0; k < 48 && b - a > W(1e-9); ++k) {
    if (fc < fd) {
      b = d;
      d = c;
      fd = fc;
      c = b - ratio * (b - a);
      fc = score(c);
    } else {
      a = c;
      c = d;
      fc = fd;
      d = a + ratio * (b - a);
      fd = score(d);
    }
  }
  W const refined = fc < fd ? c : d;
  return std::fmin(fc, fd) < best ? std::exp(refined) : std::exp(best_at);
}

}  // namespace detail
CRSPLINE_NAMESPACE_END
