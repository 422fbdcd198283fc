// Every bad-input rule: the exception type, the structured error, the
// message naming what and where, the same report from try_create, and no
// half-built object left behind.
#include <crspline/catmull_rom_curve.hpp>
#include <crspline/measured.hpp>

#include <limits>
#include <stdexcept>
#include <vector>

#include "test_framework.hpp"

using crspline::CatmullRomCurve;
using crspline::CurveError;
using crspline::CurveOptions;
using crspline::ErrorCode;
using crspline::test::contains;
using crspline::test::thrown_message;
using Curve = CatmullRomCurve<2, double>;
using V = glm::dvec2;

namespace {

double const kNaN = std::numeric_limits<double>::quiet_NaN();
double const kInf = std::numeric_limits<double>::infinity();

// Checks that both construction paths refuse the input with the same error.
void expect_refused(std::vector<V> const& points, CurveOptions<double> options, ErrorCode code,
                    std::size_t index, std::string const& fragment) {
  INFO("expected: " << fragment);
  CHECK_THROWS_AS(Curve(points, options), std::invalid_argument);
  std::string const message = thrown_message([&] { Curve bad(points, options); });
  CHECK(contains(message, fragment));
  CHECK(contains(message, "crspline::CatmullRomCurve"));
  CurveError error{};
  auto const result = Curve::try_create(points, options, &error);
  CHECK_FALSE(result.has_value());
  CHECK(error.code == code);
  CHECK(error.index == index);
  CHECK(error.message() == message);
  try {
    Curve bad(points, options);
  } catch (crspline::InvalidCurveError const& e) {
    CHECK(e.error().code == code);
  }
}

void expect_refused(std::vector<double> const& knots, std::vector<V> const& points,
                    CurveOptions<double> options, ErrorCode code, std::size_t index,
                    std::string const& fragment) {
  INFO("expected: " << fragment);
  CHECK_THROWS_AS(Curve(knots, points, options), std::invalid_argument);
  std::string const message = thrown_message([&] { Curve bad(knots, points, options); });
  CHECK(contains(message, fragment));
  CurveError error{};
  auto const result = Curve::try_create(knots, points, options, &error);
  CHECK_FALSE(result.has_value());
  CHECK(error.code == code);
  CHECK(error.index == index);
  CHECK(error.message() == message);
}

}  // namespace

TEST_CASE("Too few points are refused with the count", "[errors]") {
  expect_refused({}, {}, ErrorCode::too_few_points, 2, "at least 2 points, got 0");
  expect_refused({{1, 1}}, {}, ErrorCode::too_few_points, 2, "at least 2 points, got 1");
  expect_refused({{1, 1}, {2, 2}}, {.closed = true}, ErrorCode::too_few_points, 3,
                 "at least 3 points, got 2");
  expect_refused({0.0}, {{1, 1}}, {}, ErrorCode::too_few_points, 2, "got 1");
}

TEST_CASE("Non-finite points are refused with the point and the component", "[errors]") {
  expect_refused({{0, 0}, {1, 1}, {2, kNaN}}, {}, ErrorCode::point_not_finite, 2,
                 "point 2 has a non-finite coordinate (y = nan)");
  expect_refused({{kInf, 0}, {1, 1}}, {.alpha = 0.5}, ErrorCode::point_not_finite, 0,
                 "point 0 has a non-finite coordinate (x = inf)");
  expect_refused({0.0, 1.0, 2.0}, {{0, 0}, {-kInf, 1}, {2, 2}}, {}, ErrorCode::point_not_finite, 1,
                 "point 1");
}

TEST_CASE("Bad options are refused with their value", "[errors]") {
  std::vector<V> const p{{0, 0}, {1, 1}, {2, 0}};
  expect_refused(p, {.kappa = kNaN}, ErrorCode::kappa_not_finite, 0, "kappa is not finite");
  expect_refused(p, {.kappa = kInf}, ErrorCode::kappa_not_finite, 0, "kappa is not finite (inf)");
  expect_refused(p, {.alpha = -0.1}, ErrorCode::alpha_out_of_range, 0,
                 "alpha = -0.1 is outside [0, 1]");
  expect_refused(p, {.alpha = 1.5}, ErrorCode::alpha_out_of_range, 0, "alpha = 1.5");
  expect_refused(p, {.alpha = kNaN}, ErrorCode::alpha_out_of_range, 0, "alpha = nan");
  expect_refused({0.0, 1.0, 2.0}, p, {.alpha = 0.5}, ErrorCode::alpha_with_knots, 0,
                 "alpha = 0.5 conflicts with explicit knots");
}

TEST_CASE("Knot count, finiteness and order are checked with the index", "[errors]") {
  std::vector<V> const p{{0, 0}, {1, 1}, {2, 0}};
  expect_refused({0.0, 1.0}, p, {}, ErrorCode::knot_count_mismatch, 3,
                 "expected 3 knots (one per point, one more to close a loop), got 2");
  expect_refused({0.0, 1.0, 2.0}, p, {.closed = true}, ErrorCode::knot_count_mismatch, 4,
                 "expected 4 knots");
  expect_refused({0.0, 1.0, 1.0}, p, {}, ErrorCode::knots_not_increasing, 2,
                 "knot 2 (1) is not greater than knot 1 (1)");
  expect_refused({0.0, -1.0, 2.0}, p, {}, ErrorCode::knots_not_increasing, 1,
                 "knot 1 (-1) is not greater than knot 0 (0)");
  expect_refused({0.0, kNaN, 2.0}, p, {}, ErrorCode::knot_not_finite, 1, "knot 1 is not finite");
  expect_refused({0.0, 1.0, kInf}, p, {}, ErrorCode::knot_not_finite, 2, "knot 2 is not finite");
  expect_refused({-1e308, 1e308, 1.5e308}, p, {}, ErrorCode::not_representable, 0,
                 "segment 0 overflows");
}

