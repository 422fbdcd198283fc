/// @file
/// @brief Differential geometry and frames as free functions over any `curve`: unit tangent,
/// curvature, torsion, Frenet frame and rotation-minimizing frames.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <span>

#include <glm/geometric.hpp>

#include "concepts.hpp"
#include "config.hpp"
#include "detail/algorithm.hpp"
#include "detail/differential.hpp"
#include "detail/glm_vectors.hpp"
#include "detail/vec_math.hpp"
#include "error.hpp"

CRSPLINE_NAMESPACE_BEGIN

/// @brief An orthonormal frame on a 3D curve: tangent, normal, binormal = tangent x normal.
/// @tparam T floating-point scalar type
/// @tparam Q GLM qualifier
template <scalar T, glm::qualifier Q = glm::defaultp>
struct Frame {
  glm::vec<3, T, Q> tangent;   ///< unit tangent, the direction of motion
  glm::vec<3, T, Q> normal;    ///< unit normal, perpendicular to the tangent
  glm::vec<3, T, Q> binormal;  ///< tangent x normal
};

/// @brief A `curve` in three dimensions: torsion and frames need a cross product.
template <typename C>
concept curve3 = curve<C> && detail::vec_traits<typename C::vec_type>::length == 3;

/// @brief The `Frame` type of a 3D curve type C.
template <curve3 C>
using frame_type =
    Frame<typename C::value_type, detail::vec_traits<typename C::vec_type>::qualifier>;

