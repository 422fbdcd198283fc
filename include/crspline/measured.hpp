/// @file
/// @brief `crspline::Measured`: a curve with its arc-length table and box tree, for arc
/// length, constant-speed sampling, closest points and bounds.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <span>
#include <type_traits>
#include <utility>
#include <vector>

#include "concepts.hpp"
#include "config.hpp"
#include "detail/arc_length.hpp"
#include "detail/closest_point.hpp"
#include "detail/glm_vectors.hpp"
#include "detail/scaling.hpp"
#include "detail/segment_boxes.hpp"
#include "detail/segment_lookup.hpp"
#include "detail/vec_math.hpp"
#include "error.hpp"

namespace crspline {
inline namespace CRSPLINE_ISA_NAMESPACE {

/// @brief What `Measured::closest` returns.
/// @tparam L dimension of the GLM vectors (1 to 4)
/// @tparam T floating-point scalar type
/// @tparam Q GLM qualifier
template <glm::length_t L, scalar T, glm::qualifier Q = glm::defaultp>
struct ClosestPoint {
  T parameter;              ///< the curve parameter of the closest point
  glm::vec<L, T, Q> point;  ///< the closest point, `position(parameter)`
  T distance;               ///< its Euclidean distance from the query
};

/// @brief An axis-aligned box, as `Measured::bounds` returns it.
/// @tparam L dimension of the GLM vectors (1 to 4)
/// @tparam T floating-point scalar type
/// @tparam Q GLM qualifier
template <glm::length_t L, scalar T, glm::qualifier Q = glm::defaultp>
struct Box {
  glm::vec<L, T, Q> min;  ///< the smallest coordinate on each axis
  glm::vec<L, T, Q> max;  ///< the largest coordinate on each axis
};

/// @brief The default relative tolerance of arc lengths: 1e-6 for float, 1e-10 otherwise.
/// @tparam T floating-point scalar type
template <scalar T>
inline constexpr T default_length_tolerance = std::is_same_v<T, float> ? T(1e-6) : T(1e-10);

/// @brief The tightest relative tolerance `Measured::length(x0, x1, tolerance)`
/// works to, 8 machine epsilons: tighter requests (and NaN) are raised to it.
/// @tparam T floating-point scalar type
template <scalar T>
inline constexpr T minimum_length_tolerance = T(8) * std::numeric_limits<T>::epsilon();

/// @brief A curve together with what its geometry queries need: an arc-length
/// table, the speed minima of each segment, a tree of segment boxes and the
/// curve's exact bounds.
///
/// It is publicly the curve, so every evaluation call works unchanged; build
/// it from a curve, copied or moved: `crspline::Measured m(curve)`. The tables
/// are computed once, at construction (linear in the number of segments); no
/// query allocates, and all are `noexcept` and safe from many threads on a
/// const object.
///
/// Lengths and closest points are computed on coordinates scaled by powers of
/// two (exact), so squared speeds and distances neither overflow on huge
/// curves nor underflow on tiny ones: every curve whose coordinates are
/// normal numbers is measured to the stated tolerance.
///
/// @tparam Curve any `piecewise_curve`, for example `CatmullRomCurve<3, double>`
template <piecewise_curve Curve>
class Measured : public Curve {
 public:
  /// @brief The curve type measured.
  using curve_type = Curve;
  /// @brief The scalar type.
  using value_type = typename Curve::value_type;
  /// @brief The GLM vector type.
  using vec_type = typename Curve::vec_type;

 private:
  using T = value_type;
  static constexpr glm::length_t L = detail::vec_traits<vec_type>::length;
  static constexpr glm::qualifier Q = detail::vec_traits<vec_type>::qualifier;

 public:
  /// @brief Measures a copy of `curve`.
  /// @throws InvalidCurveError when the curve's arc length overflows T
  explicit Measured(Curve const& curve) : Curve(curve) {
    if (auto e = measure()) {
      detail::raise(*e);
    }
  }

  /// @brief Measures `curve`, taking it over.
  /// @throws InvalidCurveError when the curve's arc length overflows T
  explicit Measured(Curve&& curve) : Curve(std::move(curve)) {
    if (auto e = measure()) {
      detail::raise(*e);
    }
  }

  /// @brief Non-throwing construction, for builds without exceptions.
  /// @param curve the curve to measure
  /// @param error if not null, receives the error when the length overflows T
  /// @return the measured curve, or an empty optional
  [[nodiscard]] static std::optional<Measured> try_create(Curve curve,
                                                          CurveError* error = nullptr) {
    Measured m(std::move(curve), Unchecked{});
    if (auto e = m.measure()) {
      if (error != nullptr) {
        *error = *e;
      }
      return std::nullopt;
    }
    return m;
  }

  /// @brief The whole curve's arc length, computed once at construction to a
  /// relative error of about `default_length_tolerance<T>`.
  [[nodiscard]] T length() const noexcept { return arc_.empty() ? quiet_nan() : arc_.back(); }

  /// @brief The arc length between parameters x0 and x1, negative when x1 < x0.
  ///
  /// An open curve clamps both to the domain. On a loop they may lie on any
  /// lap: the length counts the laps between them, so a car that went from
  /// t_min() round twice and on to x has driven 2 length() + length(t_min(), x).
  /// @param x0 where to start
  /// @param x1 where to end
  /// @param tolerance relative error wanted; pieces of whole segments reuse the
  ///   construction-time lengths when it is not tighter than the default. NaN and
  ///   values below `minimum_length_tolerance<T>` are raised to that minimum.
  [[nodiscard]] T length(T x0, T x1, T tolerance = default_length_tolerance<T>) const noexcept {
    if (arc_.empty() || std::isnan(x0) || std::isnan(x1)) {
      return quiet_nan();
    }
    tolerance = std::fmax(tolerance, minimum_length_tolerance<T>);
    if (this->closed() && !(inside(x0) && inside(x1))) {
      if (!std::isfinite(x0) || !std::isfinite(x1)) {
        return quiet_nan();
      }
      Lap const a = lap(x0);
      Lap const b = lap(x1);
      return (b.count - a.count) * arc_.back() + length(a.x, b.x, tolerance);
    }
    T sign(1);
    if (x1 < x0) {
      std::swap(x0, x1);
      sign = T(-1);
    }
    std::span<T const> const k = this->knots();
    x0 = std::clamp(x0, k.front(), k.back());
    x1 = std::clamp(x1, k.front(), k.back());
    std::size_t const j0 = this->find_segment(x0);
    std::size_t const j1 = this->find_segment(x1);
    bool const reuse = tolerance >= default_length_tolerance<T>;
    T const scale = arc_.back() / T(segments());
    auto const piece = [&](std::size_t j, T a, T b) {
      T const seg = arc_[j + 1] - arc_[j];
      if (reuse && a == T(0) && b == T(1)) {
        return seg;
      }
      return detail::segment_length(velocity(j), minima_[j], a, b,
                                    tolerance * std::fmax(seg, scale));
    };
    if (j0 == j1) {
      return sign * piece(j0, local(j0, x0), local(j0, x1));
    }
    T total = piece(j0, local(j0, x0), T(1)) + piece(j1, T(0), local(j1, x1));
    if (reuse) {
      // The whole segments between are in the table: no loop over them.
      total += arc_[j1] - arc_[j0 + 1];
    } else {
      for (std::size_t j = j0 + 1; j < j1; ++j) {
        total += piece(j, T(0), T(1));
      }
    }
    return sign * total;
  }

  /// @brief The parameter at arc length s from the start: the inverse of
  /// `length(t_min(), x)`, NaN for NaN.
  ///
  /// An open curve clamps s to [0, length()] (the ends exactly). On a loop
  /// any s is a distance driven: s = k length() + r gives the parameter k
  /// laps on, t_min() + k (t_max() - t_min()) plus that of r (negative s
  /// drives backwards), which `position` wraps. Safeguarded Newton on the
  /// exact speed inside the segment the construction-time length table points to.
  [[nodiscard]] T parameter_at_length(T s) const noexcept {
    if (arc_.empty() || std::isnan(s)) {
      return quiet_nan();
    }
    T const total = arc_.back();
    if (this->closed() && total > T(0) && !(s >= T(0) && s < total)) {
      if (!std::isfinite(s)) {
        return quiet_nan();
      }
      detail::Laps<T> const laps = detail::whole_laps(s, total);
      return laps.count * (this->t_max() - this->t_min()) + parameter_in_lap(laps.rest);
    }
    return parameter_in_lap(s);
  }

  /// @brief Writes out.size() points evenly spaced by arc length, both ends
  /// included exactly (one point: the start). Allocation-free.
  ///
  /// Consecutive points are length() / (out.size() - 1) apart along the
  /// curve, to the default length tolerance.
  void sample_by_length(std::span<vec_type> out) const noexcept {
    std::size_t const n = out.size();
    if (n == 0) {
      return;
    }
    if (arc_.empty() || n == 1) {
      out[0] = this->position(this->t_min());
      std::fill(out.begin() + 1, out.end(), vec_type(quiet_nan()));
      return;
    }
    T const total = arc_.back();
    std::size_t const last = segments() - 1;
    std::size_t j = 0;
    detail::Velocity<L, T, Q> v = velocity(0);
    T t(0);  // where the previous point was found in segment j
    T g(0);  // the arc length from the start of segment j to t
    out[0] = this->position(this->t_min());
    for (std::size_t i = 1; i + 1 < n; ++i) {
      T const s = total * (T(i) / T(n - 1));
      if (j < last && s >= arc_[j + 1]) {
        while (j < last && s >= arc_[j + 1]) {
          ++j;
        }
        v = velocity(j);
        t = T(0);
        g = T(0);
      }
      std::array<T, 2> const found =
          detail::solve_length(v, minima_[j], s - arc_[j], length_tolerance(j), t, g);
      t = found[0];
      g = found[1];
      out[i] = this->position(at_local(j, t));
    }
    out[n - 1] = this->position(this->t_max());
  }

  /// @brief The point of the curve nearest q, exactly: per segment, the roots
  /// of (c(t) - q) . c'(t) (degree 5) and the ends, over the segments whose
  /// box (that of its Bezier control points, which holds it) is nearer than
  /// the best point found so far, found
  /// through a tree of boxes over consecutive segments (O(log n) typical;
  /// every segment when all are equally near, as at the centre of a circle).
  ///
  /// NaN in q gives NaN members. Coordinates are scaled by a power of two
  /// before squaring, so any finite q and curve give the nearest point; a
  /// distance beyond T's range saturates at the largest finite T.
  [[nodiscard]] ClosestPoint<L, T, Q> closest(vec_type const& q) const noexcept {
    if (arc_.empty() || !detail::all_finite(q)) {
      return {quiet_nan(), vec_type(quiet_nan()), quiet_nan()};
    }
    T magnitude(0);
    for (glm::length_t c = 0; c < L; ++c) {
      magnitude = std::fmax(magnitude, std::fmax(std::fabs(q[c]), std::fabs(tree_.lo()[c])));
      magnitude = std::fmax(magnitude, std::fabs(tree_.hi()[c]));
    }
    T const s = detail::PowerOfTwo<T>::for_magnitude(magnitude).factor;
    std::array<T, 2> best{T(0), std::numeric_limits<T>::infinity()};
    std::size_t best_j = 0;
    tree_.query(
        box_lo_, box_hi_, q, s, [&] { return best[1]; },
        [&](std::size_t j) {
          std::array<T, 2> const candidate =
              detail::closest_on_segment(this->segment(j).to_power(), q, s);
          if (candidate[1] < best[1]) {
            best = candidate;
            best_j = j;
          }
        });
    T x = at_local(best_j, best[0]);
    if (this->closed() && x == this->t_max()) {
      x = this->t_min();  // the seam: the loop's parameter starts there
    }
    vec_type const point = this->position(x);
    // A distance beyond T's range (coordinates near its maximum) saturates.
    return {x, point, std::fmin(detail::robust_length(point - q), std::numeric_limits<T>::max())};
  }

  /// @brief The exact axis-aligned bounding box of the whole curve (not of
  /// its points: Catmull-Rom curves overshoot them).
  [[nodiscard]] Box<L, T, Q> bounds() const noexcept {
    if (arc_.empty()) {
      return {vec_type(quiet_nan()), vec_type(quiet_nan())};
    }
    return bounds_;
  }

 private:
  struct Unchecked {};
  Measured(Curve&& curve, [[maybe_unused]] Unchecked tag) : Curve(std::move(curve)) {}

  static constexpr T quiet_nan() noexcept { return std::numeric_limits<T>::quiet_NaN(); }

  [[nodiscard]] bool inside(T x) const noexcept { return x >= this->t_min() && x <= this->t_max(); }

  // A loop's parameter x as whole laps from t_min() and the parameter in
  // [t_min(), t_max()) it reaches on its lap.
  struct Lap {
    T count;
    T x;
  };
  [[nodiscard]] Lap lap(T x) const noexcept {
    T const lo = this->t_min();
    detail::Laps<T> const laps = detail::whole_laps(x - lo, this->t_max() - lo);
    return {laps.count, std::min(lo + laps.rest, this->t_max())};
  }

  [[nodiscard]] std::size_t segments() const noexcept { return arc_.size() - 1; }

  [[nodiscard]] detail::Velocity<L, T, Q> velocity(std::size_t j) const noexcept {
    return detail::Velocity<L, T, Q>(this->segment(j).to_power());
  }

  // Builds the tables; on failure they stay empty.
  [[nodiscard]] std::optional<CurveError> measure() {
    std::size_t const count = this->segment_count();
    if (count == 0) {
      return std::nullopt;  // a moved-from curve: nothing to measure, queries give NaN
    }
    std::vector<T> arc(count + 1);
    std::vector<detail::SpeedMinima<T>> minima(count);
    std::vector<vec_type> lo(count);
    std::vector<vec_type> hi(count);
    Box<L, T, Q> bounds{this->segment(0).p0, this->segment(0).p0};
    // The chords give the scale of each segment's length cheaply: arc[j + 1]
    // holds segment j's chord until its length replaces it.
    T chords(0);
    for (std::size_t j = 0; j < count; ++j) {
      auto const s = this->segment(j);
      arc[j + 1] = detail::robust_length(s.p1 - s.p0);
      chords += arc[j + 1];
      for (glm::length_t c = 0; c < L; ++c) {
        bounds.min[c] = detail::smaller(bounds.min[c], s.p1[c]);
        bounds.max[c] = detail::larger(bounds.max[c], s.p1[c]);
      }
    }
    // Lengths to the default tolerance, relative to each segment's chord (or
    // to the mean chord, for segments much shorter than it).
    T const tolerance = default_length_tolerance<T>;
    arc[0] = T(0);
    for (std::size_t j = 0; j < count; ++j) {
      auto const power = this->segment(j).to_power();
      detail::Velocity<L, T, Q> const v(power);
      minima[j] = detail::speed_minima(v);
      detail::hull_box(power, lo[j], hi[j]);
      T const scale = std::fmax(arc[j + 1], chords / T(count));
      arc[j + 1] = arc[j] + detail::segment_length(v, minima[j], T(0), T(1), tolerance * scale);
      if (!std::isfinite(arc[j + 1])) {
        return CurveError{ErrorCode::length_not_representable, j, 0, 0};
      }
    }
    // The curve's extremes on each axis are at ends of segments (the points,
    // taken above) or where a segment turns back; only a segment whose hull
    // reaches beyond the extremes so far can move them.
    for (std::size_t j = 0; j < count; ++j) {
      for (glm::length_t c = 0; c < L; ++c) {
        if (lo[j][c] < bounds.min[c] || hi[j][c] > bounds.max[c]) {
          auto const a = this->segment(j).to_power();
          T low;
          T high;
          detail::axis_range<T>({a[0][c], a[1][c], a[2][c], a[3][c]}, low, high);
          bounds.min[c] = detail::smaller(bounds.min[c], low);
          bounds.max[c] = detail::larger(bounds.max[c], high);
        }
      }
    }
    tree_ = detail::BoxTree<L, T, Q>(lo, hi);
    bounds_ = bounds;
    arc_ = std::move(arc);
    minima_ = std::move(minima);
    box_lo_ = std::move(lo);
    box_hi_ = std::move(hi);
    return std::nullopt;
  }

  // The local parameter of x in segment j, and back.
  [[nodiscard]] T local(std::size_t j, T x) const noexcept {
    std::span<T const> const k = this->knots();
    return (x - k[j]) / (k[j + 1] - k[j]);
  }
  [[nodiscard]] T at_local(std::size_t j, T t) const noexcept {
    std::span<T const> const k = this->knots();
    T const k0 = k[j];
    T const k1 = k[j + 1];
    return t >= T(1) ? k1 : std::clamp(k0 + t * (k1 - k0), k0, k1);
  }

  // parameter_at_length for s clamped to [0, length()].
  [[nodiscard]] T parameter_in_lap(T s) const noexcept {
    if (!(s > T(0))) {
      return this->t_min();
    }
    if (!(s < arc_.back())) {
      return this->t_max();
    }
    std::size_t const j = segment_at_length(s);
    std::array<T, 2> const found =
        detail::solve_length(velocity(j), minima_[j], s - arc_[j], length_tolerance(j), T(0), T(0));
    return at_local(j, found[0]);
  }

  // The segment holding arc length s in [0, length()]; the last for length().
  [[nodiscard]] std::size_t segment_at_length(T s) const noexcept {
    auto const first = arc_.begin() + 1;
    auto const last = arc_.end() - 1;
    return static_cast<std::size_t>(std::upper_bound(first, last, s) - first);
  }

  // The absolute tolerance of arc-length solves in segment j.
  [[nodiscard]] T length_tolerance(std::size_t j) const noexcept {
    T const seg = arc_[j + 1] - arc_[j];
    return default_length_tolerance<T> * std::fmax(seg, arc_.back() / T(segments()));
  }

  std::vector<T> arc_;                          // arc length up to each knot
  std::vector<detail::SpeedMinima<T>> minima_;  // where each segment's speed dips
  std::vector<vec_type> box_lo_;                // hull box of each segment
  std::vector<vec_type> box_hi_;
  detail::BoxTree<L, T, Q> tree_;  // over box_lo_, box_hi_
  Box<L, T, Q> bounds_{};          // the exact box of the whole curve
};

/// @brief `crspline::Measured m(curve)` measures a copy of the curve,
/// `crspline::Measured m(std::move(curve))` takes it over.
template <piecewise_curve Curve>
Measured(Curve) -> Measured<Curve>;

}  // namespace CRSPLINE_ISA_NAMESPACE
}  // namespace crspline
