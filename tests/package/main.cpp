// A consumer: builds curves through the umbrella header and checks that they
// interpolate their points. Exits non-zero on failure.
#include <crspline/crspline.hpp>

#include <cstdio>
#include <vector>

int main() {
  std::vector<glm::vec3> const points{{0, 0, 0}, {1, 2, 0}, {3, 1, 1}, {4, 4, 2}};
  crspline::CatmullRomCurve const curve(points, crspline::CurveOptions<float>{.alpha = 0.5f});
  for (std::size_t j = 0; j < points.size(); ++j) {
    if (curve.position(curve.knots()[j]) != points[j]) {
      std::printf("consumer: the curve misses point %zu\n", j);
      return 1;
    }
  }
  // The tangent rules install with it: PCHIP passes through its keys too.
  std::vector<float> const times{0, 1, 3, 4};
  auto const monotone = crspline::pchip(times, points);
  for (std::size_t j = 0; j < points.size(); ++j) {
    if (monotone.position(times[j]) != points[j]) {
      std::printf("consumer: the PCHIP curve misses point %zu\n", j);
      return 1;
    }
  }
  std::printf("consumer: crspline %d.%d.%d works\n", CRSPLINE_VERSION_MAJOR, CRSPLINE_VERSION_MINOR,
              CRSPLINE_VERSION_PATCH);
  return 0;
}
