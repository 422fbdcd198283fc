/// @file
/// @brief Curves from measured data: `crspline::smoothing_spline`, the natural cubic
/// smoothing spline (scipy's `make_smoothing_spline`), with lambda given or chosen by GCV;
/// `crspline::fit`, a curve through few keys within a tolerance of points or of a channel.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <optional>
#include <span>
#include <type_traits>

#include "concepts.hpp"
#include "config.hpp"
#include "detail/algorithm.hpp"
#include "detail/glm_vectors.hpp"
#include "detail/hermite_build.hpp"
#include "detail/key_fit.hpp"
#include "detail/memory.hpp"
#include "detail/piecewise_hermite.hpp"
#include "detail/smoothing_spline.hpp"
#include "detail/validation.hpp"
#include "error.hpp"
#include "hermite_curve.hpp"

CRSPLINE_NAMESPACE_BEGIN

namespace detail {

// What a smoothing call asks for: one lambda for every component, or each
// component's own by GCV (reported through chosen when not null).
template <glm::length_t L, scalar T, glm::qualifier Q>
struct Smoothing {
  std::optional<T> lambda;
  glm::vec<L, T, Q>* chosen = nullptr;
};

// Each component's lambda in (0, n] of least GCV score: scores at ratios
// of 100 from 1e-6 of the balance up to n, one factorization and trace per
// lambda serving every component, then Brent's method in log lambda
// between the best score's neighbours, component by component.
template <glm::length_t L, scalar W>
[[nodiscard]] std::array<W, static_cast<std::size_t>(L)> gcv_lambdas(SmoothingSystem<W>& system) {
  constexpr auto components = static_cast<std::size_t>(L);
  W const hi = std::log(static_cast<W>(system.size()));
  W const step = std::log(W(100));
  W const lo = std::fmin(std::log(system.balance()) - W(3) * step, hi - step);
  auto const count = static_cast<std::size_t>(std::ceil((hi - lo) / step));
  std::array<W, components> best_at{};
  std::array<W, components> best{};
  best.fill(std::numeric_limits<W>::infinity());
  for (std::size_t k = 0; k <= count; ++k) {
    W const at = k == count ? hi : lo + static_cast<W>(k) * step;
    auto const scores = system.evaluate(std::exp(at), 0, components, true);
    for (std::size_t c = 0; c < components; ++c) {
      W const v = system.gcv(scores, c);
      if (v < best[c]) {
        best[c] = v;
        best_at[c] = at;
      }
    }
  }
  std::array<W, components> lambdas{};
  for (std::size_t c = 0; c < components; ++c) {
    auto const score = [&](W at) {
      return system.gcv(system.evaluate(std::exp(at), c, 1, true), 0);
    };
    // A tolerance of 1e-4 in log lambda: the score is flat to 1e-8 there.
    auto const [at, v] = brent_minimum(score, std::fmax(best_at[c] - step, lo),
                                       std::fmin(best_at[c] + step, hi), W(1e-4));
    lambdas[c] = std::exp(v < best[c] ? at : best_at[c]);
  }
  return lambdas;
}

// Checks the input, drops the points of zero weight, solves each component
// and builds the curve through the smoothed values with the spline's own
// tangents. weights empty: all ones.
template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] std::optional<HermiteCurve<L, T, Q>> try_smooth(std::span<T const> x,
                                                              std::span<glm::vec<L, T, Q> const> y,
                                                              std::span<T const> weights,
                                                              Smoothing<L, T, Q> const& how,
                                                              CurveError* error) {
  using W = std::conditional_t<std::is_same_v<T, float>, double, T>;
  using vec = glm::vec<L, T, Q>;
  return curve_by_rule<L, T, Q>(
      "crspline::smoothing_spline", error,
      [&](PiecewiseHermite<L, T, Q>& out) -> std::optional<CurveError> {
        std::size_t const n = y.size();
        if (auto e = check_knots(x, n, false)) {
          return e;
        }
        if (auto e = check_finite(y, ErrorCode::point_not_finite)) {
          return e;
        }
        if (!weights.empty() && weights.size() != n) {
          return CurveError{ErrorCode::weight_count_mismatch, n, weights.size(), 0};
        }
        std::size_t kept = weights.empty() ? n : 0;
        for (std::size_t i = 0; i < weights.size(); ++i) {
          if (!(weights[i] >= T(0) && weights[i] <= std::numeric_limits<T>::max())) {
            return CurveError{ErrorCode::weight_not_valid, i, 0, static_cast<double>(weights[i])};
          }
          kept += static_cast<std::size_t>(weights[i] > T(0));
        }
        if (n < 3) {
          return CurveError{ErrorCode::too_few_points, 3, n, 0};
        }
        if (kept < 3) {
          return CurveError{ErrorCode::too_few_weighted_points, 3, kept, 0};
        }
        if (how.lambda && !(*how.lambda > T(0) && *how.lambda <= std::numeric_limits<T>::max())) {
          return CurveError{ErrorCode::lambda_not_valid, 0, 0, static_cast<double>(*how.lambda)};
        }
        // The kept points: all, or (kept < n) the indices of positive weight.
        Buffer<std::size_t> from(kept < n ? kept : 0);
        Buffer<T> knots(kept < n ? kept : 0);
        for (std::size_t i = 0, k = 0; kept < n && i < n; ++i) {
          if (weights[i] > T(0)) {
            knots[k] = x[i];
            from[k++] = i;
          }
        }
        auto const at = [&](std::size_t k) { return kept < n ? from[k] : k; };
        SmoothingSystem<W> system(x, weights, std::span<std::size_t const>(from),
                                  static_cast<std::size_t>(L));
        for (glm::length_t c = 0; c < L; ++c) {
          W* const data = system.data(static_cast<std::size_t>(c));
          for (std::size_t k = 0; k < kept; ++k) {
            data[k] = static_cast<W>(y[at(k)][c]);
          }
        }
        std::array<W, static_cast<std::size_t>(L)> lambdas{};
        if (how.lambda) {
          lambdas.fill(static_cast<W>(*how.lambda));
        } else {
          lambdas = gcv_lambdas<L>(system);
          if (how.chosen != nullptr) {
            for (glm::length_t c = 0; c < L; ++c) {
              (*how.chosen)[c] = static_cast<T>(lambdas[static_cast<std::size_t>(c)]);
            }
          }
        }
        // One evaluation for the components that share a lambda (all, when
        // it is given), then each one's values and tangents.
        for (std::size_t c = 0; c < static_cast<std::size_t>(L);) {
          std::size_t same = 1;
          while (c + same < static_cast<std::size_t>(L) && lambdas[c + same] == lambdas[c]) {
            ++same;
          }
          (void)system.evaluate(lambdas[c], c, same, false);
          c += same;
        }
        Buffer<vec> values(kept);
        Buffer<vec> tangents(kept);
        for (glm::length_t c = 0; c < L; ++c) {
          W const* g = system.values(static_cast<std::size_t>(c));
          W const* second = system.second_derivatives(static_cast<std::size_t>(c));
          // The natural spline's derivative at each knot, from the segment
          // that starts there (the last knot: from the one that ends there).
          for (std::size_t k = 0; k < kept; ++k) {
            values[k][c] = static_cast<T>(g[k]);
            std::size_t const j = k + 1 < kept ? k : k - 1;
            W const h = system.step_at(j);
            W const slope = (g[j + 1] - g[j]) / h;
            W const d = k == j ? slope - h * (W(2) * second[j] + second[j + 1]) / W(6)
                               : slope + h * (second[j] + W(2) * second[j + 1]) / W(6);
            tangents[k][c] = static_cast<T>(d);
          }
        }
        std::span<vec const> const points(values.data(), kept);
        auto const rule = [&](TangentSlots<L, T, Q> const& slots) -> std::optional<CurveError> {
          detail::copy(tangents.begin(), tangents.end(), slots.tangents.begin());
          return std::nullopt;
        };
        return build_piecewise(points, false, false,
                               given_knots(kept < n ? std::span<T const>(knots) : x, kept, false),
                               rule, out);
      });
}

}  // namespace detail

