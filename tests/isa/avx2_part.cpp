// Built with -mavx2 -mfma and linked before portable_main.cpp: every crspline
// function this file instantiates is one the portable file uses too.
#include <crspline/catmull_rom_curve.hpp>

#include <array>
#include <span>

float avx2_part(float shift) {
  std::array<glm::vec3, 5> const points{glm::vec3(0, 0, 0), glm::vec3(1, 2, 0), glm::vec3(3, 1, 1),
                                        glm::vec3(4, 4, 2), glm::vec3(shift, 5, 3)};
  crspline::CatmullRomCurve<3, float> const curve(std::span<glm::vec3 const>(points),
                                                  {.alpha = 0.5f});
  std::array<glm::vec3, 64> out{};
  curve.sample(std::span<glm::vec3>(out));
  std::array<float, 3> const xs{0.1f, 0.7f, 1.9f};
  std::array<glm::vec3, 3> velocities{};
  curve.evaluate<1>(std::span<float const>(xs), std::span<glm::vec3>(velocities));
  return out[17].x + curve.position(1.25f).y + velocities[1].z;
}
