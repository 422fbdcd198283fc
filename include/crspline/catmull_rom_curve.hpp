/// @file
/// @brief `crspline::CatmullRomCurve`: an interpolating cubic curve through points.
#pragma once

#include <array>
#include <cstddef>
#include <initializer_list>
#include <optional>
#include <span>
#include <type_traits>
#include <utility>
#include <vector>

#include "concepts.hpp"
#include "config.hpp"
#include "detail/catmull_rom.hpp"
#include "detail/hermite_build.hpp"
#include "detail/local_edit.hpp"
#include "detail/piecewise_hermite.hpp"
#include "detail/validation.hpp"
#include "error.hpp"
#include "hermite_curve.hpp"
#include "hermite_segment.hpp"
#include "options.hpp"

CRSPLINE_NAMESPACE_BEGIN

/// @brief A Catmull-Rom (cardinal) curve through a sequence of points.
///
/// A `HermiteCurve` whose tangents come from the Catmull-Rom rule: segment j is
/// the cubic Hermite piece from point j to point j + 1 over the knot
/// interval [x(j), x(j+1)), and its tangents come from the neighbouring
/// points: 2 kappa (p(j+1) - p(j-1)) / (x(j+1) - x(j-1)) on given or uniform
/// knots, the slope of the parabola through p(j-1), p(j), p(j+1) (times
/// 2 kappa) on centripetal and chordal knots, and kappa (p1 - p0) / (x1 - x0)
/// at the ends of an open curve.
///
/// Everything is validated and computed once, at construction. Evaluation is
/// `noexcept`, allocation-free and safe to call from many threads on a const
/// curve. A moved-from curve may be assigned or destroyed; evaluating it
/// returns NaN.
///
/// @tparam L dimension of the GLM vectors (1 to 4)
/// @tparam T floating-point scalar type of points, knots and parameters
/// @tparam Q GLM qualifier (precision and alignment)
template <glm::length_t L, scalar T = float, glm::qualifier Q = glm::defaultp>
requires dimension<L>
class CatmullRomCurve : public HermiteCurve<L, T, Q> {
  using base_type = HermiteCurve<L, T, Q>;
  using core_type = typename base_type::core_type;

 public:
  /// @brief The GLM vector type of the points.
  using vec_type = glm::vec<L, T, Q>;
  /// @brief The options type.
  using options_type = CurveOptions<T>;
  /// @brief The Hermite curve this is: the same points, knots and tangents.
  using hermite_type = base_type;

  /// @brief A curve through `points` with knots chosen by `options.alpha`.
  ///
  /// Knots are t0 = 0 and t(j+1) = t(j) + |p(j+1) - p(j)|^alpha (0, 1, 2, ...
  /// for the default alpha = 0). The points are copied.
  /// @pre at least 2 points (3 when closed), all finite; kappa finite;
  ///   alpha in [0, 1]; with alpha > 0, no two consecutive points coincide
  /// @throws InvalidCurveError (a std::invalid_argument) naming the rule and the index
  explicit CatmullRomCurve(std::span<vec_type const> points, options_type options = {})
      : base_type(or_raise(build(points, options))), options_(options) {}

  /// @brief The same as the span constructor, from a braced list of points.
  CatmullRomCurve(std::initializer_list<vec_type> points, options_type options = {})
      : CatmullRomCurve(std::span<vec_type const>(points.begin(), points.size()), options) {}

  /// @brief A key-frame curve: point j is reached at parameter `knots[j]`.
  ///
  /// Derivatives are with respect to this parameter (units per second when
  /// the knots are times in seconds). A closed curve takes points.size() + 1
  /// knots: the last one is where the loop returns to the first point.
  /// @pre knots finite and strictly increasing, as many as points (+1 when
  ///   closed); options.alpha == 0; the point rules of the other constructor
  /// @throws InvalidCurveError (a std::invalid_argument) naming the rule and the index
  CatmullRomCurve(std::span<T const> knots, std::span<vec_type const> points,
                  options_type options = {})
      : base_type(or_raise(build(knots, points, options))), options_(options), keyed_(true) {}

  /// @brief The same as the key-frame span constructor, from braced lists.
  CatmullRomCurve(std::initializer_list<T> knots, std::initializer_list<vec_type> points,
                  options_type options = {})
      : CatmullRomCurve(std::span<T const>(knots.begin(), knots.size()),
                        std::span<vec_type const>(points.begin(), points.size()), options) {}

