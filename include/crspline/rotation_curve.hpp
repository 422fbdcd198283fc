/// @file
/// @brief `crspline::RotationCurve`: a C1 orientation curve through unit quaternion keys
/// (the Catmull-Rom tangent rule carried to rotations), with exact angular velocity.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <initializer_list>
#include <limits>
#include <optional>
#include <span>
#include <type_traits>
#include <utility>
#include <vector>

#include <glm/ext/quaternion_double.hpp>
#include <glm/ext/quaternion_float.hpp>
#include <glm/vec3.hpp>

#include "concepts.hpp"
#include "config.hpp"
#include "cursor.hpp"
#include "detail/algorithm.hpp"
#include "detail/dual.hpp"
#include "detail/memory.hpp"
#include "detail/quaternion.hpp"
#include "detail/segment_lookup.hpp"
#include "detail/validation.hpp"
#include "error.hpp"
#include "options.hpp"
#include "rotation_sampler.hpp"

CRSPLINE_NAMESPACE_BEGIN

/// @brief An orientation curve through unit quaternion keys: where a camera,
/// drone or bone faces, C1 in rotation.
///
/// Keys are normalized and made hemisphere-consistent (each flipped to the
/// side of its predecessor: q and -q are one rotation), so the signs a caller
/// chose never change the rotations. Segment j is Shoemake's squad from key j
/// to key j + 1 with its own out- and in-intermediates, chosen so that the
/// body angular velocity at interior key j is 4 kappa (L+ - L-) / (x(j+1) -
/// x(j-1)) in rotation-vector units per unit of the parameter, L+ = log(q(j)^-1
/// q(j+1)) and L- = log(q(j)^-1 q(j-1)): the key-frame Catmull-Rom tangent
/// rule carried to rotations, continuous at every key. Open ends use the
/// Catmull-Rom end rule, kappa 2 L / h on the first and last segment. On uniform knots
/// with kappa = 0.5 this is exactly `glm::squad` with `glm::intermediate`
/// (an end key standing in for its missing neighbour); two keys with kappa =
/// 1 give slerp at constant angular speed.
///
/// Evaluation is `noexcept`, allocation-free and safe from many threads;
/// outside the domain it clamps (open) or wraps (closed); NaN gives NaN.
/// Angular velocity and acceleration are exact derivatives (dual numbers), not
/// differences.
/// @tparam T floating-point scalar type
/// @tparam Q GLM qualifier
template <scalar T = float, glm::qualifier Q = glm::defaultp>
class RotationCurve {
 public:
  /// @brief The GLM quaternion type of the keys.
  using quat_type = glm::qua<T, Q>;
  /// @brief The angular velocity and acceleration type.
  using vec3_type = glm::vec<3, T, Q>;
  /// @brief The scalar type.
  using value_type = T;
  /// @brief The options type: kappa and closed apply; alpha must be 0.
  using options_type = CurveOptions<T>;

  /// @brief A curve through keys on knots 0, 1, 2, ...
  /// @pre at least 2 keys (3 when closed), finite and not zero; kappa finite; alpha 0
  /// @throws InvalidCurveError (a std::invalid_argument) naming the rule, the index and the value
  explicit RotationCurve(std::span<quat_type const> keys, options_type options = {})
      : options_(options) {
    if (auto e = build({}, keys, false)) {
      detail::raise(*e);
    }
  }

  /// @brief The same, from a braced list of keys.
  RotationCurve(std::initializer_list<quat_type> keys, options_type options = {})
      : RotationCurve(std::span<quat_type const>(keys.begin(), keys.size()), options) {}

  /// @brief A key-frame curve: key j is reached at parameter knots[j] (one
  /// more knot, where the loop is back at key 0, when closed). Angular
  /// velocities are per unit of this parameter (per second on times).
  /// @pre knots finite and strictly increasing, one per key (+1 closed); the key rules above
  /// @throws InvalidCurveError (a std::invalid_argument) naming the rule, the index and the value
  RotationCurve(std::span<T const> knots, std::span<quat_type const> keys,
                options_type options = {})
      : options_(options) {
    if (auto e = build(knots, keys, true)) {
      detail::raise(*e);
    }
  }

