/// @file
/// @brief Exact coordinate ranges and hull boxes of segments, distances to boxes, and a box tree
/// over consecutive segments.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include <glm/common.hpp>

#include "../concepts.hpp"
#include "../config.hpp"
#include "memory.hpp"
#include "polynomial_roots.hpp"
#include "power_form.hpp"
#include "scaling.hpp"
#include "vec_math.hpp"

CRSPLINE_NAMESPACE_BEGIN
namespace detail {

// The exact range of one coordinate p(t) = p[0] + p[1] t + p[2] t^2 +
// p[3] t^3 over [0, 1]: the ends, p[0] and end (the segment's own end
// point: Horner's value at 1 rounds, and with fused multiply-adds it can
// land past it), and the extrema where p'(t) vanishes.
template <scalar T>
void axis_range(std::array<T, 4> const& p, T end, T& low, T& high) noexcept {
  low = smaller(p[0], end);
  high = larger(p[0], end);
  // The roots do not change when all three coefficients are scaled, and
  // scaled they can be squared without overflow or underflow.
  T const largest = larger(larger(std::fabs(p[1]), std::fabs(T(2) * p[2])), std::fabs(T(3) * p[3]));
  T const s = PowerOfTwo<T>::for_magnitude(largest).factor;
  quadratic_roots(T(3) * p[3] * s, T(2) * p[2] * s, p[1] * s, [&](T t) {
    if (t > T(0) && t < T(1)) {
      T const v = horner(p, t);
      low = smaller(low, v);
      high = larger(high, v);
    }
  });
}

// The box of the segment's Bezier control points, which holds the segment
// (the convex hull property): exact on every axis along which the segment
// is monotone, wider where it turns back, and found with no roots. It is
// widened by the rounding of the control points and of evaluated positions,
// and kept finite. Written component by component: GLM 0.9.9's glm::min,
// glm::max and glm::abs go through its generic function-per-component
// machinery, which the compiler does not fold into min/max instructions
// where only SSE2 is enabled.
template <glm::length_t L, scalar T, glm::qualifier Q>
void hull_box(PowerSegment<L, T, Q> const& a, glm::vec<L, T, Q>& lo,
              glm::vec<L, T, Q>& hi) noexcept {
  T const third = T(1) / T(3);
  T const rounding = T(8) * std::numeric_limits<T>::epsilon();
  T const most = std::numeric_limits<T>::max();
  for (glm::length_t c = 0; c < L; ++c) {
    T const b0 = a[0][c];
    T const b1 = b0 + a[1][c] * third;
    T const b2 = b0 + (T(2) * a[1][c] + a[2][c]) * third;
    T const b3 = b0 + (a[1][c] + (a[2][c] + a[3][c]));
    T const room = rounding * (std::fabs(a[0][c]) + std::fabs(a[1][c]) + std::fabs(a[2][c]) +
                               std::fabs(a[3][c]));
    lo[c] = larger(smaller(smaller(b0, b3), smaller(b1, b2)) - room, -most);
    hi[c] = smaller(larger(larger(b0, b3), larger(b1, b2)) + room, most);
  }
}

// Squared distance from q to the box [lo, hi], everything multiplied by a
// power of two s first (so that nothing overflows): a lower bound for
// every point inside it, in the same scaled units.
template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] T box_distance2(glm::vec<L, T, Q> const& lo, glm::vec<L, T, Q> const& hi,
                              glm::vec<L, T, Q> const& q, T s) noexcept {
  T sum(0);
  for (glm::length_t c = 0; c < L; ++c) {
    T const d = larger(larger(lo[c] * s - q[c] * s, q[c] * s - hi[c] * s), T(0));
    sum += d * d;
  }
  return sum;
}

// Consecutive segments of a curve lie near each other, so halving the
// segment range gives a useful hierarchy without sorting anything: each node
// boxes a range of segments, leaves hold a few. A query visits the nearer
// child first and skips every node whose box is farther than the best
// point found so far.
template <glm::length_t L, scalar T, glm::qualifier Q>
class BoxTree {
 public:
  BoxTree() = default;

  BoxTree(Buffer<glm::vec<L, T, Q>> const& lo, Buffer<glm::vec<L, T, Q>> const& hi) {
    reserve(lo.size());
    build(lo, hi, 0, static_cast<std::uint32_t>(lo.size()));
  }

  // Room for the tree over `segments` boxes, so that rebuild() for that many
  // allocates nothing.
  void reserve(std::size_t segments) {
    nodes_.reserve(node_count(static_cast<std::uint32_t>(segments)));
  }

  // The tree over other boxes, in place (after reserve() for their count:
  // no allocation).
  void rebuild(Buffer<glm::vec<L, T, Q>> const& lo, Buffer<glm::vec<L, T, Q>> const& hi) {
    nodes_.clear();
    build(lo, hi, 0, static_cast<std::uint32_t>(lo.size()));
  }

