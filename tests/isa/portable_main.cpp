// Built with the project's portable flags and linked after avx2_part.cpp: run
// on a CPU without AVX (qemu-x86_64 -cpu Nehalem) it must not reach any of
// that file's AVX2 code. With an argument it calls the AVX2 file too (for a
// CPU that has AVX2), so that the two files' results can be compared.
#include <crspline/catmull_rom_curve.hpp>

#include <array>
#include <cmath>
#include <cstdio>
#include <span>

float avx2_part(float shift);

namespace {
float portable_part(float shift) {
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
}  // namespace

int main(int argc, char**) {
  float const portable = portable_part(6.0f);
  if (!std::isfinite(portable)) {
    std::puts("portable path: not finite");
    return 1;
  }
  if (argc > 1) {
    float const avx2 = avx2_part(6.0f);
    // The two paths round differently (fused multiply-adds), not more.
    if (!(std::fabs(avx2 - portable) <= 1e-4f * std::fabs(portable))) {
      std::printf("portable %.9g, AVX2 %.9g\n", static_cast<double>(portable),
                  static_cast<double>(avx2));
      return 1;
    }
  }
  std::printf("portable path: %.9g\n", static_cast<double>(portable));
  return 0;
}
