/// @file
/// @brief Real roots of low-degree polynomials on [0, 1], for closest points and bounds.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>

#include "../concepts.hpp"
#include "../config.hpp"

CRSPLINE_NAMESPACE_BEGIN
namespace detail {

// p(t) = c[0] + c[1] t + ... + c[D] t^D by Horner.
template <scalar T, std::size_t N>
[[nodiscard]] constexpr T horner(std::array<T, N> const& c, T t) noexcept {
  T v = c[N - 1];
  for (std::size_t k = N - 1; k-- > 0;) {
    v = v * t + c[k];
  }
  return v;
}

// The Bernstein coefficients on [0, 1] of the polynomial with power
// coefficients c: b_i = sum_{k <= i} C(i, k) / C(D, k) c_k.
template <scalar T, std::size_t N>
[[nodiscard]] constexpr std::array<T, N> to_bernstein(std::array<T, N> const& c) noexcept {
  constexpr std::size_t degree = N - 1;
  auto binomial = [](std::size_t n, std::size_t k) {
    T r(1);
    for (std::size_t i = 1; i <= k; ++i) {
      r = r * T(n - k + i) / T(i);
    }
    return r;
  };
  std::array<T, N> b{};
  for (std::size_t i = 0; i <= degree; ++i) {
    T sum(0);
    for (std::size_t k = 0; k <= i; ++k) {
      sum += binomial(i, k) / binomial(degree, k) * c[k];
    }
    b[i] = sum;
  }
  return b;
}

// Sign changes of the Bernstein coefficients bound the roots in the interval
// from above (Descartes' rule for the Bernstein basis); exactly one means
// exactly one root.
template <scalar T, std::size_t N>
[[nodiscard]] constexpr int sign_changes(std::array<T, N> const& b) noexcept {
  int changes = 0;
  int previous = 0;
  for (T v : b) {
    int const sign = v > T(0) ? 1 : (v < T(0) ? -1 : 0);
    if (sign != 0) {
      changes += static_cast<int>(previous != 0 && sign != previous);
      previous = sign;
    }
  }
  return changes;
}

// The bracketed root of p in [lo, hi] (p changes sign once inside; b its
// Bernstein coefficients there) to the last bits of T: Newton steps, each
// at most half the one before, replaced by bisection whenever one would
// leave the shrinking bracket or shrink more slowly than that (the
// safeguard of Numerical Recipes' rtsafe). The search ends at a t where p
// is within the rounding error of its own evaluation (there Horner's sign
// says nothing more), or after a Newton step of at most two units in the
// last place (near a simple root the next would be far smaller still).
// Newton converging from one side never shrinks the bracket from the
// other, so waiting for the bracket to close would bisect once per bit.
template <scalar T, std::size_t N>
[[nodiscard]] T refine_root(std::array<T, N> const& c, std::array<T, N> const& b, T lo,
                            T hi) noexcept {
  std::array<T, N - 1> d{};
  std::array<T, N> magnitudes{};
  for (std::size_t k = 0; k < N; ++k) {
    magnitudes[k] = std::fabs(c[k]);
    if (k > 0) {
      d[k - 1] = T(k) * c[k];
    }
  }
  // Which way p crosses: just right of lo p has the sign of the first
  // non-zero Bernstein coefficient. The values at the ends can say nothing
  // (an end that is itself a root, as where a segment's speed vanishes) or
  // the wrong thing (Horner's rounding at a subdivision point that is nearly
  // a root), either of which would send the search to an end.
  bool rising = false;
  for (T v : b) {
    if (v != T(0)) {
      rising = v < T(0);
      break;
    }
  }
  T const ulps = T(2) * std::numeric_limits<T>::epsilon();
  // Horner's rounding error is below 2 N eps sum |c_k| |t|^k.
  T const noise = T(2 * N) * std::numeric_limits<T>::epsilon();
  T t = lo + (hi - lo) / T(2);
  T step_before = hi - lo;  // the length of the step before this one
  for (int i = 0; i < 2 * std::numeric_limits<T>::digits; ++i) {
    T const f = horner(c, t);
    if (std::fabs(f) <= noise * horner(magnitudes, std::fabs(t))) {
      return t;
    }
    if ((f < T(0)) == rising) {
      lo = t;
    } else {
      hi = t;
    }
    T const slope = horner(d, t);
    T next = slope != T(0) ? t - f / slope : lo;
    bool const newton = next > lo && next < hi && std::fabs(next - t) <= step_before / T(2);
    if (!newton) {
      next = lo + (hi - lo) / T(2);
    }
    if (!(next > lo && next < hi) || next == t) {
      return next == t ? t : lo + (hi - lo) / T(2);
    }
    if (newton && std::fabs(next - t) <= ulps * std::fabs(next)) {
      return next;
    }
    step_before = std::fabs(next - t);
    t = next;
  }
  return t;
}

// Calls found(t) for the roots of p (power coefficients c) in [lo, hi],
// given p's Bernstein coefficients b on that interval: subdivide at the
// middle (de Casteljau) until each piece holds at most one sign change, then
// bisect. A piece still ambiguous at the depth limit (a multiple root)
// reports its middle.
template <scalar T, std::size_t N, typename Found>
void isolate_roots(std::array<T, N> const& c, std::array<T, N> const& b, T lo, T hi, int depth,
                   Found const& found) {
  int const changes = sign_changes(b);
  if (changes == 0) {
    return;
  }
  if (changes == 1) {
    found(refine_root(c, b, lo, hi));
    return;
  }
  T const mid = lo + (hi - lo) / T(2);
  if (depth == 0 || !(mid > lo && mid < hi)) {
    found(mid);
    return;
  }
  std::array<T, N> left{};
  std::array<T, N> right{};
  std::array<T, N> work = b;
  for (std::size_t level = 0; level < N; ++level) {
    left[level] = work[0];
    right[N - 1 - level] = work[N - 1 - level];
    for (std::size_t i = 0; i + 1 < N - level; ++i) {
      work[i] = (work[i] + work[i + 1]) / T(2);
    }
  }
  isolate_roots(c, left, lo, mid, depth - 1, found);
  // A root exactly on the split ends both halves in a zero coefficient,
  // which neither half's sign count sees: report it here, in order.
  if (left[N - 1] == T(0)) {
    found(mid);
  }
  isolate_roots(c, right, mid, hi, depth - 1, found);
}

// Calls found(t) for the real roots of a t^2 + b t + c, in closed form with
// the cancellation-free pairing of the two roots; a linear equation when a
// is zero. Found may get a root twice (a double root) or none.
template <scalar T, typename Found>
void quadratic_roots(T a, T b, T c, Found const& found) {
  if (a == T(0)) {
    if (b != T(0)) {
      found(-c / b);
    }
    return;
  }
  T const discriminant = b * b - T(4) * a * c;
  if (!(discriminant >= T(0))) {
    return;
  }
  T const q = T(-0.5) * (b + std::copysign(std::sqrt(discriminant), b));
  found(q / a);
  if (q != T(0)) {
    found(c / q);
  }
}

// Calls found(t) for every root in [0, 1] of the polynomial with power coefficients c.
template <scalar T, std::size_t N, typename Found>
void roots_in_unit_interval(std::array<T, N> const& c, Found const& found) {
  isolate_roots(c, to_bernstein(c), T(0), T(1), 60, found);
}

}  // namespace detail
CRSPLINE_NAMESPACE_END