/// @brief The natural cubic smoothing spline of data (x_i, y_i) with weights w_i:
/// the f minimizing sum w_i |y_i - f(x_i)|^2 + lambda * integral of |f''|^2,
/// component by component, as a C2 `HermiteCurve` with knots at the x_i.
///
/// The same problem and the same lambda as scipy 1.10's
/// `make_smoothing_spline(x, y, w, lam)`: the same lambda gives the same
/// curve. lambda has the units of y^2 / f''^2 integrated over x: it grows as
/// the cube of the spacing. A point of zero weight is dropped (the curve's
/// knots are the x of positive weight; scipy refuses zero weights). Beyond
/// the data the curve continues as its end segments (the natural spline is
/// straight there only with `Extrapolation::linear`). O(n) time and memory:
/// one pentadiagonal LDL^T solve (Reinsch's algorithm).
/// @param x strictly increasing and finite, one per point
/// @param y the data, all finite; at least 3 points
/// @param w one weight per point, zero or more and finite; at least 3 positive
/// @param lambda positive and finite
/// @param error if not null, receives the error when construction is refused
/// @return the curve, or an empty optional on invalid input
template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] std::optional<HermiteCurve<L, T, Q>> try_smoothing_spline(
    std::span<T const> x, std::span<glm::vec<L, T, Q> const> y, std::span<T const> w, T lambda,
    CurveError* error = nullptr) {
  return detail::try_smooth(x, y, w, detail::Smoothing<L, T, Q>{lambda}, error);
}

