/// @file
/// @brief `crspline::TimedPath`: the fastest motion along a measured curve under speed,
/// tangential acceleration and lateral acceleration limits, with exact queries at any time.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "concepts.hpp"
#include "config.hpp"
#include "detail/algorithm.hpp"
#include "error.hpp"
#include "frames.hpp"
#include "measured.hpp"

CRSPLINE_NAMESPACE_BEGIN

/// @brief The limits of a motion along a path, in the curve's length unit and seconds.
///
/// An aggregate, members in this order: `MotionLimits<double>{.speed = 2,
/// .acceleration = 1, .deceleration = 1.5, .lateral_acceleration = 0.8}`.
/// @tparam T floating-point scalar type
template <scalar T>
struct MotionLimits {
  /// @brief The largest speed: positive and finite.
  T speed = std::numeric_limits<T>::quiet_NaN();
  /// @brief The largest tangential acceleration: positive and finite.
  T acceleration = std::numeric_limits<T>::quiet_NaN();
  /// @brief The largest tangential deceleration (a magnitude): positive and finite.
  T deceleration = std::numeric_limits<T>::quiet_NaN();
  /// @brief The largest lateral (centripetal) acceleration v^2 kappa: positive,
  /// infinity for none (the default).
  T lateral_acceleration = std::numeric_limits<T>::infinity();
  /// @brief The largest tangential jerk: positive, infinity for none (the
  /// default). Finite jerk limits are not built yet and are refused.
  T jerk = std::numeric_limits<T>::infinity();
};

/// @brief The speeds at the ends of a motion, or a lap.
/// @tparam T floating-point scalar type
template <scalar T>
struct Boundary {
  /// @brief The speed at the start of an open path: zero or more.
  T start_speed = T(0);
  /// @brief The speed at the end of an open path: zero or more.
  T end_speed = T(0);
  /// @brief On a closed curve: the fastest lap that starts at the speed it
  /// ends with (the boundary speeds are then not used). An open curve with
  /// periodic set is refused (`periodic_on_open_path`).
  bool periodic = false;
};

/// @brief Where a timed motion is at one time.
/// @tparam V the curve's GLM vector type
template <typename V>
struct MotionState {
  /// @brief The scalar type.
  using T = typename V::value_type;
  T time = T(0);            ///< seconds from the start
  T distance = T(0);        ///< arc length travelled, s
  T speed = T(0);           ///< ds/dt
  T acceleration = T(0);    ///< d^2 s / dt^2, the tangential acceleration
  T parameter = T(0);       ///< the curve parameter at s
  V position{};             ///< the curve at that parameter
  V velocity{};             ///< speed times the unit tangent
  V acceleration_vector{};  ///< tangential part plus the normal part v^2 kappa N
};

/// @brief The time-optimal motion along arc length s of a `Measured` curve:
/// as fast as the limits allow, from the start speed to the end speed (or a
/// periodic lap on a closed curve).
///
/// Speed <= limits.speed, tangential acceleration in [-deceleration,
/// acceleration] and v^2 kappa(s) <= lateral_acceleration hold at every time.
/// The curvature envelope is taken on a grid of arc-length intervals, each
/// refined until the curvature sampled in it varies by less than 1%, and the
/// speed cap of an interval is set by its largest sampled curvature. Within
/// it, the profile is the fastest one for those caps: a forward pass under
/// the acceleration limit and a backward pass under the deceleration limit
/// over the intervals, then, in each interval, at most an accelerating, a
/// cruising and a braking piece. Each piece has constant acceleration, so
/// every query is exact for the profile: s(t) = s0 + v0 tau + a tau^2 / 2.
///
/// Queries are `noexcept` and allocation-free; a time outside [0, duration()]
/// is clamped; NaN gives NaN.
/// @tparam Curve the curve type a `Measured<Curve>` wraps
template <typename Curve>
class TimedPath {
 public:
  /// @brief The measured curve the motion follows.
  using measured_type = Measured<Curve>;
  /// @brief The curve's GLM vector type.
  using vec_type = typename Curve::vec_type;
  /// @brief The scalar type.
  using value_type = typename Curve::value_type;
  /// @brief The scalar type, short.
  using T = value_type;
  /// @brief What `state` returns.
  using state_type = MotionState<vec_type>;