TEST_CASE("Coincident consecutive points are refused when alpha > 0", "[errors]") {
  std::vector<V> const hold{{0, 0}, {1, 1}, {1, 1}, {2, 0}};
  expect_refused(hold, {.alpha = 0.5}, ErrorCode::zero_knot_interval, 1,
                 "points 1 and 2 are 0 apart");
  expect_refused(hold, {.alpha = 1}, ErrorCode::zero_knot_interval, 1, "points 1 and 2");
  // The closing interval of a loop counts too.
  expect_refused({{0, 0}, {1, 0}, {1, 1}, {0, 0}}, {.alpha = 0.5, .closed = true},
                 ErrorCode::zero_knot_interval, 3, "points 3 and 0");
  // A step that vanishes against the knot's magnitude is as bad as a zero one.
  expect_refused({{0, 0}, {1e20, 0}, {1e20, 1e-20}}, {.alpha = 1}, ErrorCode::zero_knot_interval, 1,
                 "points 1 and 2");
  // Uniform curves take the same points: a hold.
  CHECK_NOTHROW(Curve(hold));
}

TEST_CASE("Overflowing coordinates are refused instead of producing infinities", "[errors]") {
  double const big = std::numeric_limits<double>::max();
  expect_refused({{-big, 0}, {big, 0}}, {}, ErrorCode::not_representable, 0, "overflows");
}

TEST_CASE("A refused construction leaves the target untouched", "[errors]") {
  std::vector<V> const good{{0, 0}, {1, 2}, {3, 1}};
  Curve curve(good);
  auto const before = curve.position(1.5);
  std::vector<V> const bad{{0, 0}, {kNaN, 2}};
  CHECK_THROWS_AS(curve = Curve(bad), crspline::InvalidCurveError);
  CHECK(curve.position(1.5) == before);
  CHECK(curve.segment_count() == 2);
  CHECK(curve.points()[1] == good[1]);
}

TEST_CASE("try_create builds the same curve as the constructor", "[errors]") {
  std::vector<V> const p{{0, 0}, {1, 2}, {3, 1}, {4, 4}};
  auto const made = Curve::try_create(p, {.alpha = 0.5});
  REQUIRE(made.has_value());
  Curve const direct(p, {.alpha = 0.5});
  for (double x = 0; x <= direct.t_max(); x += 0.1) {
    CHECK(made->position(x) == direct.position(x));
  }
  std::vector<double> const k{0, 1, 3, 4};
  auto const keyed = Curve::try_create(k, p);
  REQUIRE(keyed.has_value());
  CHECK(keyed->t_max() == 4.0);
  CHECK_FALSE(Curve::try_create(std::vector<V>{{0, 0}}).has_value());  // null error pointer
}

TEST_CASE("Knots whose span overflows are refused; far queries on a far loop stay finite",
          "[errors]") {
  // Found by the fuzzer: each knot finite, their span not (float).
  std::vector<float> const wide{-3.0e38f, -1.0e38f, 1.0e38f, 3.0e38f};
  std::vector<glm::vec2> const p{{0, 0}, {1, 1}, {2, 0}, {3, 1}};
  using FloatCurve = CatmullRomCurve<2, float>;
  crspline::CurveError error{};
  CHECK_FALSE(FloatCurve::try_create(wide, p, {}, &error).has_value());
  CHECK(error.code == ErrorCode::not_representable);
  // A loop whose knots sit near -3e38: x - t_min overflows for x near +3e38.
  std::vector<float> const far{-3.0e38f, -2.9e38f, -2.8e38f, -2.7e38f};
  FloatCurve const loop(far, std::vector<glm::vec2>{{0, 0}, {1, 1}, {2, 0}}, {.closed = true});
  auto const box = crspline::Measured(loop).bounds();
  for (float x : {3.0e38f, 2.5e38f, 1.0e38f, -3.4e38f}) {
    glm::vec2 const v = loop.position(x);
    INFO("x " << x << " gives " << crspline::test::str(v));
    CHECK(std::isfinite(v.x));
    CHECK(std::isfinite(v.y));
    CHECK(v.x >= box.min.x);
    CHECK(v.x <= box.max.x);
  }
}

TEST_CASE("Uniform float knots past 2^24 are refused as knots losing precision", "[errors]") {
  // 0, 1, 2, ... are exact in float up to 2^24; knot 2^24 + 1 would round
  // to 2^24. The message says so instead of blaming alpha > 0.
  std::size_t const n = (std::size_t(1) << 24) + 2;
  std::vector<glm::vec1> const p(n, glm::vec1(0.0f));
  crspline::CurveError error{};
  auto const curve = CatmullRomCurve<1, float>::try_create(p, {}, &error);
  CHECK_FALSE(curve.has_value());
  CHECK(error.code == ErrorCode::knot_precision_lost);
  CHECK(error.index == (std::size_t(1) << 24) + 1);
  CHECK(error.message().find("2^24") != std::string::npos);
  CHECK(error.message().find("alpha") == std::string::npos);
}