  /// @brief A copy; its lookup reads its own buckets.
  RotationCurve(RotationCurve const& other)
      : knots_(other.knots_),
        keys_(other.keys_),
        segments_(other.segments_),
        buckets_(other.buckets_),
        index_(other.index_),
        options_(other.options_) {
    index_.rebind(buckets_);
  }

  /// @brief Moves the curve; the source is left empty and evaluates to NaN.
  RotationCurve(RotationCurve&& other) noexcept = default;

  /// @brief Copy assignment, through a copy.
  RotationCurve& operator=(RotationCurve const& other) {
    if (this != &other) {
      *this = RotationCurve(other);
    }
    return *this;
  }

  /// @brief Move assignment.
  RotationCurve& operator=(RotationCurve&& other) noexcept = default;

  ~RotationCurve() = default;

  /// @brief Non-throwing construction on knots 0, 1, 2, ...
  /// @param keys the keys, as for the throwing constructor
  /// @param options kappa and closed (alpha must be 0)
  /// @param error if not null, receives the error when construction is refused
  /// @return the curve, or an empty optional on invalid input
  [[nodiscard]] static std::optional<RotationCurve> try_create(std::span<quat_type const> keys,
                                                               options_type options = {},
                                                               CurveError* error = nullptr) {
    RotationCurve curve(options);
    return curve.adopt(curve.build({}, keys, false), error);
  }

  /// @brief Non-throwing construction of a key-frame curve.
  /// @param knots the key-frame parameters, as for the throwing constructor
  /// @param keys the keys, as for the throwing constructor
  /// @param options kappa and closed (alpha must be 0)
  /// @param error if not null, receives the error when construction is refused
  /// @return the curve, or an empty optional on invalid input
  [[nodiscard]] static std::optional<RotationCurve> try_create(std::span<T const> knots,
                                                               std::span<quat_type const> keys,
                                                               options_type options = {},
                                                               CurveError* error = nullptr) {
    RotationCurve curve(options);
    return curve.adopt(curve.build(knots, keys, true), error);
  }

  /// @brief A glTF 2.0 rotation sampler, read in place: `xyzw` holds four
  /// floats per key in glTF's order x, y, z, w (twelve for CUBICSPLINE:
  /// in-tangent, value, out-tangent). STEP holds each key, LINEAR is slerp
  /// the shorter way, CUBICSPLINE the specification's Hermite on the stored
  /// components, normalized; see `RotationSampler`, the class it returns
  /// (glTF's segments are not this curve's squad).
  /// @throws InvalidCurveError (a std::invalid_argument) naming the rule and the key
  [[nodiscard]] static RotationSampler<T, Q> from_gltf(std::span<T const> times,
                                                       std::span<T const> xyzw,
                                                       Interpolation mode) {
    return RotationSampler<T, Q>::from_gltf(times, xyzw, mode);
  }

  /// @brief Non-throwing `from_gltf`.
  /// @param times the sampler's input accessor
  /// @param xyzw the sampler's output accessor, x, y, z, w per quaternion
  /// @param mode `constant` (STEP), `linear` (LINEAR) or `cubic` (CUBICSPLINE)
  /// @param error if not null, receives the error when construction is refused
  /// @return the sampler, or an empty optional on invalid input
  [[nodiscard]] static std::optional<RotationSampler<T, Q>> try_from_gltf(
      std::span<T const> times, std::span<T const> xyzw, Interpolation mode,
      CurveError* error = nullptr) {
    return RotationSampler<T, Q>::try_from_gltf(times, xyzw, mode, error);
  }

  /// @brief The first knot.
  [[nodiscard]] T t_min() const noexcept { return knots_.empty() ? nan() : knots_.front(); }
  /// @brief The last knot (for a loop, where it is back at key 0).
  [[nodiscard]] T t_max() const noexcept { return knots_.empty() ? nan() : knots_.back(); }
  /// @brief Number of segments: keys - 1, or keys for a loop.
  [[nodiscard]] std::size_t segment_count() const noexcept { return segments_.size(); }
  /// @brief The knots, one per key, plus the closing knot of a loop.
  [[nodiscard]] std::span<T const> knots() const noexcept { return knots_; }
  /// @brief The keys as the curve uses them: normalized and hemisphere-consistent.
  [[nodiscard]] std::span<quat_type const> keys() const noexcept { return keys_; }
  /// @brief True for a loop.
  [[nodiscard]] bool closed() const noexcept { return options_.closed; }
  /// @brief The options the curve was built with.
  [[nodiscard]] options_type const& options() const noexcept { return options_; }

