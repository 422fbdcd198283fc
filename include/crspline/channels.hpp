/// @file
/// @brief `crspline::Channels`: many scalar channels on shared keys (morph-target weights,
/// baked clips, motion capture), all evaluated from one segment lookup.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "concepts.hpp"
#include "config.hpp"
#include "cursor.hpp"
#include "detail/algorithm.hpp"
#include "detail/catmull_rom.hpp"
#include "detail/glm_vectors.hpp"
#include "detail/hermite_evaluate.hpp"
#include "detail/memory.hpp"
#include "detail/power_form.hpp"
#include "detail/segment_lookup.hpp"
#include "detail/validation.hpp"
#include "error.hpp"
#include "hermite_curve.hpp"
#include "options.hpp"

CRSPLINE_NAMESPACE_BEGIN

/// @brief M scalar channels on one set of keys: channel c is the curve through
/// values[k * M + c] at knots[k], all interpolated alike.
///
/// Each channel is exactly the `HermiteCurve<1, T>` that `channel(c)` returns
/// (the same knots, values, tangents and interpolation); `evaluate(x, out)`
/// finds x's segment once and writes all M values in one loop over the
/// channels. Outside [t_min(), t_max()] the end values hold (every derivative
/// zero); NaN gives NaN in every channel. Evaluation is `noexcept`,
/// allocation-free and safe from many threads on a const object.
/// @tparam T floating-point scalar type of knots and values
template <scalar T = float>
class Channels {
 public:
  /// @brief The scalar type.
  using value_type = T;
  /// @brief The type `channel(c)` returns.
  using curve_type = HermiteCurve<1, T>;

  /// @brief Channels by the key-frame Catmull-Rom rule: at interior key k the
  /// slope 2 kappa (v(k+1) - v(k-1)) / (x(k+1) - x(k-1)), at the ends kappa
  /// times the end chord's slope (`CatmullRomCurve` on these knots).
  /// @param knots one per key, finite and strictly increasing (at least 2)
  /// @param values row-major: key k's M values at k * M .. k * M + M - 1
  /// @param channel_count M, at least 1
  /// @param kappa the tangent scale, finite (0.5: Catmull-Rom)
  /// @throws InvalidCurveError (a std::invalid_argument) naming the rule, the key and the channel
  Channels(std::span<T const> knots, std::span<T const> values, std::size_t channel_count,
           T kappa = T(0.5)) {
    raise_if(build_catmull_rom(knots, values, channel_count, kappa));
  }

  /// @brief Channels with the caller's tangents, broken or not, row-major as the values:
  /// segment k leaves key k with `out_tangents` and arrives at key k + 1 with
  /// `in_tangents`, both derivatives with respect to the parameter.
  /// @throws InvalidCurveError (a std::invalid_argument) naming the rule, the key and the channel
  Channels(std::span<T const> knots, std::span<T const> values, std::span<T const> in_tangents,
           std::span<T const> out_tangents, std::size_t channel_count) {
    raise_if(build_given(knots, values, in_tangents, out_tangents, channel_count));
  }

  /// @brief A copy; its lookup reads its own buckets.
  Channels(Channels const& other)
      : knots_(other.knots_),
        values_(other.values_),
        in_tangents_(other.in_tangents_),
        out_tangents_(other.out_tangents_),
        power_(other.power_),
        buckets_(other.buckets_),
        index_(other.index_),
        channels_(other.channels_),
        stride_(other.stride_),
        mode_(other.mode_) {
    index_.rebind(buckets_);
  }
  /// @brief Moves the channels; the source is left empty and evaluates to NaN.
  Channels(Channels&& other) noexcept = default;
  /// @brief Copy assignment, through a copy.
  Channels& operator=(Channels const& other) {
    if (this != &other) {
      *this = Channels(other);
    }
    return *this;
  }
  /// @brief Move assignment.
  Channels& operator=(Channels&& other) noexcept = default;
  ~Channels() = default;

