/// @file
/// @brief `crspline::TimedPath`: the fastest motion along a measured curve under speed,
/// tangential acceleration and lateral acceleration limits, with exact queries at any time.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include <glm/geometric.hpp>

#include "concepts.hpp"
#include "config.hpp"
#include "detail/algorithm.hpp"
#include "detail/jerk_smoothing.hpp"
#include "detail/motion_profile.hpp"
#include "detail/speed_envelope.hpp"
#include "error.hpp"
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
  /// @brief The largest tangential jerk d a_t / dt: positive, infinity for
  /// none (the default). With a finite jerk the acceleration is continuous.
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
/// The curvature envelope is taken on arc-length intervals, each refined
/// until the cap sampled in it is within 2% of a chord, and the speed cap of
/// an interval is that chord lowered to its samples. Within it, the profile is
/// the fastest one for those caps: a forward pass under the acceleration limit
/// and a backward pass under the deceleration limit over the intervals, then,
/// in each interval, at most an accelerating, a cruising and a braking piece.
/// Each piece has constant acceleration, so every query is exact for the
/// profile: s(t) = s0 + v0 tau + a tau^2 / 2.
///
/// With a finite `limits.jerk` the motion is that profile's moving average
/// over (acceleration + deceleration) / jerk seconds, with the caps lowered
/// where the average would run above them: |d a / d t| <= jerk, the
/// acceleration is continuous (zero at open ends), every other limit still
/// holds, and each piece has constant jerk (s cubic in time).
///
/// Queries are `noexcept` and allocation-free; a time outside [0, duration()]
/// is clamped; NaN gives NaN. The parameter at a distance comes from the
/// interval's own map (a quintic guess and a Newton step on the exact length),
/// not from `Measured::parameter_at_length`, and agrees with it to rounding.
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
  /// @brief How many pieces (of constant acceleration, or of constant jerk
  /// under a jerk limit) the profile has.
  [[nodiscard]] std::size_t piece_count() const noexcept { return pieces_.size(); }

  /// @brief The arc length travelled at time t.
  [[nodiscard]] T distance_at(T t) const noexcept {
    if (pieces_.empty() || std::isnan(t)) {
      return quiet_nan();
    }
    Piece const& p = pieces_[piece_index_at_time(t)];
    return p.distance(detail::clamp(t, p.t0, p.t1) - p.t0);
  }

  /// @brief The time at which arc length s is reached (s clamped to [0, length()]).
  [[nodiscard]] T time_at_distance(T s) const noexcept {
    if (pieces_.empty() || std::isnan(s)) {
      return quiet_nan();
    }
    Piece const& p = piece_at_distance(s);
    return p.t0 + p.time_after(detail::clamp(s, p.s0, p.s1) - p.s0);
  }

  /// @brief The speed at arc length s (s clamped to [0, length()]).
  [[nodiscard]] T speed_at_distance(T s) const noexcept {
    if (pieces_.empty() || std::isnan(s)) {
      return quiet_nan();
    }
    Piece const& p = piece_at_distance(s);
    return p.speed(p.time_after(detail::clamp(s, p.s0, p.s1) - p.s0));
  }

  /// @brief Everything about the motion at time t (clamped to [0, duration()]).
  [[nodiscard]] state_type state(T t) const noexcept {
    if (pieces_.empty() || std::isnan(t)) {
      T const nan = quiet_nan();
      return {nan, nan, nan, nan, nan, vec_type(nan), vec_type(nan), vec_type(nan)};
    }
    // The records the answer most likely has, asked for while the keys are
    // searched: the bucket's first piece and the interval its start lies in.
    std::size_t const guess = time_index_.first_candidate(t);
    detail::prefetch(&pieces_[guess]);
    detail::prefetch(&maps_[piece_interval_[guess]]);
    PathPoint const at = point_at(t);
    return state_at(*at.piece, at.tau, at.s, at.interval);
  }

  /// @brief Writes out.size() positions at times evenly spaced over [0,
  /// duration()], both ends included (one value: the start).
  void sample(std::span<vec_type> out) const noexcept {
    if (pieces_.empty()) {  // moved from
      for (vec_type& p : out) {
        p = vec_type(quiet_nan());
      }
      return;
    }
    // A block of frames at a time, in three stages a block apart: the
    // frames' pieces (their records asked for), then their distances and
    // intervals (the intervals asked for), then the parameters side by side
    // and the positions. Each stage's reads were asked for a block before.
    FrameTimes const times(*this, out.size());
    std::array<Frames, 3> ring;
    std::size_t const count = out.size();
    look(ring[0], times, 0, count);
    look(ring[1], times, Frames::size, count);
    place(ring[0]);
    for (std::size_t j = 0; j * Frames::size < count; ++j) {
      look(ring[(j + 2) % 3], times, (j + 2) * Frames::size, count);
      place(ring[(j + 1) % 3]);
      solve(ring[j % 3], out.subspan(j * Frames::size));
    }
  }

  /// @brief Writes out.size() states at times evenly spaced over [0, duration()].
  void sample_states(std::span<state_type> out) const noexcept {
    if (pieces_.empty()) {  // moved from
      for (state_type& p : out) {
        p = state(quiet_nan());
      }
      return;
    }
    FrameTimes const times(*this, out.size());
    for (std::size_t i = 0; i < out.size(); ++i) {
      PathPoint const at = point_at(times(i));
      out[i] = state_at(*at.piece, at.tau, at.s, at.interval);
    }
  }

 private:
  using Piece = detail::MotionPiece<T>;
  using Interval = detail::EnvelopeInterval<T>;
  using Map = detail::EnvelopeMap<T>;
  using Cubic = typename detail::cubic_of<vec_type>::type;

  explicit TimedPath(measured_type const& measured) : measured_(measured) {}

  static constexpr T quiet_nan() noexcept { return std::numeric_limits<T>::quiet_NaN(); }

  // Frame i of n evenly spaced over [0, duration()]: its time.
  class FrameTimes {
   public:
    FrameTimes(TimedPath const& path, std::size_t n) noexcept
        : last_(n > 0 ? n - 1 : 0), end_(path.duration()), step_(n > 1 ? end_ / T(n - 1) : T(0)) {}
    [[nodiscard]] T operator()(std::size_t i) const noexcept {
      return i == last_ && i > 0 ? end_ : T(i) * step_;
    }

   private:
    std::size_t last_;
    T end_;
    T step_;
  };

  // A block of frames in sample: their times, pieces, distances and
  // intervals.
  struct Frames {
    static constexpr std::size_t size = detail::parameter_block;
    std::size_t n = 0;
    std::array<T, size> t;
    std::array<T, size> s;
    std::array<std::size_t, size> piece;
    std::array<std::size_t, size> interval;
  };
  // The pieces of frames first, first + 1, ... (up to a block, none past
  // count), their records asked for.
  void look(Frames& f, FrameTimes const& times, std::size_t first,
            std::size_t count) const noexcept {
    f.n = first < count ? detail::smaller(Frames::size, count - first) : 0;
    for (std::size_t k = 0; k < f.n; ++k) {
      f.t[k] = times(first + k);
    }
    time_index_.find_each(f.t.data(), f.piece.data(), f.n,
                          [this](std::size_t i) { return piece_starts_[i]; });
    for (std::size_t k = 0; k < f.n; ++k) {
      detail::prefetch(&pieces_[f.piece[k]]);
    }
  }
  // Their distances and intervals, the intervals asked for.
  void place(Frames& f) const noexcept {
    for (std::size_t k = 0; k < f.n; ++k) {
      Piece const& p = pieces_[f.piece[k]];
      f.s[k] = p.distance(detail::clamp(f.t[k], p.t0, p.t1) - p.t0);
    }
    for (std::size_t k = 0; k < f.n; ++k) {
      f.interval[k] = interval_after(piece_interval_[f.piece[k]], f.s[k]);
      detail::prefetch(&maps_[f.interval[k]]);
    }
  }
  // Their positions, into out.
  void solve(Frames const& f, std::span<vec_type> out) const noexcept {
    if (f.n == 0) {
      return;
    }
    typename detail::lanes_of<vec_type>::type lanes;
    std::array<T, Frames::size> u;
    for (std::size_t k = 0; k < f.n; ++k) {
      std::size_t const i = f.interval[k];
      Map const& m = maps_[i];
      auto const [into, span] = within_interval(i, f.s[k]);
      lanes.set(k, m, cubics_[m.segment], into, span);
    }
    detail::envelope_parameters(lanes, u.data(), f.n);
    for (std::size_t k = 0; k < f.n; ++k) {
      out[k] = lanes.cubic[k]->position(u[k]);
    }
  }

  // Distance s from the start of interval i, and the interval's length.
  struct Within {
    T into;
    T span;
  };
  [[nodiscard]] Within within_interval(std::size_t i, T s) const noexcept {
    return {s - interval_starts_[i], interval_starts_[i + 1] - interval_starts_[i]};
  }
  [[nodiscard]] auto interval_start() const noexcept {
    return [this](std::size_t i) { return interval_starts_[i]; };
  }
  [[nodiscard]] std::size_t piece_index_at_time(T t) const noexcept {
    return time_index_.find(t, [this](std::size_t i) { return piece_starts_[i]; });
  }
  // The interval holding distance s, from interval k on, which starts at or
  // before s: a few steps forward, the index beyond them.
  [[nodiscard]] std::size_t interval_after(std::size_t k, T s) const noexcept {
    for (int step = 0; step < 4; ++step) {
      if (k + 1 >= maps_.size() || s < interval_starts_[k + 1]) {
        return k;
      }
      ++k;
    }
    return interval_index_.find(s, interval_start());
  }
  [[nodiscard]] Piece const& piece_at_distance(T s) const noexcept {
    return pieces_[distance_index_.find(s, [this](std::size_t i) { return pieces_[i].s0; })];
  }

  // Where the motion is at time t: its piece, found through the time index
  // (sampled frames cross many pieces each on a long curve, and a walk over
  // the piece keys grew with them: bench/README.md, "Time laws"), and the
  // interval, found from the piece's own.
  struct PathPoint {
    Piece const* piece;
    T tau;
    T s;
    std::size_t interval;
  };
  [[nodiscard]] PathPoint point_at(T t) const noexcept {
    std::size_t const piece = piece_index_at_time(t);
    Piece const& p = pieces_[piece];
    T const tau = detail::clamp(t, p.t0, p.t1) - p.t0;
    T const s = p.distance(tau);
    return {&p, tau, s, interval_after(piece_interval_[piece], s)};
  }

  // The state at time tau into piece p, at distance s in interval i.
  [[nodiscard]] state_type state_at(Piece const& p, T tau, T s, std::size_t i) const noexcept {
    Map const& m = maps_[i];
    std::size_t const j = m.segment;
    Cubic const& c = cubics_[j];
    auto const [into, span] = within_interval(i, s);
    T const u = detail::envelope_parameter(m, c, into, span);
    std::span<T const> const knots = measured_.knots();
    T const k0 = knots[j];
    T const k1 = knots[j + 1];
    state_type out;
    out.time = p.t0 + tau;
    out.distance = s;
    out.speed = p.speed(tau);
    out.acceleration = p.acceleration(tau);
    out.parameter = u >= T(1) ? k1 : detail::clamp(k0 + u * (k1 - k0), k0, k1);
    out.position = c.position(u);
    vec_type const d1 = c.first(u);
    vec_type const d2 = c.second(u);
    T const speed = std::sqrt(glm::dot(d1, d1));
    // One division, not five; a speed below the smallest normal counts as
    // none (its inverse would overflow).
    T const inverse = speed >= std::numeric_limits<T>::min() ? T(1) / speed : T(0);
    vec_type const tangent = d1 * inverse;
    // The curvature vector: d2 without its part along the tangent, over the
    // parameter speed squared.
    vec_type const normal = ((d2 - glm::dot(d2, tangent) * tangent) * inverse) * inverse;
    out.velocity = out.speed * tangent;
    out.acceleration_vector = out.acceleration * tangent + (out.speed * out.speed) * normal;
    return out;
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
    T const ends[2] = {b.start_speed, b.end_speed};
    for (std::size_t k = 0; k < 2; ++k) {
      if (!(ends[k] >= T(0)) || !std::isfinite(ends[k])) {
        return refuse({ErrorCode::boundary_speed_not_valid, k, 0, static_cast<double>(ends[k])});
      }
    }
    return std::nullopt;
  }

  // Each segment's power form, and the envelope over all of them.
  void make_grid(MotionLimits<T> const& limits) {
    std::size_t const count = measured_.segment_count();
    cubics_.resize(count);
    grid_.clear();
    grid_.reserve(40 * count);
    maps_.clear();
    maps_.reserve(40 * count);
    T at = T(0);
    T const top = limits.speed * limits.speed;
    for (std::size_t j = 0; j < count; ++j) {
      cubics_[j].a = measured_.segment(j).to_power();
      at = detail::envelope_segment(cubics_[j], static_cast<std::uint32_t>(j), top,
                                    limits.lateral_acceleration, at, grid_, maps_);
    }
    // The grid's sum and the curve's length differ in the last digits (in
    // float, by more than a short last interval): the distances are scaled
    // to the curve's length, so that the motion ends there.
    if (!grid_.empty() && at > T(0)) {
      T const total = measured_.length();
      T const f = total / at;
      T last = T(0);
      for (Interval& e : grid_) {
        e.s0 = last;
        e.s1 = detail::clamp(e.s1 * f, last, total);
        last = e.s1;
      }
      grid_.back().s1 = total;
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
    if (measured_.segment_count() > std::numeric_limits<std::uint32_t>::max()) {
      return refuse({ErrorCode::path_too_short, 0, 0, static_cast<double>(total)});
    }
    // Limits so large that squares and products of them overflow change
    // nothing a motion can show: the speed is held below sqrt(max) / 2048,
    // and the accelerations below what reaches that speed in 1e-6 of the
    // path (so that v^2 lines over the path stay finite).
    MotionLimits<T> used = limits;
    T const fastest = std::sqrt(std::numeric_limits<T>::max()) / T(2048);
    used.speed = detail::smaller(used.speed, fastest);
    T const hardest = used.speed * used.speed / (T(1e-6) * total);
    used.acceleration = detail::smaller(used.acceleration, hardest);
    used.deceleration = detail::smaller(used.deceleration, hardest);
    return build_within(used, boundary);
  }

  [[nodiscard]] std::optional<CurveError> build_within(MotionLimits<T> const& limits,
                                                       Boundary<T> const& boundary) {
    T const total = measured_.length();
    make_grid(limits);
    if (grid_.empty()) {
      return refuse({ErrorCode::path_too_short, 0, 0, static_cast<double>(total)});
    }
    interval_starts_.resize(grid_.size() + 1);
    for (std::size_t i = 0; i < grid_.size(); ++i) {
      interval_starts_[i] = grid_[i].s0;
    }
    interval_starts_.back() = grid_.back().s1;
    interval_index_.build(grid_.size(), T(0), grid_.back().s1, interval_start());
    detail::LargeBuffer<T> w;
    detail::LargeBuffer<Piece> pieces;
    auto const refused = [&](detail::ProfileRefusal<T> const& no) {
      T const speed = no.end == 0 ? boundary.start_speed : boundary.end_speed;
      return refuse(no.count == 2 ? too_slow(no.end, speed, no.upper)
                                  : too_fast(no.end, speed, no.upper, limits));
    };
    if (auto const no = detail::fastest_profile<T>(
            grid_, {}, {}, limits.acceleration, limits.deceleration, boundary.start_speed,
            boundary.end_speed, boundary.periodic, w, pieces)) {
      return refused(*no);
    }
    if (pieces.empty() || !std::isfinite(pieces.back().t1)) {
      return refuse({ErrorCode::path_too_short, 0, 0, static_cast<double>(total)});
    }
    if (std::isfinite(limits.jerk)) {
      if (auto e = limit_jerk(limits, boundary, w, pieces)) {
        return e;
      }
    }
    pieces_ = std::move(pieces);
    index();
    // The caps only make the profile: a query reads the maps and the
    // interval starts.
    detail::LargeBuffer<Interval>().swap(grid_);
    return std::nullopt;
  }

  // The jerk-limited motion: the moving average of the fastest profile over
  // a window of (acceleration + deceleration) / jerk seconds
  // (detail::smooth_profile), which keeps the speed and acceleration limits
  // and holds the jerk limit. The average can run above the envelope where
  // the profile turns from braking to accelerating (it averages a V): there
  // the caps under the profile are scaled down across the window's reach,
  // and the profile made again, until the average keeps every cap. At an
  // open end with a moving boundary speed, the profile cruises at that speed
  // for half a window, so that the average starts (or ends) at that speed
  // with no acceleration. Replaces pieces with the average's; the first
  // profile, in pieces, is the jerk-free optimum.
  [[nodiscard]] std::optional<CurveError> limit_jerk(MotionLimits<T> const& given,
                                                     Boundary<T> const& boundary,
                                                     detail::LargeBuffer<T>& w,
                                                     detail::LargeBuffer<Piece>& pieces) {
    // Under the jerk limit no motion within the speed limit reaches an
    // acceleration above sqrt(jerk speed) (a ramp up to a and down again
    // gains a^2 / jerk of speed): the profile is made with the accelerations
    // held there, so that the window stays as long as the ramps can be.
    MotionLimits<T> limits = given;
    T const reach = std::sqrt(given.jerk * given.speed);
    limits.acceleration = detail::smaller(limits.acceleration, reach);
    limits.deceleration = detail::smaller(limits.deceleration, reach);
    bool const held =
        limits.acceleration < given.acceleration || limits.deceleration < given.deceleration;
    T const window = (limits.acceleration + limits.deceleration) / limits.jerk;
    if (!std::isfinite(window)) {
      return refuse(jerk_not_met(limits));
    }
    // Whether the times of a profile that lasts `duration` cannot resolve
    // the window in T (within 10 bits of their rounding).
    auto const unresolved = [window](T duration) {
      return window < T(1024) * std::numeric_limits<T>::epsilon() * duration;
    };
    // Then the ramps are shorter than a time step the motion can express,
    // and the jerk-free profile is the answer.
    using W = typename detail::ExtendedProfile<T>::W;
    if (unresolved(pieces.back().t1)) {
      return std::nullopt;
    }
    T const total = grid_.back().s1;
    bool const periodic = boundary.periodic;
    std::size_t const m = grid_.size();
    detail::LargeBuffer<T> scale(m, T(1));
    detail::LargeBuffer<T> ceiling;
    auto const cruise = [&](T speed, T from, T to) {
      ceiling.resize(m, std::numeric_limits<T>::infinity());
      for_intervals(from, to, [&](std::size_t i) { ceiling[i] = speed; });
    };
    if (!periodic) {
      T const reach0 = boundary.start_speed * window / T(2);
      T const reach1 = boundary.end_speed * window / T(2);
      if (boundary.start_speed > T(0)) {
        cruise(boundary.start_speed, T(0), reach0);
      }
      if (boundary.end_speed > T(0)) {
        cruise(boundary.end_speed, total - reach1, total);
      }
    }
    detail::LargeBuffer<T> factor(m, T(1));
    detail::LargeBuffer<Piece> smooth;
    // The jerk-free optimum in pieces serves the first round, unless it
    // must cruise at an end.
    bool first =
        !held && (periodic || (boundary.start_speed == T(0) && boundary.end_speed == T(0)));
    for (int round = 0; round < 200; ++round) {
      if (!first) {
        if (auto const no = detail::fastest_profile<T>(grid_, scale, ceiling, limits.acceleration,
                                                       limits.deceleration, boundary.start_speed,
                                                       boundary.end_speed, periodic, w, pieces)) {
          return refuse(jerk_refusal(no->end, boundary));
        }
      }
      first = false;
      // Caps scaled down round after round can slow the motion until its
      // times no longer resolve the window (the average cannot come to rest
      // where the path's cap is zero, at a cusp or a held key): no
      // jerk-limited motion T can express.
      if (unresolved(pieces.back().t1)) {
        return refuse(jerk_not_met(limits));
      }
      detail::ExtendedProfile<T> const profile(pieces, periodic, total);
      typename detail::ExtendedProfile<T>::W start = 0;
      if (!std::isfinite(pieces.back().t1) ||
          !detail::smooth_profile<T>(profile, pieces, window, periodic, boundary.start_speed,
                                     boundary.end_speed, total, smooth, start) ||
          !std::isfinite(smooth.back().t1)) {
        return refuse(jerk_not_met(limits));
      }
      if (!periodic) {
        for (std::size_t end = 0; end < 2; ++end) {
          T const want = end == 0 ? boundary.start_speed : boundary.end_speed;
          Piece const& p = end == 0 ? smooth.front() : smooth.back();
          T const got = end == 0 ? p.v0 : p.speed(p.t1 - p.t0);
          // To rounding of the pieces' speeds (1e-6 in double).
          T const tolerance = T(64) * std::sqrt(std::numeric_limits<T>::epsilon()) * (T(1) + want);
          if (std::fabs(got - want) > tolerance) {
            return refuse(jerk_refusal(end, boundary));
          }
        }
      }
      // Scale the caps the window reaches by the cap over the speed, with
      // 1.1 times the excess, by no less than a half a round. From the
      // fourth round on, the few places left get a growing gain: the
      // average follows its window's caps only in part, and without it
      // each would take a round for a small step.
      T const gain = T(1.1) * (round < 3 ? T(1) : T(1) + T(round - 2) / T(2));
      for (T& r : factor) {
        r = T(1);
      }
      std::size_t behind = 0;
      std::size_t ahead = 0;
      std::size_t const over =
          detail::cap_excess<T>(grid_, smooth, periodic, [&](T t, T speed, T cap) {
            auto const a = profile.at(start + W(t) - W(window) / W(2), behind);
            auto const b = profile.at(start + W(t) + W(window) / W(2), ahead);
            T const by = detail::larger(T(1) - gain * (T(1) - cap / speed), T(0.5));
            scale_reach(static_cast<T>(a.s), static_cast<T>(b.s), by, factor);
          });
      if (over == 0) {
        pieces = std::move(smooth);
        return std::nullopt;
      }
      for (std::size_t i = 0; i < m; ++i) {
        scale[i] *= factor[i];
      }
    }
    return refuse(jerk_not_met(limits));
  }

  // factor[i] = min(factor[i], by) for the intervals overlapping [from, to],
  // wrapped round a lap where the range leaves [0, length].
  void scale_reach(T from, T to, T by, detail::LargeBuffer<T>& factor) const {
    T const total = grid_.back().s1;
    auto const lower = [&](std::size_t i) { factor[i] = detail::smaller(factor[i], by); };
    for_intervals(from, to, lower);
    if (from < T(0)) {
      for_intervals(from + total, total, lower);
    }
    if (to > total) {
      for_intervals(T(0), to - total, lower);
    }
  }

  // Calls f(i) for each interval i overlapping [from, to], both clamped to
  // [0, length].
  template <typename F>
  void for_intervals(T from, T to, F const& f) const {
    T const total = grid_.back().s1;
    T const a = detail::clamp(from, T(0), total);
    T const b = detail::clamp(to, T(0), total);
    for (std::size_t i = interval_index_.find(a, interval_start()); i < grid_.size(); ++i) {
      if (grid_[i].s0 > b) {
        break;
      }
      f(i);
    }
  }

  // No jerk-limited motion for limits.jerk.
  [[nodiscard]] static CurveError jerk_not_met(MotionLimits<T> const& limits) noexcept {
    return {ErrorCode::jerk_limit_not_met, 4, 0, static_cast<double>(limits.jerk)};
  }
  // A jerk-limited motion that cannot start or end at the boundary speed.
  [[nodiscard]] static CurveError jerk_refusal(std::size_t end, Boundary<T> const& b) noexcept {
    T const speed = end == 0 ? b.start_speed : b.end_speed;
    CurveError e{ErrorCode::boundary_speed_too_high, end, 3, static_cast<double>(speed)};
    e.upper = 0.0;
    return e;
  }

  void index() {
    std::size_t const n = pieces_.size();
    piece_starts_.resize(n + 1);
    piece_interval_.resize(n);
    // The interval of each piece's start, walked forward: a piece moves on
    // by less than an interval on average, so two steps without a branch,
    // then a loop for the rare piece that reaches further.
    std::size_t k = 0;
    std::size_t const last = grid_.size() - 1;
    for (std::size_t i = 0; i < n; ++i) {
      T const s0 = pieces_[i].s0;
      piece_starts_[i] = pieces_[i].t0;
      k += k < last && !(s0 < interval_starts_[k + 1]) ? std::size_t(1) : std::size_t(0);
      k += k < last && !(s0 < interval_starts_[k + 1]) ? std::size_t(1) : std::size_t(0);
      while (k < last && !(s0 < interval_starts_[k + 1])) {
        ++k;
      }
      piece_interval_[i] = static_cast<std::uint32_t>(k);
    }
    piece_starts_.back() = pieces_.back().t1;
    time_index_.build(n, T(0), pieces_.back().t1,
                      [this](std::size_t i) { return piece_starts_[i]; });
    distance_index_.build(pieces_.size(), T(0), pieces_.back().s1,
                          [this](std::size_t i) { return pieces_[i].s0; });
  }

  // The boundary speed above the cap at its end: which limit sets the cap.
  [[nodiscard]] static CurveError too_fast(std::size_t end, T speed, T cap,
                                           MotionLimits<T> const& limits) noexcept {
    bool const by_speed = cap >= limits.speed * (T(1) - T(1e-12));
    CurveError e{ErrorCode::boundary_speed_too_high, end, by_speed ? 0u : 1u,
                 static_cast<double>(speed)};
    e.upper = static_cast<double>(cap);
    return e;
  }
  // The boundary speed that braking (or accelerating) cannot reach in time.
  [[nodiscard]] static CurveError too_slow(std::size_t end, T speed, T reached) noexcept {
    CurveError e{ErrorCode::boundary_speed_too_high, end, 2, static_cast<double>(speed)};
    e.upper = static_cast<double>(reached);
    return e;
  }

  measured_type measured_;
  detail::LargeBuffer<Cubic> cubics_;
  detail::LargeBuffer<Interval> grid_;  // while the profile is made; empty after
  detail::LargeBuffer<Map> maps_;
  detail::LargeBuffer<Piece> pieces_;
  // The keys the lookups and walks compare, apart from the records, so that
  // they read 8 bytes an item: each piece's start time and each interval's
  // start distance (and, last, the end), and the interval holding each
  // piece's start.
  detail::LargeBuffer<T> piece_starts_;
  detail::LargeBuffer<T> interval_starts_;
  detail::LargeBuffer<std::uint32_t> piece_interval_;
  detail::BucketIndex time_index_;
  detail::BucketIndex distance_index_;
  detail::BucketIndex interval_index_;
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