  /// @brief The orientation at x: a unit quaternion, key j exactly at knot j
  /// (at the end of a loop, key 0 or its negative: the same rotation).
  [[nodiscard]] quat_type orientation(T x) const noexcept {
    if (knots_.empty() || std::isnan(x)) {
      return quat_type(nan(), nan(), nan(), nan());
    }
    return orientation_at(locate(x));
  }

  /// @brief `orientation(x)` from a cursor: O(1) when x falls in the cursor's
  /// segment or a neighbouring one (playback), the lookup otherwise; the same
  /// value as without the cursor, which is left on x's segment.
  [[nodiscard]] quat_type orientation(T x, Cursor& cursor) const noexcept {
    if (knots_.empty() || std::isnan(x)) {
      return quat_type(nan(), nan(), nan(), nan());
    }
    return orientation_at(locate(x, cursor.segment));
  }

 private:
  struct Location {
    std::size_t j;
    T t;
  };

  [[nodiscard]] quat_type orientation_at(Location const& at) const noexcept {
    if (at.t == T(1)) {
      return to_glm(segments_[at.j].end);
    }
    return to_glm(squad<T>(segments_[at.j], at.t));
  }

 public:
  /// @brief The world-frame angular velocity omega at x, defined by dq/dx =
  /// omega q / 2: radians per unit of the parameter about its direction.
  [[nodiscard]] vec3_type angular_velocity(T x) const noexcept {
    if (knots_.empty() || std::isnan(x)) {
      return vec3_type(nan());
    }
    auto const [j, t] = locate(x);
    T const rate = T(1) / (knots_[j + 1] - knots_[j]);
    using D = detail::Dual<T>;
    detail::Quat<D> const q = squad<D>(segments_[j], D{t, rate});
    detail::Quat<T> const value{q.w.value, q.x.value, q.y.value, q.z.value};
    detail::Quat<T> const slope{q.w.slope, q.x.slope, q.y.slope, q.z.slope};
    detail::Quat<T> const omega = slope * detail::conjugate(value);
    return vec3_type(T(2) * omega.x, T(2) * omega.y, T(2) * omega.z);
  }

  /// @brief The derivative of `angular_velocity` with respect to the
  /// parameter (world frame), exact: second derivatives by nested dual numbers.
  [[nodiscard]] vec3_type angular_acceleration(T x) const noexcept {
    if (knots_.empty() || std::isnan(x)) {
      return vec3_type(nan());
    }
    auto const [j, t] = locate(x);
    T const rate = T(1) / (knots_[j + 1] - knots_[j]);
    using D = detail::Dual<T>;
    using DD = detail::Dual<D>;
    detail::Quat<DD> const q = squad<DD>(segments_[j], DD{D{t, rate}, D{rate, T(0)}});
    auto const part = [&](auto pick) {
      return detail::Quat<T>{pick(q.w), pick(q.x), pick(q.y), pick(q.z)};
    };
    detail::Quat<T> const value = part([](DD const& d) { return d.value.value; });
    detail::Quat<T> const first = part([](DD const& d) { return d.value.slope; });
    detail::Quat<T> const second = part([](DD const& d) { return d.slope.slope; });
    // omega = 2 q' q*, so omega' = 2 (q'' q* + q' q'*).
    detail::Quat<T> const w = second * detail::conjugate(value) + first * detail::conjugate(first);
    return vec3_type(T(2) * w.x, T(2) * w.y, T(2) * w.z);
  }

  /// @brief Writes out.size() orientations at parameters evenly spaced from
  /// t_min() to t_max(), both ends included (one value: at t_min()). Allocation-free.
  void sample(std::span<quat_type> out) const noexcept {
    for (std::size_t i = 0; i < out.size(); ++i) {
      out[i] = orientation(sample_at(i, out.size()));
    }
  }

