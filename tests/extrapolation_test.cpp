// Extrapolation modes and fixed-step sample ranges. The references are the
// modes' definitions written out over the curve's own in-domain values
// (position at a wrapped parameter, the end tangent), which the domain tests
// check elsewhere; derivatives also against central differences.

#include <cmath>
#include <cstddef>
#include <random>
#include <span>
#include <vector>

#include <crspline/catmull_rom_curve.hpp>
#include <crspline/pchip.hpp>
#include <crspline/rotation_curve.hpp>

#include "reference.hpp"
#include "test_framework.hpp"

using crspline::CatmullRomCurve;
using crspline::Extrapolation;
using crspline::test::near;

namespace {

constexpr Extrapolation all_modes[] = {Extrapolation::clamp, Extrapolation::linear,
                                       Extrapolation::cycle, Extrapolation::cycle_offset,
                                       Extrapolation::oscillate};

// The value of d^order/dx^order at x by the mode's definition, from
// in-domain evaluations only: x = a + k P + r, r in [0, P).
template <typename Curve>
typename Curve::vec_type by_definition(Curve const& c, Extrapolation mode, double x, int order) {
  using V = typename Curve::vec_type;
  double const a = c.t_min();
  double const b = c.t_max();
  auto const d = [&](double at, int k) -> V {
    switch (k) {
      case 0:
        return c.template derivative<0>(at);
      case 1:
        return c.template derivative<1>(at);
      case 2:
        return c.template derivative<2>(at);
      default:
        return c.template derivative<3>(at);
    }
  };
  if (x >= a && x <= b) {
    return d(x, order);
  }
  double const end = x < a ? a : b;
  if (mode == Extrapolation::clamp) {
    return order == 0 ? d(end, 0) : V(0);
  }
  if (mode == Extrapolation::linear) {
    if (order == 0) {
      return d(end, 0) + static_cast<typename Curve::value_type>(x - end) * d(end, 1);
    }
    return order == 1 ? d(end, 1) : V(0);
  }
  double const period = b - a;
  double const k = std::floor((x - a) / period);
  double const r = (x - a) - k * period;
  bool const odd = std::fmod(std::fabs(k), 2.0) == 1.0;
  if (mode == Extrapolation::oscillate && odd) {
    V const v = d(b - r, order);
    return order % 2 == 1 ? -v : v;
  }
  V v = d(a + r, order);
  if (mode == Extrapolation::cycle_offset && order == 0) {
    auto const p = c.points();
    v += static_cast<typename Curve::value_type>(k) * (p.back() - p.front());
  }
  return v;
}

template <int Order, typename Curve>
typename Curve::vec_type at_order(Curve const& c, double x) {
  return c.template derivative<Order>(static_cast<typename Curve::value_type>(x));
}

}  // namespace

TEST_CASE("Every extrapolation mode follows its definition, on both sides, for every order",
          "[extrapolation]") {
  std::mt19937 rng(1234);
  std::vector<glm::dvec2> const p = crspline::test::random_points<2, double>(rng, 7);
  std::vector<double> const knots = crspline::test::random_knots<double>(rng, 7, -1.5);
  for (Extrapolation before : all_modes) {
    for (Extrapolation after : all_modes) {
      CatmullRomCurve const c(knots, p, {.before = before, .after = after});
      CHECK(c.before() == before);
      CHECK(c.after() == after);
      CHECK(c.options().before == before);
      double const a = c.t_min();
      double const b = c.t_max();
      double const period = b - a;
      std::uniform_real_distribution<double> x_of(a - 3.5 * period, b + 3.5 * period);
      for (int i = 0; i < 200; ++i) {
        double const x = x_of(rng);
        Extrapolation const mode = x < a ? before : after;
        double const scale = 1e-9 * (1 + std::fabs(x) / period);
        INFO("x = " << x << " mode " << static_cast<int>(mode));
        CHECK(near(at_order<0>(c, x), by_definition(c, mode, x, 0), 100 * scale));
        CHECK(near(at_order<1>(c, x), by_definition(c, mode, x, 1), 1000 * scale));
        CHECK(near(at_order<2>(c, x), by_definition(c, mode, x, 2), 1e4 * scale));
        CHECK(near(at_order<3>(c, x), by_definition(c, mode, x, 3), 1e5 * scale));
        auto const all = c.derivatives(x);
        CHECK(all[0] == at_order<0>(c, x));
        CHECK(all[3] == at_order<3>(c, x));
      }
    }
  }
}

