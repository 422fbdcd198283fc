// Independent reference formulations the library is checked against. None of
// them calls crspline: they restate the math another way.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include <crspline/detail/glm_vectors.hpp>

namespace crspline::test {

// The seed lecture's unit-interval Hermite cubic, written as its four basis
// polynomials, and their derivatives worked by hand.
template <int Order, typename V, typename T>
V seed_hermite(V const& p0, V const& m0, V const& p1, V const& m1, T t) {
  T const t2 = t * t;
  T const t3 = t2 * t;
  if constexpr (Order == 0) {
    return (T(2) * t3 - T(3) * t2 + T(1)) * p0 + (t3 - T(2) * t2 + t) * m0 +
           (T(-2) * t3 + T(3) * t2) * p1 + (t3 - t2) * m1;
  } else if constexpr (Order == 1) {
    return (T(6) * t2 - T(6) * t) * p0 + (T(3) * t2 - T(4) * t + T(1)) * m0 +
           (T(-6) * t2 + T(6) * t) * p1 + (T(3) * t2 - T(2) * t) * m1;
  } else if constexpr (Order == 2) {
    return (T(12) * t - T(6)) * p0 + (T(6) * t - T(4)) * m0 + (T(-12) * t + T(6)) * p1 +
           (T(6) * t - T(2)) * m1;
  } else {
    return T(12) * p0 + T(6) * m0 + T(-12) * p1 + T(6) * m1;
  }
}

// The Order-th derivative at x of segment j of a curve's Hermite data (its
// points, the tangents leaving and arriving at each point, its knots), by the
// seed's basis on the unit parameter and the chain rule: what every curve
// kind evaluates, restated without its power form or its lookup.
template <int Order, typename Curve, typename T>
auto hermite_on_segment(Curve const& curve, std::size_t j, T x) {
  auto const k = curve.knots();
  std::size_t const n = curve.points().size();
  T const h = k[j + 1] - k[j];
  auto const d = seed_hermite<Order>(curve.points()[j], h * curve.out_tangents()[j],
                                     curve.points()[(j + 1) % n],
                                     h * curve.in_tangents()[(j + 1) % n], (x - k[j]) / h);
  T scale(1);
  for (int i = 0; i < Order; ++i) {
    scale /= h;
  }
  return scale * d;
}

// Uniform cardinal spline in its four-point matrix form, with tension s
// (= kappa): the segment between b and c at local u in [0, 1].
template <typename V, typename T>
V cardinal_matrix(V const& a, V const& b, V const& c, V const& d, T s, T u) {
  V const c0 = b;
  V const c1 = -s * a + s * c;
  V const c2 = T(2) * s * a + (s - T(3)) * b + (T(3) - T(2) * s) * c - s * d;
  V const c3 = -s * a + (T(2) - s) * b + (s - T(2)) * c + s * d;
  return ((c3 * u + c2) * u + c1) * u + c0;
}

// Barry and Goldman's pyramid of linear interpolations: the non-uniform
// Catmull-Rom segment between p1 and p2 (kappa 0.5) at parameter t in [t1, t2].
template <typename V, typename T>
V barry_goldman(V const& p0, V const& p1, V const& p2, V const& p3, T t0, T t1, T t2, T t3, T t) {
  V const a1 = ((t1 - t) * p0 + (t - t0) * p1) / (t1 - t0);
  V const a2 = ((t2 - t) * p1 + (t - t1) * p2) / (t2 - t1);
  V const a3 = ((t3 - t) * p2 + (t - t2) * p3) / (t3 - t2);
  V const b1 = ((t2 - t) * a1 + (t - t0) * a2) / (t2 - t0);
  V const b2 = ((t3 - t) * a2 + (t - t1) * a3) / (t3 - t1);
  return ((t2 - t) * b1 + (t - t1) * b2) / (t2 - t1);
}

// Central differences exact for cubics (their error terms need a fifth or
// sixth derivative), so only rounding separates them from the true value.
template <int Order, typename F, typename T>
auto finite_difference(F const& f, T x, T h) {
  if constexpr (Order == 1) {
    return (f(x - T(2) * h) - T(8) * f(x - h) + T(8) * f(x + h) - f(x + T(2) * h)) / (T(12) * h);
  } else if constexpr (Order == 2) {
    return (-f(x - T(2) * h) + T(16) * f(x - h) - T(30) * f(x) + T(16) * f(x + h) -
            f(x + T(2) * h)) /
           (T(12) * h * h);
  } else {
    return (-f(x - T(2) * h) + T(2) * f(x - h) - T(2) * f(x + h) + f(x + T(2) * h)) /
           (T(2) * h * h * h);
  }
}

}  // namespace crspline::test

namespace crspline::test {

// The curve rules of the core issue, restated as directly as possible:
// linear search for the segment, tangents from the written formulas, the
// seed's closed-form basis, the chain rule. `parabola` selects the
// Barry-Goldman tangent (alpha > 0) instead of the central difference.
template <int Order, typename V, typename T>
V spec_curve(std::vector<T> const& x, std::vector<V> const& p, T kappa, bool closed, bool parabola,
             T at) {
  std::size_t const n = p.size();
  std::size_t const segments = closed ? n : n - 1;
  auto point = [&](std::size_t i) { return p[i % n]; };
  auto tangent = [&](std::size_t j) -> V {
    if (!closed && j == 0) {
      return kappa * (p[1] - p[0]) / (x[1] - x[0]);
    }
    if (!closed && j == n - 1) {
      return kappa * (p[n - 1] - p[n - 2]) / (x[n - 1] - x[n - 2]);
    }
    std::size_t const jj = j % n;
    V const a = point(jj + n - 1);
    V const b = point(jj);
    V const c = point(jj + 1);
    T const h0 = jj == 0 ? x[n] - x[n - 1] : x[jj] - x[jj - 1];
    T const h1 = x[jj + 1] - x[jj];
    if (!parabola) {
      return T(2) * kappa * (c - a) / (h0 + h1);
    }
    V const v0 = (b - a) / h0;
    V const v1 = (c - b) / h1;
    return T(2) * kappa * (h1 * v0 + h0 * v1) / (h0 + h1);
  };
  std::size_t j = 0;
  while (j + 1 < segments && at >= x[j + 1]) {
    ++j;
  }
  T const h = x[j + 1] - x[j];
  T const t = (at - x[j]) / h;
  V const d = seed_hermite<Order>(point(j), h * tangent(j), point(j + 1), h * tangent(j + 1), t);
  T scale(1);
  for (int k = 0; k < Order; ++k) {
    scale /= h;
  }
  return scale * d;
}

}  // namespace crspline::test
