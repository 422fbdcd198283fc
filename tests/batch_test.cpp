// The batch paths (sample, evaluate) against the seed's Hermite basis on the
// curve's points, tangents and knots (tests/reference.hpp: not the power form
// the curve stores and evaluates), and the segment lookup against a linear scan.
#include <crspline/catmull_rom_curve.hpp>
#include <crspline/hermite_curve.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <span>
#include <stdexcept>
#include <vector>

#include "reference.hpp"
#include "test_framework.hpp"

using crspline::CatmullRomCurve;
using crspline::CurveOptions;
using crspline::test::Config;
using crspline::test::near;
using crspline::test::str;

// Built with AVX2 and FMA, vec3 float and double go through the batch kernels' own
// AVX2 path: these tests then test it.
#if defined(CRSPLINE_TEST_AVX2_KERNEL)
static_assert(crspline::detail::vec3_kernel<3, float, glm::defaultp> &&
              crspline::detail::vec3_kernel<3, double, glm::defaultp>);
#endif

namespace {

template <glm::length_t L, typename T>
std::vector<CatmullRomCurve<L, T>> every_kind(std::mt19937& rng, std::size_t n) {
  auto const p = crspline::test::random_points<L, T>(rng, n);
  std::vector<CatmullRomCurve<L, T>> curves;
  for (bool closed : {false, true}) {
    for (T alpha : {T(0), T(0.5), T(1)}) {
      curves.emplace_back(p, CurveOptions<T>{.kappa = T(0.5), .alpha = alpha, .closed = closed});
    }
    auto const k = crspline::test::random_knots<T>(rng, closed ? n + 1 : n, T(-3), T(0.05), T(6));
    curves.emplace_back(k, p, CurveOptions<T>{.kappa = T(0.7), .closed = closed});
  }
  return curves;
}

// The curve at x restated from what it was built on: x wrapped into the
// domain (a loop) or held at its ends (open, the default extrapolation: the
// end point, zero derivatives); the segment by a linear scan of the knots;
// the seed's Hermite basis on its points and their tangents times the
// interval; the chain rule.
template <int Order, typename Curve, typename T = typename Curve::value_type>
typename Curve::vec_type hermite_reference(Curve const& curve, T x) {
  constexpr glm::length_t L = Curve::vec_type::length();
  std::span<T const> const k = curve.knots();
  T const lo = k.front();
  T const hi = k.back();
  if (std::isnan(x)) {
    return glm::vec<L, T>(std::numeric_limits<T>::quiet_NaN());
  }
  if (curve.closed() && (x < lo || x > hi)) {
    x = lo + std::fmod(x - lo, hi - lo);
    x += x < lo ? hi - lo : T(0);
    x = x < hi ? x : lo;  // rounded up to the seam: the loop's parameter starts there
  } else if (!curve.closed() && (x < lo || x > hi)) {
    return Order == 0 ? curve.points()[x < lo ? 0 : curve.points().size() - 1]
                      : glm::vec<L, T>(T(0));
  }
  std::size_t const n = curve.points().size();
  std::size_t const segments = curve.closed() ? n : n - 1;
  std::size_t j = 0;
  while (j + 1 < segments && x >= k[j + 1]) {
    ++j;
  }
  return crspline::test::hermite_on_segment<Order>(curve, j, x);
}

// Batch results (power form) and the reference (Hermite form) agree to a few
// ulps of the size of the segment's controls (the two roundings together),
// scaled by the chain rule: the
// rounding error of evaluating a cubic is relative to its coefficients, not
// to its value, which may cancel to near zero. Where the batch made the
// parameter itself (sample: x0 + i step, with or without a fused
// multiply-add), it may differ from x by dx, which moves the value by up to
// the next derivative's bound times dx: 6 a3 / h^3 at most, with a3 up to 6
// times the controls' size.
template <int Order, typename Curve, typename T = typename Curve::value_type>
bool agrees(Curve const& curve, T x, typename Curve::vec_type const& batch, T dx = T(0)) {
  constexpr glm::length_t L = Curve::vec_type::length();
  glm::vec<L, T> const reference = hermite_reference<Order>(curve, x);
  if (crspline::test::is_nan(reference)) {
    return crspline::test::is_nan(batch);
  }
  using crspline::test::max_abs;
  std::size_t const j = curve.find_segment(x);
  auto const s = curve.segment(j);
  T const h = curve.knots()[j + 1] - curve.knots()[j];
  T size = std::max({max_abs(s.p0), max_abs(s.m0), max_abs(s.p1), max_abs(s.m1)});
  for (int k = 0; k < Order; ++k) {
    size /= h;
  }
  INFO("batch " << str(batch) << " reference " << str(reference));
  return near(batch, reference,
              T(128) * std::numeric_limits<T>::epsilon() * size + T(36) * size / h * dx);
}

template <int Order, typename Curve>
void check_sample(Curve const& curve, std::size_t n, std::size_t every = 1) {
  using T = typename Curve::value_type;
  constexpr glm::length_t L = Curve::vec_type::length();
  std::vector<glm::vec<L, T>> out(n, glm::vec<L, T>(T(-12345)));
  curve.template sample<Order>(out);
  T const lo = curve.t_min();
  T const hi = curve.t_max();
  // Every sample, or every `every`-th and the last.
  for (std::size_t i = 0; i < n; i = i + every < n || i + 1 == n ? i + every : n - 1) {
    T const x = n == 1 ? lo : (i + 1 == n ? hi : lo + T(i) * ((hi - lo) / T(n - 1)));
    INFO("order " << Order << " n " << n << " i " << i);
    // x0 + i step rounded once (fused) or twice: an ulp of its terms apart.
    T const dx = T(2) * std::numeric_limits<T>::epsilon() * (std::abs(x) + std::abs(lo));
    CHECK(agrees<Order>(curve, x, out[i], dx));
  }
}

template <int Order, glm::length_t L, typename T>
void check_evaluate(CatmullRomCurve<L, T> const& curve, std::vector<T> const& xs) {
  std::vector<glm::vec<L, T>> out(xs.size());
  curve.template evaluate<Order>(xs, out);
  for (std::size_t i = 0; i < xs.size(); ++i) {
    INFO("order " << Order << " x " << xs[i]);
    CHECK(agrees<Order>(curve, xs[i], out[i]));
  }
}

}  // namespace

