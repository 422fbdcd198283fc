/// @file
/// @brief `crspline::CurveOptions`: the tangent scale, knot parametrization and closure of a curve.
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
  /// @brief Tangent scale κ of the seed lecture: 0.5 is Catmull-Rom, other values
  /// give cardinal splines (0 makes every tangent zero). Must be finite.
  T kappa = T(0.5);
  /// @brief Knot parametrization of the points-only constructor, in [0, 1]:
  /// knot intervals are |p(j+1) - p(j)|^alpha, so 0 is uniform, 0.5 centripetal,
  /// 1 chordal. Must be 0 when the caller gives the knots.
  T alpha = T(0);
  /// @brief True for a loop: one more segment runs from the last point back to the first.
  bool closed = false;
};

}  // namespace crspline
