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
//   (R + lambda P) gamma = Q^T y,   g = y - lambda W^-1 Q gamma,   P = Q^T W^-1 Q,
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
// the five central bands of the inverse B of the factored matrix (Hutchinson
// and de Hoog, 1985): 1 - tr A / n = lambda tr(B P) / n. The factorization
// and the trace do not depend on y: one of each serves every component.
//
// All arrays live in one block, advised onto huge pages when large: a
// million points take 96 MB, whose first touch in 4 KiB pages would cost
// more than the solves.
template <scalar W>
class SmoothingSystem {
 public:
  // The knots x and weights w (empty: all ones) of the points kept[0..n),
  // or of every point when kept is empty.
  template <scalar T>
  SmoothingSystem(std::span<T const> x, std::span<T const> w, std::span<std::size_t const> kept)
      : n_(kept.empty() ? x.size() : kept.size()), block_(kArrays * n_ * sizeof(W)) {
    advise_huge_pages(block_.get(), kArrays * n_ * sizeof(W));
    auto const at = [&](std::size_t i) { return kept.empty() ? i : kept[i]; };
    for (std::size_t i = 0; i < n_; ++i) {
      array(inv_w)[i] = w.empty() ? W(1) : W(1) / static_cast<W>(w[at(i)]);
      if (i + 1 < n_) {
        W const h = static_cast<W>(x[at(i + 1)]) - static_cast<W>(x[at(i)]);
        array(step)[i] = h;
        array(inv_step)[i] = W(1) / h;
      }
    }
    // Column j of Q, for interior knot j + 1, has entries at rows j, j+1, j+2.
    std::size_t const m = n_ - 2;
    W const* iw = array(inv_w);
    for (std::size_t j = 0; j < m; ++j) {
      W const a = q_top(j);
      W const b = q_mid(j);
      W const c = q_low(j);
      array(p0)[j] = a * a * iw[j] + b * b * iw[j + 1] + c * c * iw[j + 2];
      array(p1)[j] = j + 1 < m ? b * q_top(j + 1) * iw[j + 1] + c * q_mid(j + 1) * iw[j + 2] : W(0);
      array(p2)[j] = j + 2 < m ? c * q_top(j + 2) * iw[j + 2] : W(0);
    }
  }

  [[nodiscard]] std::size_t size() const noexcept { return n_; }
  [[nodiscard]] W step_at(std::size_t i) const noexcept { return array(step)[i]; }

  // One component's data, its smoothed values and second derivatives (n
  // each, the latter zero at both ends): the system's own scratch.
  [[nodiscard]] W* data() noexcept { return array(y); }
  [[nodiscard]] W const* values() const noexcept { return array(g); }
  [[nodiscard]] W const* second_derivatives() const noexcept { return array(second); }

  // The ratio that balances the two parts of the matrix: lambda near it
  // smooths at about the knot spacing, so GCV's search is centred there.
  [[nodiscard]] W balance() const noexcept {
    W r(0);
    W p(0);
    for (std::size_t j = 0; j < n_ - 2; ++j) {
      r += (array(step)[j] + array(step)[j + 1]) / W(3);
      p += array(p0)[j];
    }
    return r / p;
  }

  // Factors R + lambda P = L D L^T (L unit lower, two subdiagonals).
  void factor(W lambda) noexcept {
    lambda_ = lambda;
    std::size_t const m = n_ - 2;
    W const* h = array(step);
    W* inv_d = array(inverse_pivot);
    W* l1 = array(lower1);
    W* l2 = array(lower2);
    W d1(0);  // d[i - 1]
    W d2(0);  // d[i - 2]
    for (std::size_t i = 0; i < m; ++i) {
      W const a0 = (h[i] + h[i + 1]) / W(3) + lambda * array(p0)[i];
      W b2 = W(0);
      W b1 = W(0);
      if (i >= 2) {
        b2 = lambda * array(p2)[i - 2] * inv_d[i - 2];
      }
      if (i >= 1) {
        W const a1 = h[i] / W(6) + lambda * array(p1)[i - 1];
        b1 = (a1 - b2 * l1[i - 1] * d2) * inv_d[i - 1];
      }
      l1[i] = b1;
      l2[i] = b2;
      W const d = a0 - b1 * b1 * d1 - b2 * b2 * d2;
      inv_d[i] = W(1) / d;
      d2 = d1;
      d1 = d;
    }
  }