  /// @brief Non-throwing construction with the caller's tangents.
  /// @param knots the knots
  /// @param values the values, row-major
  /// @param in_tangents the derivatives arriving at each key, row-major
  /// @param out_tangents the derivatives leaving each key, row-major
  /// @param channel_count M
  /// @param error if not null, receives the error when construction is refused
  /// @return the channels, or an empty optional on invalid input
  [[nodiscard]] static std::optional<Channels> try_create(
      std::span<T const> knots, std::span<T const> values, std::span<T const> in_tangents,
      std::span<T const> out_tangents, std::size_t channel_count, CurveError* error = nullptr) {
    Channels c;
    return c.adopt(c.build_given(knots, values, in_tangents, out_tangents, channel_count), error);
  }

  /// @brief Non-throwing construction by the Catmull-Rom rule.
  /// @param knots the knots, as for the throwing constructor
  /// @param values the values, as for the throwing constructor
  /// @param channel_count M
  /// @param kappa the tangent scale
  /// @param error if not null, receives the error when construction is refused
  /// @return the channels, or an empty optional on invalid input
  [[nodiscard]] static std::optional<Channels> try_create(std::span<T const> knots,
                                                          std::span<T const> values,
                                                          std::size_t channel_count,
                                                          T kappa = T(0.5),
                                                          CurveError* error = nullptr) {
    Channels c;
    return c.adopt(c.build_catmull_rom(knots, values, channel_count, kappa), error);
  }

  /// @brief A glTF 2.0 morph-target weights sampler, read in place: M weights
  /// per key for STEP (`constant`) and LINEAR, 3 M for CUBICSPLINE (M
  /// in-tangents, M values, M out-tangents), as the output accessor stores them.
  ///
  /// The specification's interpolation channel by channel (see
  /// `HermiteCurve::from_gltf`); the end values hold outside the key range;
  /// a single key is a constant, on the knots times[0] and times[0] + 1.
  /// @throws InvalidCurveError (a std::invalid_argument) naming the rule, the key and the channel
  [[nodiscard]] static Channels from_gltf(std::span<T const> times, std::span<T const> values,
                                          std::size_t channel_count, Interpolation mode) {
    CurveError error;
    std::optional<Channels> c = try_from_gltf(times, values, channel_count, mode, &error);
    if (!c) {
      detail::raise(error);
    }
    return std::move(*c);
  }

  /// @brief Non-throwing `from_gltf`.
  /// @param times the sampler's input accessor
  /// @param values the sampler's output accessor
  /// @param channel_count M, the number of morph targets
  /// @param mode `constant` (STEP), `linear` (LINEAR) or `cubic` (CUBICSPLINE)
  /// @param error if not null, receives the error when construction is refused
  /// @return the channels, or an empty optional on invalid input
  [[nodiscard]] static std::optional<Channels> try_from_gltf(std::span<T const> times,
                                                             std::span<T const> values,
                                                             std::size_t channel_count,
                                                             Interpolation mode,
                                                             CurveError* error = nullptr) {
    Channels c;
    return c.adopt(c.build_gltf(times, values, channel_count, mode), error);
  }

  /// @brief M, the number of channels.
  [[nodiscard]] std::size_t channel_count() const noexcept { return channels_; }
  /// @brief The number of keys.
  [[nodiscard]] std::size_t key_count() const noexcept { return knots_.size(); }
  /// @brief The knots, one per key.
  [[nodiscard]] std::span<T const> knots() const noexcept { return knots_; }
  /// @brief The first knot.
  [[nodiscard]] T t_min() const noexcept { return knots_.empty() ? nan() : knots_.front(); }
  /// @brief The last knot.
  [[nodiscard]] T t_max() const noexcept { return knots_.empty() ? nan() : knots_.back(); }
  /// @brief How every segment is interpolated.
  [[nodiscard]] Interpolation interpolation() const noexcept { return mode_; }

  /// @brief Writes the M values at x into out[0 .. M-1], from one lookup.
  /// @pre out.size() >= channel_count(); only the first min(out.size(), M) are written
  void evaluate(T x, std::span<T> out) const noexcept {
    std::size_t at = 0;
    write<0>(x, out, at);
  }

