/// @file
/// @brief What crspline reports when it refuses input: `CurveError` and `InvalidCurveError`.
#pragma once

#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>

#include "config.hpp"

CRSPLINE_NAMESPACE_BEGIN

/// @brief Which construction rule the input broke.
enum class ErrorCode {
  too_few_points,        ///< fewer than 2 points (3 for a closed curve)
  too_many_points,       ///< more points than a 32-bit segment number can count
  knot_count_mismatch,   ///< explicit knots: not points.size() (+1 when closed) of them
  point_not_finite,      ///< a point has a NaN or infinite coordinate
  knot_not_finite,       ///< a knot is NaN or infinite
  knots_not_increasing,  ///< explicit knots: knot[index] <= knot[index - 1]
  kappa_not_finite,      ///< options.kappa is NaN or infinite
  alpha_out_of_range,    ///< options.alpha is not in [0, 1] (or is NaN)
  alpha_with_knots,      ///< options.alpha != 0 together with explicit knots
  zero_knot_interval,    ///< alpha > 0 and points index, index + 1 coincide (or are too close to
                         ///< give a representable knot step)
  not_representable,     ///< the tangents or knots overflow the scalar type
  knot_precision_lost,   ///< uniform knots (alpha = 0): knot index would round to knot
                         ///< index - 1, past 2^digits points of the scalar type
  length_not_representable,      ///< `Measured`: the curve's arc length overflows the scalar type
  tangent_count_mismatch,        ///< explicit tangents: not one per point
  tangent_not_finite,            ///< a tangent (an out-tangent, when broken) is NaN or infinite
  in_tangent_not_finite,         ///< broken tangents: an in-tangent is NaN or infinite
  value_count_mismatch,          ///< `from_gltf`: not the values the sampler needs per key (value:
                                 ///< 1 for STEP and LINEAR, 3 for CUBICSPLINE)
  end_derivative_not_finite,     ///< `cubic_spline`: a given end derivative is NaN or infinite
  tcb_count_mismatch,            ///< `kochanek_bartels`: not one Tcb per point
  tcb_out_of_range,              ///< `kochanek_bartels`: a tension, continuity or bias outside
                                 ///< [-1, 1] (or NaN)
  key_not_finite,                ///< `RotationCurve`: a key has a NaN or infinite component
  key_zero_length,               ///< `RotationCurve`: a key is the zero quaternion (no rotation)
  alpha_with_rotations,          ///< `RotationCurve`: options.alpha != 0 (rotations take alpha 0)
  extrapolation_on_loop,         ///< a loop with an extrapolation other than clamp (loops wrap);
                                 ///< index 0: before, 1: after
  extrapolation_with_rotations,  ///< `RotationCurve`: an extrapolation other than clamp
                                 ///< (index 0: before, 1: after)
  point_index_out_of_range,      ///< an edit names point index, but the curve has count points
                                 ///< (count + 1 places to insert)
  insert_knot_mismatch,          ///< `insert_point`: a key-frame curve without the new knot
                                 ///< (count 1), or a points-only curve with one (count 0)
  insert_knot_out_of_order,      ///< `insert_point`: the new knot (value) is not strictly between
                                 ///< the knots of the points it goes between (lower, upper)
  mode_count_mismatch,           ///< per-key interpolation: not one `Interpolation` per key
  mode_not_valid,                ///< key index has an `Interpolation` value (value) that is none
                                 ///< of constant, linear, cubic
  channel_count_not_valid,       ///< `Channels`: no channels, or values not a whole number of
                                 ///< rows of count channels
  channel_value_not_finite,      ///< `Channels`: key index, channel count has a NaN or infinite
                                 ///< value (lower 0), in-tangent (1) or out-tangent (2)
  limit_not_valid,               ///< `TimedPath`: limit index (0 speed, 1 acceleration, 2
                                 ///< deceleration, 3 lateral_acceleration, 4 jerk) is not
                                 ///< positive (and finite, for the first three)
  boundary_speed_not_valid,      ///< `TimedPath`: start (index 0) or end (1) speed negative or
                                 ///< not finite
  boundary_speed_too_high,       ///< `TimedPath`: start (0) or end (1) speed above upper, what
                                 ///< count allows: 0 the speed limit, 1 the lateral limit at the
                                 ///< path's curvature there, 2 braking or accelerating in time,
                                 ///< 3 a jerk-limited start or end at that speed
  path_too_short,                ///< `TimedPath`: the path's length (value) is zero
  jerk_limit_not_met,            ///< `TimedPath`: no jerk-limited motion (limits.jerk, the
                                 ///< value) keeps the lateral limit after 200 rounds
  periodic_on_open_path,         ///< `TimedPath`: boundary.periodic on a curve that is not closed
  weight_count_mismatch,         ///< `smoothing_spline`: not one weight per point
  weight_not_valid,              ///< `smoothing_spline`: weight index (value) is negative or
                                 ///< not finite
  too_few_weighted_points,       ///< `smoothing_spline`: fewer than index points with a positive
                                 ///< weight (count of them)
  lambda_not_valid,              ///< `smoothing_spline`: lambda (value) is not positive and finite
  tolerance_not_valid,           ///< `fit`: the tolerance (value) is not positive and finite
  fit_option_not_valid,          ///< `fit`: option index (0 corner_angle, not in (0, pi]; 1
                                 ///< max_keys, below 2) has value
};

