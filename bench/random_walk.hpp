// The points the construction and edit benchmarks build curves through.
#pragma once

#include <cstddef>
#include <random>
#include <vector>

#include <glm/vec3.hpp>

namespace bench {

// n points of a random walk with steps in [-1, 1] on each axis, always the
// same ones. No drift: the walk stays near the origin, where float is fine
// enough that consecutive points do not coincide even at a million of them.
inline std::vector<glm::vec3> random_walk(std::size_t n) {
  std::mt19937 rng(2024);
  std::uniform_real_distribution<float> step(-1, 1);
  std::vector<glm::vec3> points(n);
  glm::vec3 p(0);
  for (auto& q : points) {
    for (glm::length_t c = 0; c < 3; ++c) {
      p[c] += step(rng);
    }
    q = p;
  }
  return points;
}

}  // namespace bench
