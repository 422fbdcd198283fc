/// @file
/// @brief The choices a curve is built with: `CurveOptions` (Catmull-Rom), `SplineEnd`
/// (cubic splines), `Tcb` (Kochanek-Bartels keys), `Extrapolation` and `Interpolation`.
#pragma once

#include "concepts.hpp"
#include "config.hpp"

CRSPLINE_NAMESPACE_BEGIN

/// @brief What an open curve does outside [t_min(), t_max()], before its first
/// knot or after its last (Maya's pre- and post-infinity, Unreal's extrapolation).
///
/// With a = t_min(), b = t_max() and the period P = b - a:
enum class Extrapolation {
  clamp,         ///< holds the end point; every derivative is zero (the default)
  linear,        ///< continues along the end tangent: p(b) + (x - b) p'(b)
  cycle,         ///< repeats the curve: p(x - k P), k laps away
  cycle_offset,  ///< repeats it, shifted each lap by p(b) - p(a): p(x - k P) + k (p(b) - p(a))
  oscillate,     ///< runs it back and forth: forwards on even laps, backwards on odd ones
};

/// @brief How a key shapes the segment from it to the next key: glTF's STEP,
/// LINEAR and CUBICSPLINE, Unreal's constant, linear and cubic keys, USD's
/// held, linear and curve.
///
/// On the segment from key j (parameter x_j) to key j + 1, with u = (x - x_j) / (x_(j+1) - x_j):
enum class Interpolation : unsigned char {
  constant,  ///< holds p_j until x_(j+1), where the curve jumps to p_(j+1) (right-continuous
             ///< steps); every derivative is zero
  linear,    ///< p_j + u (p_(j+1) - p_j), at constant slope (p_(j+1) - p_j) / (x_(j+1) - x_j)
  cubic,     ///< the cubic Hermite segment of the keys' tangents
};

/// @brief How a `CatmullRomCurve` turns its points into a curve.
///
/// An aggregate, so designated initializers read well:
/// `CurveOptions<float>{.alpha = 0.5f, .closed = true}`.
///
/// @tparam T floating-point scalar type of the curve
template <scalar T>
struct CurveOptions {
  /// @brief Tangent scale κ of p′(j) = κ (p(j+1) − p(j−1)): 0.5 is Catmull-Rom, other values
  /// give cardinal splines (0 makes every tangent zero). Must be finite.
  T kappa = T(0.5);
  /// @brief Knot parametrization of the points-only constructor, in [0, 1]:
  /// knot intervals are |p(j+1) - p(j)|^alpha, so 0 is uniform, 0.5 centripetal,
  /// 1 chordal. Must be 0 when the caller gives the knots.
  T alpha = T(0);
  /// @brief True for a loop: one more segment runs from the last point back to the first.
  bool closed = false;
  /// @brief What the curve does before t_min(): an open curve only (a loop wraps).
  Extrapolation before = Extrapolation::clamp;
  /// @brief What the curve does after t_max(): an open curve only (a loop wraps).
  Extrapolation after = Extrapolation::clamp;
};

/// @brief The end conditions of `cubic_spline`, named as scipy's `CubicSpline` `bc_type`.
enum class SplineEnd {
  natural,     ///< zero second derivative at both ends
  not_a_knot,  ///< a continuous third derivative at the second and the last-but-one knot
  clamped,     ///< zero first derivative at both ends
  periodic,    ///< a loop, C2 across the seam: knots has points.size() + 1 entries
};

/// @brief The tension, continuity and bias of a Kochanek-Bartels key, each in [-1, 1].
///
/// All zero is the Catmull-Rom tangent. Tension 1 stops the curve at the key
/// (zero tangent) and -1 doubles its speed; continuity != 0 breaks the
/// tangent into different in- and out-tangents (a corner); bias > 0 leans
/// the tangent towards the chord from the previous key, < 0 towards the next.
/// @tparam T floating-point scalar type of the curve
template <scalar T>
struct Tcb {
  T tension = 0;     ///< t: 1 tight (zero tangent), -1 loose
  T continuity = 0;  ///< c: 0 smooth, != 0 a corner
  T bias = 0;        ///< b: > 0 towards the previous chord, < 0 towards the next
};

CRSPLINE_NAMESPACE_END
