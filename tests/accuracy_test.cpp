// Stated numerical accuracy (docs/accuracy.md), tested: float results against
// the same curve in double, and double results against exact
// transformations. Bounds are multiples of the scalar's epsilon times the
// data's own scale, as the documentation states them.
#include <algorithm>
#include <crspline/catmull_rom_curve.hpp>
#include <crspline/measured.hpp>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "test_framework.hpp"

using crspline::CatmullRomCurve;
using crspline::CurveOptions;
using crspline::test::max_abs;
using crspline::test::max_abs_diff;

namespace {

constexpr auto eps_f = static_cast<double>(std::numeric_limits<float>::epsilon());
constexpr double eps_d = std::numeric_limits<double>::epsilon();

// The size against which an Order-th derivative's error is measured: the
// largest control of its segment over h^Order.
template <int Order, typename T>
double derivative_scale(CatmullRomCurve<3, T> const& c, std::size_t j) {
  auto const s = c.segment(j);
  double size = std::max({max_abs(glm::dvec3(s.p0)), max_abs(glm::dvec3(s.m0)),
                          max_abs(glm::dvec3(s.p1)), max_abs(glm::dvec3(s.m1))});
  double const h = double(c.knots()[j + 1]) - double(c.knots()[j]);
  for (int k = 0; k < Order; ++k) {
    size /= h;
  }
  return size;
}

// Worst error of float evaluation against double evaluation of the same
// (float-representable) input, in units of eps_f times the scale.
template <int Order>
double worst_float_error(std::vector<glm::vec3> const& p, std::vector<float> const& knots,
                         bool centripetal) {
  std::vector<glm::dvec3> const pd(p.begin(), p.end());
  std::vector<double> const kd(knots.begin(), knots.end());
  CurveOptions<float> const of{.alpha = centripetal ? 0.5f : 0.0f};
  CurveOptions<double> const od{.alpha = centripetal ? 0.5 : 0.0};
  auto const f =
      knots.empty() ? CatmullRomCurve<3, float>(p, of) : CatmullRomCurve<3, float>(knots, p);
  auto const d =
      knots.empty() ? CatmullRomCurve<3, double>(pd, od) : CatmullRomCurve<3, double>(kd, pd);
  double worst = 0;
  for (std::size_t j = 0; j < f.segment_count(); ++j) {
    // Not at the knots: there second and third derivatives jump, and float
    // and double knots of a centripetal curve differ by rounding.
    for (float u : {0.1f, 0.33f, 0.5f, 0.77f, 0.9f}) {
      float const x = f.knots()[j] + u * (f.knots()[j + 1] - f.knots()[j]);
      glm::dvec3 const got(f.template derivative<Order>(x));
      glm::dvec3 const want = d.template derivative<Order>(double(x));
      worst = std::max(worst, max_abs_diff(got, want) / (eps_f * derivative_scale<Order>(f, j)));
    }
  }
  return worst;
}

std::vector<glm::vec3> far_points(std::mt19937& rng, float offset, std::size_t n) {
  auto p = crspline::test::random_points<3, float>(rng, n, 10.0f);
  for (auto& q : p) {
    q += glm::vec3(offset, -offset, offset / 2);
  }
  return p;
}

}  // namespace

TEST_CASE("Float positions and derivatives are within a few eps of the data's scale",
          "[accuracy]") {
  std::mt19937 rng(61);
  for (float offset : {0.0f, 1e3f, 1e6f}) {
    auto const p = far_points(rng, offset, 12);
    auto const keys = crspline::test::random_knots<float>(rng, 12, 0.0f, 0.01f, 2.0f);
    for (bool centripetal : {false, true}) {
      INFO("offset " << offset << " centripetal " << centripetal);
      CHECK(worst_float_error<0>(p, {}, centripetal) <= 8);
      CHECK(worst_float_error<1>(p, {}, centripetal) <= 32);
      CHECK(worst_float_error<2>(p, {}, centripetal) <= 64);
      CHECK(worst_float_error<3>(p, {}, centripetal) <= 128);
    }
    INFO("offset " << offset << " key frames");
    CHECK(worst_float_error<0>(p, keys, false) <= 8);
    CHECK(worst_float_error<1>(p, keys, false) <= 32);
    CHECK(worst_float_error<2>(p, keys, false) <= 64);
  }
}

TEST_CASE("Double curves far from the origin are translates of curves at the origin",
          "[accuracy]") {
  std::mt19937 rng(62);
  auto p = crspline::test::random_points<3, double>(rng, 10, 10.0);
  for (auto& q : p) {
    q = glm::round(q * 4096.0) / 4096.0;  // multiples of 2^-12 ...
  }
  glm::dvec3 const offset(1e12, -1e12, 5e11);
  std::vector<glm::dvec3> moved(p);
  for (auto& q : moved) {
    q += offset;  // ... so that this translation is exact (ulp of 1e12: 2^-13)
  }
  CatmullRomCurve<3, double> const here(p, {.alpha = 0.5});
  CatmullRomCurve<3, double> const there(moved, {.alpha = 0.5});
  for (double x = 0; x <= here.t_max(); x += here.t_max() / 101) {
    INFO("x " << x);
    // Positions: to the ulp of 1e12 (1.2e-4); derivatives: as at the origin.
    CHECK(max_abs_diff(there.position(x) - offset, here.position(x)) <= 8 * eps_d * 1e12);
    CHECK(max_abs_diff(there.derivative(x), here.derivative(x)) <= 1e-9);
    CHECK(max_abs_diff(there.derivative<2>(x), here.derivative<2>(x)) <= 1e-8);
  }
}