TEMPLATE_TEST_CASE("sample matches the Hermite reference on every kind of curve", "[batch]",
                   (Config<1, double>), (Config<2, float>), (Config<3, float>), (Config<3, double>),
                   (Config<4, float>)) {
  using T = typename TestType::T;
  constexpr auto L = TestType::L;
  std::mt19937 rng(31);
  for (auto const& curve : every_kind<L, T>(rng, 9)) {
    for (std::size_t n : {1U, 2U, 3U, 17U, 1000U}) {
      check_sample<0>(curve, n);
      check_sample<1>(curve, n);
      check_sample<2>(curve, n);
      check_sample<3>(curve, n);
    }
  }
}

// On 300 points, evaluate on sorted parameters in blocks over a few segments
// (each run through the vectorized kernel) or over many (each parameter on
// its own), with knots, repeats and a step back among them.
TEMPLATE_TEST_CASE("sorted evaluate matches the Hermite reference from sparse to dense", "[batch]",
                   (Config<3, float>), (Config<3, double>), (Config<2, double>)) {
  using T = typename TestType::T;
  constexpr auto L = TestType::L;
  std::mt19937 rng(35);
  for (auto const& curve : every_kind<L, T>(rng, 300)) {
    std::uniform_real_distribution<T> inside(curve.t_min(), curve.t_max());
    for (std::size_t n : {70U, 300U, 1000U, 5000U, 20000U}) {
      std::vector<T> xs(n);
      for (T& x : xs) {
        x = inside(rng);
      }
      for (std::size_t i = 0; i < curve.knots().size(); i += 7) {
        xs.push_back(curve.knots()[i]);
        xs.push_back(curve.knots()[i]);
      }
      std::sort(xs.begin(), xs.end());
      check_evaluate<0>(curve, xs);
      check_evaluate<1>(curve, xs);
      check_evaluate<2>(curve, xs);
      check_evaluate<3>(curve, xs);
      // One step back inside a block: that block goes the other way.
      std::swap(xs[n / 2], xs[n / 2 + 1]);
      check_evaluate<0>(curve, xs);
    }
  }
}

