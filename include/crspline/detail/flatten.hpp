/// @file
/// @brief Flattening: a polyline within a tolerance of a piecewise cubic, adaptive, never
/// with more pieces than Wang's formula gives for uniform subdivision.
#pragma once

#include <array>
#include <cmath>
#include <concepts>
#include <cstddef>

#include <glm/geometric.hpp>

#include "../concepts.hpp"
#include "../config.hpp"
#include "algorithm.hpp"
#include "glm_vectors.hpp"
#include "power_form.hpp"

CRSPLINE_NAMESPACE_BEGIN
namespace detail {

// What flatten writes to: an iterator `*out++ = point` takes, as
// std::output_iterator says, without all of <iterator>.
template <typename Out, typename V>
concept point_output = std::movable<Out> && requires(Out out, V const& v) {
  *out++ = v;
};

// `*out++ = v` appends v to a container (std::back_inserter's job, for the
// same reason).
template <typename Container>
class Appender {
 public:
  explicit Appender(Container& container) noexcept : container_(&container) {}
  Appender& operator*() noexcept { return *this; }
  Appender& operator++() noexcept { return *this; }
  Appender operator++(int) noexcept { return *this; }
  template <typename V>
  Appender& operator=(V const& v) {
    container_->push_back(v);
    return *this;
  }

 private:
  Container* container_;
};

// The larger second difference of a cubic Bezier's controls: M in Wang's formula.
template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] T second_difference(std::array<glm::vec<L, T, Q>, 4> const& b) noexcept {
  return detail::larger(glm::length(b[0] - T(2) * b[1] + b[2]),
                        glm::length(b[1] - T(2) * b[2] + b[3]));
}

// Wang's formula: the uniform pieces a cubic Bezier b0..b3 needs for every
// piece to lie within `tolerance` of its chord, ceil(sqrt(3/4 M / tolerance))
// with M the larger second difference of the control points. Capped (2^24
// pieces a segment) where the tolerance is below anything T resolves.
template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] std::size_t wang_pieces(std::array<glm::vec<L, T, Q>, 4> const& b,
                                      T tolerance) noexcept {
  T const n = std::ceil(std::sqrt(T(0.75) * second_difference(b) / tolerance));
  constexpr T cap = T(1 << 24);
  return n >= T(1) ? static_cast<std::size_t>(detail::smaller(n, cap)) : 1;
}

// Distance from q to the segment a-b.
template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] T distance_to_chord(glm::vec<L, T, Q> const& q, glm::vec<L, T, Q> const& a,
                                  glm::vec<L, T, Q> const& b) noexcept {
  glm::vec<L, T, Q> const d = b - a;
  T const dd = glm::dot(d, d);
  T const u = dd > T(0) ? detail::clamp(glm::dot(q - a, d) / dd, T(0), T(1)) : T(0);
  return glm::length(q - (a + u * d));
}

// A bound on how far the cubic with Bezier controls c strays from its chord
// c0-c3, the smallest of three: Wang's for one piece; the convex hull's
// (the curve lies in the hull of its controls, and the distance to the
// chord is largest at a vertex); and the distance from the chord's own
// parametrization, B(s) - L(s) = 3 s (1 - s) ((1 - s) e1 + s e2) with e1, e2
// the controls' offsets from the chord's thirds, at most 3/4 max |e|.
template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] T chord_error(std::array<glm::vec<L, T, Q>, 4> const& c) noexcept {
  T const m = second_difference(c);
  T const hull =
      detail::larger(distance_to_chord(c[1], c[0], c[3]), distance_to_chord(c[2], c[0], c[3]));
  T const e = detail::larger(glm::length(c[1] - (T(2) * c[0] + c[3]) / T(3)),
                             glm::length(c[2] - (c[0] + T(2) * c[3]) / T(3)));
  return detail::smaller(detail::smaller(T(0.75) * m, hull), T(0.75) * e);
}

// Writes the polyline of one segment with Hermite controls p0, m0, p1, m1 on
// its unit parameter, after p0 (the caller writes it) and ending exactly at
// p1. Greedy: from each vertex the longest piece found whose chord_error is
// within the tolerance, the next try scaled by sqrt(tolerance / error) (the
// error of a short piece grows with the square of its length); never a piece
// shorter than 1/n, n from Wang's formula, which is within it by Wang's
// bound: so at most n pieces.
template <glm::length_t L, scalar T, glm::qualifier Q, typename Out>
Out flatten_segment(std::array<glm::vec<L, T, Q>, 4> const& h, T tolerance, Out out) {
  using vec_type = glm::vec<L, T, Q>;
  PowerSegment<L, T, Q> const a = hermite_to_power(h[0], h[1], h[2], h[3]);
  std::array<vec_type, 4> const bezier{h[0], h[0] + h[1] / T(3), h[2] - h[3] / T(3), h[2]};
  T const shortest = T(1) / T(wang_pieces(bezier, tolerance));
  // Within rounding of the shortest piece, the rest of the segment is one piece.
  T const last = shortest * (T(1) + T(8) * std::numeric_limits<T>::epsilon());
  auto const position = [&](T t) { return t >= T(1) ? h[2] : evaluate_power<0>(a, t); };
  T t(0);
  vec_type at = h[0];
  vec_type velocity = h[1];
  T step = T(1);
  while (t < T(1)) {
    step = detail::larger(detail::smaller(step, T(1) - t), detail::smaller(shortest, T(1) - t));
    if (T(1) - t <= last) {
      step = T(1) - t;
    }
    for (;;) {
      if (step <= last) {
        break;  // within the tolerance by Wang's bound
      }
      T const e = detail::smaller(t + step, T(1));
      vec_type const end = position(e);
      std::array<vec_type, 4> const piece{at, at + (step / T(3)) * velocity,
                                          end - (step / T(3)) * evaluate_power<1>(a, e), end};
      T const error = chord_error(piece);
      if (error <= tolerance) {
        break;
      }
      T const shrink = T(0.95) * std::sqrt(tolerance / error);
      step = detail::larger(step * detail::clamp(shrink, T(0.1), T(0.9)), shortest);
    }
    T const e = t + step >= T(1) - T(4) * std::numeric_limits<T>::epsilon() ? T(1) : t + step;
    at = position(e);
    velocity = evaluate_power<1>(a, e);
    *out++ = at;
    t = e;
    step *= T(2);  // the next piece may be longer
  }
  return out;
}

}  // namespace detail
CRSPLINE_NAMESPACE_END
