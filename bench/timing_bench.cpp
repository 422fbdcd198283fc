// TimedPath (timing.hpp): building the time-optimal profile of an N-point
// centripetal curve (double; speed, acceleration and lateral limits), a
// state(t) at random times, and sample() of 10,000 frames, beside the
// baseline each needs in the same run: building the Measured curve itself,
// and parameter_at_length plus position at the same distances (what a state
// must at least do).
#include <crspline/crspline.hpp>

#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

#include <benchmark/benchmark.h>

namespace {

using Curve = crspline::CatmullRomCurve<3, double>;

Curve make_curve(std::size_t n) {
  std::mt19937 rng(3);
  std::normal_distribution<double> g;
  std::vector<glm::dvec3> points(n);
  glm::dvec3 p(0);
  for (glm::dvec3& q : points) {
    p += glm::dvec3(g(rng), g(rng), 0.3 * g(rng));
    q = p;
  }
  return Curve(points, crspline::CurveOptions<double>{.alpha = 0.5});
}

crspline::MotionLimits<double> const kLimits{
    .speed = 4, .acceleration = 2, .deceleration = 3, .lateral_acceleration = 1.5};

void build_measured(benchmark::State& state) {
  Curve const curve = make_curve(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) {
    crspline::Measured<Curve> m(curve);
    benchmark::DoNotOptimize(&m);
  }
}

void build_profile(benchmark::State& state) {
  crspline::Measured<Curve> const m(make_curve(static_cast<std::size_t>(state.range(0))));
  for (auto _ : state) {
    crspline::TimedPath<Curve> path(m, kLimits);
    benchmark::DoNotOptimize(&path);
  }
}

// The same limits with the jerk at most 20 m/s^3 (more than twice the
// jerk-free profile's mean |d a / d t| on these curves, and more than
// acceleration^2 / speed = 1): the profile's moving average, with the caps
// lowered where it runs above them. Reports the duration against the
// jerk-free one as a counter.
crspline::MotionLimits<double> const kJerkLimits{
    .speed = 4, .acceleration = 2, .deceleration = 3, .lateral_acceleration = 1.5, .jerk = 20};

void build_profile_jerk(benchmark::State& state) {
  crspline::Measured<Curve> const m(make_curve(static_cast<std::size_t>(state.range(0))));
  double duration = 0;
  for (auto _ : state) {
    crspline::TimedPath<Curve> path(m, kJerkLimits);
    duration = path.duration();
    benchmark::DoNotOptimize(&path);
  }
  state.counters["duration_ratio"] = duration / crspline::TimedPath<Curve>(m, kLimits).duration();
}

std::vector<double> random_fractions() {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<double> f(10000);
  for (double& x : f) {
    x = u(rng);
  }
  return f;
}

void state_random(benchmark::State& state) {
  crspline::Measured<Curve> const m(make_curve(static_cast<std::size_t>(state.range(0))));
  crspline::TimedPath<Curve> const path(m, kLimits);
  std::vector<double> const f = random_fractions();
  for (auto _ : state) {
    for (double x : f) {
      benchmark::DoNotOptimize(path.state(x * path.duration()));
    }
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(f.size()));
}

void state_random_jerk(benchmark::State& state) {
  crspline::Measured<Curve> const m(make_curve(static_cast<std::size_t>(state.range(0))));
  crspline::TimedPath<Curve> const path(m, kJerkLimits);
  std::vector<double> const f = random_fractions();
  for (auto _ : state) {
    for (double x : f) {
      benchmark::DoNotOptimize(path.state(x * path.duration()));
    }
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(f.size()));
}

// The floor of a state: the parameter at a distance and the position there.
void position_at_length_random(benchmark::State& state) {
  crspline::Measured<Curve> const m(make_curve(static_cast<std::size_t>(state.range(0))));
  std::vector<double> const f = random_fractions();
  for (auto _ : state) {
    for (double x : f) {
      benchmark::DoNotOptimize(m.position(m.parameter_at_length(x * m.length())));
    }
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(f.size()));
}

void sample_frames(benchmark::State& state) {
  crspline::Measured<Curve> const m(make_curve(static_cast<std::size_t>(state.range(0))));
  crspline::TimedPath<Curve> const path(m, kLimits);
  std::vector<glm::dvec3> out(10000);
  for (auto _ : state) {
    path.sample(std::span<glm::dvec3>(out));
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(out.size()));
}

void sizes(benchmark::internal::Benchmark* b) {
  b->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond);
}

BENCHMARK(build_measured)->Apply(sizes);
BENCHMARK(build_profile)->Apply(sizes);
BENCHMARK(build_profile_jerk)->Apply(sizes);
BENCHMARK(state_random)->Apply(sizes);
BENCHMARK(state_random_jerk)->Apply(sizes);
BENCHMARK(position_at_length_random)->Apply(sizes);
BENCHMARK(sample_frames)->Apply(sizes);

}  // namespace

BENCHMARK_MAIN();
