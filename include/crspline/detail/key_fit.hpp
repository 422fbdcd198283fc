/// @file
/// @brief Fitting a C1 Hermite curve through chosen keys to samples by least squares,
/// adding keys until every sample is within a tolerance: `crspline::fit`'s engine.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <span>

#include <glm/geometric.hpp>

#include "../concepts.hpp"
#include "../config.hpp"
#include "algorithm.hpp"
#include "hermite_basis.hpp"
#include "memory.hpp"
#include "power_form.hpp"

CRSPLINE_NAMESPACE_BEGIN
namespace detail {

// Samples v_i at parameters t_i (increasing) and the indices of the keys
// among them (the first and the last sample are keys, and their values are
// held). A fit is the C1 Hermite curve on the keys' parameters whose
// values and derivatives at the keys minimize
//   sum_i |f(t_i) - v_i|^2 + mu sum_k h_k^2 |m_k - d_k|^2,
// d_k the samples' central slope at key k and mu = 1e-9: a ridge that only
// decides a tangent no sample constrains (both its segments without
// samples inside) and leaves the others where the samples put them. The
// unknowns p_0, m_0, p_1, m_1, ... couple only within a segment, so the
// normal equations are a band of half-width 3: a banded Cholesky solve,
// O(samples + keys), once for every component.
//
// refine() adds, in every segment where a sample is farther than the
// tolerance, the farthest sample as a key (its middle sample where the
// farthest is near an end), and refits, until none is; with `reparametrize`
// (paths, where a sample's parameter is only a guess), each round starts
// from the given parameters and moves each sample's to its nearest point on
// its segment (Newton steps on the squared distance), twice, refitting
// after each. Keys keep their given parameters, which increase. The error of a sample is
// |f(t_i) - v_i|, which bounds its distance to the curve from above.
template <glm::length_t L, scalar W, glm::qualifier Q>
class KeyFit {
 public:
  using vec = glm::vec<L, W, Q>;

  KeyFit(std::span<W const> t, std::span<vec const> v)
      : start_(t), t_(t.begin(), t.end()), v_(v), keys_{0, t.size() - 1} {}

  [[nodiscard]] std::span<std::size_t const> keys() const noexcept { return keys_; }
  [[nodiscard]] std::span<vec const> points() const noexcept { return p_; }
  [[nodiscard]] std::span<vec const> tangents() const noexcept { return m_; }
  [[nodiscard]] W largest_error() const noexcept { return largest_; }

  // Adds keys until every sample is within tolerance or the keys reach
  // max_keys (at least 2).
  void refine(W tolerance, bool reparametrize, std::size_t max_keys) {
    for (;;) {
      if (reparametrize) {
        detail::copy(start_.begin(), start_.end(), t_.begin());
      }
      solve();
      if (reparametrize) {
        for (int pass = 0; pass < 2; ++pass) {
          move_parameters();
          solve();
        }
      }
      std::size_t const before = keys_.size();
      Buffer<std::size_t> added;
      largest_ = W(0);
      for (std::size_t k = 0; k + 1 < keys_.size(); ++k) {
        std::size_t const a = keys_[k];
        std::size_t const b = keys_[k + 1];
        std::size_t worst = a;
        W worst_error(0);
        for (std::size_t i = a; i <= b; ++i) {
          W const e = glm::length(value(k, t_[i]) - v_[i]);
          largest_ = std::fmax(largest_, e);
          if (e > worst_error && i > a && i < b) {
            worst_error = e;
            worst = i;
          }
        }
        if (worst_error > tolerance) {
          // The farthest sample, unless it lies near an end, where the
          // least-squares values already bend toward the samples: then the
          // middle, so that the keys refine and do not pile up.
          std::size_t const quarter = (b - a) / 4;
          added.push_back(worst - a < quarter || b - worst < quarter ? a + (b - a) / 2 : worst);
        }
      }
      if (largest_ <= tolerance || before >= max_keys) {
        return;
      }
      if (added.empty()) {
        // Only keys are too far: hold them at their samples, and go on.
        bool more = false;
        for (std::size_t k = 0; k < keys_.size(); ++k) {
          if (held_[k] == 0 && glm::length(p_[k] - v_[keys_[k]]) > tolerance) {
            held_[k] = 1;
            more = true;
          }
        }
        if (!more) {
          return;
        }
        continue;
      }
      added.resize(smaller(added.size(), max_keys - before));
      Buffer<std::size_t> merged(keys_.size() + added.size());
      for (std::size_t k = 0, i = 0, j = 0; k < merged.size(); ++k) {
        merged[k] = j == added.size() || (i < keys_.size() && keys_[i] < added[j]) ? keys_[i++]
                                                                                   : added[j++];
      }
      Buffer<unsigned char> held(merged.size(), 0);
      for (std::size_t k = 0, j = 0; k < merged.size(); ++k) {
        if (j < keys_.size() && keys_[j] == merged[k]) {
          held[k] = held_[j++];
        }
      }
      keys_ = std::move(merged);
      held_ = std::move(held);
    }
  }