/// @brief A construction error: the rule broken, where, and the offending value.
///
/// Returned by the `try_create` functions and carried by `InvalidCurveError`;
/// `message()` is the same text in both.
struct CurveError {
  ErrorCode code{};  ///< the rule broken
  /// @brief The point, knot or segment concerned (0 for options); for the count
  /// errors (`too_few_points`, `too_many_points` and the `*_count_mismatch`
  /// codes) the count required: the minimum, the maximum or the exact number.
  std::size_t index = 0;
  /// @brief For the count errors: the count given. For `point_not_finite`: the
  /// component (0 = x). For `zero_knot_interval`: the second point. For
  /// `knot_precision_lost`: the scalar type's significand bits. For
  /// `tangent_not_finite`, `in_tangent_not_finite` and
  /// `end_derivative_not_finite` (index 0: the start, 1: the end): the
  /// component. For `tcb_out_of_range`: 0 tension, 1 continuity, 2 bias. For
  /// `key_not_finite`: the component, 0 = w, 1 = x, 2 = y, 3 = z.
  std::size_t count = 0;
  double value = 0;  ///< the offending value, where there is one
  /// @brief What refused the input, as the message names it: null for
  /// `CatmullRomCurve`, otherwise for example "crspline::pchip".
  char const* source = nullptr;
  /// @brief For `knots_not_increasing`: the knot before, which knot index must exceed. For
  /// `insert_knot_out_of_order`: the knot the new one must exceed (none before point 0).
  double lower = 0;
  /// @brief For `insert_knot_out_of_order`: the knot the new one must stay below (none
  /// after the last point).
  double upper = 0;