TEST_CASE("Key-frame times far from zero (an hour in) lose nothing in double", "[accuracy]") {
  std::mt19937 rng(63);
  auto const p = crspline::test::random_points<3, double>(rng, 8);
  auto const keys = crspline::test::random_knots<double>(rng, 8, 0.0, 0.02, 0.5);
  std::vector<double> late(keys);
  double const start = 3600.0 * 28;  // 1e5 s
  for (double& k : late) {
    k += start;
  }
  CatmullRomCurve<3, double> const early(keys, p);
  CatmullRomCurve<3, double> const later(late, p);
  for (std::size_t i = 0; i <= 200; ++i) {
    double const x =
        std::min(keys.front() + (keys.back() - keys.front()) * double(i) / 200, keys.back());
    // x + start rounds to the ulp of 1e5 (1.5e-11 s): positions move by at
    // most that times the velocity.
    double const speed = glm::length(early.derivative(x));
    double const late_x = std::min(x + start, late.back());  // in the domain, after rounding
    CHECK(max_abs_diff(later.position(late_x), early.position(x)) <=
          (speed + 1) * 64 * eps_d * start);
    CHECK(max_abs_diff(later.derivative(late_x), early.derivative(x)) <= 1e-6 * (speed + 1));
  }
}

TEST_CASE("Tiny intervals beside huge ones (ratio 1e-9) stay exact and smooth", "[accuracy]") {
  std::vector<double> const knots{0.0, 1.0, 1.0 + 1e-9, 2.0 + 1e-9, 3.0};
  std::vector<glm::dvec3> const p{{0, 0, 0}, {1, 1, 0}, {1 + 1e-9, 1, 0}, {2, 0, 1}, {3, 1, 1}};
  CatmullRomCurve<3, double> const curve(knots, p);
  for (std::size_t j = 0; j < p.size(); ++j) {
    CHECK(curve.position(knots[j]) == p[j]);
  }
  for (std::size_t j = 1; j + 1 < knots.size(); ++j) {
    // C1 across each knot, relative to the derivative's size.
    auto const left = curve.segment(j - 1).derivative(1.0) / (knots[j] - knots[j - 1]);
    auto const right = curve.segment(j).derivative(0.0) / (knots[j + 1] - knots[j]);
    CHECK(max_abs_diff(left, right) <= 1e-12 * (1 + max_abs(right)));
  }
  for (double x = 0; x <= 3; x += 1.0 / 64) {
    CHECK(std::isfinite(curve.derivative<3>(x).x));
  }
  // Float: 1e-9 next to 1 is below float's resolution there, so the knots
  // collide and construction refuses them; near zero the ratio is fine.
  std::vector<float> const collide{0.0f, 1.0f, 1.0f + 1e-9f, 2.0f};
  std::vector<glm::vec3> const pf{{0, 0, 0}, {1, 1, 0}, {1, 1, 0}, {2, 0, 1}};
  using FloatCurve = CatmullRomCurve<3, float>;
  CHECK_THROWS_AS(FloatCurve(collide, pf), crspline::InvalidCurveError);
  std::vector<float> const fine{0.0f, 1e-9f, 1.0f, 2.0f};
  CatmullRomCurve<3, float> const small(fine, pf);
  for (float x = 0; x <= 2; x += 1.0f / 64) {
    CHECK(std::isfinite(small.derivative<3>(x).x));
    CHECK(std::isfinite(small.position(x).y));
  }
}

TEST_CASE("Nearly coincident points are fine under centripetal knots (relative thresholds)",
          "[accuracy]") {
  for (double gap : {1e-3, 1e-8, 1e-12, 1e-24}) {
    std::vector<glm::dvec3> const p{{0, 0, 0}, {1, 0, 0}, {1 + gap, gap, 0}, {2, 1, 0}};
    INFO("gap " << gap);
    CatmullRomCurve<3, double> const curve(p, {.alpha = 0.5});
    for (std::size_t j = 0; j < p.size(); ++j) {
      CHECK(curve.position(curve.knots()[j]) == p[j]);
    }
    for (double u = 0; u <= 1; u += 1.0 / 32) {
      double const x = curve.t_max() * u;
      CHECK(std::isfinite(curve.position(x).x));
      CHECK(std::isfinite(curve.derivative(x).x));
      CHECK(std::isfinite(curve.derivative<3>(x).x));
    }
    CHECK(std::isfinite(crspline::Measured(curve).length()));
  }
  // Only a knot step that vanishes against the knot itself is refused: here
  // sqrt(1e-100) = 1e-50 added to a knot near 1.
  std::vector<glm::dvec3> const lost{{0, 0, 0}, {1, 0, 0}, {1, 1e-100, 0}, {2, 1, 0}};
  using Curve = CatmullRomCurve<3, double>;
  CHECK_THROWS_AS(Curve(lost, {.alpha = 0.5}), crspline::InvalidCurveError);
  std::vector<glm::vec3> const pf{{0, 0, 0}, {1, 0, 0}, {1 + 1e-6f, 0, 0}, {2, 1, 0}};
  CatmullRomCurve<3, float> const curve(pf, {.alpha = 0.5f});
  CHECK(curve.position(curve.knots()[2]) == pf[2]);
  CHECK(std::isfinite(curve.derivative<3>(curve.knots()[1]).x));
}