  /// @brief `evaluate(x, out)` from a cursor: O(1) when x stays in the
  /// cursor's segment or moves to a neighbour (playback); the same values.
  void evaluate(T x, std::span<T> out, Cursor& cursor) const noexcept {
    write<0>(x, out, cursor.segment);
  }

  /// @brief Writes the Order-th derivatives at x (with respect to the parameter).
  /// @tparam Order 1 (the default), 2 or 3; 0 is `evaluate`
  template <int Order = 1>
  requires derivative_order<Order>
  void derivative(T x, std::span<T> out) const noexcept {
    std::size_t at = 0;
    write<Order>(x, out, at);
  }

  /// @brief `derivative<Order>(x, out)` from a cursor.
  template <int Order = 1>
  requires derivative_order<Order>
  void derivative(T x, std::span<T> out, Cursor& cursor) const noexcept {
    write<Order>(x, out, cursor.segment);
  }

  /// @brief Writes the M values at each parameter of xs: row i of out
  /// (out[i * M .. i * M + M - 1]) holds those at xs[i]. Any order; in order
  /// is fastest (a cursor follows the parameters).
  /// @throws std::invalid_argument if out.size() != xs.size() * M, before writing anything
  void evaluate(std::span<T const> xs, std::span<T> out) const {
    if (out.size() != xs.size() * channels_) {
      detail::raise_size_mismatch("Channels::evaluate", xs.size() * channels_, out.size());
    }
    Cursor cursor;
    for (std::size_t i = 0; i < xs.size(); ++i) {
      write<0>(xs[i], out.subspan(i * channels_, channels_), cursor.segment);
    }
  }

  /// @brief Channel c as a curve of its own: the same knots, values,
  /// tangents and interpolation, so the same values.
  /// @pre c < channel_count()
  /// @throws std::invalid_argument if c is not a channel
  [[nodiscard]] curve_type channel(std::size_t c) const {
    if (c >= channels_) {
      detail::raise_argument("Channels::channel: no such channel", static_cast<double>(c));
    }
    std::size_t const n = knots_.size();
    using V = glm::vec<1, T>;
    std::vector<V> p(n);
    std::vector<V> in(n);
    std::vector<V> out(n);
    for (std::size_t k = 0; k < n; ++k) {
      p[k] = V(values_[k * stride_ + c]);
      in[k] = V(in_tangents_[k * stride_ + c]);
      out[k] = V(out_tangents_[k * stride_ + c]);
    }
    if (mode_ == Interpolation::cubic) {
      return curve_type(knots_, p, in, out);
    }
    std::vector<Interpolation> const modes(n, mode_);
    return curve_type(knots_, p, in, out, modes);
  }

 private:
  // Channels a chunk at a time, so that each chunk is one vector loop of
  // fixed length at any optimization level; rows are padded to whole chunks.
  static constexpr std::size_t chunk = 8;

  Channels() = default;

  static constexpr T nan() noexcept { return detail::quiet_nan<T>(); }

  static void raise_if(std::optional<CurveError> const& e) {
    if (e) {
      detail::raise(*e);
    }
  }

  std::optional<Channels> adopt(std::optional<CurveError> const& e, CurveError* error) {
    if (e) {
      if (error != nullptr) {
        *error = *e;
      }
      return std::nullopt;
    }
    return std::move(*this);
  }

  // Row j of a table of rows of stride_ values.
  [[nodiscard]] static T const* row(detail::Buffer<T> const& table, std::size_t stride,
                                    std::size_t j) noexcept {
    return table.data() + j * stride;
  }