// The prefetching pipeline, which evaluate takes only from
// neighbour_prefetch_from_bytes or hermite_prefetch_from_bytes of points on,
// forced on curve at its size: the values evaluate gave (out), bit for bit.
template <typename T>
void check_asking_ahead(crspline::HermiteCurve<3, T> const& curve, std::vector<T> const& xs,
                        std::vector<glm::vec<3, T>> const& out) {
  struct Exposed : crspline::HermiteCurve<3, T> {
    explicit Exposed(crspline::HermiteCurve<3, T> c) : crspline::HermiteCurve<3, T>(std::move(c)) {}
    [[nodiscard]] auto const& view() { return this->core().view(); }
  };
  Exposed exposed{curve};
  std::vector<glm::vec<3, T>> ahead(xs.size() + 1, glm::vec<3, T>(T(-12345)));
  crspline::detail::evaluate_scattered<0, crspline::detail::bucket_ahead,
                                       crspline::detail::segment_ahead, 0, 0>(
      exposed.view(), xs.data(), 0, xs.size(), xs.size(), ahead.data());
  for (std::size_t i = 0; i < xs.size(); ++i) {
    INFO("asking ahead, i " << i << " x " << xs[i]);
    bool const same =
        crspline::test::is_nan(out[i]) ? crspline::test::is_nan(ahead[i]) : ahead[i] == out[i];
    CHECK(same);
  }
}

// On 300 points the sample counts run from a few a segment (each sample on
// its own, with segments between them skipped through the lookup) to many
// (the vectorized runs, whose rounding up to whole vectors the next
// segment's samples must overwrite).
TEMPLATE_TEST_CASE("sample matches the Hermite reference from sparse to dense", "[batch]",
                   (Config<3, float>), (Config<3, double>), (Config<2, double>)) {
  using T = typename TestType::T;
  constexpr auto L = TestType::L;
  std::mt19937 rng(34);
  for (auto const& curve : every_kind<L, T>(rng, 300)) {
    for (std::size_t n : {5U, 40U, 299U, 300U, 1000U, 1201U, 1203U, 5001U}) {
      check_sample<0>(curve, n);
      check_sample<1>(curve, n);
      check_sample<2>(curve, n);
      check_sample<3>(curve, n);
      // Nothing is written past the span, whole vectors or not.
      using V = glm::vec<L, T>;
      V const untouched(T(-7));
      std::vector<V> guarded(n + 16, untouched);
      curve.sample(std::span<V>(guarded.data(), n));
      curve.sample(std::span<V>(guarded.data(), n), curve.t_min() - T(1), curve.t_max() - T(0.25));
      std::vector<T> xs(n);
      for (std::size_t i = 0; i < n; ++i) {
        xs[i] = curve.t_min() + (curve.t_max() - curve.t_min()) * T(i) / T(n);
      }
      curve.evaluate(xs, std::span<V>(guarded.data(), n));
      CHECK(std::all_of(guarded.begin() + static_cast<std::ptrdiff_t>(n), guarded.end(),
                        [&untouched](V const& v) { return v == untouched; }));
    }
  }
}

// The compact layout goes into the vec3 kernel from each segment's Hermite
// data: the same reference, on curves of every kind relaid compact, and on
// uniform curves of compact_from_points points, compact by their size, whose
// tangents are made from their points.
TEMPLATE_TEST_CASE("sample on the compact layout matches the Hermite reference", "[batch]", float,
                   double) {
  using T = TestType;
  using crspline::detail::Layout;
  std::mt19937 rng(36);
  for (auto const& curve : every_kind<3, T>(rng, 100)) {
    auto const compact = crspline::detail::with_layout(curve.to_hermite(), Layout::compact);
    for (std::size_t n : {401U, 2001U}) {
      check_sample<0>(compact, n);
      check_sample<1>(compact, n);
      check_sample<2>(compact, n);
      check_sample<3>(compact, n);
    }
  }
  auto const p = crspline::test::random_points<3, T>(rng, crspline::detail::compact_from_points);
  for (bool closed : {false, true}) {
    CatmullRomCurve<3, T> const big(p, CurveOptions<T>{.closed = closed});
    check_sample<0>(big, 1000003, 4999);
    check_sample<1>(big, 1000003, 4999);
    // Fewer samples than four a segment: each position on its own, from the
    // segment's four points (evaluate_neighbours), and so are positions at
    // scattered parameters.
    check_sample<0>(big, 70001, 331);
    std::uniform_real_distribution<T> inside(big.t_min(), big.t_max());
    std::vector<T> xs(300);
    for (T& x : xs) {
      x = inside(rng);
    }
    check_evaluate<0>(big, xs);
    // And through the pipeline that asks ahead, forced at this size, with
    // the ends, the seam, outside the domain and NaN among them.
    if constexpr (std::is_same_v<T, float>) {
      xs.resize(4000);
      for (T& x : xs) {
        x = inside(rng);
      }
      for (T x : {big.t_min(), std::nextafter(big.t_min() + T(1), T(0)), big.t_min() + T(1),
                  big.t_max() - T(2), big.t_max() - T(1), std::nextafter(big.t_max(), T(0)),
                  big.t_max(), big.t_min() - T(3), big.t_max() + T(7),
                  std::numeric_limits<T>::quiet_NaN(), -std::numeric_limits<T>::infinity()}) {
        for (std::size_t at : {3U, 700U, 1601U, 3990U}) {
          xs[at] = x;
          xs.push_back(x);
        }
      }
      std::vector<glm::vec<3, T>> out(xs.size());
      big.evaluate(xs, out);
      check_asking_ahead<T>(big, xs, out);
    }
  }
}

