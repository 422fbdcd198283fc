// Evaluation throughput of crspline beside its peers, measured in one run:
// a store-only kernel (the memory limit), a plain hand-written loop, GLM's
// glm::catmullRom with a caller-side index, Boost.Math's catmull_rom, and
// crspline's batch and single-point paths.
//
// Every benchmark reports items_per_second (one item = one sample written);
// bench/make_table.py turns the JSON into the ratios in bench/README.md.
#include <crspline/crspline.hpp>

#include <algorithm>
#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <random>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <benchmark/benchmark.h>
// GLM 1.x refuses its gtx/ headers without this (0.9.9 only warns).
#define GLM_ENABLE_EXPERIMENTAL
#include <glm/gtx/spline.hpp>
#if CRSPLINE_BENCH_BOOST
#  include <boost/math/interpolators/catmull_rom.hpp>
#endif
#if defined(__AVX2__) && defined(__FMA__)
#  include <immintrin.h>
#endif

namespace {

constexpr std::size_t kSamples = 1'000'000;

template <typename V>
std::vector<V> make_points(std::size_t n) {
  std::mt19937 rng(2024);
  std::uniform_real_distribution<typename V::value_type> step(-1, 1);
  std::vector<V> points(n);
  V p(0);
  for (auto& q : points) {
    for (glm::length_t c = 0; c < V::length(); ++c) {
      // No drift: near the origin float resolves the steps of a million
      // points (with a drift of 0.5 a step, the float centripetal curve's
      // knots lost them before the millionth point).
      p[c] += step(rng);
    }
    q = p;
  }
  return points;
}

template <typename T>
std::vector<T> random_parameters(T lo, T hi, bool sorted) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<T> u(lo, hi);
  std::vector<T> xs(kSamples);
  for (T& x : xs) {
    x = u(rng);
  }
  if (sorted) {
    std::sort(xs.begin(), xs.end());
  }
  return xs;
}

void finish(benchmark::State& state, std::size_t per_iteration) {
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) *
                          static_cast<std::int64_t>(per_iteration));
}

// ---- Baselines --------------------------------------------------------------

// One lerp written per sample: the store-only kernel's work.
template <typename V>
void store_lerps(std::vector<V>& out) {
  using T = typename V::value_type;
  V const a(1);
  V const b(2);
  T const step = T(1) / T(out.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    T const t = T(i) * step;
    out[i] = a + t * (b - a);
  }
}