  // The derivative Order of every channel at x into out: held ends outside
  // the domain, the segment's power rows by Horner inside, the last key's
  // values exactly at t_max (where the derivatives are the last segment's).
  template <int Order>
  void write(T x, std::span<T> out, std::size_t& at) const noexcept {
    std::size_t const m = detail::smaller(out.size(), channels_);
    if (knots_.empty() || std::isnan(x)) {
      detail::fill(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(m), nan());
      return;
    }
    T const lo = knots_.front();
    T const hi = knots_.back();
    if (x < lo || x > hi) {
      if constexpr (Order == 0) {
        T const* const end = row(values_, stride_, x < lo ? 0 : knots_.size() - 1);
        detail::copy(end, end + m, out.begin());
      } else {
        detail::fill(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(m), T(0));
      }
      return;
    }
    if constexpr (Order == 0) {
      if (x == hi) {
        T const* const last = row(values_, stride_, knots_.size() - 1);
        detail::copy(last, last + m, out.begin());
        return;
      }
    }
    std::size_t const j = detail::find_near(std::span<T const>(knots_), index_, x, at);
    write_segment<Order>(j, x, out.data(), m);
  }

  // Segment j's channels at x, a chunk at a time: the power rows a1..a3 by
  // Horner from the values' row a0, then the chain rule.
  template <int Order>
  void write_segment(std::size_t j, T x, T* out, std::size_t m) const noexcept {
    T const k0 = knots_[j];
    T const h = knots_[j + 1] - k0;
    T const t = (x - k0) / h;
    T const* const a0 = row(values_, stride_, j);
    T const* const a = row(power_, 3 * stride_, j);
    std::size_t c = 0;
    for (; c + chunk <= m; c += chunk) {
      chunk_at<Order>(a0 + c, a + c, t, h, out + c);
    }
    if (c < m) {
      std::array<T, chunk> rest{};
      chunk_at<Order>(a0 + c, a + c, t, h, rest.data());
      detail::copy(rest.begin(), rest.begin() + static_cast<std::ptrdiff_t>(m - c), out + c);
    }
  }

  template <int Order>
  void chunk_at(T const* a0, T const* a, T t, T h, T* out) const noexcept {
    using axis = glm::vec<1, T>;
    for (std::size_t i = 0; i < chunk; ++i) {
      std::array<axis, 3> const upper{axis(a[i]), axis(a[stride_ + i]), axis(a[2 * stride_ + i])};
      axis const v = detail::evaluate_power<Order>(axis(a0[i]), upper, t);
      out[i] = detail::chain_rule<Order>(v, h).x;
    }
  }

  [[nodiscard]] std::optional<CurveError> build_catmull_rom(std::span<T const> knots,
                                                            std::span<T const> values,
                                                            std::size_t channel_count, T kappa) {
    if (!std::isfinite(kappa)) {
      return refuse({ErrorCode::kappa_not_finite, 0, 0, static_cast<double>(kappa)});
    }
    if (auto e = check_shape(knots.size(), values.size(), channel_count, 1)) {
      return e;
    }
    // The values first, so that a bad one is named rather than the tangents it spoils.
    for (std::size_t i = 0; i < values.size(); ++i) {
      if (!std::isfinite(values[i])) {
        return refuse({ErrorCode::channel_value_not_finite, i / channel_count, i % channel_count,
                       static_cast<double>(values[i])});
      }
    }
    // The rule, channel by channel, on a column copied out.
    std::size_t const n = knots.size();
    if (auto e = detail::check_knots(knots, n, false)) {
      return refuse(*e);
    }
    using V = glm::vec<1, T>;
    detail::Buffer<V> column(n);
    detail::Buffer<V> slope(n);
    detail::Buffer<T> tangents(values.size());
    CurveOptions<T> const options{.kappa = kappa};
    for (std::size_t c = 0; c < channel_count; ++c) {
      for (std::size_t k = 0; k < n; ++k) {
        column[k] = V(values[k * channel_count + c]);
      }
      detail::catmull_rom_tangents(std::span<V const>(column), knots, options, std::span<V>(slope));
      for (std::size_t k = 0; k < n; ++k) {
        tangents[k * channel_count + c] = slope[k].x;
      }
    }
    std::span<T const> const t(tangents);
    return build(knots, values, t, t, channel_count, Interpolation::cubic, 1);
  }

