/// @file
/// @brief `crspline::RotationSampler`: a glTF 2.0 rotation sampler (STEP, LINEAR as slerp,
/// CUBICSPLINE), read in place from the accessors in glTF's x, y, z, w order.
#pragma once

#include <cmath>
#include <cstddef>
#include <optional>
#include <span>
#include <utility>

#include <glm/ext/quaternion_double.hpp>
#include <glm/ext/quaternion_float.hpp>

#include "concepts.hpp"
#include "config.hpp"
#include "cursor.hpp"
#include "detail/algorithm.hpp"
#include "detail/memory.hpp"
#include "detail/quaternion.hpp"
#include "detail/validation.hpp"
#include "error.hpp"
#include "hermite_curve.hpp"
#include "options.hpp"

CRSPLINE_NAMESPACE_BEGIN

/// @brief The orientations of a glTF 2.0 animation sampler whose target path
/// is "rotation": what `RotationCurve::from_gltf` returns.
///
/// Between keys k and k + 1, with u = (t - t_k) / (t_(k+1) - t_k):
/// - `Interpolation::constant` (STEP) holds key k (normalized) until t_(k+1);
/// - `Interpolation::linear` (LINEAR) is the slerp from key k to key k + 1 the
///   shorter way (key k + 1 negated when the two have a negative dot product),
///   at constant angular speed;
/// - `Interpolation::cubic` (CUBICSPLINE) is the specification's Hermite
///   segment on the four components as stored (keys and tangents as given, no
///   hemisphere flips: the tangents were made for those signs), normalized;
///   where that sum is the zero quaternion the identity is returned.
///
/// At every key time the sampler returns that key (normalized). Outside
/// [t_min(), t_max()] the end keys hold. A single key is a constant. Evaluation
/// is `noexcept`, allocation-free and safe from many threads; NaN gives NaN.
/// @tparam T floating-point scalar type
/// @tparam Q GLM qualifier
template <scalar T = float, glm::qualifier Q = glm::defaultp>
class RotationSampler {
 public:
  /// @brief The GLM quaternion type of the orientations.
  using quat_type = glm::qua<T, Q>;
  /// @brief The scalar type.
  using value_type = T;

  /// @brief The sampler from glTF's accessors: `times` (one per key, strictly
  /// increasing) and `xyzw`, four floats per key for STEP and LINEAR, twelve
  /// for CUBICSPLINE (in-tangent, value, out-tangent), each x, y, z, w.
  /// @throws InvalidCurveError (a std::invalid_argument) naming the rule and the key
  [[nodiscard]] static RotationSampler from_gltf(std::span<T const> times, std::span<T const> xyzw,
                                                 Interpolation mode) {
    CurveError error;
    std::optional<RotationSampler> s = try_from_gltf(times, xyzw, mode, &error);
    if (!s) {
      detail::raise(error);
    }
    return std::move(*s);
  }

  /// @brief Non-throwing `from_gltf`.
  /// @param times the sampler's input accessor
  /// @param xyzw the sampler's output accessor, x, y, z, w per quaternion
  /// @param mode `constant` (STEP), `linear` (LINEAR) or `cubic` (CUBICSPLINE)
  /// @param error if not null, receives the error when construction is refused
  /// @return the sampler, or an empty optional on invalid input
  [[nodiscard]] static std::optional<RotationSampler> try_from_gltf(std::span<T const> times,
                                                                    std::span<T const> xyzw,
                                                                    Interpolation mode,
                                                                    CurveError* error = nullptr) {
    std::optional<RotationSampler> s;
    if (auto e = build(times, xyzw, mode, s)) {
      if (error != nullptr) {
        *error = *e;
        error->source = "crspline::RotationCurve::from_gltf";
      }
      return std::nullopt;
    }
    return s;
  }

  /// @brief The first key time.
  [[nodiscard]] T t_min() const noexcept { return components_.t_min(); }
  /// @brief The last key time (one past a single key: see `HermiteCurve::from_gltf`).
  [[nodiscard]] T t_max() const noexcept { return components_.t_max(); }
  /// @brief The key times.
  [[nodiscard]] std::span<T const> knots() const noexcept { return components_.knots(); }
  /// @brief How the sampler interpolates.
  [[nodiscard]] Interpolation interpolation() const noexcept { return mode_; }
  /// @brief The keys' components x, y, z, w as interpolated (normalized for
  /// STEP and LINEAR, as stored for CUBICSPLINE), with their Hermite tangents.
  [[nodiscard]] HermiteCurve<4, T, Q> const& components() const noexcept { return components_; }

  /// @brief The orientation at time x, a unit quaternion.
  [[nodiscard]] quat_type orientation(T x) const noexcept {
    Cursor cursor;
    cursor.segment = components_.find_segment(x);
    return orientation(x, cursor);
  }

  /// @brief `orientation(x)` from a cursor: O(1) when x stays in the cursor's
  /// segment or moves to a neighbour (playback); the same value.
  [[nodiscard]] quat_type orientation(T x, Cursor& cursor) const noexcept {
    if (std::isnan(x) || components_.knots().empty()) {
      T const nan = detail::quiet_nan<T>();
      return quat_type(nan, nan, nan, nan);
    }
    if (mode_ != Interpolation::linear) {
      return unit(components_.position(x, cursor));
    }
    std::span<T const> const k = components_.knots();
    std::span<glm::vec<4, T, Q> const> const keys = components_.points();
    if (!(x > k.front())) {
      return to_glm(keys.front());
    }
    if (!(x < k.back())) {
      return to_glm(keys.back());
    }
    std::size_t const j = components_.find_segment(x, cursor);
    T const u = (x - k[j]) / (k[j + 1] - k[j]);
    detail::Quat<T> const a = quat(keys[j]);
    detail::Quat<T> b = quat(keys[j + 1]);
    if (detail::dot(a, b) < T(0)) {
      b = detail::scaled(b, T(-1));
    }
    detail::Quat<T> const q = detail::slerp_oriented(a, b, u);
    return quat_type(q.w, q.x, q.y, q.z);
  }

