// Built with -fno-exceptions -fno-rtti: the non-throwing construction path
// reports the same errors, and a valid curve evaluates. No test framework, so
// nothing here needs exceptions; returns non-zero on any failure.
#include <crspline/crspline.hpp>

#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

static_assert(CRSPLINE_HAS_EXCEPTIONS == 0, "this test must be compiled with -fno-exceptions");

namespace {

int failures = 0;
int passes = 0;

void check(bool ok, char const* what) {
  if (!ok) {
    std::printf("FAILED: %s\n", what);
    ++failures;
  } else {
    ++passes;
  }
}

}  // namespace

int main() {
  using Curve = crspline::CatmullRomCurve<3, float>;
  std::vector<glm::vec3> const good{{0, 0, 0}, {1, 2, 0}, {3, 1, 1}, {4, 4, 2}};
  crspline::CurveError error{};
  auto const curve = Curve::try_create(good, {.alpha = 0.5f}, &error);
  check(curve.has_value(), "valid points build a curve");
  if (curve) {
    check(curve->position(curve->knots()[2]) == good[2], "the curve passes through point 2");
    check(curve->segment_count() == 3, "three segments");
  }

  std::vector<glm::vec3> const bad{{0, 0, 0}, {1, std::numeric_limits<float>::quiet_NaN(), 0}};
  auto const refused = Curve::try_create(bad, {}, &error);
  check(!refused.has_value(), "NaN point refused");
  check(error.code == crspline::ErrorCode::point_not_finite, "error code point_not_finite");
  check(error.index == 1, "error names point 1");
  check(error.message().find("point 1 has a non-finite coordinate (y = nan)") != std::string::npos,
        "message names the point and component");

  std::vector<float> const knots{0.0f, 1.0f, 1.0f, 2.0f};
  auto const keyed = Curve::try_create(knots, good, {}, &error);
  check(!keyed.has_value(), "repeated knot refused");
  check(error.code == crspline::ErrorCode::knots_not_increasing && error.index == 2,
        "error names knot 2");

  // The tangent rules and HermiteCurve serve these builds too.
  std::vector<float> const times{0.0f, 0.5f, 1.5f, 2.0f};
  auto const monotone = crspline::try_pchip(times, good, &error);
  check(monotone.has_value(), "PCHIP through valid keys");
  auto const spline = crspline::try_cubic_spline(knots, good, crspline::SplineEnd::natural, &error);
  check(!spline.has_value() && error.code == crspline::ErrorCode::knots_not_increasing,
        "cubic_spline refuses a repeated knot");
  check(error.message().rfind("crspline::cubic_spline: knot 2", 0) == 0,
        "the message names the rule");
  std::vector<glm::vec3> const three(3, glm::vec3(1));
  auto const hermite = crspline::HermiteCurve<3, float>::try_create(times, good, three, &error);
  check(!hermite.has_value() && error.code == crspline::ErrorCode::tangent_count_mismatch,
        "HermiteCurve refuses three tangents for four points");

  std::printf("no-exceptions checks: %d passed, %d failed\n", passes, failures);
  return failures == 0 ? 0 : 1;
}