TEST_CASE("sample includes both ends exactly", "[batch]") {
  std::mt19937 rng(32);
  for (auto const& curve : every_kind<3, float>(rng, 6)) {
    std::vector<glm::vec3> out(101);
    curve.sample(out);
    CHECK(out.front() == curve.points().front());
    CHECK(out.back() == (curve.closed() ? curve.points().front() : curve.points().back()));
  }
  // An empty span writes nothing; one element is the start.
  auto const curve = every_kind<3, float>(rng, 4).front();
  std::vector<glm::vec3> one{glm::vec3(-1)};
  curve.sample(std::span<glm::vec3>(one.data(), 0));
  CHECK(one[0] == glm::vec3(-1));
  curve.sample(one);
  CHECK(one[0] == curve.points().front());
}

TEMPLATE_TEST_CASE("evaluate matches the Hermite reference, sorted and shuffled", "[batch]",
                   (Config<2, double>), (Config<3, float>), (Config<3, double>),
                   (Config<4, double>)) {
  using T = typename TestType::T;
  constexpr auto L = TestType::L;
  std::mt19937 rng(33);
  for (auto const& curve : every_kind<L, T>(rng, 12)) {
    T const lo = curve.t_min();
    T const hi = curve.t_max();
    std::uniform_real_distribution<T> inside(lo, hi);
    std::vector<T> xs(500);
    for (T& x : xs) {
      x = inside(rng);
    }
    // Knots themselves, the ends, outside the domain and NaN.
    for (T k : curve.knots()) {
      xs.push_back(k);
      xs.push_back(std::nextafter(k, -std::numeric_limits<T>::infinity()));
    }
    xs.push_back(lo - T(2.5) * (hi - lo));
    xs.push_back(hi + T(0.5));
    std::sort(xs.begin(), xs.end());
    xs.push_back(std::numeric_limits<T>::quiet_NaN());
    check_evaluate<0>(curve, xs);
    check_evaluate<1>(curve, xs);
    check_evaluate<3>(curve, xs);
    std::shuffle(xs.begin(), xs.end(), rng);
    check_evaluate<0>(curve, xs);
    check_evaluate<2>(curve, xs);
    // Descending order walks the cursor backwards.
    std::sort(xs.begin(), xs.end(), [](T a, T b) { return a > b; });
    check_evaluate<0>(curve, xs);
  }
}

TEST_CASE("evaluate refuses mismatched spans before writing anything", "[batch]") {
  CatmullRomCurve<2, double> const curve{glm::dvec2(0, 0), glm::dvec2(1, 1), glm::dvec2(2, 0)};
  std::vector<double> const xs{0.0, 0.5, 1.0};
  std::vector<glm::dvec2> out(2, glm::dvec2(7, 7));
  CHECK_THROWS_AS(curve.evaluate(xs, out), std::invalid_argument);
  std::string const message = crspline::test::thrown_message([&] { curve.evaluate(xs, out); });
  CHECK(crspline::test::contains(message, "evaluate: 3 parameters but room for 2 results"));
  CHECK(out[0] == glm::dvec2(7, 7));
  CHECK(out[1] == glm::dvec2(7, 7));
}

