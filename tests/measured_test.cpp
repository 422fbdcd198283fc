// crspline::Measured at the edges of the scalar range, with bad tolerances
// and refusals; and NaN through every query. References are closed forms
// (straight lines, their lengths and nearest points) and brute force.
#include <crspline/catmull_rom_curve.hpp>
#include <crspline/measured.hpp>

#include <chrono>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include <glm/geometric.hpp>

#include "test_framework.hpp"

using crspline::CatmullRomCurve;
using crspline::Measured;

namespace {

// Evenly spaced collinear points from a to b: the curve is the segment a-b,
// run at constant speed (uniform knots, end tangents of the same speed).
template <typename T>
std::vector<glm::vec<2, T>> line(glm::vec<2, T> a, glm::vec<2, T> b, int n) {
  std::vector<glm::vec<2, T>> p;
  for (int i = 0; i < n; ++i) {
    T const u = T(i) / T(n - 1);
    p.push_back(a + u * (b - a));
  }
  return p;
}

}  // namespace

TEMPLATE_TEST_CASE("Measured lines far beyond the squares' range: lengths and closest points",
                   "[measured]", float, double) {
  using T = TestType;
  using V = glm::vec<2, T>;
  // Squared coordinates overflow T from about sqrt(max) on: 1.8e19 for
  // float, 1.3e154 for double. These lines are far longer.
  T const scale = std::is_same_v<T, float> ? T(2e37) : T(1e306);
  for (T const length : {scale / T(1e20), scale / T(8), scale}) {
    V const a(-length / T(2), T(0));
    V const b(length / T(2), T(0));
    Measured const m{CatmullRomCurve<2, T>(line(a, b, 5))};
    INFO("length " << length);
    T const eps = std::numeric_limits<T>::epsilon();
    CHECK(std::fabs(m.length() - length) <= T(64) * eps * length);
    // The midpoint and points beside the line: the nearest point is the foot.
    for (T const side : {T(0), length / T(1000), -length / T(3)}) {
      V const q(length / T(10), side);
      auto const near = m.closest(q);
      INFO("side " << side << " found " << near.distance);
      CHECK(std::fabs(near.point.x - length / T(10)) <= T(64) * eps * length);
      CHECK(std::fabs(near.distance - std::fabs(side)) <= T(64) * eps * length);
    }
    auto const box = m.bounds();
    CHECK(box.min.x == a.x);
    CHECK(box.max.x == b.x);
  }
}

TEMPLATE_TEST_CASE("Measured tiny curves: lengths, closest points, spacing by length", "[measured]",
                   float, double) {
  using T = TestType;
  using V = glm::vec<2, T>;
  // Squared speeds underflow from about sqrt(min) down: 1e-19 in float,
  // 1.5e-154 in double; these are far smaller (and still normal numbers).
  T const tiny = std::is_same_v<T, float> ? T(1e-30) : T(1e-300);
  V const a(T(0), T(0));
  V const b(T(3) * tiny, T(4) * tiny);
  Measured const m{CatmullRomCurve<2, T>(line(a, b, 4))};
  T const eps = std::numeric_limits<T>::epsilon();
  CHECK(std::fabs(m.length() - T(5) * tiny) <= T(64) * eps * T(5) * tiny);
  CHECK(std::fabs(m.length(m.t_min(), m.t_max() / T(3)) - T(5) * tiny / T(3)) <=
        T(64) * eps * tiny);
  auto const near = m.closest(V(T(-4), T(3)) * tiny);  // nearest to the start, 5 tiny away
  CHECK(near.parameter == m.t_min());
  CHECK(std::fabs(near.distance - T(5) * tiny) <= T(64) * eps * tiny);
  auto const foot = m.closest(V(T(1.5) + T(4), T(2) - T(3)) * tiny);  // beside the middle
  CHECK(std::fabs(foot.distance - T(5) * tiny) <= T(64) * eps * tiny);
  // Spaced to the default length tolerance (relative), not stacked on one point.
  std::vector<V> out(11);
  m.sample_by_length(out);
  T const spacing_tolerance = T(10) * crspline::default_length_tolerance<T> * T(5) * tiny;
  for (std::size_t i = 0; i < out.size(); ++i) {
    V const expected = a + (T(i) / T(10)) * (b - a);
    INFO("point " << i << " " << crspline::test::str(out[i]));
    CHECK(crspline::test::max_abs_diff(out[i], expected) <= spacing_tolerance);
  }
}