  /// @brief The fastest motion along `measured` under `limits` (copied in).
  /// @throws InvalidCurveError naming the field and the value
  TimedPath(measured_type const& measured, MotionLimits<T> const& limits,
            Boundary<T> const& boundary = {})
      : measured_(measured) {
    if (auto e = build(limits, boundary)) {
      detail::raise(*e);
    }
  }

  /// @brief The same, moving the measured curve in.
  TimedPath(measured_type&& measured, MotionLimits<T> const& limits,
            Boundary<T> const& boundary = {})
      : measured_(std::move(measured)) {
    if (auto e = build(limits, boundary)) {
      detail::raise(*e);
    }
  }

  /// @brief Non-throwing construction.
  /// @param measured the curve, copied
  /// @param limits the limits
  /// @param boundary the end speeds, or a periodic lap
  /// @param error if not null, receives the error when construction is refused
  /// @return the motion, or an empty optional on invalid input
  [[nodiscard]] static std::optional<TimedPath> try_create(measured_type const& measured,
                                                           MotionLimits<T> const& limits,
                                                           Boundary<T> const& boundary = {},
                                                           CurveError* error = nullptr) {
    TimedPath p(measured);
    if (auto e = p.build(limits, boundary)) {
      if (error != nullptr) {
        *error = *e;
      }
      return std::nullopt;
    }
    return p;
  }

  /// @brief The measured curve.
  [[nodiscard]] measured_type const& measured() const noexcept { return measured_; }
  /// @brief How long the motion takes, in seconds.
  [[nodiscard]] T duration() const noexcept {
    return pieces_.empty() ? quiet_nan() : pieces_.back().t1;
  }
  /// @brief The path's length.
  [[nodiscard]] T length() const noexcept { return measured_.length(); }
  /// @brief How many pieces of constant acceleration the profile has.
  [[nodiscard]] std::size_t piece_count() const noexcept { return pieces_.size(); }

  /// @brief The arc length travelled at time t.
  [[nodiscard]] T distance_at(T t) const noexcept {
    if (pieces_.empty() || std::isnan(t)) {
      return quiet_nan();
    }
    Piece const& p = piece_at_time(t);
    return p.distance(detail::clamp(t, p.t0, p.t1) - p.t0);
  }

  /// @brief The time at which arc length s is reached (s clamped to [0, length()]).
  [[nodiscard]] T time_at_distance(T s) const noexcept {
    if (pieces_.empty() || std::isnan(s)) {
      return quiet_nan();
    }
    Piece const& p = piece_at_distance(s);
    T const d = detail::clamp(s, p.s0, p.s1) - p.s0;
    // d = v0 tau + a tau^2 / 2, solved without cancellation.
    T const v = p.speed_after(d);
    T const sum = p.v0 + v;
    return sum > T(0) ? p.t0 + T(2) * d / sum : p.t0;
  }

  /// @brief The speed at arc length s (s clamped to [0, length()]).
  [[nodiscard]] T speed_at_distance(T s) const noexcept {
    if (pieces_.empty() || std::isnan(s)) {
      return quiet_nan();
    }
    Piece const& p = piece_at_distance(s);
    return p.speed_after(detail::clamp(s, p.s0, p.s1) - p.s0);
  }

  /// @brief Everything about the motion at time t (clamped to [0, duration()]).
  [[nodiscard]] state_type state(T t) const noexcept {
    state_type out;
    if (pieces_.empty() || std::isnan(t)) {
      T const nan = quiet_nan();
      out = {nan, nan, nan, nan, nan, vec_type(nan), vec_type(nan), vec_type(nan)};
      return out;
    }
    Piece const& p = piece_at_time(t);
    T const tau = detail::clamp(t, p.t0, p.t1) - p.t0;
    out.time = p.t0 + tau;
    out.distance = p.distance(tau);
    out.speed = detail::larger(p.v0 + p.a * tau, T(0));
    out.acceleration = p.a;
    out.parameter = measured_.parameter_at_length(out.distance);
    out.position = measured_.position(out.parameter);
    vec_type const tangent = unit_tangent(measured_, out.parameter);
    out.velocity = out.speed * tangent;
    out.acceleration_vector =
        p.a * tangent + (out.speed * out.speed) * curvature_vector(measured_, out.parameter);
    return out;
  }