TEST_CASE("find_segment agrees with a linear scan, even on clustered knots", "[batch]") {
  std::mt19937 rng(34);
  std::vector<std::vector<double>> knot_sets;
  knot_sets.push_back(crspline::test::random_knots<double>(rng, 200));
  // Tiny intervals beside huge ones (ratio 1e-9), and a dense cluster.
  std::vector<double> clustered{0.0};
  for (int i = 0; i < 100; ++i) {
    clustered.push_back(clustered.back() + (i % 10 == 0 ? 1.0 : 1e-9));
  }
  for (int i = 0; i < 300; ++i) {
    clustered.push_back(clustered.back() + 1e-6);
  }
  clustered.push_back(clustered.back() + 1000.0);
  knot_sets.push_back(clustered);
  // Grids of many 1,024-bucket blocks (the index is built block by block):
  // uneven knots, and bursts of close knots among wide steps, so that some
  // blocks hold no knot and some buckets hundreds.
  knot_sets.push_back(crspline::test::random_knots<double>(rng, 5000));
  std::vector<double> bursts{0.0};
  for (int i = 1; i < 4000; ++i) {
    bursts.push_back(bursts.back() + (i % 700 < 300 ? 1e-7 : 1.0 + 0.001 * (i % 7)));
  }
  knot_sets.push_back(bursts);
  for (auto const& k : knot_sets) {
    std::vector<glm::dvec2> const p = crspline::test::random_points<2, double>(rng, k.size());
    CatmullRomCurve<2, double> const curve(k, p);
    auto scan = [&](double x) {
      std::size_t j = 0;
      while (j + 2 < k.size() && x >= k[j + 1]) {
        ++j;
      }
      return j;
    };
    std::vector<double> xs;
    std::uniform_real_distribution<double> inside(k.front(), k.back());
    xs.reserve(2000 + 3 * k.size());
    for (int i = 0; i < 2000; ++i) {
      xs.push_back(inside(rng));
    }
    for (double knot : k) {
      xs.push_back(knot);
      xs.push_back(std::nextafter(knot, -1e300));
      xs.push_back(std::nextafter(knot, 1e300));
    }
    for (double x : xs) {
      double const clamped = std::clamp(x, k.front(), k.back());
      INFO("x = " << x);
      CHECK(curve.find_segment(x) == scan(clamped));
    }
  }
}

TEST_CASE("evaluate handles sorted runs broken by NaN and out-of-order values", "[batch]") {
  std::mt19937 rng(35);
  auto const p = crspline::test::random_points<3, float>(rng, 20);
  CatmullRomCurve<3, float> const curve(p, {.alpha = 0.5f});
  std::vector<float> xs(3000);
  for (std::size_t i = 0; i < xs.size(); ++i) {
    xs[i] = curve.t_max() * float(i) / float(xs.size());
  }
  // Inside what galloping takes for one segment's run: a NaN, a value from
  // another segment, and a value below the domain.
  xs[101] = std::numeric_limits<float>::quiet_NaN();
  xs[205] = xs[2900];
  xs[310] = -1.0f;
  std::vector<glm::vec3> out(xs.size());
  curve.evaluate(xs, out);
  for (std::size_t i = 0; i < xs.size(); ++i) {
    INFO("i " << i << " x " << xs[i]);
    CHECK(agrees<0>(curve, xs[i], out[i]));
  }
}