// The memory limit: one lerp written per sample.
template <typename V>
void store_only(benchmark::State& state) {
  std::vector<V> out(kSamples);
  for (auto _ : state) {
    store_lerps(out);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  finish(state, kSamples);
}

#if defined(__AVX2__) && defined(__FMA__)
// The least arithmetic of a cubic sampled by Horner in the vec3 kernel's
// layout: three vectors a step holding the components in memory order, each
// three multiply-adds on coefficients already in registers, the parameters
// advanced by one addition a vector (no conversion of an index, no segment
// set-up), and three stores. What any Horner sampling of vec3 must compute,
// written to the same array as store_only; the coefficients are a fixed
// cubic, so the values mean nothing.
inline __m256 fmadd(__m256 a, __m256 b, __m256 c) { return _mm256_fmadd_ps(a, b, c); }
inline __m256d fmadd(__m256d a, __m256d b, __m256d c) { return _mm256_fmadd_pd(a, b, c); }
inline __m256 add(__m256 a, __m256 b) { return _mm256_add_ps(a, b); }
inline __m256d add(__m256d a, __m256d b) { return _mm256_add_pd(a, b); }
inline void store(float* p, __m256 v) { _mm256_storeu_ps(p, v); }
inline void store(double* p, __m256d v) { _mm256_storeu_pd(p, v); }
template <typename W, typename T>
W splat(T x) {
  if constexpr (sizeof(T) == 4) {
    return _mm256_set1_ps(x);
  } else {
    return _mm256_set1_pd(x);
  }
}

// The 256-bit register of T (std::conditional_t drops its attributes).
template <typename T>
struct Wide {
  using type = __m256d;
};
template <>
struct Wide<float> {
  using type = __m256;
};

template <typename V>
void cubic_floor(benchmark::State& state) {
  using T = typename V::value_type;
  using W = typename Wide<T>::type;
  constexpr std::size_t step = 32 / sizeof(T);  // vec3 samples a step
  std::vector<V> out(kSamples + step);
  for (auto _ : state) {
    W t[3];
    for (std::size_t r = 0; r < 3; ++r) {
      t[r] = splat<W>(T(1e-3) * T(r));
    }
    W const dt = splat<W>(T(1) / T(kSamples));
    W const c0 = splat<W>(T(1));
    W const c1 = splat<W>(T(0.5));
    W const c2 = splat<W>(T(-0.25));
    W const c3 = splat<W>(T(0.125));
    T* p = &out[0][0];
    for (std::size_t i = 0; i < kSamples; i += step, p += 3 * step) {
      for (std::size_t r = 0; r < 3; ++r) {
        store(p + step * r, fmadd(fmadd(fmadd(c3, t[r], c2), t[r], c1), t[r], c0));
        t[r] = add(t[r], dt);
      }
    }
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  finish(state, kSamples);
}
#endif

// What the callers of per-segment functions write: the segment from the
// parameter of a uniform curve, and its four points with the ends clamped.
template <typename V>
struct Neighbours {
  V const& a;
  V const& b;
  V const& c;
  V const& d;
  typename V::value_type u;  // the local parameter in [0, 1]
};

template <typename V>
Neighbours<V> neighbours(std::vector<V> const& points, typename V::value_type x) {
  using T = typename V::value_type;
  auto const n = static_cast<std::ptrdiff_t>(points.size());
  std::ptrdiff_t const j = std::min(static_cast<std::ptrdiff_t>(x), n - 2);
  // Only the outer two can fall off the ends: clamp just those.
  return {points[static_cast<std::size_t>(std::max<std::ptrdiff_t>(j - 1, 0))],
          points[static_cast<std::size_t>(j)], points[static_cast<std::size_t>(j + 1)],
          points[static_cast<std::size_t>(std::min(j + 2, n - 1))], x - T(j)};
}

// What a user writes by hand: the uniform Catmull-Rom formula per sample.
template <typename V>
void plain_loop(benchmark::State& state) {
  using T = typename V::value_type;
  auto const points = make_points<V>(static_cast<std::size_t>(state.range(0)));
  std::vector<V> out(kSamples);
  auto const n = static_cast<std::ptrdiff_t>(points.size());
  T const step = T(n - 1) / T(kSamples - 1);
  for (auto _ : state) {
    for (std::size_t i = 0; i < kSamples; ++i) {
      auto const [a, b, c, d, u] = neighbours(points, T(i) * step);
      T const u2 = u * u;
      T const u3 = u2 * u;
      out[i] = T(0.5) * ((T(2) * b) + (c - a) * u + (T(2) * a - T(5) * b + T(4) * c - d) * u2 +
                         (T(3) * b - a - T(3) * c + d) * u3);
    }
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  finish(state, kSamples);
}

// GLM's per-segment call, with the caller finding the segment.
template <typename V>
void glm_catmull_rom(benchmark::State& state) {
  using T = typename V::value_type;
  auto const points = make_points<V>(static_cast<std::size_t>(state.range(0)));
  std::vector<V> out(kSamples);
  auto const n = static_cast<std::ptrdiff_t>(points.size());
  T const step = T(n - 1) / T(kSamples - 1);
  for (auto _ : state) {
    for (std::size_t i = 0; i < kSamples; ++i) {
      auto const [a, b, c, d, u] = neighbours(points, T(i) * step);
      out[i] = glm::catmullRom(a, b, c, d, u);
    }
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  finish(state, kSamples);
}

// The same at random parameters (those of the random single-point and
// evaluate benchmarks, on the uniform curve's domain [0, n - 1]): the loop a
// GLM user writes for random access, the index given by the parameter. With
// Ahead > 0, the four points of the parameter Ahead places on are asked for
// first: a points-only evaluator that keeps lookups in flight, without
// crspline's handling of the ends, the domain and NaN.
template <typename V, std::size_t Ahead = 0>
void glm_catmull_rom_random(benchmark::State& state) {
  using T = typename V::value_type;
  auto const points = make_points<V>(static_cast<std::size_t>(state.range(0)));
  auto const xs = random_parameters<T>(T(0), T(points.size() - 1), false);
  std::vector<V> out(kSamples);
  for (auto _ : state) {
    for (std::size_t i = 0; i < kSamples; ++i) {
      if (Ahead > 0 && i + Ahead < kSamples) {
        auto const [a, b, c, d, u] = neighbours(points, xs[i + Ahead]);
        __builtin_prefetch(&a);
        __builtin_prefetch(reinterpret_cast<char const*>(&d + 1) - 1);
      }
      auto const [a, b, c, d, u] = neighbours(points, xs[i]);
      out[i] = glm::catmullRom(a, b, c, d, u);
    }
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  finish(state, kSamples);
}

// ---- Floors: the bytes evaluation reads, and nothing done with them --------

// Arrays laid out as a curve of n points holds what evaluation reads, with
// huge pages as the curve asks for them: in the in-cache layout the points
// and each segment's three power coefficients a1..a3 (48 bytes a segment for
// vec3 float), in the compact one (from detail::compact_from_points points)
// the points and the tangents (24 bytes).
template <typename V>
struct EvaluationBytes {
  bool compact;
  std::vector<V> points;
  std::vector<V> rest;  // a1..a3 of each segment, or the tangents

  explicit EvaluationBytes(std::size_t n)
      : compact(crspline::detail::layout_for(n) == crspline::detail::Layout::compact),
        points(make_points<V>(n)),
        rest(compact ? n : 3 * n) {
    crspline::detail::advise_huge_pages(points.data(), points.size() * sizeof(V));
    crspline::detail::advise_huge_pages(rest.data(), rest.size() * sizeof(V));
    for (std::size_t j = 0; j < rest.size(); ++j) {
      rest[j] = j % 2 == 0 ? points[j % n] : -points[j % n];
    }
  }

  // Segment j's bytes, summed.
  [[nodiscard]] V read(std::size_t j) const noexcept {
    if (compact) {
      return points[j] + points[j + 1] + rest[j] + rest[j + 1];
    }
    return points[j] + rest[3 * j] + rest[3 * j + 1] + rest[3 * j + 2];
  }
};

// What a random position on a uniform curve reads, whatever it does with it:
// its segment's point and coefficients (or tangents), at the parameters of
// glm_catmull_rom_random (which reads four neighbouring points instead).
// With Ahead > 0 each parameter's bytes are asked for Ahead parameters
// before they are read (16: the scattered pipeline's segment distance): what
// a batch that keeps lookups in flight can reach on uniform knots, the
// lookup itself aside.
template <typename V, std::size_t Ahead = 0>
void random_read_floor(benchmark::State& state) {
  using T = typename V::value_type;
  auto const n = static_cast<std::size_t>(state.range(0));
  EvaluationBytes<V> const bytes(n);
  auto const xs = random_parameters<T>(T(0), T(n - 1), false);
  std::vector<V> out(kSamples);
  auto const segment = [&](std::size_t i) {
    return std::min(static_cast<std::size_t>(xs[i]), n - 2);
  };
  for (auto _ : state) {
    for (std::size_t i = 0; i < kSamples; ++i) {
      if constexpr (Ahead > 0) {
        if (i + Ahead < kSamples) {
          std::size_t const j = segment(i + Ahead);
          __builtin_prefetch(&bytes.points[j]);
          __builtin_prefetch(&bytes.points[j + 1]);
          std::size_t const r = bytes.compact ? j : 3 * j;
          __builtin_prefetch(&bytes.rest[r]);
          __builtin_prefetch(&bytes.rest[r + (bytes.compact ? 1 : 2)]);
        }
      }
      out[i] = bytes.read(segment(i));
    }
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  finish(state, kSamples);
}

// The least memory traffic of sample on a curve of n points: every
// segment's point and coefficients read once, as fast as a vectorized pass
// reads them (their words xor-ed together: integer work, which the compiler
// vectorizes, where a float sum keeps its order), and the samples written
// as the store-only kernel writes them.
template <typename V>
void sample_read_floor(benchmark::State& state) {
  using T = typename V::value_type;
  using Word = std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>;
  constexpr auto L = static_cast<std::size_t>(V::length());
  auto const n = static_cast<std::size_t>(state.range(0));
  EvaluationBytes<V> const bytes(n);
  auto const xor_words = [](T const* data, std::size_t count) {
    Word x = 0;
    for (std::size_t i = 0; i < count; ++i) {
      x ^= std::bit_cast<Word>(data[i]);
    }
    return x;
  };
  std::vector<V> out(kSamples);
  for (auto _ : state) {
    Word x = xor_words(&bytes.points[0][0], bytes.points.size() * L);
    x ^= xor_words(&bytes.rest[0][0], bytes.rest.size() * L);
    benchmark::DoNotOptimize(x);
    store_lerps(out);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  finish(state, kSamples);
}

#if CRSPLINE_BENCH_BOOST
// Boost.Math's centripetal catmull_rom: sequential or random parameters.
template <typename V>
void boost_catmull_rom(benchmark::State& state, bool random) {
  using T = typename V::value_type;
  constexpr auto L = static_cast<std::size_t>(V::length());
  auto const points = make_points<V>(static_cast<std::size_t>(state.range(0)));
  std::vector<std::array<T, L>> pts(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    for (std::size_t c = 0; c < L; ++c) {
      pts[i][c] = points[i][static_cast<glm::length_t>(c)];
    }
  }
  boost::math::catmull_rom<std::array<T, L>> const curve(std::move(pts));
  T const hi = curve.max_parameter();
  std::vector<T> xs = random ? random_parameters<T>(T(0), hi, false) : std::vector<T>(kSamples);
  if (!random) {
    for (std::size_t i = 0; i < kSamples; ++i) {
      xs[i] = std::min(hi, T(i) * (hi / T(kSamples - 1)));
    }
  }
  std::vector<std::array<T, L>> out(kSamples);
  for (auto _ : state) {
    for (std::size_t i = 0; i < kSamples; ++i) {
      out[i] = curve(xs[i]);
    }
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  finish(state, kSamples);
}
#endif

// ---- crspline ---------------------------------------------------------------

template <typename V>
auto make_curve(std::size_t n, typename V::value_type alpha) {
  auto const points = make_points<V>(n);
  return crspline::CatmullRomCurve<V::length(), typename V::value_type>(points, {.alpha = alpha});
}

// The same points through PCHIP on the centripetal curve's knots: another
// tangent rule on the same evaluation core, which should cost the same.
template <typename V>
auto make_pchip(std::size_t n) {
  auto const points = make_points<V>(n);
  // The curve outlives the span of its knots (a temporary's was unmapped
  // before the copy at a million points).
  auto const curve = make_curve<V>(n, typename V::value_type(0.5));
  std::vector<typename V::value_type> const k(curve.knots().begin(), curve.knots().end());
  return crspline::pchip(k, points);
}

template <typename V, int Order>
void crspline_sample(benchmark::State& state, typename V::value_type alpha) {
  auto const curve = make_curve<V>(static_cast<std::size_t>(state.range(0)), alpha);
  std::vector<V> out(kSamples);
  for (auto _ : state) {
    curve.template sample<Order>(out);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  finish(state, kSamples);
}

template <typename V>
void crspline_evaluate(benchmark::State& state, typename V::value_type alpha, bool sorted) {
  using T = typename V::value_type;
  auto const curve = make_curve<V>(static_cast<std::size_t>(state.range(0)), alpha);
  auto const xs = random_parameters<T>(curve.t_min(), curve.t_max(), sorted);
  std::vector<V> out(kSamples);
  for (auto _ : state) {
    curve.evaluate(xs, out);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  finish(state, kSamples);
}

// One position() call per parameter of xs, into out: the loop every
// single-point benchmark times.
template <typename Curve, typename T, typename V>
void position_loop(benchmark::State& state, Curve const& curve, std::vector<T> const& xs,
                   std::vector<V>& out) {
  for (auto _ : state) {
    for (std::size_t i = 0; i < xs.size(); ++i) {
      out[i] = curve.position(xs[i]);
    }
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  finish(state, xs.size());
}

// One position() call per sample: the single-point path, lookup included.
template <typename V>
void crspline_single_point(benchmark::State& state, typename V::value_type alpha, bool random) {
  using T = typename V::value_type;
  auto const curve = make_curve<V>(static_cast<std::size_t>(state.range(0)), alpha);
  std::vector<T> xs =
      random ? random_parameters<T>(curve.t_min(), curve.t_max(), false) : std::vector<T>(kSamples);
  if (!random) {
    T const step = (curve.t_max() - curve.t_min()) / T(kSamples - 1);
    for (std::size_t i = 0; i < kSamples; ++i) {
      xs[i] = curve.t_min() + T(i) * step;
    }
  }
  std::vector<V> out(kSamples);
  position_loop(state, curve, xs, out);
}

// ---- The two layouts, and the scattered pipeline's prefetch distances -------
// (vec3 float only: they choose detail::compact_from_points and the distances)

// Random single positions on one curve held in the given layout.
void layout_single_random(benchmark::State& state, crspline::detail::Layout layout, float alpha) {
  auto const base = make_curve<glm::vec3>(static_cast<std::size_t>(state.range(0)), alpha);
  auto const curve = crspline::detail::with_layout(base.to_hermite(), layout);
  auto const xs = random_parameters<float>(curve.t_min(), curve.t_max(), false);
  std::vector<glm::vec3> out(kSamples);
  position_loop(state, curve, xs, out);
}

// A curve's evaluation view, which a derived class may see.
struct Exposed : crspline::HermiteCurve<3, float> {
  explicit Exposed(crspline::HermiteCurve<3, float> curve)
      : crspline::HermiteCurve<3, float>(std::move(curve)) {}
  [[nodiscard]] auto const& view() { return this->core().view(); }
};

// The scattered pipeline alone, with the given distances (in parameters).
template <std::size_t BucketAhead, std::size_t SegmentAhead>
void scattered_distances(benchmark::State& state, float alpha) {
  Exposed curve(
      make_curve<glm::vec3>(static_cast<std::size_t>(state.range(0)), alpha).to_hermite());
  auto const xs = random_parameters<float>(curve.t_min(), curve.t_max(), false);
  std::vector<glm::vec3> out(kSamples);
  auto const& view = curve.view();
  for (auto _ : state) {
    // Prefetching at every size, whatever the strategy's size to start from.
    crspline::detail::evaluate_scattered<0, BucketAhead, SegmentAhead, 0, 0>(
        view, xs.data(), 0, kSamples, kSamples, out.data());
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  finish(state, kSamples);
}

template <typename V>
void pchip_sample(benchmark::State& state) {
  auto const curve = make_pchip<V>(static_cast<std::size_t>(state.range(0)));
  std::vector<V> out(kSamples);
  for (auto _ : state) {
    curve.sample(out);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  finish(state, kSamples);
}

template <typename V>
void pchip_single_point_random(benchmark::State& state) {
  using T = typename V::value_type;
  auto const curve = make_pchip<V>(static_cast<std::size_t>(state.range(0)));
  auto const xs = random_parameters<T>(curve.t_min(), curve.t_max(), false);
  std::vector<V> out(kSamples);
  position_loop(state, curve, xs, out);
}

// The 16 bytes at `at` as one vector: the read floors' unit of reading.
glm::vec4 word(void const* at) {
  glm::vec4 w;
  std::memcpy(&w, at, sizeof(w));
  return w;
}

// What a random position on a compact uniform curve made from points reads,
// and nothing done with it but a sum: the four points around the parameter
// (48 bytes for vec3 float) as three 16-byte words, summed as vectors and
// stored as one (the least work that reads them: a sum point by point was
// slower than evaluation itself), from an array advised onto huge pages as
// the curve's storage is, each asked for Ahead parameters early (0: nothing
// asked for). The ceiling of random `evaluate` on uniform knots past the
// caches, before any arithmetic.
template <std::size_t Ahead>
void neighbour_read_floor(benchmark::State& state) {
  using V = glm::vec3;
  using W = glm::vec4;  // 16 bytes
  auto const n = static_cast<std::size_t>(state.range(0));
  std::vector<V> points = make_points<V>(n);
  crspline::detail::advise_huge_pages(points.data(), points.size() * sizeof(V));
  auto const xs = random_parameters<float>(0.0F, float(n - 1), false);
  auto const first = [&](float x) {  // the first of the four, the ends held
    return std::min(static_cast<std::size_t>(std::max(x, 1.0F)), n - 3) - 1;
  };
  std::vector<V> out(kSamples + 1);  // the last 16-byte store's slack
  for (auto _ : state) {
    for (std::size_t i = 0; i < kSamples; ++i) {
      if (Ahead > 0 && i + Ahead < kSamples) {
        V const* const q = &points[first(xs[i + Ahead])];
        __builtin_prefetch(q);
        __builtin_prefetch(reinterpret_cast<char const*>(q + 4) - 1);
      }
      float const* const q = &points[first(xs[i])][0];
      W const sum = word(q) + word(q + 4) + word(q + 8);
      std::memcpy(&out[i], &sum, sizeof(W));
    }
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  finish(state, kSamples);
}

template <typename T>
using Huge = std::vector<T, crspline::detail::LargeBlockAllocator<T>>;

// The read floors' lookup, as KnotIndex's compact form: `buckets` equal
// parts of the knots' domain, each entry the first segment reaching into
// its part, held at most n - 4 (so that f + 3 stays inside the arrays).
class FloorLookup {
 public:
  FloorLookup(Huge<float> const& knots, std::size_t n, std::size_t buckets)
      : starts_(buckets + 1),
        buckets_(buckets),
        lo_(knots.front()),
        scale_(float(buckets) / (knots[n - 1] - lo_)) {
    for (std::size_t b = 0, j = 0; b <= buckets; ++b) {
      while (j + 1 < n - 1 && (knots[j + 1] - lo_) * scale_ < float(b)) {
        ++j;
      }
      starts_[b] = static_cast<std::uint32_t>(std::min(j, n - 4));
    }
  }
  // The entry for x, and where it is held (to ask for it ahead).
  [[nodiscard]] std::uint32_t operator()(float x) const { return *entry(x); }
  [[nodiscard]] std::uint32_t const* entry(float x) const {
    return &starts_[std::min(static_cast<std::size_t>((x - lo_) * scale_), buckets_ - 1)];
  }

 private:
  Huge<std::uint32_t> starts_;
  std::size_t buckets_;
  float lo_;
  float scale_;
};

// What a random position on a compact centripetal curve must read, and
// nothing done with it but a sum of 16-byte words (the least work that reads
// them: sums component by component were slower than evaluation of the
// uniform curve itself): the lookup's entry (4 bytes a segment: the first
// segment of each of n - 1 buckets over the domain, as KnotIndex's compact
// form), then, from the segment f it names, the knots f .. f + 3 and the
// points and tangents f .. f + 2 (the answer is f, f + 1 or, rarely, f + 2),
// through the scattered pipeline's two stages (the entry asked for
// BucketAhead parameters early; from it, the knots, points and tangents
// SegmentAhead early; 0 and 0: a loop of single calls, nothing asked for
// ahead). Each array on huge pages from its first byte, as the curve's
// storage is. Separate: the curve's own arrays (points(), tangents() and knots() are
// spans). Interleaved: one 28-byte record a point holding all three, which
// the spans rule out: the bytes a layout without them would read.
// Points and knots: the knots f - 1 .. f + 3 and the points f - 1 .. f + 3 of
// the same arrays, no tangents: what a position would read that made its
// segment's two tangents by the rule from the points and knots around them.
enum class Reads : std::uint8_t { separate, interleaved, points_and_knots };

template <Reads What, std::size_t BucketAhead = crspline::detail::bucket_ahead,
          std::size_t SegmentAhead = crspline::detail::segment_ahead>
void centripetal_read_floor(benchmark::State& state) {
  constexpr bool Interleaved = What == Reads::interleaved;
  constexpr bool PointsAndKnots = What == Reads::points_and_knots;
  using V = glm::vec3;
  using W = glm::vec4;  // 16 bytes
  auto const n = static_cast<std::size_t>(state.range(0));
  auto const curve = make_curve<V>(n, 0.5F);
  Huge<float> const knots(curve.knots().begin(), curve.knots().end());
  Huge<V> const points(curve.points().begin(), curve.points().end());
  Huge<V> const tangents(curve.tangents().begin(), curve.tangents().end());
  struct Record {
    V point;
    V tangent;
    float knot;
  };
  Huge<Record> records(n);
  for (std::size_t j = 0; j < n; ++j) {
    records[j] = {points[j], tangents[j], knots[j]};
  }
  FloorLookup const lookup(knots, n, n - 1);
  auto const xs = random_parameters<float>(knots.front(), knots.back(), false);
  std::vector<V> out(kSamples + 1);  // the last 16-byte store's slack
  for (auto _ : state) {
    for (std::size_t i = 0; i < kSamples; ++i) {
      if (BucketAhead > 0 && i + BucketAhead < kSamples) {
        __builtin_prefetch(lookup.entry(xs[i + BucketAhead]));
      }
      if (SegmentAhead > 0 && i + SegmentAhead < kSamples) {
        std::size_t const f = lookup(xs[i + SegmentAhead]);
        if constexpr (PointsAndKnots) {
          std::size_t const g = f > 0 ? f - 1 : 0;
          __builtin_prefetch(&knots[g]);
          __builtin_prefetch(&points[g]);
          __builtin_prefetch(reinterpret_cast<char const*>(&points[g] + 5) - 1);
        } else if constexpr (Interleaved) {
          __builtin_prefetch(&records[f]);
          __builtin_prefetch(reinterpret_cast<char const*>(&records[f] + 3) - 1);
        } else {
          __builtin_prefetch(&knots[f]);
          __builtin_prefetch(&points[f]);
          __builtin_prefetch(reinterpret_cast<char const*>(&points[f] + 3) - 1);
          __builtin_prefetch(&tangents[f]);
          __builtin_prefetch(reinterpret_cast<char const*>(&tangents[f] + 3) - 1);
        }
      }
      std::size_t const f = lookup(xs[i]);
      W sum;
      if constexpr (PointsAndKnots) {
        std::size_t const g = f > 0 ? f - 1 : 0;
        float const* const p = &points[g][0];  // 15 floats: points f - 1 .. f + 3
        sum = word(&knots[g]) + word(&knots[g + 1]) + word(p) + word(p + 4) + word(p + 8) +
              word(p + 11);
      } else if constexpr (Interleaved) {
        float const* const r = &records[f].point[0];  // 21 floats: records f .. f + 2
        sum = word(r) + word(r + 4) + word(r + 8) + word(r + 12) + word(r + 16) + word(r + 17);
      } else {
        float const* const p = &points[f][0];  // 9 floats: points f .. f + 2
        float const* const m = &tangents[f][0];
        sum = word(&knots[f]) + word(p) + word(p + 5) + word(m) + word(m + 5);
      }
      std::memcpy(&out[i], &sum, sizeof(W));
    }
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  finish(state, kSamples);
}

// centripetal_read_floor with a lookup Per times coarser (one entry per Per
// segments: 256 KB at a million points for Per = 16, where the fine one holds
// 4 MB), the least a layout could hold for the search: the entry asked for
// nothing (it stays in the caches); from it, the Per + 4 knots after its
// segment asked for BucketAhead parameters early; from them, counted against
// x (the search a coarse bucket needs), the segment's points and, with
// Tangents, its tangents SegmentAhead early; then the knot, the two points and
// the two tangents read. Without Tangents: a position made from points and
// knots alone, through the smallest lookup.
template <std::size_t Per, bool Tangents, std::size_t BucketAhead = 64,
          std::size_t SegmentAhead = 16>
void coarse_read_floor(benchmark::State& state) {
  static_assert(BucketAhead < 256 && SegmentAhead < BucketAhead);
  using V = glm::vec3;
  using W = glm::vec4;  // 16 bytes
  auto const n = static_cast<std::size_t>(state.range(0));
  auto const curve = make_curve<V>(n, 0.5F);
  Huge<float> knots(n + Per + 8);  // the search reads up to Per + 4 knots past its start
  std::copy(curve.knots().begin(), curve.knots().end(), knots.begin());
  std::fill(knots.begin() + std::ptrdiff_t(n), knots.end(), curve.knots().back());
  Huge<V> const points(curve.points().begin(), curve.points().end());
  Huge<V> const tangents(curve.tangents().begin(), curve.tangents().end());
  FloorLookup const lookup(knots, n, (n - 1 + Per - 1) / Per);
  auto const search = [&](std::size_t f, float x) {
    std::uint32_t c = 0;
    for (std::size_t k = 1; k <= Per + 4; ++k) {
      c += knots[f + k] <= x ? 1U : 0U;
    }
    return static_cast<std::uint32_t>(std::min(f + c, n - 3));
  };
  auto const xs = random_parameters<float>(knots.front(), knots[n - 1], false);
  std::vector<V> out(kSamples + 1);         // the last 16-byte store's slack
  std::array<std::uint32_t, 256> firsts{};  // rings: each parameter's entry, then its segment
  std::array<std::uint32_t, 256> found{};
  for (auto _ : state) {
    for (std::size_t i = 0; i < std::min(BucketAhead, kSamples); ++i) {
      firsts[i & 255] = lookup(xs[i]);
    }
    for (std::size_t i = 0; i < std::min(SegmentAhead, kSamples); ++i) {
      found[i & 255] = search(firsts[i & 255], xs[i]);
    }
    for (std::size_t i = 0; i < kSamples; ++i) {
      if (i + BucketAhead < kSamples) {
        std::uint32_t const f = lookup(xs[i + BucketAhead]);
        firsts[(i + BucketAhead) & 255] = f;
        __builtin_prefetch(&knots[f]);
        __builtin_prefetch(&knots[f + Per + 4]);
      }
      if (i + SegmentAhead < kSamples) {
        std::uint32_t const j = search(firsts[(i + SegmentAhead) & 255], xs[i + SegmentAhead]);
        found[(i + SegmentAhead) & 255] = j;
        __builtin_prefetch(&points[j]);
        __builtin_prefetch(reinterpret_cast<char const*>(&points[j] + 2) - 1);
        if constexpr (Tangents) {
          __builtin_prefetch(&tangents[j]);
          __builtin_prefetch(reinterpret_cast<char const*>(&tangents[j] + 2) - 1);
        }
      }
      std::size_t const j = found[i & 255];
      float const* const p = &points[j][0];
      W sum = word(&knots[j]) + word(p) + word(p + 2);
      if constexpr (Tangents) {
        float const* const m = &tangents[j][0];
        sum += word(m) + word(m + 2);
      }
      std::memcpy(&out[i], &sum, sizeof(W));
    }
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  finish(state, kSamples);
}

// Forward playback: kSamples frames from t_min to t_max in order, each by
// position(x, cursor) or by position(x): what a player calls every frame.
void playback_forward(benchmark::State& state, bool with_cursor) {
  auto const curve = make_curve<glm::vec3>(static_cast<std::size_t>(state.range(0)), 0.5F);
  std::vector<float> xs(kSamples);
  float const step = (curve.t_max() - curve.t_min()) / float(kSamples - 1);
  for (std::size_t i = 0; i < kSamples; ++i) {
    xs[i] = curve.t_min() + float(i) * step;
  }
  std::vector<glm::vec3> out(kSamples);
  for (auto _ : state) {
    crspline::Cursor cursor;
    for (std::size_t i = 0; i < kSamples; ++i) {
      out[i] = with_cursor ? curve.position(xs[i], cursor) : curve.position(xs[i]);
    }
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  finish(state, kSamples);
}

void register_layouts() {
  using crspline::detail::Layout;
  auto const sizes = [](benchmark::internal::Benchmark* b) {
    for (std::int64_t n : {1024, 4096, 8192, 16384, 32768, 65536, 262144, 1048576}) {
      b->Arg(n);
    }
    b->Unit(benchmark::kMillisecond);
  };
  for (auto const& [name, layout] :
       {std::pair{"in_cache", Layout::in_cache}, std::pair{"compact", Layout::compact}}) {
    for (auto const& [kind, alpha] : {std::pair{"uniform", 0.0F}, std::pair{"centripetal", 0.5F}}) {
      sizes(benchmark::RegisterBenchmark(
          (std::string("layout_single_random_") + kind + "/" + name).c_str(),
          [layout = layout, alpha = alpha](benchmark::State& s) {
            layout_single_random(s, layout, alpha);
          }));
    }
  }
  auto const floors = [](benchmark::internal::Benchmark* b) {
    b->Arg(65536)->Arg(1048576)->Unit(benchmark::kMillisecond);
  };
  floors(benchmark::RegisterBenchmark("centripetal_read_floor/separate",
                                      centripetal_read_floor<Reads::separate>));
  floors(benchmark::RegisterBenchmark("centripetal_read_floor/separate_unprefetched",
                                      centripetal_read_floor<Reads::separate, 0, 0>));
  floors(benchmark::RegisterBenchmark("centripetal_read_floor/interleaved",
                                      centripetal_read_floor<Reads::interleaved>));
  floors(benchmark::RegisterBenchmark("centripetal_read_floor/points_and_knots",
                                      centripetal_read_floor<Reads::points_and_knots>));
  // Other distances (the floor is not the pipeline's distances) and smaller layouts.
  floors(benchmark::RegisterBenchmark("centripetal_read_floor/points_and_knots_ahead_64_32",
                                      centripetal_read_floor<Reads::points_and_knots, 64, 32>));
  floors(benchmark::RegisterBenchmark("centripetal_read_floor/points_and_knots_ahead_256_64",
                                      centripetal_read_floor<Reads::points_and_knots, 256, 64>));
  floors(benchmark::RegisterBenchmark("centripetal_read_floor/coarse_lookup",
                                      coarse_read_floor<16, true>));
  floors(benchmark::RegisterBenchmark("centripetal_read_floor/coarse_lookup_no_tangents",
                                      coarse_read_floor<16, false>));
  floors(benchmark::RegisterBenchmark("glm_catmull_rom_random_prefetched/vec3",
                                      glm_catmull_rom_random<glm::vec3, 16>));
  floors(
      benchmark::RegisterBenchmark("neighbour_read_floor/unprefetched", neighbour_read_floor<0>));
  floors(benchmark::RegisterBenchmark("neighbour_read_floor/ahead16", neighbour_read_floor<16>));
  floors(benchmark::RegisterBenchmark("neighbour_read_floor/ahead32", neighbour_read_floor<32>));
  floors(benchmark::RegisterBenchmark("neighbour_read_floor/ahead64", neighbour_read_floor<64>));
  for (bool with_cursor : {true, false}) {
    benchmark::RegisterBenchmark(
        with_cursor ? "playback_forward/cursor" : "playback_forward/lookup",
        [with_cursor](benchmark::State& s) { playback_forward(s, with_cursor); })
        ->Arg(16)
        ->Arg(1024)
        ->Arg(65536)
        ->Arg(1048576)
        ->Unit(benchmark::kMillisecond);
  }
  auto const distances = [](benchmark::internal::Benchmark* b) {
    b->Arg(65536)->Arg(1048576)->Unit(benchmark::kMillisecond);
  };
#define CRSPLINE_DISTANCES(B, S)                                         \
  distances(benchmark::RegisterBenchmark(                                \
      "scattered_centripetal/bucket" #B "_segment" #S,                   \
      [](benchmark::State& s) { scattered_distances<B, S>(s, 0.5F); })); \
  distances(benchmark::RegisterBenchmark(                                \
      "scattered_uniform/bucket" #B "_segment" #S,                       \
      [](benchmark::State& s) { scattered_distances<B, S>(s, 0.0F); }))
  CRSPLINE_DISTANCES(0, 0);  // nothing asked for ahead of its use
  CRSPLINE_DISTANCES(16, 8);
  CRSPLINE_DISTANCES(32, 16);
  CRSPLINE_DISTANCES(64, 16);
  CRSPLINE_DISTANCES(64, 32);
  CRSPLINE_DISTANCES(128, 64);
#undef CRSPLINE_DISTANCES
  // Where asking ahead starts to pay on a centripetal curve
  // (hermite_prefetch_from_bytes): nothing asked for, and the default
  // distances, at sizes between the two above.
  auto const thresholds = [](benchmark::internal::Benchmark* b) {
    for (std::int64_t n : {65536, 262144, 393216, 524288, 786432, 1048576}) {
      b->Arg(n);
    }
    b->Unit(benchmark::kMillisecond);
  };
  thresholds(benchmark::RegisterBenchmark(
      "prefetch_from/centripetal_unprefetched",
      [](benchmark::State& s) { scattered_distances<0, 0>(s, 0.5F); }));
  thresholds(
      benchmark::RegisterBenchmark("prefetch_from/centripetal_prefetched", [](benchmark::State& s) {
        scattered_distances<crspline::detail::bucket_ahead, crspline::detail::segment_ahead>(s,
                                                                                             0.5F);
      }));
}

template <typename V>
void register_all(char const* name) {
  using T = typename V::value_type;
  auto const sizes = [](benchmark::internal::Benchmark* b) {
    b->Arg(16)->Arg(1024)->Arg(65536)->Arg(1048576)->Unit(benchmark::kMillisecond);
  };
  std::string const suffix = std::string("/") + name;
  benchmark::RegisterBenchmark(("store_only" + suffix).c_str(), store_only<V>)
      ->Arg(0)
      ->Unit(benchmark::kMillisecond);
  sizes(benchmark::RegisterBenchmark(("random_read_floor" + suffix).c_str(), random_read_floor<V>));
  sizes(benchmark::RegisterBenchmark(("random_read_floor_prefetched" + suffix).c_str(),
                                     random_read_floor<V, 16>));
  sizes(benchmark::RegisterBenchmark(("sample_read_floor" + suffix).c_str(), sample_read_floor<V>));
#if defined(__AVX2__) && defined(__FMA__)
  if constexpr (V::length() == 3) {
    benchmark::RegisterBenchmark(("cubic_floor" + suffix).c_str(), cubic_floor<V>)
        ->Arg(0)
        ->Unit(benchmark::kMillisecond);
  }
#endif
  sizes(benchmark::RegisterBenchmark(("plain_loop" + suffix).c_str(), plain_loop<V>));
  sizes(benchmark::RegisterBenchmark(("glm_catmull_rom" + suffix).c_str(), glm_catmull_rom<V>));
  sizes(benchmark::RegisterBenchmark(("glm_catmull_rom_random" + suffix).c_str(),
                                     glm_catmull_rom_random<V>));
#if CRSPLINE_BENCH_BOOST
  // Boost.Math's float curve refuses a million of these points (its float
  // knots stop growing: std::domain_error), so in float it runs to 65,536.
  auto const boost_sizes = [&](benchmark::internal::Benchmark* b) {
    if constexpr (std::is_same_v<T, float>) {
      b->Arg(16)->Arg(1024)->Arg(65536)->Unit(benchmark::kMillisecond);
    } else {
      sizes(b);
    }
  };
  boost_sizes(
      benchmark::RegisterBenchmark(("boost_sequential" + suffix).c_str(),
                                   [](benchmark::State& s) { boost_catmull_rom<V>(s, false); }));
  boost_sizes(
      benchmark::RegisterBenchmark(("boost_random" + suffix).c_str(),
                                   [](benchmark::State& s) { boost_catmull_rom<V>(s, true); }));
#endif
  sizes(benchmark::RegisterBenchmark(("sample_uniform" + suffix).c_str(),
                                     [](benchmark::State& s) { crspline_sample<V, 0>(s, T(0)); }));
  sizes(
      benchmark::RegisterBenchmark(("sample_centripetal" + suffix).c_str(),
                                   [](benchmark::State& s) { crspline_sample<V, 0>(s, T(0.5)); }));
  sizes(benchmark::RegisterBenchmark(("sample_derivative_uniform" + suffix).c_str(),
                                     [](benchmark::State& s) { crspline_sample<V, 1>(s, T(0)); }));
  sizes(benchmark::RegisterBenchmark(
      ("evaluate_sorted_centripetal" + suffix).c_str(),
      [](benchmark::State& s) { crspline_evaluate<V>(s, T(0.5), true); }));
  sizes(benchmark::RegisterBenchmark(
      ("evaluate_random_uniform" + suffix).c_str(),
      [](benchmark::State& s) { crspline_evaluate<V>(s, T(0), false); }));
  sizes(benchmark::RegisterBenchmark(
      ("evaluate_random_centripetal" + suffix).c_str(),
      [](benchmark::State& s) { crspline_evaluate<V>(s, T(0.5), false); }));
  sizes(benchmark::RegisterBenchmark(
      ("single_point_uniform" + suffix).c_str(),
      [](benchmark::State& s) { crspline_single_point<V>(s, T(0), false); }));
  sizes(benchmark::RegisterBenchmark(
      ("single_point_random_uniform" + suffix).c_str(),
      [](benchmark::State& s) { crspline_single_point<V>(s, T(0), true); }));
  sizes(benchmark::RegisterBenchmark(
      ("single_point_random_centripetal" + suffix).c_str(),
      [](benchmark::State& s) { crspline_single_point<V>(s, T(0.5), true); }));
  sizes(benchmark::RegisterBenchmark(("sample_pchip" + suffix).c_str(), pchip_sample<V>));
  sizes(benchmark::RegisterBenchmark(("single_point_random_pchip" + suffix).c_str(),
                                     pchip_single_point_random<V>));
}

}  // namespace

int main(int argc, char** argv) {
  register_all<glm::vec3>("vec3");
  register_layouts();
  register_all<glm::dvec3>("dvec3");
  register_all<glm::vec2>("vec2");
  register_all<glm::vec4>("vec4");
  register_all<glm::dvec2>("dvec2");
  register_all<glm::dvec4>("dvec4");
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) {
    return 1;
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
