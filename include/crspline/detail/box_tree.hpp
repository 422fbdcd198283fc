/// @file
/// @brief A bounding-box tree over consecutive segments, for closest-point queries.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/common.hpp>

#include "../concepts.hpp"
#include "geometry.hpp"

namespace crspline::detail {

// Consecutive segments of a curve lie near each other, so halving the
// segment range gives a useful hierarchy without sorting anything: each node
// boxes a range of segments, leaves hold a few. A query visits the nearer
// child first and skips every node whose box is farther than the best
// point found so far.
template <glm::length_t L, scalar T, glm::qualifier Q>
class BoxTree {
 public:
  BoxTree() = default;

  BoxTree(std::vector<glm::vec<L, T, Q>> const& lo, std::vector<glm::vec<L, T, Q>> const& hi) {
    nodes_.reserve(2 * lo.size());
    build(lo, hi, 0, static_cast<std::uint32_t>(lo.size()));
  }

  // Calls visit(j) for the segments j whose box is nearer q (squared
  // distance) than best(), which visit may lower; nearest subtrees first.
  template <typename Best, typename Visit>
  void query(std::vector<glm::vec<L, T, Q>> const& lo, std::vector<glm::vec<L, T, Q>> const& hi,
             glm::vec<L, T, Q> const& q, Best const& best, Visit const& visit) const noexcept {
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
      if (!(box_distance2(node.lo, node.hi, q) < best())) {
        continue;
      }
      if (node.left == 0) {
        for (std::uint32_t j = node.begin; j < node.end; ++j) {
          if (box_distance2(lo[j], hi[j], q) < best()) {
            visit(j);
          }
        }
        continue;
      }
      T const dl = box_distance2(nodes_[node.left].lo, nodes_[node.left].hi, q);
      T const dr = box_distance2(nodes_[node.right].lo, nodes_[node.right].hi, q);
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

  std::uint32_t build(std::vector<glm::vec<L, T, Q>> const& lo,
                      std::vector<glm::vec<L, T, Q>> const& hi, std::uint32_t begin,
                      std::uint32_t end) {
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

  std::vector<Node> nodes_;
};

}  // namespace crspline::detail