TEST_CASE("Extrapolated derivatives are the derivatives of the extrapolated position",
          "[extrapolation]") {
  std::mt19937 rng(99);
  std::vector<glm::dvec3> const p = crspline::test::random_points<3, double>(rng, 6);
  for (Extrapolation mode : all_modes) {
    CatmullRomCurve const c(p, {.alpha = 0.5, .before = mode, .after = mode});
    auto const f = [&](double x) { return c.position(x); };
    double const b = c.t_max();
    // Points inside the laps, away from the joins where cycle jumps.
    for (double x : {-0.61 * b, -1.37 * b, 1.29 * b, 2.43 * b, 3.71 * b}) {
      INFO("mode " << static_cast<int>(mode) << " x = " << x);
      double const h = 1e-3;
      CHECK(near(c.derivative<1>(x), crspline::test::finite_difference<1>(f, x, h), 1e-6));
      CHECK(near(c.derivative<2>(x), crspline::test::finite_difference<2>(f, x, h), 1e-4));
    }
  }
}

TEST_CASE("Extrapolation joins: linear, cycle_offset and oscillate are continuous at the ends",
          "[extrapolation]") {
  std::vector<glm::vec2> const p{{0, 0}, {1, 2}, {3, 1}, {4, 4}};
  double const eps = 1e-4;
  for (Extrapolation mode :
       {Extrapolation::linear, Extrapolation::cycle_offset, Extrapolation::oscillate}) {
    CatmullRomCurve const c(p, {.before = mode, .after = mode});
    float const a = c.t_min();
    float const b = c.t_max();
    INFO("mode " << static_cast<int>(mode));
    CHECK(near(c.position(a - float(eps)), c.position(a), 1e-3f));
    CHECK(near(c.position(b + float(eps)), c.position(b), 1e-3f));
  }
  // cycle_offset: the next lap starts where this one ends; linear keeps the end velocity.
  CatmullRomCurve const offset(p, {.after = Extrapolation::cycle_offset});
  CHECK(near(offset.position(3.0f + 3.0f), p.back() + (p.back() - p.front()), 1e-5f));
  CatmullRomCurve const linear(p, {.after = Extrapolation::linear});
  glm::vec2 const v = linear.derivative<1>(3.0f);
  CHECK(near(linear.position(13.0f), p.back() + 10.0f * v, 1e-4f));
  CHECK(linear.derivative<1>(13.0f) == v);
  CHECK(linear.derivative<2>(13.0f) == glm::vec2(0));
  // clamp: the end point, and no motion.
  CatmullRomCurve const clamped(p);
  CHECK(clamped.position(-5.0f) == p.front());
  CHECK(clamped.position(8.0f) == p.back());
  CHECK(clamped.derivative<1>(8.0f) == glm::vec2(0));
  CHECK(clamped.derivative<1>(3.0f) != glm::vec2(0));
}