/// @brief `try_smoothing_spline` with every weight one.
/// @param x strictly increasing and finite, one per point
/// @param y the data, all finite; at least 3 points
/// @param lambda positive and finite
/// @param error if not null, receives the error when construction is refused
/// @return the curve, or an empty optional on invalid input
template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] std::optional<HermiteCurve<L, T, Q>> try_smoothing_spline(
    std::span<T const> x, std::span<glm::vec<L, T, Q> const> y, T lambda,
    CurveError* error = nullptr) {
  return detail::try_smooth(x, y, std::span<T const>(), detail::Smoothing<L, T, Q>{lambda}, error);
}

/// @brief The smoothing spline with each component's lambda chosen by generalized
/// cross-validation, as scipy 1.10's `make_smoothing_spline(x, y, w)` chooses it.
///
/// Per component, the lambda in (0, n] (n the points of positive weight) of
/// least GCV score V = (1/n) sum (y_i - f(x_i))^2 / (1 - tr A / n)^2, A the
/// hat matrix, with the residuals unweighted as scipy computes them:
/// scores at ratios of 100 from 1e-6 of the spacing's natural lambda up to
/// n (one factorization per lambda serving every component), then Brent's
/// method in log lambda between the best score's neighbours. Each score is
/// O(n) (the trace from five bands of the inverse, by Hutchinson and de
/// Hoog's recursion); about 25 of them for one component. `smoothing_lambda`
/// reports the lambdas chosen.
/// @param x strictly increasing and finite, one per point
/// @param y the data, all finite; at least 3 points
/// @param w one weight per point, zero or more and finite; at least 3 positive
/// @param error if not null, receives the error when construction is refused
/// @return the curve, or an empty optional on invalid input
template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] std::optional<HermiteCurve<L, T, Q>> try_smoothing_spline(
    std::span<T const> x, std::span<glm::vec<L, T, Q> const> y, std::span<T const> w,
    CurveError* error = nullptr) {
  return detail::try_smooth(x, y, w, detail::Smoothing<L, T, Q>{}, error);
}

/// @brief The GCV smoothing spline with every weight one.
/// @param x strictly increasing and finite, one per point
/// @param y the data, all finite; at least 3 points
/// @param error if not null, receives the error when construction is refused
/// @return the curve, or an empty optional on invalid input
template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] std::optional<HermiteCurve<L, T, Q>> try_smoothing_spline(
    std::span<T const> x, std::span<glm::vec<L, T, Q> const> y, CurveError* error = nullptr) {
  return detail::try_smooth(x, y, std::span<T const>(), detail::Smoothing<L, T, Q>{}, error);
}

/// @brief `try_smoothing_spline` that throws.
/// @throws InvalidCurveError (a std::invalid_argument) naming the rule, the index and the value
template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] HermiteCurve<L, T, Q> smoothing_spline(std::span<T const> x,
                                                     std::span<glm::vec<L, T, Q> const> y,
                                                     std::span<T const> w, T lambda) {
  return detail::curve_or_raise<HermiteCurve<L, T, Q>>(
      [&](CurveError* e) { return try_smoothing_spline(x, y, w, lambda, e); });
}