  [[nodiscard]] std::optional<CurveError> build_given(std::span<T const> knots,
                                                      std::span<T const> values,
                                                      std::span<T const> in_tangents,
                                                      std::span<T const> out_tangents,
                                                      std::size_t channel_count) {
    if (auto e = check_shape(knots.size(), values.size(), channel_count, 1)) {
      return e;
    }
    for (std::span<T const> tangents : {in_tangents, out_tangents}) {
      if (tangents.size() != values.size()) {
        return refuse({ErrorCode::tangent_count_mismatch, values.size(), tangents.size(), 0});
      }
    }
    return build(knots, values, in_tangents, out_tangents, channel_count, Interpolation::cubic, 1);
  }

  [[nodiscard]] std::optional<CurveError> build_gltf(std::span<T const> times,
                                                     std::span<T const> values,
                                                     std::size_t channel_count,
                                                     Interpolation mode) {
    auto const raw = static_cast<unsigned>(mode);
    if (raw > static_cast<unsigned>(Interpolation::cubic)) {
      return refuse({ErrorCode::mode_not_valid, 0, 0, static_cast<double>(raw)}, true);
    }
    std::size_t const per_key = mode == Interpolation::cubic ? 3 : 1;
    if (auto e = check_shape(times.size(), values.size(), channel_count, per_key, true)) {
      return e;
    }
    std::size_t const value_at = mode == Interpolation::cubic ? 1 : 0;
    if (times.size() == 1) {
      if (auto e = detail::check_knots(times, 1, false)) {
        return refuse(*e, true);
      }
      T const once[2] = {times[0], times[0] + T(1)};
      detail::Buffer<T> twice(2 * channel_count);
      for (std::size_t c = 0; c < channel_count; ++c) {
        twice[c] = twice[channel_count + c] = values[value_at * channel_count + c];
      }
      detail::Buffer<T> const zero(2 * channel_count, T(0));
      return build(once, twice, zero, zero, channel_count, Interpolation::constant, 1, true);
    }
    if (mode != Interpolation::cubic) {
      detail::Buffer<T> const zero(values.size(), T(0));
      return build(times, values, zero, zero, channel_count, mode, 1, true);
    }
    // In place: in-tangents, values and out-tangents are every third row.
    return build(times, values.subspan(channel_count), values, values.subspan(2 * channel_count),
                 channel_count, mode, 3, true);
  }

  [[nodiscard]] static std::optional<CurveError> refuse(CurveError e, bool gltf = false) {
    e.source = gltf ? "crspline::Channels::from_gltf" : "crspline::Channels";
    return e;
  }

  // M >= 1 and values a whole number of keys of per_key rows of M, one key per knot.
  [[nodiscard]] static std::optional<CurveError> check_shape(std::size_t knots, std::size_t values,
                                                             std::size_t channel_count,
                                                             std::size_t per_key,
                                                             bool gltf = false) {
    if (channel_count == 0 || values % channel_count != 0) {
      return refuse({ErrorCode::channel_count_not_valid, values, channel_count, 0}, gltf);
    }
    if (values != knots * per_key * channel_count || knots == 0) {
      return refuse({ErrorCode::value_count_mismatch, knots * per_key * channel_count, values,
                     static_cast<double>(per_key * channel_count)},
                    gltf);
    }
    if (!gltf && knots < 2) {
      return refuse({ErrorCode::too_few_points, 2, knots, 0});
    }
    return std::nullopt;
  }

