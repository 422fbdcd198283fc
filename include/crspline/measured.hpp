/// @file
/// @brief `crspline::Measured`: a curve with its arc-length table and box tree, for arc
/// length, constant-speed sampling, closest points and bounds.
#pragma once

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
#include "detail/algorithm.hpp"
#include "detail/arc_length.hpp"
#include "detail/closest_point.hpp"
#include "detail/glm_vectors.hpp"
#include "detail/memory.hpp"
#include "detail/scaling.hpp"
#include "detail/segment_boxes.hpp"
#include "detail/segment_lookup.hpp"
#include "detail/vec_math.hpp"
#include "error.hpp"

CRSPLINE_NAMESPACE_BEGIN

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
/// are computed at construction (linear in the number of segments); no
/// query allocates, and all are `noexcept` and safe from many threads on a
/// const object.
///
/// Where the curve has edits (`set_point`, `insert_point`, `erase_point`),
/// Measured has them too and they keep the tables true: each re-measures the
/// few segments the edit changed, then redoes the cheap passes over all
/// segments (prefix sums, bounds, and the box tree: refitted after
/// `set_point`, rebuilt after an insertion or removal). The result equals a
/// fresh `Measured` of the edited curve to the length tolerance (bounds
/// exactly). Edit through the Measured object: editing its curve through a
/// `Curve&` would leave the tables behind.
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

  /// @brief `Curve::set_point(i, p)`, then the tables re-measured where it
  /// changed the curve (see the class comment for the cost).
  /// @throws InvalidCurveError as the curve's edit does, or when the edited
  ///   curve's length overflows T; either way nothing is changed
  void set_point(std::size_t i, vec_type const& p) requires requires(Curve& c) {
    c.set_point(i, p);
  }
  {
    vec_type const old = this->points()[i < this->points().size() ? i : 0];
    Curve::set_point(i, p);
    after_edit(Change::moved, i, [&] { Curve::set_point(i, old); });
  }

  /// @brief `Curve::insert_point(i, p)` (a points-only curve), then the
  /// tables re-measured where it changed the curve.
  /// @throws InvalidCurveError as the curve's edit does, or when the edited
  ///   curve's length overflows T; either way nothing is changed
  void insert_point(std::size_t i, vec_type const& p) requires requires(Curve& c) {
    c.insert_point(i, p);
  }
  {
    make_room();
    Curve::insert_point(i, p);
    after_edit(Change::inserted, i, [&] { Curve::erase_point(i); });
  }

  /// @brief `Curve::insert_point(i, knot, p)` (a key-frame curve), then the
  /// tables re-measured where it changed the curve.
  /// @throws InvalidCurveError as the curve's edit does, or when the edited
  ///   curve's length overflows T; either way nothing is changed
  void insert_point(std::size_t i, T knot, vec_type const& p) requires requires(Curve& c) {
    c.insert_point(i, knot, p);
  }
  {
    make_room();
    Curve::insert_point(i, knot, p);
    after_edit(Change::inserted, i, [&] { Curve::erase_point(i); });
  }

  /// @brief `Curve::erase_point(i)`, then the tables re-measured where it
  /// changed the curve.
  /// @throws InvalidCurveError as the curve's edit does, or when the edited
  ///   curve's length overflows T; either way nothing is changed
  void erase_point(std::size_t i) requires requires(Curve& c) { c.erase_point(i); }
  {
    std::size_t const n = this->points().size();
    vec_type const old = this->points()[i < n ? i : 0];
    T const knot = i < n ? this->knots()[i] : T(0);
    Curve::erase_point(i);
    after_edit(Change::erased, i, [&] {
      if constexpr (requires(Curve & c) { c.keyed(); }) {
        if (this->keyed()) {
          Curve::insert_point(i, knot, old);
          return;
        }
      }
      Curve::insert_point(i, old);
    });
  }

  /// @brief The whole curve's arc length, computed once at construction to a
  /// relative error of about `default_length_tolerance<T>`.
  [[nodiscard]] T length() const noexcept {
    return tables_.arc.empty() ? quiet_nan() : tables_.arc.back();
  }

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
    if (tables_.arc.empty() || std::isnan(x0) || std::isnan(x1)) {
      return quiet_nan();
    }
    tolerance = std::fmax(tolerance, minimum_length_tolerance<T>);
    if (this->closed() && !(inside(x0) && inside(x1))) {
      if (!std::isfinite(x0) || !std::isfinite(x1)) {
        return quiet_nan();
      }
      Lap const a = lap(x0);
      Lap const b = lap(x1);
      return (b.count - a.count) * tables_.arc.back() + length(a.x, b.x, tolerance);
    }
    T sign(1);
    if (x1 < x0) {
      std::swap(x0, x1);
      sign = T(-1);
    }
    std::span<T const> const k = this->knots();
    x0 = detail::clamp(x0, k.front(), k.back());
    x1 = detail::clamp(x1, k.front(), k.back());
    std::size_t const j0 = this->find_segment(x0);
    std::size_t const j1 = this->find_segment(x1);
    bool const reuse = tolerance >= default_length_tolerance<T>;
    T const scale = tables_.arc.back() / T(segments());
    auto const piece = [&](std::size_t j, T a, T b) {
      T const seg = tables_.arc[j + 1] - tables_.arc[j];
      if (reuse && a == T(0) && b == T(1)) {
        return seg;
      }
      return detail::segment_length(velocity(j), tables_.minima[j], a, b,
                                    tolerance * std::fmax(seg, scale));
    };
    if (j0 == j1) {
      return sign * piece(j0, local(j0, x0), local(j0, x1));
    }
    T total = piece(j0, local(j0, x0), T(1)) + piece(j1, T(0), local(j1, x1));
    if (reuse) {
      // The whole segments between are in the table: no loop over them.
      total += tables_.arc[j1] - tables_.arc[j0 + 1];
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
    if (tables_.arc.empty() || std::isnan(s)) {
      return quiet_nan();
    }
    T const total = tables_.arc.back();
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
    if (tables_.arc.empty() || n == 1) {
      out[0] = this->position(this->t_min());
      detail::fill(out.begin() + 1, out.end(), vec_type(quiet_nan()));
      return;
    }
    T const total = tables_.arc.back();
    std::size_t const last = segments() - 1;
    std::size_t j = 0;
    detail::Velocity<L, T, Q> v = velocity(0);
    T t(0);  // where the previous point was found in segment j
    T g(0);  // the arc length from the start of segment j to t
    out[0] = this->position(this->t_min());
    for (std::size_t i = 1; i + 1 < n; ++i) {
      T const s = total * (T(i) / T(n - 1));
      if (j < last && s >= tables_.arc[j + 1]) {
        while (j < last && s >= tables_.arc[j + 1]) {
          ++j;
        }
        v = velocity(j);
        t = T(0);
        g = T(0);
      }
      std::array<T, 2> const found = detail::solve_length(v, tables_.minima[j], s - tables_.arc[j],
                                                          length_tolerance(j), t, g, t);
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
    if (tables_.arc.empty() || !detail::all_finite(q)) {
      return {quiet_nan(), vec_type(quiet_nan()), quiet_nan()};
    }
    T magnitude(0);
    for (glm::length_t c = 0; c < L; ++c) {
      magnitude = std::fmax(magnitude, std::fmax(std::fabs(q[c]), std::fabs(tables_.tree.lo()[c])));
      magnitude = std::fmax(magnitude, std::fabs(tables_.tree.hi()[c]));
    }
    T const s = detail::PowerOfTwo<T>::for_magnitude(magnitude).factor;
    std::array<T, 2> best{T(0), std::numeric_limits<T>::infinity()};
    std::size_t best_j = 0;
    tables_.tree.query(
        tables_.lo, tables_.hi, q, s, [&] { return best[1]; },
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
    if (tables_.arc.empty()) {
      return {vec_type(quiet_nan()), vec_type(quiet_nan())};
    }
    return tables_.bounds;
  }

 private:
  struct Unchecked {};

  // Per segment: its length, where its speed dips, its hull box; then the
  // arc length up to each knot, the tree over the boxes and the curve's box.
  struct Tables {
    detail::Buffer<T> lengths;
    detail::Buffer<detail::SpeedMinima<T>> minima;
    detail::Buffer<vec_type> lo;
    detail::Buffer<vec_type> hi;
    detail::Buffer<T> arc;
    detail::BoxTree<L, T, Q> tree;
    Box<L, T, Q> bounds{};
  };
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
    return {laps.count, detail::smaller(lo + laps.rest, this->t_max())};
  }

  [[nodiscard]] std::size_t segments() const noexcept { return tables_.arc.size() - 1; }

  [[nodiscard]] detail::Velocity<L, T, Q> velocity(std::size_t j) const noexcept {
    return detail::Velocity<L, T, Q>(this->segment(j).to_power());
  }

  // Builds the tables; on failure they stay empty.
  [[nodiscard]] std::optional<CurveError> measure() {
    std::size_t const count = this->segment_count();
    if (count == 0) {
      return std::nullopt;  // a moved-from curve: nothing to measure, queries give NaN
    }
    Tables t;
    t.arc.resize(count + 1);
    t.lengths.resize(count);
    t.minima.resize(count);
    t.lo.resize(count);
    t.hi.resize(count);
    T const mean = mean_chord();
    for (std::size_t j = 0; j < count; ++j) {
      measure_segment(t, j, mean);
    }
    if (auto e = sum_lengths(t, 0)) {
      return e;
    }
    t.tree = detail::BoxTree<L, T, Q>(t.lo, t.hi);
    t.bounds = exact_bounds(t);
    tables_ = std::move(t);
    return std::nullopt;
  }

  // What an edit did at point i, for the tables' segment entries.
  enum class Change { moved, inserted, erased };

  // Room for one more segment in every table, before an insertion edits the
  // curve: what follows it then allocates nothing.
  void make_room() {
    std::size_t const count = tables_.lengths.size() + 1;
    tables_.arc.reserve(count + 1);
    tables_.lengths.reserve(count);
    tables_.minima.reserve(count);
    tables_.lo.reserve(count);
    tables_.hi.reserve(count);
    tables_.tree.reserve(count);
  }

  // After the curve's edit at point i: the segment entries moved as the
  // curve's segments did, the segments near i measured again (an edit of
  // point i changes the tangents of points i - 1 to i + 1, so segments
  // i - 2 to i + 1; three on each side are measured), then the prefix sums,
  // the bounds and the tree. When the new length overflows, `undo` reverts
  // the curve and the tables are measured back before the error is raised.
  template <typename Undo>
  void after_edit(Change change, std::size_t i, Undo const& undo) {
    if (tables_.arc.empty()) {
      return;  // a moved-from curve measured nothing (and the edit refused it)
    }
    if (auto e = remeasure(change, i)) {
      undo();
      Change const back = change == Change::inserted ? Change::erased
                          : change == Change::erased ? Change::inserted
                                                     : Change::moved;
      static_cast<void>(remeasure(back, i));
      detail::raise(*e);
    }
  }

  [[nodiscard]] std::optional<CurveError> remeasure(Change change, std::size_t i) {
    Tables& t = tables_;
    std::size_t const count = this->segment_count();
    if (change == Change::inserted) {
      std::size_t const at = detail::smaller(i, t.lengths.size());
      t.lengths.insert(t.lengths.begin() + static_cast<std::ptrdiff_t>(at), T(0));
      t.minima.insert(t.minima.begin() + static_cast<std::ptrdiff_t>(at), detail::SpeedMinima<T>{});
      t.lo.insert(t.lo.begin() + static_cast<std::ptrdiff_t>(at), vec_type(T(0)));
      t.hi.insert(t.hi.begin() + static_cast<std::ptrdiff_t>(at), vec_type(T(0)));
      t.arc.push_back(T(0));
    } else if (change == Change::erased) {
      std::size_t const at = detail::smaller(i, t.lengths.size() - 1);
      t.lengths.erase(t.lengths.begin() + static_cast<std::ptrdiff_t>(at));
      t.minima.erase(t.minima.begin() + static_cast<std::ptrdiff_t>(at));
      t.lo.erase(t.lo.begin() + static_cast<std::ptrdiff_t>(at));
      t.hi.erase(t.hi.begin() + static_cast<std::ptrdiff_t>(at));
      t.arc.pop_back();
    }
    constexpr std::size_t reach = 3;
    T const mean = mean_chord();
    std::size_t first = 0;
    if (this->closed() && count > 2 * reach) {
      first = count;
      for (std::size_t d = 0; d < 2 * reach; ++d) {
        std::size_t const j = (i + count + d - reach) % count;  // i - reach + d, round the loop
        measure_segment(t, j, mean);
        first = detail::smaller(first, j);
      }
    } else {
      first = this->closed() ? 0 : detail::smaller(i, count) - detail::smaller(i, reach);
      std::size_t const stop = this->closed() ? count : detail::smaller(i + reach, count);
      for (std::size_t j = first; j < stop; ++j) {
        measure_segment(t, j, mean);
      }
    }
    auto e = sum_lengths(t, change == Change::moved ? first : 0);
    if (change == Change::moved) {
      t.tree.refit(t.lo, t.hi);
    } else {
      t.tree.rebuild(t.lo, t.hi);
    }
    t.bounds = exact_bounds(t);
    return e;
  }

  // The mean chord: the scale of lengths for segments much shorter than it.
  [[nodiscard]] T mean_chord() const noexcept {
    std::size_t const count = this->segment_count();
    T chords(0);
    for (std::size_t j = 0; j < count; ++j) {
      auto const s = this->segment(j);
      chords += detail::robust_length(s.p1 - s.p0);
    }
    return chords / T(count);
  }

  // Segment j's length to the default tolerance, relative to its chord (or to
  // the mean chord, for segments much shorter than it), its speed minima and
  // its hull box.
  void measure_segment(Tables& t, std::size_t j, T mean_chord) const noexcept {
    auto const s = this->segment(j);
    auto const power = s.to_power();
    detail::Velocity<L, T, Q> const v(power);
    t.minima[j] = detail::speed_minima(v);
    detail::hull_box(power, t.lo[j], t.hi[j]);
    T const scale = std::fmax(detail::robust_length(s.p1 - s.p0), mean_chord);
    t.lengths[j] =
        detail::segment_length(v, t.minima[j], T(0), T(1), default_length_tolerance<T> * scale);
  }

  // The arc length up to each knot from segment `first` on.
  [[nodiscard]] static std::optional<CurveError> sum_lengths(Tables& t, std::size_t first) {
    t.arc[0] = T(0);
    for (std::size_t j = first; j < t.lengths.size(); ++j) {
      t.arc[j + 1] = t.arc[j] + t.lengths[j];
      if (!std::isfinite(t.arc[j + 1])) {
        return CurveError{ErrorCode::length_not_representable, j, 0, 0};
      }
    }
    return std::nullopt;
  }

  // The curve's extremes on each axis are at ends of segments (its points)
  // or where a segment turns back; only a segment whose hull reaches beyond
  // the extremes so far can move them.
  [[nodiscard]] Box<L, T, Q> exact_bounds(Tables const& t) const noexcept {
    std::size_t const count = t.lengths.size();
    Box<L, T, Q> bounds{this->segment(0).p0, this->segment(0).p0};
    for (std::size_t j = 0; j < count; ++j) {
      auto const s = this->segment(j);
      for (glm::length_t c = 0; c < L; ++c) {
        bounds.min[c] = detail::smaller(bounds.min[c], s.p1[c]);
        bounds.max[c] = detail::larger(bounds.max[c], s.p1[c]);
      }
    }
    for (std::size_t j = 0; j < count; ++j) {
      for (glm::length_t c = 0; c < L; ++c) {
        if (t.lo[j][c] < bounds.min[c] || t.hi[j][c] > bounds.max[c]) {
          auto const s = this->segment(j);
          auto const a = s.to_power();
          T low;
          T high;
          detail::axis_range<T>({a[0][c], a[1][c], a[2][c], a[3][c]}, s.p1[c], low, high);
          bounds.min[c] = detail::smaller(bounds.min[c], low);
          bounds.max[c] = detail::larger(bounds.max[c], high);
        }
      }
    }
    return bounds;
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
    return t >= T(1) ? k1 : detail::clamp(k0 + t * (k1 - k0), k0, k1);
  }

  // parameter_at_length for s clamped to [0, length()].
  [[nodiscard]] T parameter_in_lap(T s) const noexcept {
    if (!(s > T(0))) {
      return this->t_min();
    }
    if (!(s < tables_.arc.back())) {
      return this->t_max();
    }
    std::size_t const j = segment_at_length(s);
    detail::Velocity<L, T, Q> const v = velocity(j);
    T const target = s - tables_.arc[j];
    T const tolerance = length_tolerance(j);
    // Start in proportion to the segment's length: near the answer where the
    // speed varies little, and one quadrature either way.
    T const share = tables_.lengths[j] > T(0) ? target / tables_.lengths[j] : T(0);
    T const t = detail::clamp(share, T(0), T(1));
    T const g = detail::segment_length(v, tables_.minima[j], T(0), t, tolerance / T(8));
    std::array<T, 2> const found =
        detail::solve_length(v, tables_.minima[j], target, tolerance, t, g, T(0));
    return at_local(j, found[0]);
  }

  // The segment holding arc length s in [0, length()]; the last for length().
  [[nodiscard]] std::size_t segment_at_length(T s) const noexcept {
    auto const first = tables_.arc.begin() + 1;
    auto const last = tables_.arc.end() - 1;
    return static_cast<std::size_t>(detail::upper_bound(first, last, s) - first);
  }

  // The absolute tolerance of arc-length solves in segment j.
  [[nodiscard]] T length_tolerance(std::size_t j) const noexcept {
    T const seg = tables_.arc[j + 1] - tables_.arc[j];
    return default_length_tolerance<T> * std::fmax(seg, tables_.arc.back() / T(segments()));
  }

  Tables tables_;
};

/// @brief `crspline::Measured m(curve)` measures a copy of the curve,
/// `crspline::Measured m(std::move(curve))` takes it over.
template <piecewise_curve Curve>
Measured(Curve) -> Measured<Curve>;

CRSPLINE_NAMESPACE_END