 private:
  // The fitted curve on segment k at parameter t.
  [[nodiscard]] vec value(std::size_t k, W t) const noexcept {
    W const t0 = t_[keys_[k]];
    W const h = t_[keys_[k + 1]] - t0;
    W const s = (t - t0) / h;
    std::array<W, 4> const c = basis(s, h);
    return c[0] * p_[k] + c[1] * m_[k] + c[2] * p_[k + 1] + c[3] * m_[k + 1];
  }

  // The Hermite basis at s, its tangent weights times h (tangents are
  // derivatives with respect to t).
  [[nodiscard]] static std::array<W, 4> basis(W s, W h) noexcept {
    std::array<W, 4> w = basis_weights<W, 0>(s);
    w[1] *= h;
    w[3] *= h;
    return w;
  }

  // The least-squares fit on the current keys and parameters.
  void solve() {
    std::size_t const keys = keys_.size();
    held_.resize(keys, 0);
    held_.front() = 1;
    held_.back() = 1;
    std::size_t const unknowns = 2 * keys;
    // Band storage: a[r][d] is A[r][r + d], d = 0..3.
    Buffer<std::array<W, 4>> a(unknowns, std::array<W, 4>{});
    Buffer<vec> b(unknowns, vec(W(0)));
    auto const held = [&](std::size_t r) { return r % 2 == 0 && held_[r / 2] != 0; };
    auto const held_value = [&](std::size_t r) { return v_[keys_[r / 2]]; };
    for (std::size_t k = 0; k + 1 < keys; ++k) {
      W const t0 = t_[keys_[k]];
      W const h = t_[keys_[k + 1]] - t0;
      std::size_t const last = k + 2 == keys ? keys_[k + 1] : keys_[k + 1] - 1;
      for (std::size_t i = keys_[k]; i <= last; ++i) {
        std::array<W, 4> const c = basis((t_[i] - t0) / h, h);
        vec target = v_[i];
        for (std::size_t q = 0; q < 4; ++q) {
          if (held(2 * k + q)) {
            target -= c[q] * held_value(2 * k + q);
          }
        }
        for (std::size_t q = 0; q < 4; ++q) {
          std::size_t const r = 2 * k + q;
          if (held(r)) {
            continue;
          }
          b[r] += c[q] * target;
          for (std::size_t u = q; u < 4; ++u) {
            if (!held(2 * k + u)) {
              a[r][u - q] += c[q] * c[u];
            }
          }
        }
      }
    }
    for (std::size_t k = 0; k < keys; ++k) {
      std::size_t const i = keys_[k];
      std::size_t const lo = i > 0 ? i - 1 : i;
      std::size_t const hi = i + 1 < t_.size() ? i + 1 : i;
      vec const slope = (v_[hi] - v_[lo]) / (start_[hi] - start_[lo]);
      W const before = k > 0 ? t_[i] - t_[keys_[k - 1]] : W(0);
      W const after = k + 1 < keys ? t_[keys_[k + 1]] - t_[i] : W(0);
      W const mu = W(1e-9) * (before * before + after * after);
      a[2 * k + 1][0] += mu;
      b[2 * k + 1] += mu * slope;
      if (held_[k] != 0) {
        a[2 * k] = {W(1), W(0), W(0), W(0)};
        b[2 * k] = v_[i];
      }
    }
    // Banded Cholesky, A = U^T U with U upper (stored over a), then the two
    // triangular solves, for all components at once.
    // A pivot that rounding takes to zero or below (samples that all sit
    // where a tangent's weight vanishes) is floored at 1e-12 of its row's
    // diagonal: the ridge's decision, kept finite.
    for (std::size_t r = 0; r < unknowns; ++r) {
      W const diagonal = a[r][0];
      for (std::size_t k = r >= 3 ? r - 3 : 0; k < r; ++k) {
        W const ukr = a[k][r - k];
        for (std::size_t c = r; c < smaller(unknowns, k + 4); ++c) {
          a[r][c - r] -= ukr * a[k][c - k];
        }
      }
      W const pivot = std::sqrt(std::fmax(a[r][0], W(1e-12) * diagonal));
      for (std::size_t d = 0; d < 4; ++d) {
        a[r][d] /= pivot;
      }
    }
    for (std::size_t r = 0; r < unknowns; ++r) {
      for (std::size_t k = r >= 3 ? r - 3 : 0; k < r; ++k) {
        b[r] -= a[k][r - k] * b[k];
      }
      b[r] /= a[r][0];
    }
    for (std::size_t r = unknowns; r-- > 0;) {
      for (std::size_t d = 1; d < 4 && r + d < unknowns; ++d) {
        b[r] -= a[r][d] * b[r + d];
      }
      b[r] /= a[r][0];
    }
    p_.resize(keys);
    m_.resize(keys);
    for (std::size_t k = 0; k < keys; ++k) {
      p_[k] = b[2 * k];
      m_[k] = b[2 * k + 1];
    }
  }