  // The shared construction, once the callers have checked the counts: knots
  // checked, each key's row of values and tangents (row k at k * step * M in
  // its own span) checked and copied into padded rows, the power rows made,
  // the lookup built. Built into locals, so a refusal leaves the object as it was.
  [[nodiscard]] std::optional<CurveError> build(std::span<T const> knots, std::span<T const> values,
                                                std::span<T const> in_tangents,
                                                std::span<T const> out_tangents,
                                                std::size_t channel_count, Interpolation mode,
                                                std::size_t step, bool gltf = false) {
    std::size_t const n = knots.size();
    std::size_t const m = channel_count;
    if (auto e = detail::check_knots(knots, n, false)) {
      return refuse(*e, gltf);
    }
    if (!detail::KnotIndex<T>::spans(knots)) {
      return refuse({ErrorCode::not_representable, n - 2, 0, 0}, gltf);
    }
    std::size_t const stride = (m + chunk - 1) / chunk * chunk;
    detail::Buffer<T> p(n * stride, T(0));
    detail::Buffer<T> in(n * stride, T(0));
    detail::Buffer<T> out(n * stride, T(0));
    for (std::size_t k = 0; k < n; ++k) {
      for (std::size_t c = 0; c < m; ++c) {
        std::size_t const from = k * step * m + c;
        T const entries[3] = {values[from], in_tangents[from], out_tangents[from]};
        for (std::size_t which = 0; which < 3; ++which) {
          if (!std::isfinite(entries[which])) {
            CurveError e{ErrorCode::channel_value_not_finite, k, c,
                         static_cast<double>(entries[which])};
            e.lower = static_cast<double>(which);
            return refuse(e, gltf);
          }
        }
        p[k * stride + c] = values[from];
        in[k * stride + c] = in_tangents[from];
        out[k * stride + c] = out_tangents[from];
      }
    }
    // Power rows a1, a2, a3 of each segment: the arithmetic of every other
    // curve's power form (moded_power, make_power), so channel(c) agrees.
    std::size_t const segments = n - 1;
    detail::Buffer<T> power(segments * 3 * stride, T(0));
    using axis = glm::vec<1, T>;
    for (std::size_t j = 0; j < segments; ++j) {
      T const h = knots[j + 1] - knots[j];
      T* const a = power.data() + j * 3 * stride;
      for (std::size_t c = 0; c < m; ++c) {
        T const p0 = p[j * stride + c];
        T const p1 = p[(j + 1) * stride + c];
        if (mode == Interpolation::cubic) {
          detail::PowerSegment<1, T, glm::defaultp> const s =
              detail::hermite_to_power(axis(p0), axis(h * out[j * stride + c]), axis(p1),
                                       axis(h * in[(j + 1) * stride + c]));
          a[c] = s[1].x;
          a[stride + c] = s[2].x;
          a[2 * stride + c] = s[3].x;
        } else {
          a[c] = mode == Interpolation::linear ? p1 - p0 : T(0);
          // The tangents a held or linear segment reports, as HermiteCurve's.
          T const slope = mode == Interpolation::linear ? (p1 - p0) / h : T(0);
          out[j * stride + c] = slope;
          in[(j + 1) * stride + c] = slope;
        }
      }
    }
    detail::Buffer<T> x(knots.begin(), knots.end());
    detail::Buffer<typename detail::KnotIndex<T>::Bucket> buckets(
        detail::KnotIndex<T>::bucket_count(segments));
    using Bucket = typename detail::KnotIndex<T>::Bucket;
    detail::KnotIndex<T> const index{std::span<T const>(x), std::span<Bucket>(buckets)};
    knots_ = std::move(x);
    values_ = std::move(p);
    in_tangents_ = std::move(in);
    out_tangents_ = std::move(out);
    power_ = std::move(power);
    buckets_ = std::move(buckets);
    index_ = index;
    index_.rebind(buckets_);
    channels_ = m;
    stride_ = stride;
    mode_ = mode;
    return std::nullopt;
  }

  detail::Buffer<T> knots_;
  detail::Buffer<T> values_;        // key k's channels at k * stride_
  detail::Buffer<T> in_tangents_;   // the same rows
  detail::Buffer<T> out_tangents_;  // the same rows
  detail::Buffer<T> power_;         // segment j's rows a1, a2, a3 at 3 j stride_
  detail::Buffer<typename detail::KnotIndex<T>::Bucket> buckets_;
  detail::KnotIndex<T> index_;
  std::size_t channels_ = 0;
  std::size_t stride_ = 0;
  Interpolation mode_ = Interpolation::cubic;
};

CRSPLINE_NAMESPACE_END