/// @brief `try_smoothing_spline` with every weight one, that throws.
/// @throws InvalidCurveError (a std::invalid_argument) naming the rule, the index and the value
template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] HermiteCurve<L, T, Q> smoothing_spline(std::span<T const> x,
                                                     std::span<glm::vec<L, T, Q> const> y,
                                                     T lambda) {
  return detail::curve_or_raise<HermiteCurve<L, T, Q>>(
      [&](CurveError* e) { return try_smoothing_spline(x, y, lambda, e); });
}

/// @brief The GCV smoothing spline, that throws.
/// @throws InvalidCurveError (a std::invalid_argument) naming the rule, the index and the value
template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] HermiteCurve<L, T, Q> smoothing_spline(std::span<T const> x,
                                                     std::span<glm::vec<L, T, Q> const> y,
                                                     std::span<T const> w) {
  return detail::curve_or_raise<HermiteCurve<L, T, Q>>(
      [&](CurveError* e) { return try_smoothing_spline(x, y, w, e); });
}

/// @brief The GCV smoothing spline with every weight one, that throws.
/// @throws InvalidCurveError (a std::invalid_argument) naming the rule, the index and the value
template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] HermiteCurve<L, T, Q> smoothing_spline(std::span<T const> x,
                                                     std::span<glm::vec<L, T, Q> const> y) {
  return detail::curve_or_raise<HermiteCurve<L, T, Q>>(
      [&](CurveError* e) { return try_smoothing_spline(x, y, e); });
}

/// @brief The lambda of each component that `smoothing_spline(x, y, w)` chooses by GCV.
/// @param x strictly increasing and finite, one per point
/// @param y the data, all finite; at least 3 points
/// @param w one weight per point, zero or more and finite (empty: all ones)
/// @throws InvalidCurveError (a std::invalid_argument) naming the rule, the index and the value
template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] glm::vec<L, T, Q> smoothing_lambda(std::span<T const> x,
                                                 std::span<glm::vec<L, T, Q> const> y,
                                                 std::span<T const> w = {}) {
  glm::vec<L, T, Q> chosen(T(0));
  CurveError error;
  if (!detail::try_smooth(x, y, w, detail::Smoothing<L, T, Q>{std::nullopt, &chosen}, &error)) {
    detail::raise(error);
  }
  return chosen;
}

/// @brief `smoothing_spline` from contiguous ranges (`std::vector`, `std::array`, ...).
template <detail::contiguous_points X, detail::contiguous_points R>
[[nodiscard]] auto smoothing_spline(X const& x, R const& y,
                                    typename detail::range_vec_traits<R>::value_type lambda) {
  return smoothing_spline(detail::knots_span<R>(x), detail::points_span(y), lambda);
}

/// @brief The GCV `smoothing_spline` from contiguous ranges.
template <detail::contiguous_points X, detail::contiguous_points R>
[[nodiscard]] auto smoothing_spline(X const& x, R const& y) {
  return smoothing_spline(detail::knots_span<R>(x), detail::points_span(y));
}

/// @brief The weighted `smoothing_spline` from contiguous ranges.
template <detail::contiguous_points X, detail::contiguous_points R, detail::contiguous_points Wr>
[[nodiscard]] auto smoothing_spline(X const& x, R const& y, Wr const& w,
                                    typename detail::range_vec_traits<R>::value_type lambda) {
  return smoothing_spline(detail::knots_span<R>(x), detail::points_span(y),
                          detail::knots_span<R>(w), lambda);
}

/// @brief The weighted GCV `smoothing_spline` from contiguous ranges.
template <detail::contiguous_points X, detail::contiguous_points R, detail::contiguous_points Wr>
[[nodiscard]] auto smoothing_spline(X const& x, R const& y, Wr const& w) {
  return smoothing_spline(detail::knots_span<R>(x), detail::points_span(y),
                          detail::knots_span<R>(w));
}

/// @brief `smoothing_lambda` from contiguous ranges.
template <detail::contiguous_points X, detail::contiguous_points R>
[[nodiscard]] auto smoothing_lambda(X const& x, R const& y) {
  return smoothing_lambda(detail::knots_span<R>(x), detail::points_span(y));
}