  /// @brief Writes out.size() positions at times evenly spaced over [0,
  /// duration()], both ends included (one value: the start).
  void sample(std::span<vec_type> out) const noexcept {
    std::size_t const n = out.size();
    for (std::size_t i = 0; i < n; ++i) {
      out[i] = measured_.position(measured_.parameter_at_length(distance_at(time_of(i, n))));
    }
  }

  /// @brief Writes out.size() states at times evenly spaced over [0, duration()].
  void sample_states(std::span<state_type> out) const noexcept {
    std::size_t const n = out.size();
    for (std::size_t i = 0; i < n; ++i) {
      out[i] = state(time_of(i, n));
    }
  }

 private:
  // A piece of constant acceleration a from (t0, s0, v0) to (t1, s1).
  struct Piece {
    T t0, t1, s0, s1, v0, a;
    [[nodiscard]] T distance(T tau) const noexcept {
      return detail::smaller(s0 + tau * (v0 + T(0.5) * a * tau), s1);
    }
    [[nodiscard]] T speed_after(T d) const noexcept {
      return std::sqrt(detail::larger(v0 * v0 + T(2) * a * d, T(0)));
    }
  };

  explicit TimedPath(measured_type const& measured) : measured_(measured) {}

  static constexpr T quiet_nan() noexcept { return std::numeric_limits<T>::quiet_NaN(); }

  [[nodiscard]] T time_of(std::size_t i, std::size_t n) const noexcept {
    if (n < 2) {
      return T(0);
    }
    return i + 1 == n ? duration() : duration() * (T(i) / T(n - 1));
  }

  [[nodiscard]] Piece const& piece_at_time(T t) const noexcept {
    auto const it = detail::partition_point(pieces_.begin(), pieces_.end(),
                                            [t](Piece const& p) { return !(t < p.t1); });
    return it == pieces_.end() ? pieces_.back() : *it;
  }
  [[nodiscard]] Piece const& piece_at_distance(T s) const noexcept {
    auto const it = detail::partition_point(pieces_.begin(), pieces_.end(),
                                            [s](Piece const& p) { return !(s < p.s1); });
    return it == pieces_.end() ? pieces_.back() : *it;
  }

  [[nodiscard]] static std::optional<CurveError> refuse(CurveError e) {
    e.source = "crspline::TimedPath";
    return e;
  }

  [[nodiscard]] static std::optional<CurveError> check_limits(MotionLimits<T> const& l,
                                                              Boundary<T> const& b) {
    T const required[3] = {l.speed, l.acceleration, l.deceleration};
    for (std::size_t k = 0; k < 3; ++k) {
      if (!(required[k] > T(0)) || !std::isfinite(required[k])) {
        return refuse({ErrorCode::limit_not_valid, k, 0, static_cast<double>(required[k])});
      }
    }
    T const optional[2] = {l.lateral_acceleration, l.jerk};
    for (std::size_t k = 0; k < 2; ++k) {
      if (!(optional[k] > T(0))) {
        return refuse({ErrorCode::limit_not_valid, 3 + k, 0, static_cast<double>(optional[k])});
      }
    }
    if (std::isfinite(l.jerk)) {
      return refuse({ErrorCode::jerk_limit_not_supported, 4, 0, static_cast<double>(l.jerk)});
    }
    T const ends[2] = {b.start_speed, b.end_speed};
    for (std::size_t k = 0; k < 2; ++k) {
      if (!(ends[k] >= T(0)) || !std::isfinite(ends[k])) {
        return refuse({ErrorCode::boundary_speed_not_valid, k, 0, static_cast<double>(ends[k])});
      }
    }
    return std::nullopt;
  }

