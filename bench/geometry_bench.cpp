// Geometry queries beside the approach most engines use (three.js, Unity): a
// dense polyline with a cumulative chord-length table. Same curve, same run:
// a 1,000-point centripetal 3D curve (double), sampled at constant speed into
// 100,000 points, and 10,000 closest-point queries.
//
// Besides items_per_second each benchmark reports its accuracy as counters,
// measured against crspline's own tight-tolerance length and exact closest
// point (for crspline itself that shows its error against a tighter self).
#include <crspline/crspline.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <random>
#include <vector>

#include <benchmark/benchmark.h>
#include <glm/geometric.hpp>

namespace {

using Curve = crspline::Measured<crspline::CatmullRomCurve<3, double>>;
constexpr std::size_t kPoints = 1000;
constexpr std::size_t kSamples = 100'000;
constexpr std::size_t kQueries = 10'000;

Curve const& curve() {
  static Curve const c = [] {
    std::mt19937 rng(99);
    std::uniform_real_distribution<double> step(-1, 1);
    std::vector<glm::dvec3> p(kPoints);
    glm::dvec3 at(0);
    for (auto& q : p) {
      at += glm::dvec3(step(rng), step(rng), step(rng));
      q = at;
    }
    return Curve(crspline::CatmullRomCurve<3, double>(p, {.alpha = 0.5}));
  }();
  return c;
}

std::vector<glm::dvec3> const& queries() {
  static std::vector<glm::dvec3> const q = [] {
    crspline::Box<3, double> const box = curve().bounds();
    std::mt19937 rng(5);
    std::vector<glm::dvec3> out(kQueries);
    for (auto& v : out) {
      for (glm::length_t c = 0; c < 3; ++c) {
        v[c] = std::uniform_real_distribution<double>(box.min[c], box.max[c])(rng);
      }
    }
    return out;
  }();
  return q;
}

// The peer: `per_segment` chords per segment, their cumulative lengths, and
// the parameter at each polyline vertex.
struct Polyline {
  std::vector<glm::dvec3> vertices;
  std::vector<double> cumulative;
  std::vector<double> parameters;

  Polyline(Curve const& c, std::size_t per_segment) {
    std::size_t const n = per_segment * c.segment_count() + 1;
    vertices.resize(n);
    parameters.resize(n);
    cumulative.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      parameters[i] = c.t_min() + (c.t_max() - c.t_min()) * double(i) / double(n - 1);
      vertices[i] = c.position(parameters[i]);
      cumulative[i] = i == 0 ? 0 : cumulative[i - 1] + glm::length(vertices[i] - vertices[i - 1]);
    }
  }

  // three.js getUtoTmapping: the table, a binary search, a linear
  // interpolation of the parameter.
  [[nodiscard]] double parameter_at_length(double s) const {
    auto const it = std::upper_bound(cumulative.begin(), cumulative.end(), s);
    std::size_t const i = std::clamp<std::size_t>(static_cast<std::size_t>(it - cumulative.begin()),
                                                  1, cumulative.size() - 1);
    double const span = cumulative[i] - cumulative[i - 1];
    double const f = span > 0 ? (s - cumulative[i - 1]) / span : 0;
    return parameters[i - 1] + f * (parameters[i] - parameters[i - 1]);
  }

  // Nearest point of the polyline: every chord, projected.
  [[nodiscard]] double distance(glm::dvec3 const& q) const {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 1; i < vertices.size(); ++i) {
      glm::dvec3 const d = vertices[i] - vertices[i - 1];
      double const len2 = glm::dot(d, d);
      double const u = len2 > 0 ? std::clamp(glm::dot(q - vertices[i - 1], d) / len2, 0.0, 1.0) : 0;
      glm::dvec3 const r = vertices[i - 1] + u * d - q;
      best = std::min(best, glm::dot(r, r));
    }
    return std::sqrt(best);
  }
};

// Largest deviation of consecutive arc-length spacings from the ideal one,
// relative to it, with lengths from crspline at a tight tolerance.
double spacing_error(std::vector<double> const& parameters) {
  double const ideal = curve().length() / double(parameters.size() - 1);
  double worst = 0;
  for (std::size_t i = 1; i < parameters.size(); i += 97) {
    double const s = curve().length(parameters[i - 1], parameters[i], 1e-12);
    worst = std::max(worst, std::fabs(s - ideal) / ideal);
  }
  return worst;
}

void constant_speed_crspline(benchmark::State& state) {
  std::vector<glm::dvec3> out(kSamples);
  for (auto _ : state) {
    curve().sample_by_length(out);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  std::vector<double> params(kSamples);
  for (std::size_t i = 0; i < kSamples; ++i) {
    params[i] = curve().parameter_at_length(curve().length() * double(i) / double(kSamples - 1));
  }
  state.counters["max_spacing_error"] = spacing_error(params);
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(kSamples));
}

void constant_speed_polyline(benchmark::State& state) {
  auto const per_segment = static_cast<std::size_t>(state.range(0));
  std::vector<glm::dvec3> out(kSamples);
  std::vector<double> params(kSamples);
  for (auto _ : state) {
    Polyline const line(curve(), per_segment);  // the table is part of the job
    double const total = line.cumulative.back();
    for (std::size_t i = 0; i < kSamples; ++i) {
      params[i] = line.parameter_at_length(total * double(i) / double(kSamples - 1));
      out[i] = curve().position(params[i]);
    }
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.counters["max_spacing_error"] = spacing_error(params);
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(kSamples));
}

void closest_crspline(benchmark::State& state) {
  auto const& q = queries();
  double sum = 0;
  for (auto _ : state) {
    for (auto const& v : q) {
      sum += curve().closest(v).distance;
    }
  }
  benchmark::DoNotOptimize(sum);
  state.counters["mean_distance_error"] = 0;  // the reference itself
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(kQueries));
}

void closest_polyline(benchmark::State& state) {
  auto const& q = queries();
  Polyline const line(curve(), static_cast<std::size_t>(state.range(0)));
  std::size_t const n = std::min<std::size_t>(q.size(), 1000);  // 1,000 per iteration: slow
  double sum = 0;
  for (auto _ : state) {
    for (std::size_t i = 0; i < n; ++i) {
      sum += line.distance(q[i]);
    }
  }
  benchmark::DoNotOptimize(sum);
  double error = 0;
  for (std::size_t i = 0; i < n; i += 10) {
    error += line.distance(q[i]) - curve().closest(q[i]).distance;
  }
  state.counters["mean_distance_error"] = error / double(n / 10);
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(n));
}

BENCHMARK(constant_speed_crspline)->Unit(benchmark::kMillisecond);
BENCHMARK(constant_speed_polyline)->Arg(10)->Arg(100)->Unit(benchmark::kMillisecond);
BENCHMARK(closest_crspline)->Unit(benchmark::kMillisecond);
BENCHMARK(closest_polyline)->Arg(10)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