/// @brief How `fit` chooses its keys.
template <scalar T>
struct FitOptions {
  /// @brief A path turning by more than this (radians) over about four tolerances
  /// either side of a point is broken there: a key with separate in and out
  /// tangents. Default 60 degrees; pi breaks nowhere.
  T corner_angle = std::numbers::pi_v<T> / T(3);
  /// @brief The most keys the curve may have (at least 2): reached, `fit` stops
  /// adding keys, and the tolerance may not hold.
  std::size_t max_keys = std::numeric_limits<std::size_t>::max();
};

namespace detail {

template <scalar T>
[[nodiscard]] std::optional<CurveError> check_fit(T tolerance, FitOptions<T> const& options) {
  if (!(tolerance > T(0) && tolerance <= std::numeric_limits<T>::max())) {
    return CurveError{ErrorCode::tolerance_not_valid, 0, 0, static_cast<double>(tolerance)};
  }
  if (!(options.corner_angle > T(0) && options.corner_angle <= std::numbers::pi_v<T>)) {
    return CurveError{ErrorCode::fit_option_not_valid, 0, 0,
                      static_cast<double>(options.corner_angle)};
  }
  if (options.max_keys < 2) {
    return CurveError{ErrorCode::fit_option_not_valid, 1, 0, static_cast<double>(options.max_keys)};
  }
  return std::nullopt;
}

// The keys of the pieces (pieces[i] to pieces[i + 1] of the samples, held
// at both ends), fitted within tolerance and assembled into one curve:
// broken tangents where pieces meet.
template <glm::length_t L, scalar T, glm::qualifier Q, scalar W>
[[nodiscard]] std::optional<CurveError> fit_pieces(std::span<W> t,
                                                   std::span<glm::vec<L, W, Q> const> v,
                                                   std::span<std::size_t const> pieces, T tolerance,
                                                   bool reparametrize, std::size_t max_keys,
                                                   PiecewiseHermite<L, T, Q>& out) {
  using vec = glm::vec<L, T, Q>;
  Buffer<T> knots;
  Buffer<vec> points;
  Buffer<vec> in;
  Buffer<vec> outgoing;
  std::size_t const count = pieces.size() - 1;
  for (std::size_t piece = 0; piece < count; ++piece) {
    std::size_t const a = pieces[piece];
    std::size_t const b = pieces[piece + 1];
    KeyFit<L, W, Q> fit(std::span<W const>(t.subspan(a, b - a + 1)), v.subspan(a, b - a + 1));
    std::size_t const used = knots.size();
    std::size_t const budget =
        max_keys > used + (count - piece) ? max_keys - used - (count - piece - 1) : 2;
    // The tolerance in W, a hair inside so that rounding back to T keeps it.
    fit.refine(static_cast<W>(tolerance) *
                   (W(1) - W(64) * static_cast<W>(std::numeric_limits<T>::epsilon())),
               reparametrize, detail::larger<std::size_t>(budget, 2));
    auto const keys = fit.keys();
    for (std::size_t k = 0; k < keys.size(); ++k) {
      vec const m(fit.tangents()[k]);
      if (k == 0 && piece > 0) {
        outgoing.back() = m;  // the corner's key: the left piece's last
        continue;
      }
      knots.push_back(static_cast<T>(t[a + keys[k]]));
      points.push_back(vec(fit.points()[k]));
      in.push_back(m);
      outgoing.push_back(m);
    }
  }
  auto const rule = [&](TangentSlots<L, T, Q> const& slots) -> std::optional<CurveError> {
    detail::copy(outgoing.begin(), outgoing.end(), slots.tangents.begin());
    detail::copy(in.begin(), in.end(), slots.in_tangents.begin());
    return std::nullopt;
  };
  std::span<vec const> const keys(points.data(), points.size());
  return build_piecewise(
      keys, false, true,
      given_knots(std::span<T const>(knots.data(), knots.size()), keys.size(), false), rule, out);
}

}  // namespace detail

