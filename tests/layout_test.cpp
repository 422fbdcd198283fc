// The two layouts of the evaluation core (detail/hermite_storage.hpp): the
// in-cache one (power coefficients and a knot grid beside the Hermite data)
// and the compact one (the Hermite data and 4 bytes of lookup a segment),
// each against the seed's Hermite basis on the curve's own points, tangents
// and knots (tests/reference.hpp), with the segment found by a binary search
// of the knots: nothing of crspline's evaluation or lookup.
#include <crspline/crspline.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <random>
#include <span>
#include <vector>

#include "reference.hpp"
#include "test_framework.hpp"

using crspline::CatmullRomCurve;
using crspline::CurveOptions;
using crspline::HermiteCurve;
using crspline::detail::Layout;
using crspline::test::near;
using crspline::test::str;

namespace {

// The layout a curve holds, read through the core a derived curve may see.
template <glm::length_t L, typename T>
struct LayoutOf : HermiteCurve<L, T> {
  explicit LayoutOf(HermiteCurve<L, T> const& curve) : HermiteCurve<L, T>(curve) {}
  [[nodiscard]] Layout layout() { return this->core().layout(); }
};

template <glm::length_t L, typename T>
Layout layout_of(HermiteCurve<L, T> const& curve) {
  return LayoutOf<L, T>(curve).layout();
}

// The curve at x, inside the domain, from its Hermite data: the segment by
// std::upper_bound over the knots, the seed's basis, the chain rule.
template <int Order, glm::length_t L, typename T>
glm::vec<L, T> reference(HermiteCurve<L, T> const& curve, T x) {
  std::span<T const> const k = curve.knots();
  std::size_t const segments = k.size() - 1;
  auto const above = std::upper_bound(k.begin(), k.end(), x);
  std::size_t const j =
      std::min<std::size_t>(static_cast<std::size_t>(above - k.begin()), segments) - 1;
  return crspline::test::hermite_on_segment<Order>(curve, j, x);
}

// docs/accuracy.md's batch bound, 128 eps S / h^Order, S the segment's
// controls' size: the same for both layouts.
template <int Order, glm::length_t L, typename T>
T bound(HermiteCurve<L, T> const& curve, T x) {
  using crspline::test::max_abs;
  auto const s = curve.segment(curve.find_segment(x));
  std::size_t const j = curve.find_segment(x);
  T const h = curve.knots()[j + 1] - curve.knots()[j];
  T size = std::max({max_abs(s.p0), max_abs(s.m0), max_abs(s.p1), max_abs(s.m1)});
  for (int k = 0; k < Order; ++k) {
    size /= h;
  }
  return T(128) * std::numeric_limits<T>::epsilon() * size;
}

// Every order at `count` random parameters inside the domain, one by one and
// as a batch (shuffled, then sorted), against the reference.
template <int Order, glm::length_t L, typename T>
void check_against_reference(HermiteCurve<L, T> const& curve, std::mt19937& rng,
                             std::size_t count) {
  std::uniform_real_distribution<T> u(curve.t_min(), curve.t_max());
  std::vector<T> xs(count);
  for (T& x : xs) {
    x = u(rng);
  }
  xs.front() = curve.t_min();
  xs.back() = curve.t_max();
  for (bool sorted : {false, true}) {
    if (sorted) {
      std::sort(xs.begin(), xs.end());
    }
    std::vector<glm::vec<L, T>> out(count);
    curve.template evaluate<Order>(xs, out);
    std::size_t bad = 0;
    for (std::size_t i = 0; i < count; ++i) {
      glm::vec<L, T> const want = reference<Order>(curve, xs[i]);
      T const tol = bound<Order>(curve, xs[i]);
      bool const single_ok = near(curve.template derivative<Order>(xs[i]), want, tol);
      bool const batch_ok = near(out[i], want, tol);
      if (!single_ok || !batch_ok) {
        INFO("order " << Order << " x " << xs[i] << " batch " << str(out[i]) << " want "
                      << str(want));
        CHECK(single_ok);
        CHECK(batch_ok);
        ++bad;
      }
    }
    CHECK(bad == 0);
  }
}

template <glm::length_t L, typename T>
void check_all_orders(HermiteCurve<L, T> const& curve, std::mt19937& rng, std::size_t count) {
  check_against_reference<0>(curve, rng, count);
  check_against_reference<1>(curve, rng, count);
  check_against_reference<2>(curve, rng, count);
  check_against_reference<3>(curve, rng, count);
}

template <typename T>
std::vector<HermiteCurve<3, T>> every_kind(std::mt19937& rng, std::size_t n) {
  auto const p = crspline::test::random_points<3, T>(rng, n);
  std::vector<HermiteCurve<3, T>> curves;
  for (bool closed : {false, true}) {
    for (T alpha : {T(0), T(0.5), T(1)}) {
      curves.push_back(
          CatmullRomCurve<3, T>(p, CurveOptions<T>{.alpha = alpha, .closed = closed}).to_hermite());
    }
    auto const k = crspline::test::random_knots<T>(rng, closed ? n + 1 : n, T(-3), T(0.05), T(6));
    curves.push_back(CatmullRomCurve<3, T>(k, p, CurveOptions<T>{.closed = closed}).to_hermite());
  }
  auto const k = crspline::test::random_knots<T>(rng, n, T(1), T(0.01), T(3));
  auto const in = crspline::test::random_points<3, T>(rng, n);
  auto const out = crspline::test::random_points<3, T>(rng, n);
  curves.emplace_back(k, p, in, out);  // broken tangents
  curves.push_back(crspline::pchip(k, p));
  return curves;
}

}  // namespace