TEST_CASE("A length beyond the scalar's range is refused by Measured, not by the curve",
          "[measured]") {
  // Back and forth 40 times over 1e37 in float: the curve and its
  // derivatives are fine, its length (4e38) is not.
  std::vector<glm::vec2> p;
  p.reserve(41);
  for (int i = 0; i <= 40; ++i) {
    p.emplace_back(i % 2 == 0 ? 0.0f : 1e37f, 0.0f);
  }
  CatmullRomCurve<2, float> const curve(p);
  CHECK(std::isfinite(curve.position(1.5f).x));
  using M = Measured<CatmullRomCurve<2, float>>;
  CHECK_THROWS_AS(M(curve), crspline::InvalidCurveError);
  crspline::CurveError error{};
  CHECK_FALSE(M::try_create(curve, &error).has_value());
  CHECK(error.code == crspline::ErrorCode::length_not_representable);
  CHECK(error.message().find("arc length") != std::string::npos);
  // A 2e19 line, whose squared length overflows float, is measured.
  std::vector<glm::vec2> const long_line{{0, 0}, {2e19f, 0}};
  auto const measured = M::try_create(CatmullRomCurve<2, float>(long_line), &error);
  REQUIRE(measured.has_value());
  CHECK(std::fabs(measured->length() - 2e19f) <= 1e-6f * 2e19f);
}

TEST_CASE("length() raises NaN, negative and tiny tolerances to the minimum, quickly",
          "[measured]") {
  std::vector<glm::dvec3> p;
  p.reserve(1000);
  for (int i = 0; i < 1000; ++i) {
    p.emplace_back(std::cos(0.1 * i) * 10, std::sin(0.13 * i) * 10, 0.01 * i);
  }
  Measured const m{CatmullRomCurve<3, double>(p, {.alpha = 0.5})};
  double const x0 = m.t_min() + 0.1;
  double const x1 = m.t_max() - 0.1;
  double const floor = m.length(x0, x1, crspline::minimum_length_tolerance<double>);
  CHECK(m.length(x0, x1, -1.0) == floor);
  CHECK(m.length(x0, x1, std::numeric_limits<double>::quiet_NaN()) == floor);
  CHECK(m.length(x0, x1, 0.0) == floor);
  CHECK(std::fabs(floor - m.length(x0, x1)) <= 1e-9 * floor);
}

TEST_CASE("NaN in gives NaN out, through every query of a curve and of Measured", "[measured]") {
  double const nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<glm::dvec3> const p{{0, 0, 0}, {1, 2, 0}, {3, 1, 1}, {4, 4, 2}};
  Measured const m{CatmullRomCurve<3, double>(p, {.alpha = 0.5})};
  CHECK(std::isnan(m.position(nan).x));
  CHECK(std::isnan(m.derivative<1>(nan).x));
  CHECK(std::isnan(m.derivative<2>(nan).y));
  CHECK(std::isnan(m.derivative<3>(nan).z));
  for (auto const& d : m.derivatives(nan)) {
    CHECK(std::isnan(d.x));
  }
  std::vector<double> const xs{0.5, nan, 1.5};
  std::vector<glm::dvec3> out(3);
  m.evaluate<3>(xs, out);
  CHECK_FALSE(std::isnan(out[0].x));
  CHECK(std::isnan(out[1].x));
  m.evaluate<0>(xs, out);
  CHECK(std::isnan(out[1].y));
  CHECK(std::isnan(m.length(nan, 1.0)));
  CHECK(std::isnan(m.parameter_at_length(nan)));
  CHECK(std::isnan(m.closest(glm::dvec3(nan, 0, 0)).parameter));
  auto const segment = m.segment(1);
  CHECK(std::isnan(segment.derivative<3>(nan).x));
  CHECK(std::isnan(segment.position(nan).x));
}

