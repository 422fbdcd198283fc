// Edits: what set_point, insert_point and erase_point cost beside rebuilding
// the curve from the edited points, in the same run. vec3 float, a random
// walk of N points, uniform and centripetal (alpha = 0.5) points-only curves
// and key-frame curves; each iteration edits a random point (the same
// sequence of indices for every benchmark). insert_erase inserts a point and
// erases it again, so the curve keeps its size: its time is two edits.
// Reported: edits per second (items_per_second).
#include <crspline/catmull_rom_curve.hpp>

#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

#include <benchmark/benchmark.h>

#include "random_walk.hpp"

namespace {

using V = glm::vec3;
using Curve = crspline::CatmullRomCurve<3, float>;

std::vector<V> make_points(std::size_t n) { return bench::random_walk(n); }

std::vector<float> make_knots(std::size_t n) {
  std::vector<float> knots(n);
  for (std::size_t i = 0; i < n; ++i) {
    knots[i] = 0.5f * static_cast<float>(i);
  }
  return knots;
}

// Kinds: 0 uniform points-only, 1 centripetal points-only, 2 key frames.
Curve make_curve(std::vector<V> const& points, std::vector<float> const& knots, int kind) {
  if (kind == 2) {
    return Curve(knots, points);
  }
  return Curve(points, {.alpha = kind == 1 ? 0.5f : 0.0f});
}

// A point near p that keeps its distance from the neighbours.
V moved(V p) { return p + V(0.25f, -0.125f, 0.0625f); }

void rebuild(benchmark::State& state) {
  auto const n = static_cast<std::size_t>(state.range(0));
  int const kind = static_cast<int>(state.range(1));
  std::vector<V> points = make_points(n);
  std::vector<float> const knots = make_knots(n);
  std::mt19937 rng(7);
  std::uniform_int_distribution<std::size_t> index(1, n - 2);
  for (auto _ : state) {
    std::size_t const i = index(rng);
    points[i] = moved(points[i]);
    Curve const curve = make_curve(points, knots, kind);
    benchmark::DoNotOptimize(curve.segment_count());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

void set_point(benchmark::State& state) {
  auto const n = static_cast<std::size_t>(state.range(0));
  int const kind = static_cast<int>(state.range(1));
  std::vector<V> const points = make_points(n);
  Curve curve = make_curve(points, make_knots(n), kind);
  std::mt19937 rng(7);
  std::uniform_int_distribution<std::size_t> index(1, n - 2);
  for (auto _ : state) {
    std::size_t const i = index(rng);
    curve.set_point(i, moved(curve.points()[i]));
    benchmark::DoNotOptimize(curve.tangents().data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

void insert_erase(benchmark::State& state) {
  auto const n = static_cast<std::size_t>(state.range(0));
  int const kind = static_cast<int>(state.range(1));
  std::vector<V> const points = make_points(n);
  Curve curve = make_curve(points, make_knots(n), kind);
  std::mt19937 rng(7);
  std::uniform_int_distribution<std::size_t> index(1, n - 2);
  for (auto _ : state) {
    std::size_t const i = index(rng);
    V const between = 0.5f * (curve.points()[i - 1] + curve.points()[i]);
    if (kind == 2) {
      curve.insert_point(i, 0.5f * (curve.knots()[i - 1] + curve.knots()[i]), between);
    } else {
      curve.insert_point(i, between);
    }
    curve.erase_point(i);
    benchmark::DoNotOptimize(curve.tangents().data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

void sizes(benchmark::internal::Benchmark* b) {
  b->ArgNames({"n", "kind"});
  for (std::int64_t n : {1024, 65536, 1048576}) {
    for (std::int64_t kind : {0, 1, 2}) {
      b->Args({n, kind});
    }
  }
}

}  // namespace

BENCHMARK(rebuild)->Apply(sizes);
BENCHMARK(set_point)->Apply(sizes);
BENCHMARK(insert_erase)->Apply(sizes);

BENCHMARK_MAIN();