  /// @brief Non-throwing construction from points, for builds without exceptions.
  /// @param points the points, as for the throwing constructor
  /// @param options the options, as for the throwing constructor
  /// @param error if not null, receives the error when construction is refused
  /// @return the curve, or an empty optional on invalid input
  [[nodiscard]] static std::optional<CatmullRomCurve> try_create(std::span<vec_type const> points,
                                                                 options_type options = {},
                                                                 CurveError* error = nullptr) {
    return adopt(build(points, options), options, error);
  }

  /// @brief Non-throwing construction of a key-frame curve.
  /// @param knots the key-frame parameters, as for the throwing constructor
  /// @param points the points, as for the throwing constructor
  /// @param options the options (alpha must be 0)
  /// @param error if not null, receives the error when construction is refused
  /// @return the curve, or an empty optional on invalid input
  [[nodiscard]] static std::optional<CatmullRomCurve> try_create(std::span<T const> knots,
                                                                 std::span<vec_type const> points,
                                                                 options_type options = {},
                                                                 CurveError* error = nullptr) {
    std::optional<CatmullRomCurve> curve = adopt(build(knots, points, options), options, error);
    if (curve) {
      curve->keyed_ = true;
    }
    return curve;
  }

  /// @brief The options the curve was built with, and its extrapolation now
  /// (`set_extrapolation` changes `before` and `after`).
  [[nodiscard]] options_type options() const noexcept {
    options_type options = options_;
    options.before = this->before();
    options.after = this->after();
    return options;
  }

  /// @brief True for a key-frame curve (built with knots), false when the
  /// knots come from the points.
  [[nodiscard]] bool keyed() const noexcept { return keyed_; }

  /// @brief Moves point i to p, recomputing only what depends on it.
  ///
  /// The tangents of points i - 1, i and i + 1 and the four segments that
  /// use them. On a points-only curve with alpha > 0 the two knot steps
  /// beside point i follow, and the later knots shift with them (one pass
  /// over the knots and the lookup). The curve then equals one built afresh
  /// from the edited points (to rounding, in the shifted knots).
  /// @pre i < points().size(); p finite; with alpha > 0, p differs from its neighbours
  /// @throws InvalidCurveError, leaving the curve unchanged
  void set_point(std::size_t i, vec_type const& p) { edit(detail::Edit::set, i, p, T(0)); }

  /// @brief Inserts p before point i (i == points().size() appends) on a
  /// points-only curve; the knots follow from the points.
  ///
  /// Moves the points, tangents and segments after i by one (in place while
  /// there is room, which grows by half when used up), recomputes the
  /// tangents beside p and the segments that use them, and the knots and
  /// the lookup.
  /// @pre !keyed(); i <= points().size(); the point rules of the constructor
  /// @throws InvalidCurveError, leaving the curve unchanged
  void insert_point(std::size_t i, vec_type const& p) {
    if (keyed_) {
      detail::raise({ErrorCode::insert_knot_mismatch, i, 1, 0});
    }
    edit(detail::Edit::insert, i, p, T(0));
  }

  /// @brief Inserts p, reached at parameter `knot`, before point i of a key-frame curve.
  /// @pre keyed(); i <= points().size(); knot finite, between knots()[i - 1]
  ///   and knots()[i] (of those that exist); p finite
  /// @throws InvalidCurveError, leaving the curve unchanged
  void insert_point(std::size_t i, T knot, vec_type const& p) {
    if (!keyed_) {
      detail::raise({ErrorCode::insert_knot_mismatch, i, 0, 0});
    }
    edit(detail::Edit::insert, i, p, knot);
  }

  /// @brief Removes point i (and its knot, on a key-frame curve).
  /// @pre i < points().size(); at least 2 points remain (3 for a loop)
  /// @throws InvalidCurveError, leaving the curve unchanged
  void erase_point(std::size_t i) { edit(detail::Edit::erase, i, vec_type(T(0)), T(0)); }

  /// @brief A copy as the plain `HermiteCurve` it is (the same values everywhere),
  /// for code that stores curves of every kind as one type.
  [[nodiscard]] hermite_type to_hermite() const { return hermite_type(*this); }

 private:
  // What a build returns: the core, or why it was refused.
  struct Built {
    core_type core;
    std::optional<CurveError> error;
  };

  CatmullRomCurve(core_type&& core, options_type const& options) noexcept
      : base_type(std::move(core)), options_(options) {}

  [[nodiscard]] static core_type or_raise(Built&& built) {
    if (built.error) {
      detail::raise(*built.error);
    }
    return std::move(built.core);
  }

  [[nodiscard]] static std::optional<CatmullRomCurve> adopt(Built&& built,
                                                            options_type const& options,
                                                            CurveError* error) {
    if (built.error) {
      if (error != nullptr) {
        *error = *built.error;
      }
      return std::nullopt;
    }
    return CatmullRomCurve(std::move(built.core), options);
  }