namespace detail {

// Position and derivatives 1 to 3 at x: one lookup where the curve offers
// them together, four calls otherwise.
template <curve C>
[[nodiscard]] std::array<typename C::vec_type, 4> jet(C const& c,
                                                      typename C::value_type x) noexcept {
  if constexpr (requires { c.derivatives(x); }) {
    return c.derivatives(x);
  } else {
    return {c.template derivative<0>(x), c.template derivative<1>(x), c.template derivative<2>(x),
            c.template derivative<3>(x)};
  }
}

template <curve C>
[[nodiscard]] std::size_t segments_of(C const& c) noexcept {
  if constexpr (requires { c.segment_count(); }) {
    return detail::larger<std::size_t>(c.segment_count(), 1);
  } else {
    return 1;
  }
}

template <curve C>
[[nodiscard]] bool closed_curve(C const& c) noexcept {
  if constexpr (requires { c.closed(); }) {
    return c.closed();
  } else {
    return false;
  }
}

template <curve3 C>
[[nodiscard]] frame_type<C> frenet_from_jet(std::array<typename C::vec_type, 4> const& d) noexcept {
  using V = typename C::vec_type;
  using T = typename C::value_type;
  if (!all_finite(d[1]) || !all_finite(d[2]) || !all_finite(d[3])) {
    V const nan(std::numeric_limits<T>::quiet_NaN());
    return {nan, nan, nan};
  }
  V const t = unit_tangent(d[1], d[2], d[3]);
  V n = normalize_or_zero(curvature_vector(d[1], d[2]));
  if (!(glm::dot(n, n) > T(0))) {
    n = any_perpendicular(t);
  }
  return {t, n, glm::cross(t, n)};
}

// How many double-reflection steps to take from x0 to x1: at least 32 per
// segment, in proportion to the share of the parameter range covered.
template <curve C>
[[nodiscard]] std::size_t step_count(C const& c, typename C::value_type x0,
                                     typename C::value_type x1) noexcept {
  using T = typename C::value_type;
  T const wanted =
      std::ceil(T(32) * T(segments_of(c)) * std::fabs(x1 - x0) / (c.t_max() - c.t_min()));
  return wanted >= T(1) && wanted < T(1 << 24) ? static_cast<std::size_t>(wanted) : 1;
}

// The double-reflection steps between consecutive parameters x_at(0) <=
// ... <= x_at(count - 1): step(x) at each step, then reached(i) once the
// parameter of output i is reached. Both passes below walk through this one
// loop, so the second sees exactly the steps of the first.
template <curve C, typename At, typename Step, typename Reached>
void for_each_step(C const& c, At const& x_at, std::size_t count, Step const& step,
                   Reached const& reached) noexcept {
  using T = typename C::value_type;
  for (std::size_t i = 1; i < count; ++i) {
    T const x0 = x_at(i - 1);
    T const x1 = x_at(i);
    std::size_t const steps = step_count(c, x0, x1);
    for (std::size_t k = 1; k <= steps; ++k) {
      step(k == steps ? x1 : x0 + (x1 - x0) * (T(k) / T(steps)));
    }
    reached(i);
  }
}

// Rotation-minimizing frames at the parameters x_at(i) into out[i], by
// double reflection. Returns the distance travelled (the polyline through
// the steps).
// The first frame's normal from an up vector: `up` made perpendicular to
// the tangent, or the Frenet normal where up is parallel to the tangent (or
// zero): its perpendicular part is then below sqrt(eps) of its length, and
// its direction rounding noise. A non-finite up never gets here (nan_up).
template <scalar T, glm::qualifier Q>
[[nodiscard]] Frame<T, Q> upright(Frame<T, Q> const& frenet, glm::vec<3, T, Q> const& up) noexcept {
  using V = glm::vec<3, T, Q>;
  V const& t = frenet.tangent;
  V const perpendicular = up - glm::dot(up, t) * t;
  T const length = robust_length(perpendicular);
  if (!(length > std::sqrt(std::numeric_limits<T>::epsilon()) * robust_length(up))) {
    return frenet;
  }
  V const normal = perpendicular / length;
  return {t, normal, glm::cross(t, normal)};
}

template <curve3 C, typename At, glm::qualifier Q>
typename C::value_type walk_frames(C const& c, At const& x_at,
                                   std::span<Frame<typename C::value_type, Q>> out,
                                   typename C::vec_type const* up = nullptr) noexcept {
  using V = typename C::vec_type;
  using T = typename C::value_type;
  std::array<V, 4> const d0 = jet(c, x_at(0));
  auto const frenet = frenet_from_jet<C>(d0);
  Frame<T, Q> const start{frenet.tangent, frenet.normal, frenet.binormal};
  Frame<T, Q> const first = up != nullptr ? upright(start, *up) : start;
  out[0] = first;
  V x_prev = d0[0];
  V t_prev = first.tangent;
  V r = first.normal;
  T distance(0);
  for_each_step(
      c, x_at, out.size(),
      [&](T x) {
        std::array<V, 4> const d = jet(c, x);
        V t = unit_tangent(d[1], d[2], d[3]);
        if (!(glm::dot(t, t) > T(0))) {
          t = t_prev;  // a held (constant) segment: the frame holds too
        }
        r = double_reflection(x_prev, t_prev, r, d[0], t);
        distance += robust_length(d[0] - x_prev);
        x_prev = d[0];
        t_prev = t;
      },
      [&](std::size_t i) {
        out[i] = {t_prev, r, glm::cross(t_prev, r)};
      });
  return distance;
}

// On a loop walked from t_min to t_max the last normal differs from the
// first by a rotation about the (shared) tangent; undo it gradually, in
// proportion to the distance travelled, which a second pass over the same
// steps recomputes (positions only) so that nothing is allocated.
template <curve3 C, typename At, glm::qualifier Q>
void spread_seam_twist(C const& c, At const& x_at, typename C::value_type total,
                       std::span<Frame<typename C::value_type, Q>> out) noexcept {
  using V = typename C::vec_type;
  using T = typename C::value_type;
  std::size_t const n = out.size();
  Frame<T, Q> const& first = out[0];
  V const& r_end = out[n - 1].normal;
  T const angle = std::atan2(glm::dot(glm::cross(r_end, first.normal), first.tangent),
                             glm::dot(r_end, first.normal));
  V x_prev = c.template derivative<0>(x_at(0));
  T distance(0);
  for_each_step(
      c, x_at, n,
      [&](T x) {
        V const p = c.template derivative<0>(x);
        distance += robust_length(p - x_prev);
        x_prev = p;
      },
      [&](std::size_t i) {
        T const fraction = total > T(0) ? distance / total : T(i) / T(n - 1);
        T const a = angle * fraction;
        Frame<T, Q>& f = out[i];
        V const normal = std::cos(a) * f.normal + std::sin(a) * f.binormal;
        f.normal = normal;
        f.binormal = glm::cross(f.tangent, normal);
      });
}

// True (and every frame NaN) when up is given and not finite: the double
// reflections would otherwise recover a normal from the NaN start.
template <typename V, typename F>
[[nodiscard]] bool nan_up(V const* up, std::span<F> out) noexcept {
  if (up == nullptr || all_finite(*up)) {
    return false;
  }
  V const nan(std::numeric_limits<typename V::value_type>::quiet_NaN());
  for (F& f : out) {
    f = {nan, nan, nan};
  }
  return true;
}

// The evenly spaced frames of rotation_minimizing_frames(c, out[, up]).
template <curve3 C>
void evenly_spaced_frames(C const& c, std::span<frame_type<C>> out,
                          typename C::vec_type const* up) noexcept {
  using T = typename C::value_type;
  std::size_t const n = out.size();
  if (n == 0 || nan_up(up, out)) {
    return;
  }
  T const lo = c.t_min();
  T const hi = c.t_max();
  T const dx = (hi - lo) / T(n > 1 ? n - 1 : 1);
  auto const x_at = [&](std::size_t i) { return i + 1 == n && n > 1 ? hi : lo + T(i) * dx; };
  T const total = walk_frames(c, x_at, out, up);
  if (closed_curve(c) && n > 1) {
    spread_seam_twist(c, x_at, total, out);
  }
}

// The frames at the caller's parameters of rotation_minimizing_frames(c, xs, out[, up]).
template <curve3 C>
void frames_at(C const& c, std::span<typename C::value_type const> xs, std::span<frame_type<C>> out,
               typename C::vec_type const* up) {
  if (xs.size() != out.size()) {
    raise_size_mismatch("rotation_minimizing_frames", xs.size(), out.size());
  }
  if (xs.empty() || nan_up(up, out)) {
    return;
  }
  auto const x_at = [&](std::size_t i) { return xs[i]; };
  auto const total = walk_frames(c, x_at, out, up);
  if (closed_curve(c) && xs.size() > 1 && xs.front() == c.t_min() && xs.back() == c.t_max()) {
    spread_seam_twist(c, x_at, total, out);
  }
}

}  // namespace detail

