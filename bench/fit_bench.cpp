// Curves from measured data (fit.hpp): the smoothing spline of N noisy
// points (double, scalar and 3-D), at a given lambda and with each
// component's lambda by GCV, beside the interpolating natural cubic spline
// of the same points (one tridiagonal solve) in the same run.
#include <crspline/crspline.hpp>

#include <cmath>
#include <cstddef>
#include <random>
#include <vector>

#include <benchmark/benchmark.h>

namespace {

template <glm::length_t L>
struct Data {
  std::vector<double> x;
  std::vector<glm::vec<L, double>> y;
};

template <glm::length_t L>
Data<L> make_data(std::size_t n) {
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0, 0.05);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  Data<L> d{std::vector<double>(n), std::vector<glm::vec<L, double>>(n)};
  for (std::size_t i = 0; i < n; ++i) {
    d.x[i] = (static_cast<double>(i) + jitter(rng)) * 0.01;
    for (glm::length_t c = 0; c < L; ++c) {
      d.y[i][c] = std::sin(d.x[i] * (1 + c)) + noise(rng);
    }
  }
  return d;
}

template <glm::length_t L>
void interpolating_spline(benchmark::State& state) {
  auto const d = make_data<L>(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) {
    auto curve = crspline::cubic_spline(d.x, d.y, crspline::SplineEnd::natural);
    benchmark::DoNotOptimize(&curve);
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

template <glm::length_t L>
void smoothing_given_lambda(benchmark::State& state) {
  auto const d = make_data<L>(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) {
    auto curve = crspline::smoothing_spline(d.x, d.y, 1e-4);
    benchmark::DoNotOptimize(&curve);
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

template <glm::length_t L>
void smoothing_gcv(benchmark::State& state) {
  auto const d = make_data<L>(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) {
    auto curve = crspline::smoothing_spline(d.x, d.y);
    benchmark::DoNotOptimize(&curve);
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void sizes(benchmark::internal::Benchmark* b) {
  b->RangeMultiplier(10)->Range(1000, 1000000)->Unit(benchmark::kMillisecond);
}

}  // namespace

BENCHMARK(interpolating_spline<1>)->Apply(sizes);
BENCHMARK(smoothing_given_lambda<1>)->Apply(sizes);
BENCHMARK(smoothing_gcv<1>)->Apply(sizes);
BENCHMARK(interpolating_spline<3>)->Apply(sizes);
BENCHMARK(smoothing_given_lambda<3>)->Apply(sizes);
BENCHMARK(smoothing_gcv<3>)->Apply(sizes);

BENCHMARK_MAIN();