  /// @brief A one-line description that says what is wrong and where.
  [[nodiscard]] std::string message() const {
    char buffer[256];
    char prefix[64];
    std::snprintf(prefix, sizeof prefix,
                  "%s: ", source != nullptr ? source : "crspline::CatmullRomCurve");
    static constexpr char axes[] = "xyzw";
    static constexpr char const* tcb[] = {"tension", "continuity", "bias"};
    static constexpr char const* limit_names[] = {"speed", "acceleration", "deceleration",
                                                  "lateral_acceleration", "jerk"};
    switch (code) {
      case ErrorCode::too_few_points:
        std::snprintf(buffer, sizeof buffer, "%sneeds at least %zu points, got %zu", prefix, index,
                      count);
        break;
      case ErrorCode::too_many_points:
        std::snprintf(buffer, sizeof buffer, "%stakes at most %zu points, got %zu", prefix, index,
                      count);
        break;
      case ErrorCode::knot_count_mismatch:
        std::snprintf(buffer, sizeof buffer,
                      "%sexpected %zu knots (one per point, one more to close a loop), got %zu",
                      prefix, index, count);
        break;
      case ErrorCode::point_not_finite:
        std::snprintf(buffer, sizeof buffer, "%spoint %zu has a non-finite coordinate (%c = %g)",
                      prefix, index, axes[count < 4 ? count : 0], value);
        break;
      case ErrorCode::knot_not_finite:
        std::snprintf(buffer, sizeof buffer, "%sknot %zu is not finite (%g)", prefix, index, value);
        break;
      case ErrorCode::knots_not_increasing:
        std::snprintf(buffer, sizeof buffer,
                      "%sknot %zu (%.17g) is not greater than knot %zu (%.17g): knots must be "
                      "strictly increasing",
                      prefix, index, value, index - 1, lower);
        break;
      case ErrorCode::kappa_not_finite:
        std::snprintf(buffer, sizeof buffer, "%soption kappa is not finite (%g)", prefix, value);
        break;
      case ErrorCode::alpha_out_of_range:
        std::snprintf(buffer, sizeof buffer, "%soption alpha = %g is outside [0, 1]", prefix,
                      value);
        break;
      case ErrorCode::alpha_with_knots:
        std::snprintf(buffer, sizeof buffer,
                      "%soption alpha = %g conflicts with explicit knots: alpha must be 0 when "
                      "knots are given",
                      prefix, value);
        break;
      case ErrorCode::zero_knot_interval:
        std::snprintf(buffer, sizeof buffer,
                      "%spoints %zu and %zu are %g apart, which gives no knot interval with "
                      "alpha > 0",
                      prefix, index, count, value);
        break;
      case ErrorCode::knot_precision_lost:
        std::snprintf(buffer, sizeof buffer,
                      "%suniform knot %zu would round to knot %zu (%.17g): past 2^%zu points the "
                      "knots 0, 1, 2, ... are not exact in this scalar type (use double)",
                      prefix, index, index - 1, value, count);
        break;
      case ErrorCode::length_not_representable:
        std::snprintf(buffer, sizeof buffer,
                      "crspline::Measured: the arc length up to segment %zu overflows the scalar "
                      "type",
                      index);
        break;
      case ErrorCode::tangent_count_mismatch:
        std::snprintf(buffer, sizeof buffer, "%sexpected %zu tangents (one per point), got %zu",
                      prefix, index, count);
        break;
      case ErrorCode::tangent_not_finite:
      case ErrorCode::in_tangent_not_finite:
        std::snprintf(buffer, sizeof buffer, "%s%s %zu has a non-finite coordinate (%c = %g)",
                      prefix, code == ErrorCode::tangent_not_finite ? "tangent" : "in-tangent",
                      index, axes[count < 4 ? count : 0], value);
        break;
      case ErrorCode::value_count_mismatch:
        // value: the values per key, where it is not glTF CUBICSPLINE's three.
        if (value == 0 || value == 3) {
          std::snprintf(buffer, sizeof buffer,
                        "%sexpected %zu values (in-tangent, value, out-tangent for each key), got "
                        "%zu",
                        prefix, index, count);
        } else {
          std::snprintf(buffer, sizeof buffer, "%sexpected %zu values (%g for each key), got %zu",
                        prefix, index, value, count);
        }
        break;
      case ErrorCode::mode_count_mismatch:
        std::snprintf(buffer, sizeof buffer,
                      "%sexpected %zu interpolation modes (one per key), got %zu", prefix, index,
                      count);
        break;
      case ErrorCode::mode_not_valid:
        std::snprintf(buffer, sizeof buffer,
                      "%skey %zu: interpolation mode %g is not constant, linear or cubic", prefix,
                      index, value);
        break;
      case ErrorCode::limit_not_valid:
        std::snprintf(buffer, sizeof buffer, "%slimits.%s = %g must be positive%s", prefix,
                      limit_names[index < 5 ? index : 0], value,
                      index < 3 ? " and finite" : " (infinity for no limit)");
        break;
      case ErrorCode::boundary_speed_not_valid:
        std::snprintf(buffer, sizeof buffer, "%sboundary.%s = %g must be zero or more and finite",
                      prefix, index == 0 ? "start_speed" : "end_speed", value);
        break;
      case ErrorCode::boundary_speed_too_high:
        if (count == 3) {
          std::snprintf(buffer, sizeof buffer,
                        "%sboundary.%s = %g: under limits.jerk the motion %s with no "
                        "acceleration, and the path's limits there leave no time to cruise at "
                        "that speed for half a jerk window",
                        prefix, index == 0 ? "start_speed" : "end_speed", value,
                        index == 0 ? "starts" : "ends");
          break;
        }
        std::snprintf(buffer, sizeof buffer,
                      "%sboundary.%s = %g is %g above the %g that %s allows at that end", prefix,
                      index == 0 ? "start_speed" : "end_speed", value, value - upper, upper,
                      count == 0   ? "limits.speed"
                      : count == 1 ? "limits.lateral_acceleration at the path's curvature"
                      : index == 0 ? "braking within limits.deceleration before the path's "
                                     "later limits"
                                   : "accelerating within limits.acceleration from the start");
        break;
      case ErrorCode::path_too_short:
        std::snprintf(buffer, sizeof buffer, "%sthe path's length is %g: nothing to move along",
                      prefix, value);
        break;
      case ErrorCode::periodic_on_open_path:
        std::snprintf(buffer, sizeof buffer,
                      "%sboundary.periodic: a lap needs a closed curve; this one is open (give "
                      "start and end speeds instead)",
                      prefix);
        break;
      case ErrorCode::jerk_limit_not_met:
        std::snprintf(buffer, sizeof buffer,
                      "%slimits.jerk = %g: no jerk-limited motion below the path's lateral "
                      "limit was found (raise limits.jerk or lower the other limits)",
                      prefix, value);
        break;
      case ErrorCode::channel_value_not_finite:
        std::snprintf(buffer, sizeof buffer, "%skey %zu, channel %zu: the %s is not finite (%g)",
                      prefix, index, count,
                      lower == 1 ? "in-tangent" : (lower == 2 ? "out-tangent" : "value"), value);
        break;
      case ErrorCode::channel_count_not_valid:
        std::snprintf(buffer, sizeof buffer,
                      "%s%zu values do not make whole keys of %zu channels (need at least one "
                      "channel)",
                      prefix, index, count);
        break;
      case ErrorCode::end_derivative_not_finite:
        std::snprintf(buffer, sizeof buffer,
                      "%sthe %s derivative has a non-finite coordinate (%c = %g)", prefix,
                      index == 0 ? "start" : "end", axes[count < 4 ? count : 0], value);
        break;
      case ErrorCode::tcb_count_mismatch:
        std::snprintf(buffer, sizeof buffer,
                      "%sexpected %zu tension/continuity/bias entries (one per point), got %zu",
                      prefix, index, count);
        break;
      case ErrorCode::tcb_out_of_range:
        std::snprintf(buffer, sizeof buffer, "%skey %zu: %s = %g is outside [-1, 1]", prefix, index,
                      tcb[count < 3 ? count : 0], value);
        break;
      case ErrorCode::key_not_finite:
        std::snprintf(buffer, sizeof buffer, "%skey %zu has a non-finite component (%c = %g)",
                      prefix, index, "wxyz"[count < 4 ? count : 0], value);
        break;
      case ErrorCode::key_zero_length:
        std::snprintf(buffer, sizeof buffer,
                      "%skey %zu is the zero quaternion, which is no rotation", prefix, index);
        break;
      case ErrorCode::alpha_with_rotations:
        std::snprintf(buffer, sizeof buffer,
                      "%soption alpha = %g: rotation curves take alpha = 0 (uniform or key-frame "
                      "knots)",
                      prefix, value);
        break;
      case ErrorCode::extrapolation_on_loop:
      case ErrorCode::extrapolation_with_rotations:
        std::snprintf(buffer, sizeof buffer, "%soption %s: %s", prefix,
                      index == 0 ? "before" : "after",
                      code == ErrorCode::extrapolation_on_loop
                          ? "a loop wraps its parameter and takes only Extrapolation::clamp"
                          : "rotation curves hold their end keys (Extrapolation::clamp) or wrap");
        break;
      case ErrorCode::point_index_out_of_range:
        std::snprintf(buffer, sizeof buffer, "%spoint %zu does not exist: the curve has %zu points",
                      prefix, index, count);
        break;
      case ErrorCode::insert_knot_mismatch:
        std::snprintf(buffer, sizeof buffer, "%s%s", prefix,
                      count == 1 ? "insert_point: a key-frame curve needs the new point's knot"
                                 : "insert_point: a points-only curve computes its knots, so "
                                   "it takes no knot");
        break;
      case ErrorCode::insert_knot_out_of_order:
        if (count == 1) {
          std::snprintf(buffer, sizeof buffer,
                        "%sinsert_point(%zu, %.17g, ...): the new first knot must be below "
                        "knot 0 (%.17g)",
                        prefix, index, value, upper);
        } else if (count == 2) {
          std::snprintf(buffer, sizeof buffer,
                        "%sinsert_point(%zu, %.17g, ...): the new last knot must be above "
                        "knot %zu (%.17g)",
                        prefix, index, value, index - 1, lower);
        } else {
          std::snprintf(buffer, sizeof buffer,
                        "%sinsert_point(%zu, %.17g, ...): the new knot must lie strictly between "
                        "knot %zu (%.17g) and knot %zu (%.17g)",
                        prefix, index, value, index - 1, lower, index, upper);
        }
        break;
      case ErrorCode::weight_count_mismatch:
        std::snprintf(buffer, sizeof buffer, "%sexpected %zu weights (one per point), got %zu",
                      prefix, index, count);
        break;
      case ErrorCode::weight_not_valid:
        std::snprintf(buffer, sizeof buffer,
                      "%sweight %zu is %g: weights must be zero or more and finite", prefix, index,
                      value);
        break;
      case ErrorCode::too_few_weighted_points:
        std::snprintf(buffer, sizeof buffer,
                      "%sneeds at least %zu points with a positive weight, got %zu", prefix, index,
                      count);
        break;
      case ErrorCode::lambda_not_valid:
        std::snprintf(buffer, sizeof buffer, "%slambda = %g must be positive and finite", prefix,
                      value);
        break;
      case ErrorCode::tolerance_not_valid:
        std::snprintf(buffer, sizeof buffer, "%stolerance = %g must be positive and finite", prefix,
                      value);
        break;
      case ErrorCode::fit_option_not_valid:
        std::snprintf(buffer, sizeof buffer, "%s%s", prefix,
                      index == 0 ? "options.corner_angle must be in (0, pi] radians"
                                 : "options.max_keys must be at least 2");
        std::snprintf(buffer + std::strlen(buffer), sizeof buffer - std::strlen(buffer),
                      " (got %g)", value);
        break;
      case ErrorCode::not_representable:
        std::snprintf(buffer, sizeof buffer,
                      "%ssegment %zu overflows the scalar type (coordinates or knots too large)",
                      prefix, index);
        break;
    }
    return buffer;
  }
};