  // The grid: arc-length intervals, on each a speed cap whose square is
  // linear in s and nowhere above g(s) = min(speed^2, lateral / kappa(s)):
  // the chord of g between the interval's ends, lowered by the most it rises
  // above g at five samples (g itself taken 1e-4 below the lateral limit,
  // for what lies between them).
  // Following such a cap is a piece of constant acceleration, so the
  // profile stays exact. Each segment starts as 16 equal parameter pieces; a
  // piece whose chord rises above g, or sags below it, by more than 1e-2 of
  // g is halved, down to 1/64 of the start. The samples' distances, the
  // piece's length among them, come from Simpson's rule on the speeds there.
  struct Interval {
    T s0, s1;  // where it starts and ends
    T c0, c1;  // the cap squared at both ends
  };

  void make_grid(std::vector<Interval>& grid, MotionLimits<T> const& limits) const {
    std::span<T const> const knots = measured_.knots();
    T const top = limits.speed * limits.speed;
    auto const cap = [&](std::array<vec_type, 4> const& d) {
      T const kappa = detail::robust_length(detail::curvature_vector(d[1], d[2]));
      // 1e-4 below the lateral limit, for what lies between the samples.
      return kappa > T(0) ? detail::smaller(top, limits.lateral_acceleration * T(0.9999) / kappa)
                          : top;
    };
    std::vector<std::pair<T, T>> todo;
    T at = T(0);
    for (std::size_t j = 0; j + 1 < knots.size(); ++j) {
      constexpr int start = 16;
      T const h = (knots[j + 1] - knots[j]) / T(start);
      for (int k = 0; k < start; ++k) {
        todo.emplace_back(knots[j] + static_cast<T>(k) * h,
                          k + 1 == start ? knots[j + 1] : knots[j] + static_cast<T>(k + 1) * h);
        while (!todo.empty()) {
          auto const [x0, x1] = todo.back();
          todo.pop_back();
          std::array<T, 5> g{};
          std::array<T, 5> v{};
          for (std::size_t q = 0; q < 5; ++q) {
            // The last sample just inside: at a knot the curvature jumps,
            // and the piece's own segment is the one before the knot.
            T const x =
                q == 4 ? std::nextafter(x1, x0) : x0 + (x1 - x0) * (static_cast<T>(q) / T(4));
            std::array<vec_type, 4> const d = detail::jet(measured_, x);
            g[q] = cap(d);
            v[q] = detail::robust_length(d[1]);
          }
          // Distances at the samples: Simpson on each half, the quarters by
          // the trapezoid corrected to the halves.
          std::array<T, 5> r{};
          T const half0 = (v[0] + T(4) * v[1] + v[2]) / T(6);
          T const half1 = (v[2] + T(4) * v[3] + v[4]) / T(6);
          r[1] = half0 * (v[0] + v[1]) / (v[0] + T(2) * v[1] + v[2]);
          r[2] = half0;
          r[3] = half0 + half1 * (v[2] + v[3]) / (v[2] + T(2) * v[3] + v[4]);
          r[4] = half0 + half1;
          T lowest = g[0];
          T rise = T(0);  // how far the chord rises above g (the cap must not)
          T sag = T(0);   // how far it sags below g (time lost)
          for (std::size_t q = 1; q < 4; ++q) {
            T const f = r[4] > T(0) ? r[q] / r[4] : static_cast<T>(q) / T(4);
            T const chord = g[0] + (g[4] - g[0]) * (std::isfinite(f) ? f : T(0));
            rise = detail::larger(rise, chord - g[q]);
            sag = detail::larger(sag, g[q] - chord);
            lowest = detail::smaller(lowest, g[q]);
          }
          lowest = detail::smaller(lowest, g[4]);
          if (detail::larger(rise, sag) > T(1e-2) * lowest && (x1 - x0) > h / T(64)) {
            T const mid = x0 + (x1 - x0) / T(2);
            todo.emplace_back(mid, x1);  // the later half after the earlier one
            todo.emplace_back(x0, mid);
            continue;
          }
          T const lower = rise;
          // The length by Simpson's rule on the two halves (the speeds are
          // smooth on a piece this small: within 1e-2 of a chord).
          T const length = r[4] * (x1 - x0) / T(2);
          grid.push_back({at, at + length, detail::larger(g[0] - lower, T(0)),
                          detail::larger(g[4] - lower, T(0))});
          at += length;
        }
      }
    }
    // The grid's sum and the curve's length differ in the last digits: the
    // last interval ends at the curve's length, so that the motion ends there.
    if (!grid.empty()) {
      grid.back().s1 = measured_.length();
    }
  }

