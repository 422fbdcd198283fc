// Curves from measured data (fit.hpp): the smoothing spline of N noisy
// points (double, scalar and 3-D), at a given lambda and with each
// component's lambda by GCV, beside the interpolating natural cubic spline
// of the same points (one tridiagonal solve) in the same run; fit() of a
// noisy 2-D stroke of N points within 0.1 and of a 60 Hz channel within
// 0.01, beside the Catmull-Rom curve through the same points. The counter
// `keys` is the fitted curve's key count.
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

std::vector<glm::dvec2> stroke(std::size_t n) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<glm::dvec2> p(n);
  for (std::size_t i = 0; i < n; ++i) {
    double const s = 12.0 * static_cast<double>(i) / static_cast<double>(n);
    p[i] = glm::dvec2(std::cos(s), std::sin(s)) * (3 + std::sin(2 * s)) +
           0.02 * glm::dvec2(u(rng), u(rng));
  }
  return p;
}

void catmull_rom_through_stroke(benchmark::State& state) {
  auto const p = stroke(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) {
    crspline::CatmullRomCurve<2, double> curve(p);
    benchmark::DoNotOptimize(&curve);
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void fit_stroke(benchmark::State& state) {
  auto const p = stroke(static_cast<std::size_t>(state.range(0)));
  std::size_t keys = 0;
  for (auto _ : state) {
    auto curve = crspline::fit(p, 0.1);
    keys = curve.points().size();
    benchmark::DoNotOptimize(&curve);
  }
  state.counters["keys"] = static_cast<double>(keys);
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void fit_channel(benchmark::State& state) {
  auto const n = static_cast<std::size_t>(state.range(0));
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<double> times(n);
  std::vector<glm::dvec1> values(n);
  for (std::size_t i = 0; i < n; ++i) {
    times[i] = static_cast<double>(i) / 60;
    values[i].x = std::sin(times[i]) + 0.3 * std::sin(3.1 * times[i]) + 0.002 * u(rng);
  }
  std::size_t keys = 0;
  for (auto _ : state) {
    auto curve = crspline::fit(times, values, 0.01);
    keys = curve.points().size();
    benchmark::DoNotOptimize(&curve);
  }
  state.counters["keys"] = static_cast<double>(keys);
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

BENCHMARK(catmull_rom_through_stroke)
    ->RangeMultiplier(10)
    ->Range(1000, 100000)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(fit_stroke)->RangeMultiplier(10)->Range(1000, 100000)->Unit(benchmark::kMillisecond);
BENCHMARK(fit_channel)->RangeMultiplier(10)->Range(1000, 100000)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
