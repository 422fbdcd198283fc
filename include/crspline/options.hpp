/// @file
/// @brief The choices a curve is built with: `CurveOptions` (Catmull-Rom), `SplineEnd`
/// (cubic splines) and `Tcb` (Kochanek-Bartels keys).
#pragma once

#include "concepts.hpp"

namespace crspline {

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

}  // namespace crspline
