// Construction: what building a curve costs, beside Boost.Math's catmull_rom
// constructor on the same points in the same run. vec3 float, centripetal
// knots (alpha = 0.5, the costliest), a random walk of N points; every
// curve copies the points, as Boost.Math's does when the caller keeps theirs.
// The same in double, up to 16,777,216 points. Two floors: fresh_memory
// (obtaining and first touching the memory) and store_floor (writing it).
// Animation channels (double scalars on uneven key times): pchip, akima and
// cubic_spline beside Boost.Math's pchip and makima constructors, which
// take their own copies of the times and values.
// Reported: points per second (items_per_second) and, from a counting global
// operator new, the heap bytes the built object holds per segment.
#include <crspline/akima.hpp>
#include <crspline/catmull_rom_curve.hpp>
#include <crspline/cubic_spline.hpp>
#include <crspline/measured.hpp>
#include <crspline/pchip.hpp>

#include <algorithm>
#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <new>
#include <random>
#include <utility>
#include <vector>

#include <benchmark/benchmark.h>

#include "random_walk.hpp"

#if CRSPLINE_BENCH_BOOST
#  include <boost/math/interpolators/catmull_rom.hpp>
#  include <cmath>
// Boost 1.74's pchip.hpp and makima.hpp call isnan unqualified.
using std::isnan;
#  include <boost/math/interpolators/makima.hpp>
#  include <boost/math/interpolators/pchip.hpp>
#endif

namespace {

// Bytes currently allocated through operator new (the counting replacement below).
std::atomic<std::int64_t> heap_bytes{0};

}  // namespace

// The replaced global allocation functions: each block carries its size in a
// header, so that delete can subtract it. Not inlined: inlined into a
// container's deallocation, GCC 12 at -O3 takes the header arithmetic for
// out-of-bounds access and free() for a mismatched delete (false positives
// of -Warray-bounds and -Wmismatched-new-delete).
[[gnu::noinline]] void* operator new(std::size_t size) {
  constexpr std::size_t header = alignof(std::max_align_t);
  void* const block = std::malloc(size + header);
  if (block == nullptr) {
    throw std::bad_alloc();
  }
  *static_cast<std::size_t*>(block) = size;
  heap_bytes += static_cast<std::int64_t>(size);
  return static_cast<char*>(block) + header;
}

[[gnu::noinline]] void operator delete(void* p) noexcept {
  if (p == nullptr) {
    return;
  }
  constexpr std::size_t header = alignof(std::max_align_t);
  void* const block = static_cast<char*>(p) - header;
  heap_bytes -= static_cast<std::int64_t>(*static_cast<std::size_t*>(block));
  std::free(block);
}

[[gnu::noinline]] void operator delete(void* p, std::size_t /*size*/) noexcept {
  operator delete(p);
}

// The aligned forms (a large curve's storage starts on a huge page): the
// header takes a whole alignment, so that the block after it keeps it.
[[gnu::noinline]] void* operator new(std::size_t size, std::align_val_t align) {
  auto const a = static_cast<std::size_t>(align);
  std::size_t const header = std::max(a, alignof(std::max_align_t));
  void* const block = std::aligned_alloc(header, (size + 2 * header - 1) / header * header);
  if (block == nullptr) {
    throw std::bad_alloc();
  }
  *static_cast<std::size_t*>(block) = size;
  heap_bytes += static_cast<std::int64_t>(size);
  return static_cast<char*>(block) + header;
}

[[gnu::noinline]] void operator delete(void* p, std::align_val_t align) noexcept {
  if (p == nullptr) {
    return;
  }
  std::size_t const header = std::max(static_cast<std::size_t>(align), alignof(std::max_align_t));
  void* const block = static_cast<char*>(p) - header;
  heap_bytes -= static_cast<std::int64_t>(*static_cast<std::size_t*>(block));
  std::free(block);
}

[[gnu::noinline]] void operator delete(void* p, std::size_t /*size*/,
                                       std::align_val_t align) noexcept {
  operator delete(p, align);
}