  // Moves every sample between keys to the parameter of its nearest point
  // on its segment: Newton steps on |f(t) - v|^2, kept inside the segment.
  void move_parameters() noexcept {
    for (std::size_t k = 0; k + 1 < keys_.size(); ++k) {
      W const t0 = t_[keys_[k]];
      W const t1 = t_[keys_[k + 1]];
      W const h = t1 - t0;
      auto const [a0, a1, a2, a3] = hermite_to_power(p_[k], h * m_[k], p_[k + 1], h * m_[k + 1]);
      for (std::size_t i = keys_[k] + 1; i < keys_[k + 1]; ++i) {
        W s = (t_[i] - t0) / h;
        for (int step = 0; step < 3; ++step) {
          vec const r = ((a3 * s + a2) * s + a1) * s + a0 - v_[i];
          vec const d1 = (W(3) * a3 * s + W(2) * a2) * s + a1;
          vec const d2 = W(6) * a3 * s + W(2) * a2;
          W const slope = glm::dot(d1, d1) + glm::dot(r, d2);
          if (!(slope > W(0))) {
            break;
          }
          s = clamp(s - glm::dot(r, d1) / slope, W(0), W(1));
        }
        t_[i] = t0 + s * h;
      }
    }
  }

  std::span<W const> start_;  // the samples' first parameters, and the keys' knots
  Buffer<W> t_;               // the samples' parameters now
  std::span<vec const> v_;
  Buffer<std::size_t> keys_;
  Buffer<unsigned char> held_;
  Buffer<vec> p_, m_;
  W largest_ = W(0);
};

}  // namespace detail
CRSPLINE_NAMESPACE_END