TEMPLATE_TEST_CASE("Both layouts evaluate every kind of curve to the Hermite reference", "[layout]",
                   float, double) {
  using T = TestType;
  std::mt19937 rng(81);
  for (std::size_t n : {std::size_t(3), std::size_t(40), std::size_t(700)}) {
    for (HermiteCurve<3, T> const& curve : every_kind<T>(rng, n)) {
      for (Layout layout : {Layout::in_cache, Layout::compact}) {
        HermiteCurve<3, T> const relaid = crspline::detail::with_layout(curve, layout);
        INFO("n " << n << " layout " << (layout == Layout::compact ? "compact" : "in_cache")
                  << " closed " << curve.closed());
        REQUIRE(layout_of(relaid) == layout);
        check_all_orders(relaid, rng, 600);
        // The same values in both layouts, outside the domain and at NaN too.
        for (T x : {curve.t_min() - T(2.5), curve.t_max() + T(7), T(NAN), curve.t_max()}) {
          for (int order = 0; order < 4; ++order) {
            auto const a = curve.derivatives(x)[static_cast<std::size_t>(order)];
            auto const b = relaid.derivatives(x)[static_cast<std::size_t>(order)];
            INFO("x " << x << " order " << order << " " << str(a) << " " << str(b));
            CHECK((near(a, b, bound<0>(curve, curve.t_max()) * T(1e3)) ||
                   (crspline::test::is_nan(a) && crspline::test::is_nan(b))));
          }
        }
        std::vector<glm::vec<3, T>> samples(3 * n + 5);
        relaid.sample(samples);
        CHECK(samples.front() == curve.points().front());
        CHECK(samples.back() == (curve.closed() ? curve.points().front() : curve.points().back()));
        for (std::size_t i = 1; i + 1 < samples.size(); ++i) {
          T const x =
              curve.t_min() + T(i) * ((curve.t_max() - curve.t_min()) / T(samples.size() - 1));
          // x0 + i step rounded once or twice: up to the next order's slope times an ulp.
          T const slack = T(1e3) * std::numeric_limits<T>::epsilon() *
                          crspline::test::max_abs(reference<1>(relaid, x)) * (std::abs(x) + T(1));
          CHECK(near(samples[i], reference<0>(relaid, x), bound<0>(relaid, x) + slack));
        }
      }
    }
  }
}

TEST_CASE("Curves take the compact layout from compact_from_points points on, with the same values",
          "[layout]") {
  constexpr std::size_t limit = crspline::detail::compact_from_points;
  std::mt19937 rng(82);
  // Centripetal knots, and uniform ones open and closed, whose compact
  // layout makes the tangents from the points (the uniform rule's).
  struct Kind {
    float alpha;
    bool closed;
  };
  for (Kind const kind : {Kind{0.5F, false}, Kind{0.0F, false}, Kind{0.0F, true}})
    for (std::size_t n : {limit - 1, limit}) {
      auto const p = crspline::test::random_points<3, float>(rng, n);
      HermiteCurve<3, float> const curve =
          CatmullRomCurve<3, float>(p,
                                    CurveOptions<float>{.alpha = kind.alpha, .closed = kind.closed})
              .to_hermite();
      INFO("n " << n << " alpha " << kind.alpha << " closed " << kind.closed);
      CHECK((layout_of(curve) == Layout::compact) == (n >= limit));
      check_all_orders(curve, rng, 4000);
      // Scattered batches on a curve this large go through the prefetching
      // pipeline: parameters outside the domain and NaN among them give what
      // single calls give.
      std::vector<float> xs;
      std::uniform_real_distribution<float> wide(curve.t_min() - 50.0F, curve.t_max() + 50.0F);
      for (int i = 0; i < 3000; ++i) {
        xs.push_back(i % 97 == 0 ? NAN : wide(rng));
      }
      std::vector<glm::vec3> batch(xs.size());
      curve.evaluate(xs, batch);
      std::size_t differ = 0;
      for (std::size_t i = 0; i < xs.size(); ++i) {
        glm::vec3 const single = curve.position(xs[i]);
        bool const same =
            crspline::test::is_nan(single) ? crspline::test::is_nan(batch[i]) : single == batch[i];
        differ += same ? 0 : 1;
      }
      CHECK(differ == 0);
      // The other layout of the same curve agrees with it to the batch bound.
      HermiteCurve<3, float> const other =
          crspline::detail::with_layout(curve, n >= limit ? Layout::in_cache : Layout::compact);
      std::uniform_real_distribution<float> u(curve.t_min(), curve.t_max());
      for (int i = 0; i < 4000; ++i) {
        float const x = u(rng);
        CHECK(near(curve.position(x), other.position(x), bound<0>(curve, x)));
      }
    }
}