  /// @brief Writes the orientation at each parameter of xs into out.
  /// @throws std::invalid_argument if xs and out differ in size, before writing anything
  void evaluate(std::span<T const> xs, std::span<quat_type> out) const {
    if (xs.size() != out.size()) {
      detail::raise_size_mismatch("RotationCurve::evaluate", xs.size(), out.size());
    }
    for (std::size_t i = 0; i < xs.size(); ++i) {
      out[i] = orientation(xs[i]);
    }
  }

  /// @brief Writes the angular velocity at each parameter of xs into out.
  /// @throws std::invalid_argument if xs and out differ in size, before writing anything
  void evaluate_angular_velocity(std::span<T const> xs, std::span<vec3_type> out) const {
    if (xs.size() != out.size()) {
      detail::raise_size_mismatch("RotationCurve::evaluate_angular_velocity", xs.size(),
                                  out.size());
    }
    for (std::size_t i = 0; i < xs.size(); ++i) {
      out[i] = angular_velocity(xs[i]);
    }
  }

 private:
  // Segment j: squad(q, end, a, b; t) = slerp(p, s, 2t(1-t)) with
  // p = q exp(t log_q) and s = a exp(t log_a), log_q = log(q^-1 end) and
  // log_a = log(a^-1 b), both stored so that evaluation takes no logarithm
  // of keys.
  struct Segment {
    detail::Quat<T> q;
    detail::Quat<T> end;
    detail::Quat<T> a;
    detail::Quat<T> log_q;
    detail::Quat<T> log_a;
  };

  explicit RotationCurve(options_type const& options) : options_(options) {}

  static constexpr T nan() noexcept { return std::numeric_limits<T>::quiet_NaN(); }

  static quat_type to_glm(detail::Quat<T> const& q) noexcept {
    return quat_type(q.w, q.x, q.y, q.z);
  }

  [[nodiscard]] T sample_at(std::size_t i, std::size_t n) const noexcept {
    if (n < 2 || i == 0) {
      return t_min();
    }
    if (i + 1 == n) {
      return t_max();
    }
    return t_min() + T(i) * ((t_max() - t_min()) / T(n - 1));
  }

  // The segment and unit parameter of x, by the lookup or from a cursor's segment.
  [[nodiscard]] Location locate(T x) const noexcept {
    T const inside = detail::into_domain(x, knots_.front(), knots_.back(), options_.closed);
    return located(inside, index_.find(std::span<T const>(knots_), inside));
  }
  [[nodiscard]] Location locate(T x, std::size_t& near) const noexcept {
    T const inside = detail::into_domain(x, knots_.front(), knots_.back(), options_.closed);
    return located(inside, detail::find_near(std::span<T const>(knots_), index_, inside, near));
  }
  [[nodiscard]] Location located(T inside, std::size_t j) const noexcept {
    T const t = inside == knots_[j + 1] ? T(1) : (inside - knots_[j]) / (knots_[j + 1] - knots_[j]);
    return {j, t};
  }

  template <typename S>
  [[nodiscard]] static detail::Quat<S> lift(detail::Quat<T> const& q) noexcept {
    return {detail::constant<S>(q.w), detail::constant<S>(q.x), detail::constant<S>(q.y),
            detail::constant<S>(q.z)};
  }

  template <typename S>
  [[nodiscard]] static detail::Quat<S> squad(Segment const& seg, S const& t) noexcept {
    detail::Quat<S> const p =
        lift<S>(seg.q) * detail::exp_pure(detail::scaled(lift<S>(seg.log_q), t));
    detail::Quat<S> const s =
        lift<S>(seg.a) * detail::exp_pure(detail::scaled(lift<S>(seg.log_a), t));
    S const h = detail::constant<S>(2) * t * (detail::constant<S>(1) - t);
    return detail::slerp_oriented(p, s, h);
  }

  std::optional<RotationCurve> adopt(std::optional<CurveError> const& e, CurveError* error) {
    if (e) {
      if (error != nullptr) {
        *error = *e;
      }
      return std::nullopt;
    }
    return std::move(*this);
  }