/// @brief The exception the throwing constructors raise: a `std::invalid_argument`
/// whose `what()` is `CurveError::message()`.
class InvalidCurveError : public std::invalid_argument {
 public:
  /// @brief Wraps the error; the message is computed once, here.
  explicit InvalidCurveError(CurveError const& error)
      : std::invalid_argument(error.message()), error_(error) {}

  /// @brief The structured error, for code that wants the index or the rule.
  [[nodiscard]] CurveError const& error() const noexcept { return error_; }

 private:
  CurveError error_;
};

namespace detail {

// The one place a construction error leaves the library.
[[noreturn]] inline void raise(CurveError const& error) {
#if CRSPLINE_HAS_EXCEPTIONS
  throw InvalidCurveError(error);
#else
  std::fprintf(stderr, "%s\n", error.message().c_str());
  std::abort();
#endif
}

// Batch calls whose input and output spans differ in length.
[[noreturn]] inline void raise_size_mismatch(char const* function, std::size_t in,
                                             std::size_t out) {
  char buffer[160];
  std::snprintf(buffer, sizeof buffer, "crspline::%s: %zu parameters but room for %zu results",
                function, in, out);
#if CRSPLINE_HAS_EXCEPTIONS
  throw std::invalid_argument(buffer);
#else
  std::fprintf(stderr, "%s\n", buffer);
  std::abort();
#endif
}

// A call whose argument is out of range (not a construction error).
[[noreturn]] inline void raise_argument(char const* what, double value) {
  char buffer[160];
  std::snprintf(buffer, sizeof buffer, "crspline::%s, got %g", what, value);
#if CRSPLINE_HAS_EXCEPTIONS
  throw std::invalid_argument(buffer);
#else
  std::fprintf(stderr, "%s\n", buffer);
  std::abort();
#endif
}

}  // namespace detail

CRSPLINE_NAMESPACE_END
