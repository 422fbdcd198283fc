/// @file
/// @brief Orientation along a path: rotation-minimizing frames as quaternions, with a
/// roll about the tangent interpolated by any 1D curve.
#pragma once

#include <cmath>
#include <cstddef>
#include <span>
#include <type_traits>
#include <vector>

#include <glm/ext/quaternion_trigonometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>

#include "concepts.hpp"
#include "config.hpp"
#include "detail/glm_vectors.hpp"
#include "detail/memory.hpp"
#include "error.hpp"
#include "frames.hpp"

CRSPLINE_NAMESPACE_BEGIN

/// @brief The rotation that takes +X to the frame's tangent (forward), +Y to
/// its normal (up) and +Z to its binormal (tangent x normal): right-handed.
///
/// For engines that look along -Z with +Y up, use
/// `frame_orientation(f) * glm::angleAxis(-glm::half_pi<T>(), glm::vec<3, T, Q>(0, 1, 0))`,
/// which takes -Z to the tangent and keeps +Y on the normal.
/// @tparam T floating-point scalar type
/// @tparam Q GLM qualifier
template <scalar T, glm::qualifier Q>
[[nodiscard]] glm::qua<T, Q> frame_orientation(Frame<T, Q> const& f) noexcept {
  glm::mat<3, 3, T, Q> const axes(f.tangent, f.normal, f.binormal);
  return glm::normalize(glm::quat_cast(axes));
}

/// @brief The orientations of frames (for example from
/// `rotation_minimizing_frames(c, xs, frames)`), each turned by roll(xs[i])
/// radians about its tangent: `frame_orientation` times a rotation about +X.
///
/// `roll` is any curve with one-dimensional values (a `CatmullRomCurve<1>`,
/// a `pchip` channel) on the same parameter as xs. Allocation-free.
/// @throws std::invalid_argument if the three spans differ in size, before writing anything
template <scalar T, glm::qualifier Q, curve Roll>
void frame_orientations(std::span<Frame<T, Q> const> frames, std::span<T const> xs,
                        Roll const& roll, std::span<glm::qua<T, Q>> out) {
  static_assert(detail::vec_traits<typename Roll::vec_type>::length == 1,
                "crspline::frame_orientations requires a roll curve of one-dimensional values");
  if (frames.size() != out.size() || xs.size() != out.size()) {
    detail::raise_size_mismatch("frame_orientations", xs.size(), out.size());
  }
  glm::vec<3, T, Q> const forward(T(1), T(0), T(0));
  for (std::size_t i = 0; i < out.size(); ++i) {
    T const angle = static_cast<T>(roll.template derivative<0>(xs[i])[0]);
    out[i] = glm::normalize(frame_orientation(frames[i]) * glm::angleAxis(angle, forward));
  }
}

namespace detail {

template <typename C>
using orientation_t =
    glm::qua<typename C::value_type, detail::vec_traits<typename C::vec_type>::qualifier>;

// path_orientation's overloads: the frames (upright where up is given), then
// their orientations, turned by roll where one is given.
template <curve3 C, typename Roll>
void oriented_frames(C const& path, std::span<typename C::value_type const> xs,
                     std::span<orientation_t<C>> out, Roll const* roll,
                     typename C::vec_type const* up) {
  if (xs.size() != out.size()) {
    raise_size_mismatch("path_orientation", xs.size(), out.size());
  }
  Buffer<frame_type<C>> frames(xs.size());
  frames_at(path, xs, std::span<frame_type<C>>(frames), up);
  if constexpr (!std::is_same_v<Roll, std::nullptr_t>) {
    frame_orientations(std::span<frame_type<C> const>(frames), xs, *roll, out);
  } else {
    for (std::size_t i = 0; i < out.size(); ++i) {
      out[i] = frame_orientation(frames[i]);
    }
  }
}

}  // namespace detail

/// @brief The orientation of a 3D position curve at sorted parameters xs:
/// its rotation-minimizing frames (closing without a seam on a loop sampled
/// from t_min() to t_max()) as quaternions, turned by roll(xs[i]) about the
/// tangent. The axis convention is `frame_orientation`'s.
///
/// Allocates xs.size() frames; `rotation_minimizing_frames` into your own
/// storage and `frame_orientations` do the same without allocating.
/// @throws std::invalid_argument if xs and out differ in size, before writing anything
template <curve3 C, curve Roll>
void path_orientation(C const& path, std::span<typename C::value_type const> xs,
                      std::span<detail::orientation_t<C>> out, Roll const& roll) {
  detail::oriented_frames(path, xs, out, &roll, nullptr);
}

/// @brief `path_orientation(path, xs, out, roll)` starting upright: the first
/// frame's normal (the orientation's +Y) is `up` made perpendicular to the
/// start tangent, as `rotation_minimizing_frames(c, xs, out, up)` makes it;
/// the roll turns on top of it.
/// @throws std::invalid_argument if xs and out differ in size, before writing anything
template <curve3 C, curve Roll>
void path_orientation(C const& path, std::span<typename C::value_type const> xs,
                      std::span<detail::orientation_t<C>> out, Roll const& roll,
                      typename C::vec_type const& up) {
  detail::oriented_frames(path, xs, out, &roll, &up);
}

/// @brief `path_orientation` without a roll: the rotation-minimizing frames as quaternions.
/// @throws std::invalid_argument if xs and out differ in size, before writing anything
template <curve3 C>
void path_orientation(C const& path, std::span<typename C::value_type const> xs,
                      std::span<detail::orientation_t<C>> out) {
  detail::oriented_frames(path, xs, out, static_cast<std::nullptr_t const*>(nullptr), nullptr);
}

/// @brief `path_orientation` without a roll, starting upright (see the roll overload).
/// @throws std::invalid_argument if xs and out differ in size, before writing anything
template <curve3 C>
void path_orientation(C const& path, std::span<typename C::value_type const> xs,
                      std::span<detail::orientation_t<C>> out, typename C::vec_type const& up) {
  detail::oriented_frames(path, xs, out, static_cast<std::nullptr_t const*>(nullptr), &up);
}

CRSPLINE_NAMESPACE_END
