// The work both files of the mixed-ISA test do: build a CatmullRomCurve<3,
// float>, sample it, evaluate derivatives at given parameters, a single
// position, and measure it (Measured's tables are crspline's own vectors), so
// that both instantiate the same crspline functions. Internal
// linkage (an unnamed namespace): each file keeps its own copy of this
// function, so only crspline's functions could be shared between them.
#pragma once

#include <crspline/catmull_rom_curve.hpp>
#include <crspline/measured.hpp>

#include <array>
#include <span>

namespace {

float curve_work(float shift) {
  std::array<glm::vec3, 5> const points{glm::vec3(0, 0, 0), glm::vec3(1, 2, 0), glm::vec3(3, 1, 1),
                                        glm::vec3(4, 4, 2), glm::vec3(shift, 5, 3)};
  crspline::CatmullRomCurve<3, float> const curve(std::span<glm::vec3 const>(points),
                                                  {.alpha = 0.5f});
  std::array<glm::vec3, 64> out{};
  curve.sample(std::span<glm::vec3>(out));
  std::array<float, 3> const xs{0.1f, 0.7f, 1.9f};
  std::array<glm::vec3, 3> velocities{};
  curve.evaluate<1>(std::span<float const>(xs), std::span<glm::vec3>(velocities));
  crspline::Measured const measured(curve);
  measured.sample_by_length(std::span<glm::vec3>(out));
  return out[17].x + curve.position(1.25f).y + velocities[1].z + measured.length() +
         measured.closest(glm::vec3(1, 1, 1)).distance;
}

}  // namespace