/// @brief The unit tangent of c at x, from the first derivative; at a point
/// where the speed vanishes (a cusp), the direction of the first non-zero
/// higher derivative; zero only on a constant curve. NaN for NaN x.
/// @tparam C a `curve`: `HermiteSegment`, `CatmullRomCurve`, `Measured`, ...
template <curve C>
[[nodiscard]] typename C::vec_type unit_tangent(C const& c, typename C::value_type x) noexcept {
  std::array<typename C::vec_type, 4> const d = detail::jet(c, x);
  if (!detail::all_finite(d[1])) {
    return typename C::vec_type(std::numeric_limits<typename C::value_type>::quiet_NaN());
  }
  return detail::unit_tangent(d[1], d[2], d[3]);
}

/// @brief The curvature vector d^2 c / ds^2 of c at x, with respect to arc
/// length: the second derivative without its tangential part, over the
/// squared speed. Zero on straight pieces and where the speed vanishes; NaN
/// for NaN x. The same at the same point whatever the parametrization.
/// @tparam C a `curve`
template <curve C>
[[nodiscard]] typename C::vec_type curvature_vector(C const& c, typename C::value_type x) noexcept {
  std::array<typename C::vec_type, 4> const d = detail::jet(c, x);
  if (!detail::all_finite(d[1]) || !detail::all_finite(d[2])) {
    return typename C::vec_type(std::numeric_limits<typename C::value_type>::quiet_NaN());
  }
  return detail::curvature_vector(d[1], d[2]);
}

/// @brief The curvature |d^2 c / ds^2| of c at x: 0 on straight pieces and
/// where the speed vanishes; near a cusp it saturates at the largest finite T
/// instead of overflowing. NaN for NaN x.
/// @tparam C a `curve`
template <curve C>
[[nodiscard]] typename C::value_type curvature(C const& c, typename C::value_type x) noexcept {
  using T = typename C::value_type;
  T const k = detail::robust_length(curvature_vector(c, x));
  return std::isnan(k) || std::isfinite(k) ? k : std::numeric_limits<T>::max();
}

