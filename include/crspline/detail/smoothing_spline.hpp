/// @file
/// @brief The smoothing-spline rule: Reinsch's banded solve for the natural cubic
/// spline that minimizes sum w (y - f)^2 + lambda int f''^2, and its GCV score.
#pragma once

#include <array>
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
// million points of three components take 128 MB, whose first touch in
// 4 KiB pages would cost more than the solves.
template <scalar W>
class SmoothingSystem {
 public:
  // What one evaluation at a lambda gives: 1 - tr A / n (with `trace`) and
  // each component's sum of squared unweighted residuals.
  struct Scores {
    W fraction = W(0);
    std::array<W, 4> residual2{};
  };

  // The knots x and weights w (empty: all ones) of the points kept[0..n),
  // or of every point when kept is empty, for `components` (1 to 4)
  // components of data.
  template <scalar T>
  SmoothingSystem(std::span<T const> x, std::span<T const> w, std::span<std::size_t const> kept,
                  std::size_t components)
      : n_(kept.empty() ? x.size() : kept.size()),
        components_(components),
        block_((kFixed + 2 * components + 1) * n_ * sizeof(W)) {
    advise_huge_pages(block_.get(), (kFixed + 2 * components + 1) * n_ * sizeof(W));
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

  // Component c's data (n values), to be filled before evaluating.
  [[nodiscard]] W* data(std::size_t c) noexcept { return array(kFixed + c); }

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

  // Factors R + lambda P = L D L^T (L unit lower, two subdiagonals) and
  // solves for gamma of components first..first+count-1, in two passes over
  // the arrays: forward, the factorization with the forward substitution;
  // backward, the back substitution with each residual as soon as its three
  // gammas are known and, with `trace`, the five central bands of the
  // inverse (the bytes read decide the cost past the caches).
  Scores evaluate(W lambda, std::size_t first, std::size_t count, bool trace) noexcept {
    std::size_t const m = n_ - 2;
    W const* h = array(step);
    W const* ih = array(inv_step);
    W const* q0 = array(p0);
    W const* q1 = array(p1);
    W const* q2 = array(p2);
    W* inv_d = array(inverse_pivot);
    W* l1 = array(lower1);
    W* l2 = array(lower2);
    std::array<W const*, 4> y{};
    std::array<W*, 4> z{};  // gamma in place, at the interior knots
    for (std::size_t k = 0; k < count; ++k) {
      y[k] = array(kFixed + first + k);
      z[k] = array(kFixed + components_ + first + k) + 1;
      lambda_of_[first + k] = lambda;
    }
    W d1(0);  // d[i - 1]
    W d2(0);  // d[i - 2]
    for (std::size_t i = 0; i < m; ++i) {
      W const a0 = (h[i] + h[i + 1]) / W(3) + lambda * q0[i];
      W b2 = W(0);
      W b1 = W(0);
      if (i >= 2) {
        b2 = lambda * q2[i - 2] * inv_d[i - 2];
      }
      if (i >= 1) {
        W const a1 = h[i] / W(6) + lambda * q1[i - 1];
        b1 = (a1 - b2 * l1[i - 1] * d2) * inv_d[i - 1];
      }
      l1[i] = b1;
      l2[i] = b2;
      W const d = a0 - b1 * b1 * d1 - b2 * b2 * d2;
      inv_d[i] = W(1) / d;
      d2 = d1;
      d1 = d;
      for (std::size_t k = 0; k < count; ++k) {
        W const* yk = y[k];
        W v = (yk[i + 2] - yk[i + 1]) * ih[i + 1] - (yk[i + 1] - yk[i]) * ih[i];
        if (i >= 1) {
          v -= b1 * z[k][i - 1];
        }
        if (i >= 2) {
          v -= b2 * z[k][i - 2];
        }
        z[k][i] = v;
      }
    }
    Scores out;
    W const* iw = array(inv_w);
    // B's bands from the bottom right (Hutchinson and de Hoog): with U = L^T,
    // B[i][j] = delta_ij / d_i - U[i][i+1] B[i+1][j] - U[i][i+2] B[i+2][j], j >= i.
    W b0_next2(0);  // B[i+2][i+2]
    W b0_next(0);   // B[i+1][i+1]
    W b1_next(0);   // B[i+1][i+2]
    W bands(0);
    for (std::size_t j = m; j-- > 0;) {
      W const u1 = j + 1 < m ? l1[j + 1] : W(0);
      W const u2 = j + 2 < m ? l2[j + 2] : W(0);
      for (std::size_t k = 0; k < count; ++k) {
        W* const zk = z[k];
        W v = zk[j] * inv_d[j];
        if (j + 1 < m) {
          v -= u1 * zk[j + 1];
        }
        if (j + 2 < m) {
          v -= u2 * zk[j + 2];
        }
        zk[j] = v;
        W const r = lambda * iw[j + 2] * q_gamma(zk, j + 2);
        out.residual2[k] += r * r;
      }
      if (trace) {
        W const b2 = -u1 * b1_next - u2 * b0_next2;  // B[j][j+2]
        W const b1 = -u1 * b0_next - u2 * b1_next;   // B[j][j+1]
        W const b0 = inv_d[j] - u1 * b1 - u2 * b2;
        bands += b0 * q0[j] + W(2) * (b1 * q1[j] + b2 * q2[j]);
        b0_next2 = b0_next;
        b0_next = b0;
        b1_next = b1;
      }
    }
    for (std::size_t k = 0; k < count; ++k) {
      for (std::size_t i = 0; i < 2; ++i) {
        W const r = lambda * iw[i] * q_gamma(z[k], i);
        out.residual2[k] += r * r;
      }
      z[k][-1] = W(0);  // the natural ends
      z[k][n_ - 2] = W(0);
    }
    out.fraction = lambda * bands / static_cast<W>(n_);
    return out;
  }

  // After evaluate() of component c: its smoothed values, written to the
  // system's scratch, and its second derivatives (zero at both ends).
  [[nodiscard]] W const* values(std::size_t c) noexcept {
    W const* z = second_derivatives(c) + 1;
    W const* yc = array(kFixed + c);
    W const* iw = array(inv_w);
    W* g = array(values_array());
    for (std::size_t i = 0; i < n_; ++i) {
      g[i] = yc[i] - lambda_of_[c] * iw[i] * q_gamma(z, i);
    }
    return g;
  }
  [[nodiscard]] W const* second_derivatives(std::size_t c) const noexcept {
    return array(kFixed + components_ + c);
  }

  // The GCV score from an evaluation's scores (infinity where it is not a number).
  [[nodiscard]] W gcv(Scores const& scores, std::size_t k) const noexcept {
    W const v = scores.residual2[k] / static_cast<W>(n_) / (scores.fraction * scores.fraction);
    return std::isnan(v) ? std::numeric_limits<W>::infinity() : v;
  }

 private:
  // The fixed arrays; then the components' data, their gammas, and g.
  enum Array : std::size_t { step, inv_step, inv_w, p0, p1, p2, inverse_pivot, lower1, lower2 };
  static constexpr std::size_t kFixed = 9;
  [[nodiscard]] std::size_t values_array() const noexcept { return kFixed + 2 * components_; }
  // new std::byte[] is aligned for W and creates its objects implicitly.
  [[nodiscard]] W* array(std::size_t a) noexcept {
    return reinterpret_cast<W*>(block_.get()) + a * n_;
  }
  [[nodiscard]] W const* array(std::size_t a) const noexcept {
    return reinterpret_cast<W const*>(block_.get()) + a * n_;
  }

  // (Q gamma)_i, gamma at the interior knots (z[j] at knot j + 1), from the
  // columns i - 2, i - 1, i that reach row i.
  [[nodiscard]] W q_gamma(W const* z, std::size_t i) const noexcept {
    std::size_t const m = n_ - 2;
    W v(0);
    if (i >= 2) {
      v += q_low(i - 2) * z[i - 2];
    }
    if (i >= 1 && i - 1 < m) {
      v += q_mid(i - 1) * z[i - 1];
    }
    if (i < m) {
      v += q_top(i) * z[i];
    }
    return v;
  }

  // Q's column j: rows j, j + 1 and j + 2.
  [[nodiscard]] W q_top(std::size_t j) const noexcept { return array(inv_step)[j]; }
  [[nodiscard]] W q_mid(std::size_t j) const noexcept {
    return -array(inv_step)[j] - array(inv_step)[j + 1];
  }
  [[nodiscard]] W q_low(std::size_t j) const noexcept { return array(inv_step)[j + 1]; }

  std::size_t n_;
  std::size_t components_;
  std::array<W, 4> lambda_of_{};  // each component's last lambda
  ByteBlock block_;               // the arrays of n_ each, uninitialized until written
};

// The minimum of f on [a, b] to within tolerance in its argument, and f
// there: Brent's
// method (parabolic steps through the three best points, golden sections
// where a parabola would step badly), as in Brent's "Algorithms for
// Minimization without Derivatives", chapter 5.
template <scalar W, typename F>
[[nodiscard]] std::array<W, 2> brent_minimum(F const& f, W a, W b, W tolerance) {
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
  return {x, fx};
}

}  // namespace detail
CRSPLINE_NAMESPACE_END