TEST_CASE("A moved-from Measured answers NaN and can be assigned again", "[measured]") {
  std::vector<glm::dvec2> const p{{0, 0}, {1, 2}, {3, 1}};
  Measured<CatmullRomCurve<2, double>> a{CatmullRomCurve<2, double>(p)};
  double const length = a.length();
  Measured<CatmullRomCurve<2, double>> b(std::move(a));
  CHECK(b.length() == length);
  // NOLINTBEGIN(bugprone-use-after-move): the moved-from state is what is tested
  CHECK(std::isnan(a.length()));
  CHECK(std::isnan(a.closest(glm::dvec2(0, 0)).distance));
  CHECK(std::isnan(a.bounds().min.x));
  CHECK(std::isnan(a.position(0.5).x));
  std::vector<glm::dvec2> out(3);
  a.sample_by_length(out);
  CHECK(std::isnan(out[0].x));
  a = b;
  CHECK(a.length() == length);
  // NOLINTEND(bugprone-use-after-move)
}

TEST_CASE("Loops: arc lengths count laps, parameter_at_length wraps, the seam is t_min",
          "[measured][loop]") {
  // A circle of radius 10 through 8 points: one lap is close to 20 pi.
  std::vector<glm::dvec2> p;
  for (int i = 0; i < 8; ++i) {
    double const a = 2 * 3.141592653589793 * i / 8;
    p.emplace_back(10 * std::cos(a), 10 * std::sin(a));
  }
  crspline::Measured const loop(CatmullRomCurve<2, double>(p, {.alpha = 0.5, .closed = true}));
  double const lap = loop.length();
  double const period = loop.t_max() - loop.t_min();
  CHECK(std::fabs(lap - 20 * 3.141592653589793) < 0.05 * lap);
  double const x0 = loop.t_min() + 0.3 * period;
  double const x1 = loop.t_min() + 0.8 * period;
  double const inside = loop.length(x0, x1);
  for (int k : {1, 2, 5}) {
    INFO("laps " << k);
    CHECK(std::fabs(loop.length(x0, x1 + k * period) - (k * lap + inside)) < 1e-9 * k * lap);
    CHECK(std::fabs(loop.length(x0 - k * period, x1) - (k * lap + inside)) < 1e-9 * k * lap);
    CHECK(std::fabs(loop.length(x1 + k * period, x0) + (k * lap + inside)) < 1e-9 * k * lap);
  }
  // A car 1,000 m along a lap of ~63 m: on its 16th lap, and still moving.
  for (double s : {1000.0, 3.5 * lap, -0.25 * lap, lap}) {
    INFO("s " << s);
    double const x = loop.parameter_at_length(s);
    double const r = s - std::floor(s / lap) * lap;
    CHECK(glm::length(loop.position(x) - loop.position(loop.parameter_at_length(r))) < 1e-7);
    CHECK(std::fabs(loop.length(loop.t_min(), x) - s) < 1e-8 * (1 + std::fabs(s)));
  }
  CHECK(loop.parameter_at_length(2000.0) > loop.parameter_at_length(1000.0));
  CHECK(std::isnan(loop.parameter_at_length(std::numeric_limits<double>::infinity())));
  // The seam point: t_min, not t_max.
  auto const seam = loop.closest(p[0]);
  CHECK(seam.parameter == loop.t_min());
  CHECK(seam.distance < 1e-12);
  // A loop that stays put has no laps to count (found by the fuzzer: recursion).
  crspline::Measured const still{
      CatmullRomCurve<2, double>(std::vector<glm::dvec2>(3, glm::dvec2(1, 2)), {.closed = true})};
  CHECK(still.length() == 0);
  CHECK(still.parameter_at_length(5.0) == still.t_max());
  CHECK(still.parameter_at_length(-5.0) == still.t_min());
  // Open curves keep clamping.
  crspline::Measured const open{CatmullRomCurve<2, double>(p)};
  CHECK(open.parameter_at_length(1000.0) == open.t_max());
  CHECK(std::fabs(open.length(open.t_min(), open.t_max() + 5) - open.length()) <
        1e-12 * open.length());
}