  // With the system factored: gamma for the data in data(), and the sum of
  // the squared unweighted residuals; with `values`, also g.
  W solve(bool values) noexcept {
    std::size_t const m = n_ - 2;
    W const* yv = array(y);
    W const* ih = array(inv_step);
    W const* inv_d = array(inverse_pivot);
    W const* l1 = array(lower1);
    W const* l2 = array(lower2);
    W* const z = array(second) + 1;  // gamma in place, at the interior knots
    for (std::size_t j = 0; j < m; ++j) {
      W v = (yv[j + 2] - yv[j + 1]) * ih[j + 1] - (yv[j + 1] - yv[j]) * ih[j];
      if (j >= 1) {
        v -= l1[j] * z[j - 1];
      }
      if (j >= 2) {
        v -= l2[j] * z[j - 2];
      }
      z[j] = v;
    }
    for (std::size_t j = m; j-- > 0;) {
      W v = z[j] * inv_d[j];
      if (j + 1 < m) {
        v -= l1[j + 1] * z[j + 1];
      }
      if (j + 2 < m) {
        v -= l2[j + 2] * z[j + 2];
      }
      z[j] = v;
    }
    array(second)[0] = W(0);
    array(second)[n_ - 1] = W(0);
    W const* iw = array(inv_w);
    W* gv = array(g);
    W residual2(0);
    for (std::size_t i = 0; i < n_; ++i) {
      // (Q gamma)_i from the columns j = i - 2, i - 1, i that reach row i.
      W qg(0);
      if (i >= 2) {
        qg += q_low(i - 2) * z[i - 2];
      }
      if (i >= 1 && i - 1 < m) {
        qg += q_mid(i - 1) * z[i - 1];
      }
      if (i < m) {
        qg += q_top(i) * z[i];
      }
      W const r = lambda_ * iw[i] * qg;
      if (values) {
        gv[i] = yv[i] - r;
      }
      residual2 += r * r;
    }
    return residual2;
  }

  // With the system factored: lambda tr(B P) / n, that is 1 - tr A / n.
  [[nodiscard]] W one_minus_trace_fraction() const noexcept {
    std::size_t const m = n_ - 2;
    W const* inv_d = array(inverse_pivot);
    W const* l1 = array(lower1);
    W const* l2 = array(lower2);
    // B's bands from the bottom right (Hutchinson and de Hoog): with U = L^T,
    // B[i][j] = delta_ij / d_i - U[i][i+1] B[i+1][j] - U[i][i+2] B[i+2][j], j >= i.
    W b0_next2(0);  // B[i+2][i+2]
    W b0_next(0);   // B[i+1][i+1]
    W b1_next(0);   // B[i+1][i+2]
    W trace(0);
    for (std::size_t i = m; i-- > 0;) {
      W const u1 = i + 1 < m ? l1[i + 1] : W(0);
      W const u2 = i + 2 < m ? l2[i + 2] : W(0);
      W const b2 = -u1 * b1_next - u2 * b0_next2;  // B[i][i+2]
      W const b1 = -u1 * b0_next - u2 * b1_next;   // B[i][i+1]
      W const b0 = inv_d[i] - u1 * b1 - u2 * b2;
      trace += b0 * array(p0)[i] + W(2) * (b1 * array(p1)[i] + b2 * array(p2)[i]);
      b0_next2 = b0_next;
      b0_next = b0;
      b1_next = b1;
    }
    return lambda_ * trace / static_cast<W>(n_);
  }

