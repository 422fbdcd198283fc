// A consumer: builds a curve through the umbrella header and checks that it
// interpolates its points. Exits non-zero on failure.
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
  std::printf("consumer: crspline %d.%d.%d works\n", CRSPLINE_VERSION_MAJOR, CRSPLINE_VERSION_MINOR,
              CRSPLINE_VERSION_PATCH);
  return 0;
}