// Scattered positions on a compact curve that reads its tangents go eight at
// a time in AVX2 builds (vec3 float: evaluate_hermite, its lookups in vector
// lanes): centripetal curves of compact_from_points points, open and closed
// (whose last segment ends at the first point); a key-frame curve with
// broken tangents on the knots 0, 1, 2, ... (no buckets); and knots in
// clusters of six, whose crowded buckets are looked up one by one. The
// parameters: at random, in the clusters, at and just below knots, in the
// last segments, at both ends, outside the domain and NaN, scattered.
TEMPLATE_TEST_CASE("scattered positions on compact curves that read their tangents", "[batch]",
                   float, double) {
  using T = TestType;
  using V = glm::vec<3, T>;
  std::mt19937 rng(37);
  std::size_t const n = crspline::detail::compact_from_points;
  auto const p = crspline::test::random_points<3, T>(rng, n);
  auto const check = [&](auto const& curve, std::vector<T> const& within) {
    T const lo = curve.t_min();
    T const hi = curve.t_max();
    std::uniform_real_distribution<T> inside(lo, hi);
    std::vector<T> xs(within);
    for (int i = 0; i < 600; ++i) {
      xs.push_back(inside(rng));
    }
    std::span<T const> const k = curve.knots();
    for (std::size_t j :
         {std::size_t(1), std::size_t(777), k.size() - 4, k.size() - 3, k.size() - 2}) {
      xs.push_back(k[j]);
      xs.push_back(std::nextafter(k[j], lo));
      xs.push_back(k[j] + T(0.5) * (k[j + 1] - k[j]));
    }
    for (T x : {lo, hi, lo - T(3), hi + T(0.25), std::numeric_limits<T>::quiet_NaN()}) {
      xs.push_back(x);
    }
    std::shuffle(xs.begin(), xs.end(), rng);
    std::vector<V> out(xs.size(), V(T(-12345)));
    curve.evaluate(xs, out);
    for (std::size_t i = 0; i < xs.size(); ++i) {
      INFO("i " << i << " x " << xs[i]);
      CHECK(agrees<0>(curve, xs[i], out[i]));
    }
    // The pipeline that asks ahead, which evaluate takes from
    // hermite_prefetch_from_bytes of points on, forced at this size: the
    // same values.
    check_asking_ahead<T>(curve, xs, out);
    // Sorted, over more segments than a fourth of their count (the same
    // path without asking ahead), and samples fewer than four a segment.
    std::erase_if(xs, [](T x) { return std::isnan(x); });
    std::sort(xs.begin(), xs.end());
    out.resize(xs.size());
    curve.evaluate(xs, out);
    for (std::size_t i = 0; i < xs.size(); ++i) {
      INFO("sorted, i " << i << " x " << xs[i]);
      CHECK(agrees<0>(curve, xs[i], out[i]));
    }
    check_sample<0>(curve, 3 * n / 2 + 1, 211);
  };
  for (bool closed : {false, true}) {
    INFO("centripetal, closed " << closed);
    check(CatmullRomCurve<3, T>(p, CurveOptions<T>{.alpha = T(0.5), .closed = closed}), {});
  }
  for (bool closed : {false, true}) {
    INFO("broken tangents on the knots 0, 1, 2, ..., closed " << closed);
    std::vector<T> k(closed ? n + 1 : n);
    for (std::size_t i = 0; i < k.size(); ++i) {
      k[i] = T(i);
    }
    auto const in = crspline::test::random_points<3, T>(rng, n);
    auto const out = crspline::test::random_points<3, T>(rng, n);
    check(crspline::HermiteCurve<3, T>(k, p, in, out), {});
  }
  {
    INFO("clustered knots");
    std::vector<T> k(n);
    std::vector<T> within;
    T x = T(0);
    for (std::size_t i = 0; i < n; ++i) {
      bool const clustered = i % 1000 < 6;  // six knots 0.01 apart, every thousand
      k[i] = x;
      if (clustered) {
        std::uniform_real_distribution<T> among(x, x + T(0.01));
        within.push_back(among(rng));
      }
      x += clustered ? T(0.01) : T(1);
    }
    check(CatmullRomCurve<3, T>(k, p, CurveOptions<T>{}), within);
  }
}

TEST_CASE("evaluate on scattered parameters, then sorted ones, in one call", "[batch]") {
  // Enough segments and parameters that the scattered path fills whole
  // blocks, meets values outside the domain and NaN inside them, and hands
  // back to the cursor when the sorted half begins.
  std::mt19937 rng(36);
  auto const p = crspline::test::random_points<3, double>(rng, 3000);
  CatmullRomCurve<3, double> const curve(p, {.alpha = 0.5});
  std::uniform_real_distribution<double> inside(curve.t_min(), curve.t_max());
  std::vector<double> xs(4000);
  for (double& x : xs) {
    x = inside(rng);
  }
  std::sort(xs.begin() + 2000, xs.end());
  xs[700] = std::numeric_limits<double>::quiet_NaN();
  xs[701] = curve.t_max() + 1.0;
  xs[900] = curve.t_min() - 1.0;
  xs[1999] = curve.t_max();
  std::vector<glm::dvec3> out(xs.size());
  std::vector<glm::dvec3> slope(xs.size());
  curve.evaluate(xs, out);
  curve.evaluate<1>(xs, slope);
  for (std::size_t i = 0; i < xs.size(); ++i) {
    INFO("i " << i << " x " << xs[i]);
    CHECK(agrees<0>(curve, xs[i], out[i]));
    CHECK(agrees<1>(curve, xs[i], slope[i]));
  }
}