  [[nodiscard]] std::optional<CurveError> build(MotionLimits<T> const& limits,
                                                Boundary<T> const& boundary) {
    if (auto e = check_limits(limits, boundary)) {
      return e;
    }
    T const total = measured_.length();
    if (!(total > T(0))) {
      return refuse({ErrorCode::path_too_short, 0, 0, static_cast<double>(total)});
    }
    if (boundary.periodic && !measured_.closed()) {
      return refuse({ErrorCode::periodic_on_open_path, 0, 0, 0});
    }
    bool const periodic = boundary.periodic;
    std::vector<Interval> grid;
    make_grid(grid, limits);
    if (grid.empty()) {
      return refuse({ErrorCode::path_too_short, 0, 0, static_cast<double>(total)});
    }
    std::size_t const m = grid.size();
    // Node speeds squared: at most the caps on both sides (node m is node 0 on a lap).
    std::vector<T> w(m + 1);
    for (std::size_t j = 0; j <= m; ++j) {
      T const before = j > 0 ? grid[j - 1].c1 : (periodic ? grid[m - 1].c1 : grid[0].c0);
      T const after = j < m ? grid[j].c0 : (periodic ? grid[0].c0 : grid[m - 1].c1);
      w[j] = detail::smaller(before, after);
    }
    auto const ds = [&](std::size_t j) { return grid[j].s1 - grid[j].s0; };
    T const a2 = T(2) * limits.acceleration;
    T const d2 = T(2) * limits.deceleration;
    if (periodic) {
      // The node of the smallest cap moves at its cap in the periodic
      // optimum (nothing can force it lower): both passes start there and
      // go once round, node m being node 0.
      std::size_t first = 0;
      for (std::size_t k = 1; k + 1 < w.size(); ++k) {
        first = w[k] < w[first] ? k : first;
      }
      for (std::size_t step = 0; step < m; ++step) {
        std::size_t const k = (first + step) % m;
        std::size_t const next = (k + 1) % m;
        w[next] = detail::smaller(w[next], w[k] + a2 * ds(k));
      }
      for (std::size_t step = 0; step < m; ++step) {
        std::size_t const k = (first + 2 * m - 1 - step) % m;
        w[k] = detail::smaller(w[k], w[(k + 1) % m] + d2 * ds(k));
      }
      w[m] = w[0];
    } else {
      T const start = boundary.start_speed * boundary.start_speed;
      T const end = boundary.end_speed * boundary.end_speed;
      if (start > w[0] * (T(1) + T(1e-12))) {
        return refuse(too_fast(0, boundary.start_speed, w[0], limits));
      }
      if (end > w[m] * (T(1) + T(1e-12))) {
        return refuse(too_fast(1, boundary.end_speed, w[m], limits));
      }
      w[0] = start;
      w[m] = end;
      for (std::size_t j = 0; j < m; ++j) {
        w[j + 1] = detail::smaller(w[j + 1], w[j] + a2 * ds(j));
      }
      for (std::size_t j = m; j-- > 0;) {
        w[j] = detail::smaller(w[j], w[j + 1] + d2 * ds(j));
      }
      for (std::size_t k = 0; k < 2; ++k) {
        T const want = k == 0 ? start : end;
        T const got = k == 0 ? w[0] : w[m];
        if (got < want * (T(1) - T(1e-9))) {
          CurveError e{ErrorCode::boundary_speed_too_high, k, 2,
                       static_cast<double>(k == 0 ? boundary.start_speed : boundary.end_speed)};
          e.upper = static_cast<double>(std::sqrt(got));
          return refuse(e);
        }
      }
    }
    // Each interval: the lowest of three lines in v^2 against s, the
    // acceleration line from w[j], the braking line to w[j + 1] and the cap:
    // at most three pieces, each of constant acceleration (half the slope).
    std::vector<Piece> pieces;
    T t = T(0);
    auto const add = [&](T s0, T s1, T v0sq, T v1sq) {
      if (!(s1 > s0)) {
        return;
      }
      T const v0 = std::sqrt(detail::larger(v0sq, T(0)));
      T const v1 = std::sqrt(detail::larger(v1sq, T(0)));
      T const dt = T(2) * (s1 - s0) / (v0 + v1);
      T const a = (v1 - v0) / dt;
      if (!pieces.empty() && pieces.back().a == a && pieces.back().s1 == s0) {
        pieces.back().t1 = t + dt;  // the same acceleration goes on
        pieces.back().s1 = s1;
      } else {
        pieces.push_back({t, t + dt, s0, s1, v0, a});
      }
      t += dt;
    };
    for (std::size_t j = 0; j < m; ++j) {
      Interval const& in = grid[j];
      T const length = in.s1 - in.s0;
      // Lines value(u) = start + slope u, u the distance from in.s0.
      std::array<std::pair<T, T>, 3> const lines{
          std::pair{w[j], a2}, std::pair{w[j + 1] + d2 * length, -d2},
          std::pair{in.c0, length > T(0) ? (in.c1 - in.c0) / length : T(0)}};
      auto const value = [&](std::size_t l, T u) { return lines[l].first + lines[l].second * u; };
      std::array<T, 5> cut{T(0), length, length, length, length};
      std::size_t cuts = 1;
      for (std::size_t p = 0; p < 3; ++p) {
        for (std::size_t q = p + 1; q < 3; ++q) {
          T const dslope = lines[p].second - lines[q].second;
          if (dslope != T(0)) {
            T const u = (lines[q].first - lines[p].first) / dslope;
            if (u > T(0) && u < length) {
              cut[cuts++] = u;
            }
          }
        }
      }
      cut[cuts++] = length;
      for (std::size_t c = 1; c < cuts; ++c) {  // at most five: by insertion
        for (std::size_t b = c; b > 0 && cut[b] < cut[b - 1]; --b) {
          std::swap(cut[b], cut[b - 1]);
        }
      }
      for (std::size_t c = 0; c + 1 < cuts; ++c) {
        T const u0 = cut[c];
        T const u1 = cut[c + 1];
        if (!(u1 > u0)) {
          continue;
        }
        T const mid = (u0 + u1) / T(2);
        std::size_t best = 0;
        for (std::size_t l = 1; l < 3; ++l) {
          if (value(l, mid) < value(best, mid)) {
            best = l;
          }
        }
        add(in.s0 + u0, c + 2 == cuts ? in.s1 : in.s0 + u1, value(best, u0),
            c + 2 == cuts ? w[j + 1] : value(best, u1));
      }
    }
    if (pieces.empty() || !std::isfinite(t)) {
      return refuse({ErrorCode::path_too_short, 0, 0, static_cast<double>(total)});
    }
    pieces_ = std::move(pieces);
    return std::nullopt;
  }

  // The boundary speed above the cap at its end: which limit sets the cap.
  [[nodiscard]] static CurveError too_fast(std::size_t end, T speed, T cap_squared,
                                           MotionLimits<T> const& limits) noexcept {
    bool const by_speed = cap_squared >= limits.speed * limits.speed * (T(1) - T(1e-12));
    CurveError e{ErrorCode::boundary_speed_too_high, end, by_speed ? 0u : 1u,
                 static_cast<double>(speed)};
    e.upper = static_cast<double>(std::sqrt(cap_squared));
    return e;
  }

  measured_type measured_;
  std::vector<Piece> pieces_;
};

/// @brief Deduces the curve type from the `Measured` curve.
template <typename Curve>
TimedPath(Measured<Curve> const&, MotionLimits<typename Curve::value_type> const&)
    -> TimedPath<Curve>;
/// @brief Deduces the curve type from the `Measured` curve and the boundary.
template <typename Curve>
TimedPath(Measured<Curve> const&, MotionLimits<typename Curve::value_type> const&,
          Boundary<typename Curve::value_type> const&) -> TimedPath<Curve>;

CRSPLINE_NAMESPACE_END