  // Validates, normalizes and flips the keys, then the body angular
  // velocity at each key and each segment's intermediates. Built into
  // locals, so a refusal leaves the curve as it was.
  [[nodiscard]] std::optional<CurveError> build(std::span<T const> knots,
                                                std::span<quat_type const> keys, bool keyed) {
    auto const refuse = [](CurveError e) {
      e.source = "crspline::RotationCurve";
      return std::optional<CurveError>(e);
    };
    if (!std::isfinite(options_.kappa)) {
      return refuse({ErrorCode::kappa_not_finite, 0, 0, static_cast<double>(options_.kappa)});
    }
    if (options_.alpha != T(0)) {
      return refuse({ErrorCode::alpha_with_rotations, 0, 0, static_cast<double>(options_.alpha)});
    }
    if (options_.before != Extrapolation::clamp || options_.after != Extrapolation::clamp) {
      return refuse({ErrorCode::extrapolation_with_rotations,
                     options_.before != Extrapolation::clamp ? 0u : 1u, 0, 0});
    }
    bool const closed = options_.closed;
    std::size_t const n = keys.size();
    std::size_t const needed = closed ? 3 : 2;
    if (n < needed) {
      return refuse({ErrorCode::too_few_points, needed, n, 0});
    }
    std::size_t const count = closed ? n : n - 1;
    detail::Buffer<T> x(count + 1);
    if (keyed) {
      if (auto e = detail::check_knots(knots, n, closed)) {
        return refuse(*e);
      }
      detail::copy(knots.begin(), knots.end(), x.begin());
    } else {
      for (std::size_t j = 0; j <= count; ++j) {
        x[j] = T(j);
      }
    }
    if (!detail::KnotIndex<T>::spans(x)) {
      return refuse({ErrorCode::not_representable, count - 1, 0, 0});
    }
    detail::Buffer<detail::Quat<T>> q(n);
    for (std::size_t j = 0; j < n; ++j) {
      T const c[4] = {keys[j].w, keys[j].x, keys[j].y, keys[j].z};
      for (std::size_t k = 0; k < 4; ++k) {
        if (!std::isfinite(c[k])) {
          return refuse({ErrorCode::key_not_finite, j, k, static_cast<double>(c[k])});
        }
      }
      // The length from scaled components, so that huge and tiny keys normalize.
      T const big = detail::larger(detail::larger(std::fabs(c[0]), std::fabs(c[1])),
                                   detail::larger(std::fabs(c[2]), std::fabs(c[3])));
      if (!(big > T(0))) {
        return refuse({ErrorCode::key_zero_length, j, 0, 0});
      }
      detail::Quat<T> const u{c[0] / big, c[1] / big, c[2] / big, c[3] / big};
      T const length = std::sqrt(detail::dot(u, u));
      q[j] = detail::scaled(u, T(1) / length);
      if (j > 0 && detail::dot(q[j], q[j - 1]) < T(0)) {
        q[j] = detail::scaled(q[j], T(-1));
      }
    }
    detail::Buffer<Segment> segments(count);
    for (std::size_t j = 0; j < count; ++j) {
      detail::Quat<T> end = q[j + 1 == n ? 0 : j + 1];
      if (detail::dot(end, q[j]) < T(0)) {
        end = detail::scaled(end, T(-1));  // only the closing segment of a loop
      }
      segments[j].q = q[j];
      segments[j].end = end;
      segments[j].log_q = detail::log_unit(detail::conjugate(q[j]) * end);
    }
    // Body angular velocity at key j per unit of the parameter, as a pure
    // quaternion holding half the rotation-vector rate. log(q(j)^-1 q(j-1))
    // is minus the log of the segment before.
    T const kappa = options_.kappa;
    auto const half_rate = [&](std::size_t j) -> detail::Quat<T> {
      if (!closed && j == 0) {
        return detail::scaled(segments[0].log_q, kappa / (x[1] - x[0]));
      }
      if (!closed && j == n - 1) {
        return detail::scaled(segments[count - 1].log_q, kappa / (x[count] - x[count - 1]));
      }
      std::size_t const before = j == 0 ? count - 1 : j - 1;
      T const around = (x[before + 1] - x[before]) + (x[j + 1] - x[j]);
      return detail::scaled(segments[j].log_q + segments[before].log_q, T(2) * kappa / around);
    };
    for (std::size_t j = 0; j < count; ++j) {
      std::size_t const next = j + 1 == n ? 0 : j + 1;
      T const h = x[j + 1] - x[j];
      detail::Quat<T> const l = segments[j].log_q;
      // With omega = 2 half_rate the body rate at a key (omega' at the next):
      // log(q^-1 a) = omega h / 4 - L / 2 and log(end^-1 b) = L / 2 - omega' h / 4,
      // so that squad leaves and arrives with those angular velocities.
      detail::Quat<T> const out_log =
          detail::scaled(half_rate(j), h / T(2)) - detail::scaled(l, T(0.5));
      detail::Quat<T> const in_log =
          detail::scaled(l, T(0.5)) - detail::scaled(half_rate(next), h / T(2));
      detail::Quat<T> const a = q[j] * detail::exp_pure(out_log);
      detail::Quat<T> const b = segments[j].end * detail::exp_pure(in_log);
      segments[j].a = a;
      segments[j].log_a = detail::log_unit(detail::conjugate(a) * b);
    }
    for (Segment const& s : segments) {
      T const c[] = {s.a.w, s.a.x, s.a.y, s.a.z, s.log_a.x, s.log_a.y, s.log_a.z};
      for (T v : c) {
        if (!std::isfinite(v)) {
          return refuse(
              {ErrorCode::not_representable, static_cast<std::size_t>(&s - segments.data()), 0, 0});
        }
      }
    }
    detail::Buffer<quat_type> kept(n);
    for (std::size_t j = 0; j < n; ++j) {
      kept[j] = to_glm(q[j]);
    }
    detail::Buffer<typename detail::KnotIndex<T>::Bucket> buckets(
        detail::KnotIndex<T>::bucket_count(count));
    using Bucket = typename detail::KnotIndex<T>::Bucket;
    detail::KnotIndex<T> const index{std::span<T const>(x), std::span<Bucket>(buckets)};
    knots_ = std::move(x);
    keys_ = std::move(kept);
    segments_ = std::move(segments);
    buckets_ = std::move(buckets);
    index_ = index;
    index_.rebind(buckets_);
    return std::nullopt;
  }