namespace {

// The random walk, in T.
template <typename T>
std::vector<glm::vec<3, T>> make_points(std::size_t n) {
  std::vector<glm::vec3> const walk = bench::random_walk(n);
  return {walk.begin(), walk.end()};
}

void finish(benchmark::State& state, std::size_t points, std::int64_t held) {
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) *
                          static_cast<std::int64_t>(points));
  state.counters["heap_bytes_per_segment"] =
      static_cast<double>(held) / static_cast<double>(points - 1);
}

// Heap bytes held by what make() returns, counted once outside the timing.
template <typename Make>
std::int64_t held_by(Make const& make) {
  std::int64_t const before = heap_bytes.load();
  auto const object = make();
  std::int64_t const held = heap_bytes.load() - before;
  benchmark::DoNotOptimize(&object);
  return held;
}

template <typename T>
void crspline_build(benchmark::State& state) {
  auto const points = make_points<T>(static_cast<std::size_t>(state.range(0)));
  auto const make = [&] { return crspline::CatmullRomCurve<3, T>(points, {.alpha = T(0.5)}); };
  for (auto _ : state) {
    auto const curve = make();
    benchmark::DoNotOptimize(curve.segment_count());
  }
  finish(state, points.size(), held_by(make));
}

// The curve and its geometry tables together: what length() and closest() cost up front.
template <typename T>
void measured_build(benchmark::State& state) {
  auto const points = make_points<T>(static_cast<std::size_t>(state.range(0)));
  auto const make = [&] {
    return crspline::Measured(crspline::CatmullRomCurve<3, T>(points, {.alpha = T(0.5)}));
  };
  for (auto _ : state) {
    auto const measured = make();
    benchmark::DoNotOptimize(measured.length());
  }
  finish(state, points.size(), held_by(make));
}

#if CRSPLINE_BENCH_BOOST
template <typename T>
void boost_build(benchmark::State& state) {
  auto const points = make_points<T>(static_cast<std::size_t>(state.range(0)));
  auto const make = [&] {
    std::vector<std::array<T, 3>> copy(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
      copy[i] = {points[i].x, points[i].y, points[i].z};
    }
    return boost::math::catmull_rom<std::array<T, 3>>(std::move(copy), false, T(0.5));
  };
  for (auto _ : state) {
    auto const curve = make();
    benchmark::DoNotOptimize(curve.max_parameter());
  }
  finish(state, points.size(), held_by(make));
}
#endif

// The floor under any build that needs fresh memory: obtaining and first
// touching 80 bytes a point (what a crspline curve holds), one store per
// 4 KiB page, and nothing else, with the same request for huge pages as a
// curve's storage makes (on Linux, from 32 MiB). Where the allocator
// returns memory to the system between builds, every build pays this: the
// system hands out zeroed pages.
void fresh_memory(benchmark::State& state) {
  auto const points = static_cast<std::size_t>(state.range(0));
  std::size_t const bytes = 80 * points;
  for (auto _ : state) {
    std::unique_ptr<char[]> const block(new char[bytes]);
    crspline::detail::advise_huge_pages(block.get(), bytes);
    for (std::size_t i = 0; i < bytes; i += 4096) {
      block[i] = 1;
    }
    benchmark::DoNotOptimize(block.get());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) *
                          static_cast<std::int64_t>(points));
  state.counters["heap_bytes_per_segment"] = 80;
}

// The floor under any build at this size once memory is reused: writing 80
// bytes a point (what a crspline curve holds) into a block allocated once,
// and nothing else. Where the block outgrows the caches this is the write
// bandwidth, which no build of a curve that holds it can beat.
void store_floor(benchmark::State& state) {
  auto const points = static_cast<std::size_t>(state.range(0));
  std::vector<float> block(20 * points);
  float value = 0;
  for (auto _ : state) {
    value += 1;
    std::fill(block.begin(), block.end(), value);
    benchmark::DoNotOptimize(block.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) *
                          static_cast<std::int64_t>(points));
  state.counters["heap_bytes_per_segment"] = 80;
}