  // The GCV score of the data in data() at the factored lambda, given that
  // lambda's one_minus_trace_fraction(); infinity where it is not a number.
  [[nodiscard]] W gcv(W fraction) noexcept {
    W const v = solve(false) / static_cast<W>(n_) / (fraction * fraction);
    return std::isnan(v) ? std::numeric_limits<W>::infinity() : v;
  }

 private:
  enum Array : std::size_t {
    step,
    inv_step,
    inv_w,
    p0,
    p1,
    p2,
    inverse_pivot,
    lower1,
    lower2,
    y,
    g,
    second,
    kArrays
  };
  // new std::byte[] is aligned for W and creates its objects implicitly.
  [[nodiscard]] W* array(Array a) noexcept { return reinterpret_cast<W*>(block_.get()) + a * n_; }
  [[nodiscard]] W const* array(Array a) const noexcept {
    return reinterpret_cast<W const*>(block_.get()) + a * n_;
  }

  // Q's column j: rows j, j + 1 and j + 2.
  [[nodiscard]] W q_top(std::size_t j) const noexcept { return array(inv_step)[j]; }
  [[nodiscard]] W q_mid(std::size_t j) const noexcept {
    return -array(inv_step)[j] - array(inv_step)[j + 1];
  }
  [[nodiscard]] W q_low(std::size_t j) const noexcept { return array(inv_step)[j + 1]; }

  std::size_t n_;
  W lambda_ = W(0);
  ByteBlock block_;  // kArrays arrays of n_, uninitialized until written
};

// The minimum of f on [a, b] to within tolerance in its argument: Brent's
// method (parabolic steps through the three best points, golden sections
// where a parabola would step badly), as in Brent's "Algorithms for
// Minimization without Derivatives", chapter 5.
template <scalar W, typename F>
[[nodiscard]] W brent_minimum(F const& f, W a, W b, W tolerance) {
  W const golden = (W(3) - std::sqrt(W(5))) / W(2);
  W x = a + golden * (b - a);
  W w = x;
  W v = x;
  W fx = f(x);
  W fw = fx;
  W fv = fx;
  W d(0);
  W e(0);
  for (int iteration = 0; iteration < 100; ++iteration) {
    W const middle = (a + b) / W(2);
    if (std::fabs(x - middle) <= W(2) * tolerance - (b - a) / W(2)) {
      break;
    }
    bool parabolic = false;
    if (std::fabs(e) > tolerance) {
      W r = (x - w) * (fx - fv);
      W q = (x - v) * (fx - fw);
      W p = (x - v) * q - (x - w) * r;
      q = W(2) * (q - r);
      if (q > W(0)) {
        p = -p;
      }
      q = std::fabs(q);
      W const previous = e;
      e = d;
      if (std::fabs(p) < std::fabs(q * previous / W(2)) && p > q * (a - x) && p < q * (b - x)) {
        d = p / q;
        W const u = x + d;
        if (u - a < W(2) * tolerance || b - u < W(2) * tolerance) {
          d = x < middle ? tolerance : -tolerance;
        }
        parabolic = true;
      }
    }
    if (!parabolic) {
      e = (x < middle ? b : a) - x;
      d = golden * e;
    }
    W const u = std::fabs(d) >= tolerance ? x + d : x + (d > W(0) ? tolerance : -tolerance);
    W const fu = f(u);
    if (fu <= fx) {
      (u < x ? b : a) = x;
      v = w;
      fv = fw;
      w = x;
      fw = fx;
      x = u;
      fx = fu;
    } else {
      (u < x ? a : b) = u;
      if (fu <= fw || w == x) {
        v = w;
        fv = fw;
        w = u;
        fw = fu;
      } else if (fu <= fv || v == x || v == w) {
        v = u;
        fv = fu;
      }
    }
  }
  return x;
}

}  // namespace detail
CRSPLINE_NAMESPACE_END