  // The nodes' boxes again from the same number of segment boxes, some of
  // which changed: the shape stays, so no allocation.
  void refit(Buffer<glm::vec<L, T, Q>> const& lo, Buffer<glm::vec<L, T, Q>> const& hi) noexcept {
    for (std::size_t k = nodes_.size(); k-- > 0;) {
      // Children come after their parent, so going backwards they are done.
      Node& node = nodes_[k];
      if (node.left == 0) {
        node.lo = lo[node.begin];
        node.hi = hi[node.begin];
        for (std::uint32_t j = node.begin + 1; j < node.end; ++j) {
          node.lo = glm::min(node.lo, lo[j]);
          node.hi = glm::max(node.hi, hi[j]);
        }
      } else {
        node.lo = glm::min(nodes_[node.left].lo, nodes_[node.right].lo);
        node.hi = glm::max(nodes_[node.left].hi, nodes_[node.right].hi);
      }
    }
  }

  // Calls visit(j) for the segments j whose box is nearer q than best(),
  // which visit may lower; nearest subtrees first. Distances are squared and
  // in coordinates multiplied by the power of two s.
  template <typename Best, typename Visit>
  void query(Buffer<glm::vec<L, T, Q>> const& lo, Buffer<glm::vec<L, T, Q>> const& hi,
             glm::vec<L, T, Q> const& q, T s, Best const& best, Visit const& visit) const noexcept {
    if (nodes_.empty()) {
      return;
    }
    // Depth is at most log2(segments) + 1 < 33 with 32-bit indices; each
    // level pushes at most one deferred sibling.
    std::array<std::uint32_t, 72> stack{};
    std::size_t top = 0;
    stack[top++] = 0;
    while (top > 0) {
      Node const& node = nodes_[stack[--top]];
      if (!(box_distance2(node.lo, node.hi, q, s) < best())) {
        continue;
      }
      if (node.left == 0) {
        for (std::uint32_t j = node.begin; j < node.end; ++j) {
          if (box_distance2(lo[j], hi[j], q, s) < best()) {
            visit(j);
          }
        }
        continue;
      }
      T const dl = box_distance2(nodes_[node.left].lo, nodes_[node.left].hi, q, s);
      T const dr = box_distance2(nodes_[node.right].lo, nodes_[node.right].hi, q, s);
      // Push the farther child first, so the nearer one is searched first.
      stack[top++] = dl < dr ? node.right : node.left;
      stack[top++] = dl < dr ? node.left : node.right;
    }
  }

  // The box of every segment together (the root's); the tree is not empty.
  [[nodiscard]] glm::vec<L, T, Q> const& lo() const noexcept { return nodes_.front().lo; }
  [[nodiscard]] glm::vec<L, T, Q> const& hi() const noexcept { return nodes_.front().hi; }

 private:
  struct Node {
    glm::vec<L, T, Q> lo;
    glm::vec<L, T, Q> hi;
    std::uint32_t begin;
    std::uint32_t end;
    std::uint32_t left;  // 0 for a leaf (the root is never a child)
    std::uint32_t right;
  };

  static constexpr std::uint32_t leaf_size = 4;

  // How many nodes build() makes for a range of the given size; halving
  // gives at most two distinct sizes per level, so this is cheap.
  [[nodiscard]] static std::size_t node_count(std::uint32_t size) noexcept {
    if (size <= leaf_size) {
      return 1;
    }
    return 1 + node_count(size / 2) + node_count(size - size / 2);
  }

  std::uint32_t build(Buffer<glm::vec<L, T, Q>> const& lo, Buffer<glm::vec<L, T, Q>> const& hi,
                      std::uint32_t begin, std::uint32_t end) {
    auto const index = static_cast<std::uint32_t>(nodes_.size());
    nodes_.push_back(Node{lo[begin], hi[begin], begin, end, 0, 0});
    if (end - begin <= leaf_size) {
      for (std::uint32_t j = begin + 1; j < end; ++j) {
        nodes_[index].lo = glm::min(nodes_[index].lo, lo[j]);
        nodes_[index].hi = glm::max(nodes_[index].hi, hi[j]);
      }
      return index;
    }
    std::uint32_t const mid = begin + (end - begin) / 2;
    std::uint32_t const left = build(lo, hi, begin, mid);
    std::uint32_t const right = build(lo, hi, mid, end);
    nodes_[index].left = left;
    nodes_[index].right = right;
    nodes_[index].lo = glm::min(nodes_[left].lo, nodes_[right].lo);
    nodes_[index].hi = glm::max(nodes_[left].hi, nodes_[right].hi);
    return index;
  }

  Buffer<Node> nodes_;
};

}  // namespace detail
CRSPLINE_NAMESPACE_END