TEST_CASE("Edits of a compact curve equal a fresh build, and a refused edit changes nothing",
          "[layout]") {
  std::mt19937 rng(83);
  std::size_t const n = crspline::detail::compact_from_points + 10;
  for (double const alpha : {0.5, 0.0}) {
    auto points = crspline::test::random_points<3, double>(rng, n);
    CurveOptions<double> const options{.alpha = alpha};
    CatmullRomCurve<3, double> curve(points, options);
    INFO("alpha " << alpha);
    REQUIRE(layout_of(curve.to_hermite()) == Layout::compact);
    std::uniform_int_distribution<std::size_t> pick(0, n - 20);
    auto const p = crspline::test::random_points<3, double>(rng, 30);
    for (std::size_t e = 0; e < 30; ++e) {
      std::size_t const i = pick(rng);
      if (e % 3 == 0) {
        curve.insert_point(i, p[e]);
        points.insert(points.begin() + static_cast<std::ptrdiff_t>(i), p[e]);
      } else if (e % 3 == 1) {
        curve.erase_point(i);
        points.erase(points.begin() + static_cast<std::ptrdiff_t>(i));
      } else {
        curve.set_point(i, p[e]);
        points[i] = p[e];
      }
      // A refused edit (a NaN point) leaves every value as it was.
      auto const before = curve.position(curve.knots()[i] + 0.25);
      CHECK_THROWS_AS(curve.set_point(i, glm::dvec3(std::numeric_limits<double>::quiet_NaN())),
                      crspline::InvalidCurveError);
      CHECK(curve.position(curve.knots()[i] + 0.25) == before);
      CatmullRomCurve<3, double> const fresh(points, options);
      std::uniform_real_distribution<double> u(fresh.t_min(), fresh.t_max());
      for (int q = 0; q < 200; ++q) {
        double const x = u(rng);
        INFO("edit " << e << " x " << x);
        CHECK(near(curve.position(x), fresh.position(x), 1e-9));
      }
    }
    // A copy of the edited curve evaluates as it does.
    CatmullRomCurve<3, double> const copy = curve;
    CHECK(copy.position(1234.5) == curve.position(1234.5));
  }
}

TEST_CASE(
    "A curve whose storage starts on a huge page keeps its values through copies, moves "
    "and edits",
    "[layout]") {
  // 32 bytes a point from 65,536 points on: this curve's block passes
  // huge_page_bytes, so it is allocated on a huge page (detail/memory.hpp).
  std::size_t const n = crspline::detail::huge_page_bytes / 32 + 1000;
  std::mt19937 rng(84);
  auto points = crspline::test::random_points<3, float>(rng, n);
  CatmullRomCurve<3, float> curve(points, CurveOptions<float>{.alpha = 0.5F});
  auto const start = reinterpret_cast<std::uintptr_t>(curve.points().data());
  CHECK(start % crspline::detail::huge_page == 0);
  std::uniform_real_distribution<float> u(curve.t_min(), curve.t_max());
  std::vector<float> xs(2000);
  for (float& x : xs) {
    x = u(rng);
  }
  auto const values = [&](CatmullRomCurve<3, float> const& c) {
    std::vector<glm::vec3> out(xs.size());
    c.evaluate(xs, out);
    return out;
  };
  std::vector<glm::vec3> const want = values(curve);
  CatmullRomCurve<3, float> copy = curve;
  CHECK(values(copy) == want);
  CatmullRomCurve<3, float> moved = std::move(copy);
  CHECK(values(moved) == want);
  copy = moved;  // assigned to after the move
  CHECK(values(copy) == want);
  // An edit that grows the block, against a fresh build of the same points.
  glm::vec3 const extra(0.25F, -0.5F, 2.0F);
  moved.insert_point(n / 2, extra);
  points.insert(points.begin() + static_cast<std::ptrdiff_t>(n / 2), extra);
  CatmullRomCurve<3, float> const fresh(points, CurveOptions<float>{.alpha = 0.5F});
  HermiteCurve<3, float> const hermite = fresh.to_hermite();
  std::uniform_real_distribution<float> v(fresh.t_min(), fresh.t_max());
  for (int i = 0; i < 2000; ++i) {
    float const x = v(rng);
    CHECK(near(moved.position(x), fresh.position(x), bound<0>(hermite, x)));
  }
}
