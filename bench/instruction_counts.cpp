// Instruction counts per sample, for valgrind --tool=callgrind: each kernel
// runs once over kSamples samples inside a function of its own that is never
// inlined, so callgrind's --toggle-collect can count it alone. Repeatable on a
// busy machine, unlike timings. bench/README.md has the command.
//
// Valgrind does not decode AVX-512: build this for x86-64-v3 (AVX2 + FMA),
// as the bench preset does for this program. The number of points is the
// first argument (1,024 without one).
#include <crspline/crspline.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

// GLM 1.x refuses its gtx/ headers without this (0.9.9 only warns).
#define GLM_ENABLE_EXPERIMENTAL
#include <glm/gtx/spline.hpp>

namespace {

constexpr std::size_t kSamples = 1'000'000;

// The evaluation benchmark's walk: no drift, so that float resolves the
// centripetal knots of a million points.
std::vector<glm::vec3> points(std::size_t n) {
  std::mt19937 rng(2024);
  std::uniform_real_distribution<float> step(-1, 1);
  std::vector<glm::vec3> out(n);
  glm::vec3 p(0);
  for (auto& q : out) {
    for (glm::length_t c = 0; c < 3; ++c) {
      p[c] += step(rng);
    }
    q = p;
  }
  return out;
}

[[gnu::noinline]] void count_store_only(std::vector<glm::vec3>& out) {
  glm::vec3 const a(1);
  glm::vec3 const b(2);
  float const step = 1.0f / float(kSamples);
  for (std::size_t i = 0; i < kSamples; ++i) {
    out[i] = a + (float(i) * step) * (b - a);
  }
}

[[gnu::noinline]] void count_glm(std::vector<glm::vec3> const& p, std::vector<glm::vec3>& out) {
  auto const n = static_cast<std::ptrdiff_t>(p.size());
  float const step = float(n - 1) / float(kSamples - 1);
  for (std::size_t i = 0; i < kSamples; ++i) {
    float const x = float(i) * step;
    std::ptrdiff_t const j = std::min(static_cast<std::ptrdiff_t>(x), n - 2);
    auto const at = [&](std::ptrdiff_t k) {
      return p[static_cast<std::size_t>(std::clamp<std::ptrdiff_t>(k, 0, n - 1))];
    };
    out[i] = glm::catmullRom(at(j - 1), at(j), at(j + 1), at(j + 2), x - float(j));
  }
}

[[gnu::noinline]] void count_sample(crspline::CatmullRomCurve<3, float> const& curve,
                                    std::vector<glm::vec3>& out) {
  curve.sample(out);
}

[[gnu::noinline]] void count_sample_derivative(crspline::CatmullRomCurve<3, float> const& curve,
                                               std::vector<glm::vec3>& out) {
  curve.sample<1>(out);
}

[[gnu::noinline]] void count_evaluate(crspline::CatmullRomCurve<3, float> const& curve,
                                      std::vector<float> const& xs, std::vector<glm::vec3>& out) {
  curve.evaluate(xs, out);
}

[[gnu::noinline]] void count_single_point(crspline::CatmullRomCurve<3, float> const& curve,
                                          std::vector<float> const& xs,
                                          std::vector<glm::vec3>& out) {
  for (std::size_t i = 0; i < kSamples; ++i) {
    out[i] = curve.position(xs[i]);
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t const n = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 1024;
  auto const p = points(n);
  crspline::CatmullRomCurve<3, float> const uniform(p);
  crspline::CatmullRomCurve<3, float> const centripetal(p, {.alpha = 0.5f});
  std::vector<float> sorted(kSamples);
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(centripetal.t_min(), centripetal.t_max());
  for (float& x : sorted) {
    x = u(rng);
  }
  std::vector<float> random = sorted;
  std::sort(sorted.begin(), sorted.end());
  std::vector<glm::vec3> out(kSamples);

  count_store_only(out);
  count_glm(p, out);
  count_sample(centripetal, out);
  count_sample_derivative(uniform, out);
  count_evaluate(centripetal, sorted, out);
  count_single_point(centripetal, random, out);
  std::printf("%g\n", double(out[kSamples / 2].x));  // keep the results alive
  return 0;
}