// A scalar channel: key times with uneven gaps, values a random walk.
struct Channel {
  std::vector<double> times;
  std::vector<double> values;
  std::vector<glm::dvec1> keys;  // the values as crspline takes them
};

Channel make_channel(std::size_t n) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> gap(0.01, 0.1);
  std::uniform_real_distribution<double> step(-1, 1);
  Channel c;
  double t = 0;
  double v = 0;
  for (std::size_t i = 0; i < n; ++i) {
    c.times.push_back(t);
    c.values.push_back(v);
    c.keys.emplace_back(v);
    t += gap(rng);
    v += step(rng);
  }
  return c;
}

template <typename Build>
void channel_build(benchmark::State& state, Build const& build) {
  Channel const c = make_channel(static_cast<std::size_t>(state.range(0)));
  auto const make = [&] { return build(c); };
  for (auto _ : state) {
    auto const curve = make();
    benchmark::DoNotOptimize(&curve);
  }
  finish(state, c.times.size(), held_by(make));
}

void pchip_build(benchmark::State& state) {
  channel_build(state, [](Channel const& c) { return crspline::pchip(c.times, c.keys); });
}

void akima_build(benchmark::State& state) {
  channel_build(state, [](Channel const& c) { return crspline::akima(c.times, c.keys); });
}

void cubic_spline_build(benchmark::State& state) {
  channel_build(state, [](Channel const& c) { return crspline::cubic_spline(c.times, c.keys); });
}

#if CRSPLINE_BENCH_BOOST
void boost_pchip_build(benchmark::State& state) {
  channel_build(state, [](Channel const& c) {
    std::vector<double> x = c.times;
    std::vector<double> y = c.values;
    return boost::math::interpolators::pchip<std::vector<double>>(std::move(x), std::move(y));
  });
}

void boost_makima_build(benchmark::State& state) {
  channel_build(state, [](Channel const& c) {
    std::vector<double> x = c.times;
    std::vector<double> y = c.values;
    return boost::math::interpolators::makima<std::vector<double>>(std::move(x), std::move(y));
  });
}
#endif

void sizes(benchmark::internal::Benchmark* b) {
  b->Arg(1024)->Arg(65536)->Arg(1048576)->Unit(benchmark::kMillisecond);
}

// Double also at 16,777,216 points. Float stops at a million: a float curve
// of this walk's centripetal knots (they grow to about 0.9 a point) refuses
// a few million points in, where a knot step falls below half a unit in the
// last place of the knot (zero_knot_interval), and Boost.Math's would
// silently merge the knots.
void sizes_double(benchmark::internal::Benchmark* b) {
  sizes(b);
  b->Arg(16777216);
}

BENCHMARK(fresh_memory)->Apply(sizes);
BENCHMARK(store_floor)->Apply(sizes);
BENCHMARK(crspline_build<float>)->Name("crspline_build")->Apply(sizes);
BENCHMARK(measured_build<float>)->Name("measured_build")->Apply(sizes);
#if CRSPLINE_BENCH_BOOST
BENCHMARK(boost_build<float>)->Name("boost_build")->Apply(sizes);
#endif
BENCHMARK(crspline_build<double>)->Name("crspline_build_double")->Apply(sizes_double);
BENCHMARK(measured_build<double>)->Name("measured_build_double")->Apply(sizes_double);
#if CRSPLINE_BENCH_BOOST
BENCHMARK(boost_build<double>)->Name("boost_build_double")->Apply(sizes_double);
#endif
BENCHMARK(pchip_build)->Apply(sizes);
BENCHMARK(akima_build)->Apply(sizes);
BENCHMARK(cubic_spline_build)->Apply(sizes);
#if CRSPLINE_BENCH_BOOST
BENCHMARK(boost_pchip_build)->Apply(sizes);
BENCHMARK(boost_makima_build)->Apply(sizes);
#endif

}  // namespace

BENCHMARK_MAIN();
