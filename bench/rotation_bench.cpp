// Orientation: RotationCurve beside what a GLM user writes by hand, in the
// same run: glm::squad with glm::intermediate precomputed per key and the
// caller finding the segment on uniform knots. Random parameters, float
// quaternions, N keys (a random walk of rotations); one item = one sample.
#define GLM_ENABLE_EXPERIMENTAL  // glm::squad, glm::intermediate (gtx)
#include <crspline/rotation_curve.hpp>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

#include <benchmark/benchmark.h>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/quaternion.hpp>

namespace {

constexpr std::size_t kSamples = 100'000;

std::vector<glm::quat> make_keys(std::size_t n) {
  std::mt19937 rng(5);
  std::normal_distribution<float> g;
  std::vector<glm::quat> keys(n);
  glm::quat q(1, 0, 0, 0);
  for (auto& k : keys) {
    glm::vec3 const axis = glm::normalize(glm::vec3(g(rng), g(rng), g(rng)));
    q = glm::normalize(glm::angleAxis(0.5f + 0.3f * std::fabs(g(rng)), axis) * q);
    k = q;
  }
  return keys;
}

std::vector<float> random_parameters(float hi) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(0, hi);
  std::vector<float> xs(kSamples);
  for (float& x : xs) {
    x = u(rng);
  }
  return xs;
}

void finish(benchmark::State& state) {
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) *
                          static_cast<std::int64_t>(kSamples));
}

void glm_squad(benchmark::State& state) {
  auto const n = static_cast<std::size_t>(state.range(0));
  // The keys as the curve uses them (one hemisphere), so both compute the same curve.
  crspline::RotationCurve<float> const curve(make_keys(n));
  std::vector<glm::quat> const q(curve.keys().begin(), curve.keys().end());
  std::vector<glm::quat> s(n);
  for (std::size_t j = 0; j < n; ++j) {
    s[j] = glm::intermediate(q[j == 0 ? 0 : j - 1], q[j], q[std::min(j + 1, n - 1)]);
  }
  auto const xs = random_parameters(float(n - 1));
  std::vector<glm::quat> out(kSamples);
  for (auto _ : state) {
    for (std::size_t i = 0; i < kSamples; ++i) {
      auto const j = std::min(static_cast<std::size_t>(xs[i]), n - 2);
      float const t = xs[i] - float(j);
      out[i] = glm::squad(q[j], q[j + 1], s[j], s[j + 1], t);
    }
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  finish(state);
}

void crspline_orientation(benchmark::State& state) {
  crspline::RotationCurve<float> const curve(make_keys(static_cast<std::size_t>(state.range(0))));
  auto const xs = random_parameters(curve.t_max());
  std::vector<glm::quat> out(kSamples);
  for (auto _ : state) {
    curve.evaluate(xs, out);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  finish(state);
}

void crspline_angular_velocity(benchmark::State& state) {
  crspline::RotationCurve<float> const curve(make_keys(static_cast<std::size_t>(state.range(0))));
  auto const xs = random_parameters(curve.t_max());
  std::vector<glm::vec3> out(kSamples);
  for (auto _ : state) {
    curve.evaluate_angular_velocity(xs, out);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  finish(state);
}

void sizes(benchmark::internal::Benchmark* b) {
  b->Arg(16)->Arg(1024)->Arg(65536)->Unit(benchmark::kMillisecond);
}

BENCHMARK(glm_squad)->Apply(sizes);
BENCHMARK(crspline_orientation)->Apply(sizes);
BENCHMARK(crspline_angular_velocity)->Apply(sizes);

}  // namespace

BENCHMARK_MAIN();