/// @brief The torsion of a 3D curve c at x; 0 where the curvature vanishes,
/// saturated at the largest finite T where it would overflow, NaN for NaN x.
/// @tparam C a `curve` in three dimensions
template <curve3 C>
[[nodiscard]] typename C::value_type torsion(C const& c, typename C::value_type x) noexcept {
  std::array<typename C::vec_type, 4> const d = detail::jet(c, x);
  if (!detail::all_finite(d[1]) || !detail::all_finite(d[2]) || !detail::all_finite(d[3])) {
    return std::numeric_limits<typename C::value_type>::quiet_NaN();
  }
  return detail::torsion(d[1], d[2], d[3]);
}

/// @brief The Frenet frame of a 3D curve c at x: unit tangent, principal
/// normal, binormal. NaN members for NaN x.
///
/// Where the curvature vanishes (straight pieces, inflections) the normal is
/// undefined; a fixed perpendicular of the tangent is used instead.
/// @tparam C a `curve` in three dimensions
template <curve3 C>
[[nodiscard]] frame_type<C> frenet_frame(C const& c, typename C::value_type x) noexcept {
  return detail::frenet_from_jet<C>(detail::jet(c, x));
}

/// @brief Rotation-minimizing frames of a 3D curve at out.size() parameters
/// evenly spaced from t_min() to t_max() (like `sample`), by double reflection.
///
/// The first normal is the Frenet normal at t_min() (a fixed perpendicular
/// where that is undefined). Between output frames the reflections take at
/// least 32 steps per segment, so accuracy does not depend on out.size(). On
/// a loop (`closed()`) the twist left at the seam is spread over the frames in
/// proportion to the distance travelled, so the last frame meets the first.
/// Allocation-free; NaN frames on a moved-from curve.
/// @tparam C a `curve` in three dimensions
template <curve3 C>
void rotation_minimizing_frames(C const& c, std::span<frame_type<C>> out) noexcept {
  detail::evenly_spaced_frames(c, out, nullptr);
}

/// @brief `rotation_minimizing_frames(c, out)` starting upright: the first
/// normal is `up` made perpendicular to the start tangent (the Frenet normal
/// where `up` is parallel to it, or zero), and the frames carry it along, as
/// a camera on a rail keeps its up. On a loop the seam's twist is spread as
/// without `up`. NaN in `up` gives NaN frames. Allocation-free.
/// @tparam C a `curve` in three dimensions
template <curve3 C>
void rotation_minimizing_frames(C const& c, std::span<frame_type<C>> out,
                                typename C::vec_type const& up) noexcept {
  detail::evenly_spaced_frames(c, out, &up);
}

/// @brief Rotation-minimizing frames of a 3D curve at the caller's parameters
/// xs (sorted, increasing), for example a camera's frame times or arc-length
/// positions: out[i] is the frame at xs[i].
///
/// The same construction as the evenly spaced overload: the first normal is
/// the Frenet normal at xs[0], at least 32 double-reflection steps per
/// segment lie between consecutive frames. On a loop sampled from t_min() to
/// t_max() exactly (xs.front() == t_min(), xs.back() == t_max()) the seam's
/// twist is spread so that the last frame meets the first. Allocation-free.
/// @tparam C a `curve` in three dimensions
/// @throws std::invalid_argument if xs and out differ in size, before writing anything
template <curve3 C>
void rotation_minimizing_frames(C const& c, std::span<typename C::value_type const> xs,
                                std::span<frame_type<C>> out) {
  detail::frames_at(c, xs, out, nullptr);
}

/// @brief `rotation_minimizing_frames(c, xs, out)` starting upright: the
/// first normal is `up` made perpendicular to the tangent at xs[0] (the
/// Frenet normal where `up` is parallel to it, or zero), and the frames carry
/// it along. NaN in `up` gives NaN frames. Allocation-free.
/// @tparam C a `curve` in three dimensions
/// @throws std::invalid_argument if xs and out differ in size, before writing anything
template <curve3 C>
void rotation_minimizing_frames(C const& c, std::span<typename C::value_type const> xs,
                                std::span<frame_type<C>> out, typename C::vec_type const& up) {
  detail::frames_at(c, xs, out, &up);
}

CRSPLINE_NAMESPACE_END