/// @brief A curve over time through a subset of the sample times, within tolerance
/// of every sample: |f(times[i]) - values[i]| <= tolerance (Euclidean), the key
/// reduction of a baked or captured animation channel.
///
/// The first and last samples are keys and held exactly. Between them keys are
/// added where the fit is worst, and the keys' values and tangents are a least-
/// squares fit to all the samples (a C1 `HermiteCurve`, so keys need not sit on
/// noisy samples), until every sample is within tolerance or `options.max_keys`
/// is reached. O(samples x rounds), the rounds about log2 of the keys.
/// @param times strictly increasing and finite, one per value (at least 2)
/// @param values the samples, all finite
/// @param tolerance positive and finite
/// @param options the most keys (`corner_angle` is for paths, unused here)
/// @param error if not null, receives the error when the fit is refused
/// @return the curve, or an empty optional on invalid input
template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] std::optional<HermiteCurve<L, T, Q>> try_fit(
    std::span<T const> times, std::span<glm::vec<L, T, Q> const> values, T tolerance,
    FitOptions<T> const& options = {}, CurveError* error = nullptr) {
  using W = std::conditional_t<std::is_same_v<T, float>, double, T>;
  return detail::curve_by_rule<L, T, Q>(
      "crspline::fit", error,
      [&](detail::PiecewiseHermite<L, T, Q>& out) -> std::optional<CurveError> {
        if (auto e = detail::check_points(values, false)) {
          return e;
        }
        if (auto e = detail::check_knots(times, values.size(), false)) {
          return e;
        }
        if (auto e = detail::check_fit(tolerance, options)) {
          return e;
        }
        std::size_t const n = values.size();
        detail::Buffer<W> t(n);
        detail::Buffer<glm::vec<L, W, Q>> v(n);
        for (std::size_t i = 0; i < n; ++i) {
          t[i] = static_cast<W>(times[i]);
          v[i] = glm::vec<L, W, Q>(values[i]);
        }
        std::array<std::size_t, 2> const whole{0, n - 1};
        return detail::fit_pieces<L, T, Q, W>(t, v, whole, tolerance, false, options.max_keys, out);
      });
}

/// @brief A curve through few keys with every point within tolerance of it by true
/// (Euclidean, nearest-point) distance: the simplification of a digitized stroke,
/// a GPS track or an outline.
///
/// The curve starts at the first point and ends at the last. Its knots are the
/// points' cumulative chord lengths at the keys. Where the path turns by more
/// than `options.corner_angle` (over about four tolerances either side) it is
/// split, and the pieces meet at a key with broken tangents; elsewhere the
/// curve is C1. Within a piece, keys are added where the fit is worst; the
/// keys' positions and tangents are a least-squares fit to all the points, each
/// point at its nearest parameter on the curve (found again after each fit,
/// Schneider's reparametrization), until every point is within tolerance of
/// its parameter's point, which bounds its distance to the curve. Consecutive
/// repeated points count once.
/// @param points at least 2, all finite
/// @param tolerance positive and finite, in the points' units
/// @param options the corner angle and the most keys
/// @param error if not null, receives the error when the fit is refused
/// @return the curve, or an empty optional on invalid input
template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] std::optional<HermiteCurve<L, T, Q>> try_fit(
    std::span<glm::vec<L, T, Q> const> points, T tolerance, FitOptions<T> const& options = {},
    CurveError* error = nullptr) {
  using W = std::conditional_t<std::is_same_v<T, float>, double, T>;
  using V = glm::vec<L, W, Q>;
  return detail::curve_by_rule<L, T, Q>(
      "crspline::fit", error,
      [&](detail::PiecewiseHermite<L, T, Q>& out) -> std::optional<CurveError> {
        if (auto e = detail::check_points(points, false)) {
          return e;
        }
        if (auto e = detail::check_fit(tolerance, options)) {
          return e;
        }
        detail::Buffer<V> v;
        v.reserve(points.size());
        for (auto const& p : points) {
          if (v.empty() || V(p) != v.back()) {
            v.push_back(V(p));
          }
        }
        if (v.size() < 2) {
          return CurveError{ErrorCode::path_too_short, 0, 0, 0};
        }
        std::size_t const n = v.size();
        // Parameters: the chord length between anchors a tolerance or more
        // apart, and by index between them (the chord length of every
        // noisy step would count the noise: a path 7x too long).
        detail::Buffer<W> t(n);
        W const spacing = static_cast<W>(tolerance);
        t[0] = W(0);
        for (std::size_t anchor = 0; anchor + 1 < n;) {
          std::size_t next = anchor + 1;
          while (next + 1 < n && glm::length(v[next] - v[anchor]) < spacing) {
            ++next;
          }
          W const step = glm::length(v[next] - v[anchor]);
          for (std::size_t i = anchor + 1; i <= next; ++i) {
            t[i] = t[anchor] + step * static_cast<W>(i - anchor) / static_cast<W>(next - anchor);
          }
          anchor = next;
        }
        // Corners: the turn between the chords to the points `reach` or more
        // away in parameter (which does not count the noise) on either side;
        // of a run of points over the angle, the sharpest. Both ends of the
        // window only move forward: O(n).
        W const reach = W(4) * static_cast<W>(tolerance);
        W const limit = std::cos(static_cast<W>(options.corner_angle));
        detail::Buffer<std::size_t> pieces{0};
        W run_best = W(2);
        std::size_t run_at = 0;
        // Noise can split one turn into runs: of corners closer than
        // `reach`, the sharper.
        W last_cosine = W(2);
        auto const add_corner = [&](std::size_t at, W cosine) {
          if (pieces.size() > 1 && t[at] - t[pieces.back()] < reach) {
            if (cosine < last_cosine) {
              pieces.back() = at;
              last_cosine = cosine;
            }
            return;
          }
          pieces.push_back(at);
          last_cosine = cosine;
        };
        std::size_t a = 0;
        std::size_t b = 0;
        for (std::size_t i = 1; i + 1 < n; ++i) {
          while (a + 1 < i && t[i] - t[a + 1] >= reach) {
            ++a;
          }
          b = detail::larger(b, i);
          while (b + 1 < n && t[b] - t[i] < reach) {
            ++b;
          }
          V const back = v[i] - v[a];
          V const ahead = v[b] - v[i];
          // Near the ends the chords are too short to see past the noise: no corner.
          W const lengths = glm::length(back) * glm::length(ahead);
          W const cosine = glm::length(back) >= reach / W(2) && glm::length(ahead) >= reach / W(2)
                               ? glm::dot(back, ahead) / lengths
                               : W(1);
          if (cosine < limit) {
            if (cosine < run_best) {
              run_best = cosine;
              run_at = i;
            }
          } else if (run_best < W(2)) {
            add_corner(run_at, run_best);
            run_best = W(2);
          }
        }
        if (run_best < W(2)) {
          add_corner(run_at, run_best);
        }
        pieces.push_back(n - 1);
        return detail::fit_pieces<L, T, Q, W>(t, v, pieces, tolerance, true, options.max_keys, out);
      });
}