TEST_CASE("Extrapolation: NaN and infinities, loops refuse, set_extrapolation", "[extrapolation]") {
  std::vector<glm::vec3> const p{{0, 0, 0}, {1, 2, 0}, {3, 1, 1}, {4, 4, 2}};
  float const inf = std::numeric_limits<float>::infinity();
  for (Extrapolation mode : all_modes) {
    CatmullRomCurve const c(p, {.before = mode, .after = mode});
    CHECK(crspline::test::is_nan(c.position(std::nanf(""))));
    CHECK(crspline::test::is_nan(c.derivative<3>(std::nanf(""))));
    glm::vec3 const far = c.position(inf);
    if (mode == Extrapolation::clamp) {
      CHECK(far == p.back());
    } else if (mode == Extrapolation::linear) {
      CHECK(std::isinf(far.x));
    } else {
      CHECK(crspline::test::is_nan(far));
    }
  }
  crspline::CurveError error;
  CHECK_FALSE(
      CatmullRomCurve<3>::try_create(p, {.closed = true, .after = Extrapolation::cycle}, &error));
  CHECK(error.code == crspline::ErrorCode::extrapolation_on_loop);
  CHECK(error.index == 1);
  CHECK(crspline::test::contains(error.message(), "option after"));
  CHECK_FALSE(crspline::RotationCurve<float>::try_create(
      std::vector<glm::quat>{glm::quat(1, 0, 0, 0), glm::quat(0, 1, 0, 0)},
      {.before = Extrapolation::linear}, &error));
  CHECK(error.code == crspline::ErrorCode::extrapolation_with_rotations);

  CatmullRomCurve c(p);
  c.set_extrapolation(Extrapolation::linear, Extrapolation::oscillate);
  CHECK(c.options().before == Extrapolation::linear);
  CHECK(c.position(4.0f) == c.position(2.0f));
  CatmullRomCurve loop(p, {.closed = true});
  CHECK_THROWS_AS(loop.set_extrapolation(Extrapolation::clamp, Extrapolation::cycle),
                  crspline::InvalidCurveError);
  CHECK(loop.after() == Extrapolation::clamp);
  // The Hermite kinds take it too.
  std::vector<float> const k{0, 1, 2, 3};
  std::vector<glm::vec3> const q{{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {3, 3, 3}};
  auto curve = crspline::pchip(k, q);
  curve.set_extrapolation(Extrapolation::linear, Extrapolation::linear);
  CHECK(near(curve.position(5.0f), glm::vec3(5.0f), 1e-5f));
  CHECK(near(curve.position(-2.0f), glm::vec3(-2.0f), 1e-5f));
}

TEST_CASE("Batch evaluate extrapolates as position does, in any order", "[extrapolation]") {
  std::mt19937 rng(5);
  std::vector<glm::dvec3> const p = crspline::test::random_points<3, double>(rng, 40);
  for (Extrapolation mode : all_modes) {
    CatmullRomCurve const c(p, {.alpha = 0.5, .before = mode, .after = Extrapolation::cycle});
    std::uniform_real_distribution<double> x_of(-2 * c.t_max(), 3 * c.t_max());
    std::vector<double> xs(500);
    for (double& x : xs) {
      x = x_of(rng);
    }
    for (bool sorted : {false, true}) {
      if (sorted) {
        std::sort(xs.begin(), xs.end());
      }
      std::vector<glm::dvec3> out(xs.size());
      c.evaluate<1>(xs, out);
      for (std::size_t i = 0; i < xs.size(); ++i) {
        REQUIRE(near(out[i], c.derivative<1>(xs[i]), 1e-9));
      }
    }
  }
}

TEMPLATE_TEST_CASE("sample(out, x0, x1) equals position at the evenly spaced parameters",
                   "[extrapolation][sample]", float, double) {
  using T = TestType;
  using V = glm::vec<3, T>;
  std::mt19937 rng(17);
  std::vector<V> const p = crspline::test::random_points<3, T>(rng, 30);
  for (T alpha : {T(0), T(0.5)}) {
    CatmullRomCurve const c(
        p, {.alpha = alpha, .before = Extrapolation::oscillate, .after = Extrapolation::linear});
    T const a = c.t_min();
    T const b = c.t_max();
    struct Range {
      T x0, x1;
      std::size_t n;
    };
    for (Range r : {Range{a, b, 101}, Range{a - T(3), b + T(4), 997}, Range{a + T(1.3), T(2.2), 7},
                    Range{T(1) / T(60), T(1) / T(60) + T(599) / T(60), 600}, Range{b, a, 33},
                    Range{b + 1, b + 2, 5}, Range{a - 2, a - 1, 3}, Range{a, a, 4},
                    Range{a + 1, b * T(0.999), 5000}}) {
      std::vector<V> out(r.n);
      c.sample(std::span<V>(out), r.x0, r.x1);
      T const step = (r.x1 - r.x0) / T(r.n - 1);
      for (std::size_t i = 0; i < r.n; ++i) {
        T const x = i + 1 == r.n ? r.x1 : r.x0 + T(i) * step;
        INFO("x0 " << r.x0 << " x1 " << r.x1 << " i " << i << " x " << x);
        REQUIRE(near(out[i], c.position(x), T(64) * std::numeric_limits<T>::epsilon() * T(30)));
      }
      CHECK(out.front() == c.position(r.x0));
      CHECK(out.back() == c.position(r.x1));
      std::vector<V> velocity(r.n);
      c.template sample<1>(std::span<V>(velocity), r.x0, r.x1);
      std::size_t const mid = r.n / 2;
      T const mid_x = r.x0 + T(mid) * step;
      CHECK(near(velocity[mid], c.template derivative<1>(mid_x),
                 T(1e3) * std::numeric_limits<T>::epsilon() * T(30)));
    }
    // Over the whole domain it is sample(out), value for value.
    std::vector<V> whole(257);
    std::vector<V> range(257);
    c.sample(std::span<V>(whole));
    c.sample(std::span<V>(range), a, b);
    CHECK(whole == range);
    // One value: at x0; none: nothing written.
    std::vector<V> one(1);
    c.sample(std::span<V>(one), a + T(0.5), b);
    CHECK(one[0] == c.position(a + T(0.5)));
    c.sample(std::span<V>(), a, b);
    // Infinite and NaN ends: the first sample is x0, the last x1, the rest one by one.
    std::vector<V> far(5);
    T const inf = std::numeric_limits<T>::infinity();
    c.sample(std::span<V>(far), a, inf);
    CHECK(far.front() == c.position(a));
    CHECK(far.back() == c.position(inf));
    c.sample(std::span<V>(far), std::numeric_limits<T>::quiet_NaN(), b);
    CHECK(crspline::test::is_nan(far.front()));
    CHECK(far.back() == c.position(b));
  }
}