  detail::Buffer<T> knots_;
  detail::Buffer<quat_type> keys_;
  detail::Buffer<Segment> segments_;
  detail::Buffer<typename detail::KnotIndex<T>::Bucket> buckets_;
  detail::KnotIndex<T> index_;
  options_type options_;
};

namespace detail {

// The scalar and qualifier of glm::qua<T, Q>.
template <typename V>
struct quat_traits;

template <typename T, glm::qualifier Q>
struct quat_traits<glm::qua<T, Q>> {
  using value_type = T;
  static constexpr glm::qualifier qualifier = Q;
};

template <typename R>
using range_quat_traits = quat_traits<std::remove_cvref_t<detail::range_value_t<R>>>;

}  // namespace detail

/// @brief Deduces the curve type from a contiguous range of GLM quaternions.
template <detail::contiguous_points R>
RotationCurve(R&&) -> RotationCurve<typename detail::range_quat_traits<R>::value_type,
                                    detail::range_quat_traits<R>::qualifier>;

/// @brief Deduces the curve type from keys and options (braced options too).
template <detail::contiguous_points R>
RotationCurve(R&&, CurveOptions<typename detail::range_quat_traits<R>::value_type>)
    -> RotationCurve<typename detail::range_quat_traits<R>::value_type,
                     detail::range_quat_traits<R>::qualifier>;

/// @brief Deduces the curve type from key-frame knots and keys.
template <detail::contiguous_points K, detail::contiguous_points R>
RotationCurve(K&&, R&&) -> RotationCurve<typename detail::range_quat_traits<R>::value_type,
                                         detail::range_quat_traits<R>::qualifier>;

/// @brief Deduces the curve type from key-frame knots, keys and options.
template <detail::contiguous_points K, detail::contiguous_points R>
RotationCurve(K&&, R&&, CurveOptions<typename detail::range_quat_traits<R>::value_type>)
    -> RotationCurve<typename detail::range_quat_traits<R>::value_type,
                     detail::range_quat_traits<R>::qualifier>;

CRSPLINE_NAMESPACE_END