  // The Catmull-Rom tangent rule, written into the core from its points and knots.
  // A local rule (each tangent from its neighbours), so the core builds the
  // tangents block by block, each block's segments after it.
  [[nodiscard]] static auto tangent_rule(options_type const& options) {
    return [options](detail::TangentSlots<L, T, Q> const& slots, std::span<vec_type const> points,
                     std::size_t first, std::size_t last) {
      detail::catmull_rom_tangents(points, slots.knots, options, slots.tangents, first, last);
    };
  }

  // Points only: the knots from the points by options.alpha.
  [[nodiscard]] static Built build(std::span<vec_type const> points, options_type const& options) {
    Built built;
    built.error = detail::check_options(options, false);
    if (!built.error) {
      auto const knots = [&](std::span<T> out) { return detail::make_knots(points, options, out); };
      built.error = detail::build_piecewise(points, options.closed, false, knots,
                                            tangent_rule(options), built.core);
    }
    built.core.set_extrapolation(options.before, options.after);
    built.core.set_neighbour_rule(neighbour_kappa(options));
    return built;
  }

  // Key frames: the caller's knots, checked.
  [[nodiscard]] static Built build(std::span<T const> knots, std::span<vec_type const> points,
                                   options_type const& options) {
    Built built;
    built.error = detail::check_options(options, true);
    if (!built.error) {
      built.error = detail::build_piecewise(
          points, options.closed, false, detail::given_knots(knots, points.size(), options.closed),
          tangent_rule(options), built.core);
    }
    built.core.set_extrapolation(options.before, options.after);
    return built;
  }

  void edit(detail::Edit kind, std::size_t i, vec_type const& p, T knot) {
    core_type& core = this->core();
    if (core.knots().empty()) {
      detail::raise({ErrorCode::too_few_points, options_.closed ? 3u : 2u, 0, 0});
    }
    options_type const options = options_;
    auto const tangent = [&options](core_type& c, std::size_t j) {
      c.writable_tangents()[j] = detail::catmull_rom_tangent(c.points(), c.knots(), j, options);
    };
    if (auto e = detail::edit_point(core, kind, i, p, keyed_, knot, options.alpha, tangent)) {
      detail::raise(*e);
    }
    core.set_neighbour_rule(keyed_ ? detail::quiet_nan<T>() : neighbour_kappa(options));
  }

  // The kappa of the uniform rule a points-only curve's tangents follow
  // (alpha 0), NaN for the other knots.
  [[nodiscard]] static T neighbour_kappa(options_type const& options) noexcept {
    return options.alpha == T(0) ? options.kappa : detail::quiet_nan<T>();
  }

  options_type options_;
  bool keyed_ = false;
};

/// @brief Deduces the curve type from a contiguous range of GLM vectors:
/// `CatmullRomCurve curve(std::vector<glm::vec3>{...})`.
template <detail::contiguous_points R>
CatmullRomCurve(R&&) -> CatmullRomCurve<detail::range_vec_traits<R>::length,
                                        typename detail::range_vec_traits<R>::value_type,
                                        detail::range_vec_traits<R>::qualifier>;

/// @brief Deduces the curve type from points and options; the options' type
/// follows from the points, so a braced `{.alpha = 0.5f}` works too.
template <detail::contiguous_points R>
CatmullRomCurve(R&&, CurveOptions<typename detail::range_vec_traits<R>::value_type>)
    -> CatmullRomCurve<detail::range_vec_traits<R>::length,
                       typename detail::range_vec_traits<R>::value_type,
                       detail::range_vec_traits<R>::qualifier>;

/// @brief Deduces the curve type from key-frame knots and points.
template <detail::contiguous_points K, detail::contiguous_points R>
CatmullRomCurve(K&&, R&&) -> CatmullRomCurve<detail::range_vec_traits<R>::length,
                                             typename detail::range_vec_traits<R>::value_type,
                                             detail::range_vec_traits<R>::qualifier>;

/// @brief Deduces the curve type from key-frame knots, points and options
/// (braced options too: `CatmullRomCurve camera(times, points, {.kappa = 0.5f})`).
template <detail::contiguous_points K, detail::contiguous_points R>
CatmullRomCurve(K&&, R&&, CurveOptions<typename detail::range_vec_traits<R>::value_type>)
    -> CatmullRomCurve<detail::range_vec_traits<R>::length,
                       typename detail::range_vec_traits<R>::value_type,
                       detail::range_vec_traits<R>::qualifier>;

CRSPLINE_NAMESPACE_END