  /// @brief Writes out.size() orientations at times evenly spaced from
  /// t_min() to t_max(), both included (one value: at t_min()).
  void sample(std::span<quat_type> out) const noexcept {
    std::size_t const n = out.size();
    Cursor cursor;
    for (std::size_t i = 0; i < n; ++i) {
      T const x = i + 1 == n && n > 1
                      ? t_max()
                      : t_min() + T(i) * ((t_max() - t_min()) / T(n > 1 ? n - 1 : 1));
      out[i] = orientation(x, cursor);
    }
  }

  /// @brief Writes the orientation at each time of xs into out (any order;
  /// in order is fastest, a cursor follows the times).
  /// @throws std::invalid_argument if xs and out differ in size, before writing anything
  void evaluate(std::span<T const> xs, std::span<quat_type> out) const {
    if (xs.size() != out.size()) {
      detail::raise_size_mismatch("RotationSampler::evaluate", xs.size(), out.size());
    }
    Cursor cursor;
    for (std::size_t i = 0; i < xs.size(); ++i) {
      out[i] = orientation(xs[i], cursor);
    }
  }

 private:
  using vec4 = glm::vec<4, T, Q>;

  RotationSampler(HermiteCurve<4, T, Q>&& components, Interpolation mode) noexcept
      : components_(std::move(components)), mode_(mode) {}

  [[nodiscard]] static detail::Quat<T> quat(vec4 const& v) noexcept { return {v.w, v.x, v.y, v.z}; }
  [[nodiscard]] static quat_type to_glm(vec4 const& v) noexcept {
    return quat_type(v.w, v.x, v.y, v.z);
  }

  // v / |v| from scaled components (huge and tiny sums normalize); the
  // identity where v is zero.
  [[nodiscard]] static quat_type unit(vec4 const& v) noexcept {
    T const big = detail::larger(detail::larger(std::fabs(v.x), std::fabs(v.y)),
                                 detail::larger(std::fabs(v.z), std::fabs(v.w)));
    if (!(big > T(0))) {
      return std::isnan(big) ? quat_type(big, big, big, big) : quat_type(T(1), T(0), T(0), T(0));
    }
    vec4 const s = v / big;
    return to_glm(s / std::sqrt(glm::dot(s, s)));
  }

  // The keys checked (finite; values not zero) and, for STEP and LINEAR,
  // normalized; the components curve made by HermiteCurve::from_gltf.
  [[nodiscard]] static std::optional<CurveError> build(std::span<T const> times,
                                                       std::span<T const> xyzw, Interpolation mode,
                                                       std::optional<RotationSampler>& out) {
    auto const raw = static_cast<unsigned>(mode);
    if (raw > static_cast<unsigned>(Interpolation::cubic)) {
      return CurveError{ErrorCode::mode_not_valid, 0, 0, static_cast<double>(raw)};
    }
    std::size_t const keys = times.size();
    std::size_t const per_key = mode == Interpolation::cubic ? 3 : 1;
    if (keys == 0 || xyzw.size() != 4 * per_key * keys) {
      return CurveError{ErrorCode::value_count_mismatch, 4 * per_key * keys, xyzw.size(),
                        static_cast<double>(4 * per_key)};
    }
    if (auto e = detail::check_knots(times, keys, false)) {
      return e;
    }
    detail::Buffer<vec4> values(per_key * keys);
    for (std::size_t i = 0; i < values.size(); ++i) {
      std::size_t const key = i / per_key;
      for (glm::length_t c = 0; c < 4; ++c) {
        T const v = xyzw[4 * i + static_cast<std::size_t>(c)];
        if (!std::isfinite(v)) {
          // The error names components w, x, y, z as 0 to 3.
          return CurveError{ErrorCode::key_not_finite, key, static_cast<std::size_t>((c + 1) % 4),
                            static_cast<double>(v)};
        }
        values[i][c] = v;
      }
      bool const is_value = per_key == 1 || i % 3 == 1;
      if (is_value) {
        vec4 const& q = values[i];
        T const big = detail::larger(detail::larger(std::fabs(q.x), std::fabs(q.y)),
                                     detail::larger(std::fabs(q.z), std::fabs(q.w)));
        if (!(big > T(0))) {
          return CurveError{ErrorCode::key_zero_length, key, 0, 0};
        }
        if (per_key == 1) {
          vec4 const s = q / big;
          values[i] = s / std::sqrt(glm::dot(s, s));
        }
      }
    }
    CurveError error;
    std::optional<HermiteCurve<4, T, Q>> components =
        HermiteCurve<4, T, Q>::try_from_gltf(times, std::span<vec4 const>(values), mode, &error);
    if (!components) {
      return error;
    }
    out = RotationSampler(std::move(*components), mode);
    return std::nullopt;
  }

  HermiteCurve<4, T, Q> components_;
  Interpolation mode_ = Interpolation::cubic;
};

CRSPLINE_NAMESPACE_END