/// @brief `try_fit` of a channel over time, that throws.
/// @throws InvalidCurveError (a std::invalid_argument) naming the rule, the index and the value
template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] HermiteCurve<L, T, Q> fit(std::span<T const> times,
                                        std::span<glm::vec<L, T, Q> const> values, T tolerance,
                                        FitOptions<T> const& options = {}) {
  return detail::curve_or_raise<HermiteCurve<L, T, Q>>(
      [&](CurveError* e) { return try_fit(times, values, tolerance, options, e); });
}

/// @brief `try_fit` of a path, that throws.
/// @throws InvalidCurveError (a std::invalid_argument) naming the rule, the index and the value
template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] HermiteCurve<L, T, Q> fit(std::span<glm::vec<L, T, Q> const> points, T tolerance,
                                        FitOptions<T> const& options = {}) {
  return detail::curve_or_raise<HermiteCurve<L, T, Q>>(
      [&](CurveError* e) { return try_fit(points, tolerance, options, e); });
}

/// @brief `fit` of a path from a contiguous range (`std::vector`, `std::array`, ...).
template <detail::contiguous_points R>
[[nodiscard]] auto fit(
    R const& points, typename detail::range_vec_traits<R>::value_type tolerance,
    FitOptions<typename detail::range_vec_traits<R>::value_type> const& options = {}) {
  return fit(detail::points_span(points), tolerance, options);
}

/// @brief `fit` of a channel from contiguous ranges.
template <detail::contiguous_points K, detail::contiguous_points R>
[[nodiscard]] auto fit(
    K const& times, R const& values, typename detail::range_vec_traits<R>::value_type tolerance,
    FitOptions<typename detail::range_vec_traits<R>::value_type> const& options = {}) {
  return fit(detail::knots_span<R>(times), detail::points_span(values), tolerance, options);
}

CRSPLINE_NAMESPACE_END
