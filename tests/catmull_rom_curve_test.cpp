// CatmullRomCurve evaluation against independent formulations: GLM's
// catmullRom, the cardinal matrix form, Barry-Goldman's pyramid, the issue's
// rules restated naively, finite differences and affine re-timing.
#include <crspline/catmull_rom_curve.hpp>
#include <crspline/cubic_spline.hpp>
#include <crspline/kochanek_bartels.hpp>

#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

// GLM 1.x refuses its gtx/ headers without this (0.9.9 only warns).
#define GLM_ENABLE_EXPERIMENTAL
#include <glm/gtx/spline.hpp>

#include "reference.hpp"
#include "test_framework.hpp"

using crspline::CatmullRomCurve;
using crspline::CurveOptions;
using crspline::test::Config;
using crspline::test::max_abs;
using crspline::test::near;
using crspline::test::str;

namespace {

// Tolerance for values of size `scale`, a few hundred ulps.
template <typename T>
T tolerance(T scale) {
  return T(256) * std::numeric_limits<T>::epsilon() * std::max(scale, T(1));
}

template <typename V>
auto data_scale(std::vector<V> const& points) {
  typename V::value_type s(0);
  for (auto const& p : points) {
    s = std::max(s, max_abs(p));
  }
  return s;
}

}  // namespace

TEMPLATE_TEST_CASE("Uniform curves agree with glm::catmullRom on interior segments", "[curve]",
                   (Config<2, float>), (Config<3, float>), (Config<4, float>), (Config<2, double>),
                   (Config<3, double>), (Config<4, double>)) {
  using T = typename TestType::T;
  constexpr auto L = TestType::L;
  std::mt19937 rng(11);
  auto const p = crspline::test::random_points<L, T>(rng, 12);
  CatmullRomCurve<L, T> const curve(p);
  REQUIRE(curve.segment_count() == p.size() - 1);
  for (std::size_t j = 1; j + 2 < p.size(); ++j) {
    for (T u : {T(0), T(0.1), T(0.25), T(0.5), T(0.9), T(0.999)}) {
      T const x = T(j) + u;
      auto const expected = glm::catmullRom(p[j - 1], p[j], p[j + 1], p[j + 2], u);
      INFO("segment " << j << " u = " << u << " got " << str(curve.position(x)) << " want "
                      << str(expected));
      CHECK(near(curve.position(x), expected, tolerance(data_scale(p))));
    }
  }
}

TEMPLATE_TEST_CASE("The open-end rule is the interior rule with the end point doubled", "[curve]",
                   (Config<2, float>), (Config<3, double>)) {
  // kappa (p1 - p0) at the first point is the central difference
  // kappa (p1 - p(-1)) with a phantom p(-1) = p0: so the end segments are
  // glm::catmullRom with the end point repeated, which shares no code with
  // crspline's tangent rule.
  using T = typename TestType::T;
  constexpr auto L = TestType::L;
  std::mt19937 rng(13);
  auto const p = crspline::test::random_points<L, T>(rng, 6);
  CatmullRomCurve<L, T> const curve(p);
  std::size_t const n = p.size();
  for (T u : {T(0), T(0.2), T(0.5), T(0.8), T(1)}) {
    INFO("u = " << u);
    CHECK(near(curve.position(u), glm::catmullRom(p[0], p[0], p[1], p[2], u),
               tolerance(data_scale(p))));
    CHECK(near(curve.position(T(n - 2) + u),
               glm::catmullRom(p[n - 3], p[n - 2], p[n - 1], p[n - 1], u),
               tolerance(data_scale(p))));
  }
}

TEST_CASE("Uniform cardinal curves match the four-point matrix form for any kappa", "[curve]") {
  std::mt19937 rng(12);
  auto const p = crspline::test::random_points<3, double>(rng, 9);
  for (double kappa : {0.0, 0.25, 0.5, 0.8, 1.0, -0.3}) {
    CatmullRomCurve<3, double> const curve(p, CurveOptions<double>{.kappa = kappa});
    for (std::size_t j = 1; j + 2 < p.size(); ++j) {
      for (double u = 0; u < 1; u += 0.125) {
        INFO("kappa " << kappa << " segment " << j << " u " << u);
        auto const expected =
            crspline::test::cardinal_matrix(p[j - 1], p[j], p[j + 1], p[j + 2], kappa, u);
        CHECK(near(curve.position(double(j) + u), expected, 1e-12));
      }
    }
  }
}

TEST_CASE("Uniform end segments follow the seed's end rule kappa (p1 - p0)", "[curve]") {
  std::vector<glm::dvec2> const p{{0, 0}, {2, 1}, {3, 4}, {6, 4}};
  for (double kappa : {0.5, 0.3}) {
    CatmullRomCurve<2, double> const curve(p, {.kappa = kappa});
    CHECK(near(curve.tangents()[0], kappa * (p[1] - p[0]), 1e-15));
    CHECK(near(curve.tangents()[3], kappa * (p[3] - p[2]), 1e-15));
    CHECK(near(curve.tangents()[1], kappa * (p[2] - p[0]), 1e-15));
    CHECK(near(curve.derivative(0.0), kappa * (p[1] - p[0]), 1e-15));
    CHECK(near(curve.derivative(3.0), kappa * (p[3] - p[2]), 1e-15));
    // The first segment is the seed's Hermite cubic with those tangents.
    for (double u = 0; u <= 1; u += 0.25) {
      auto const expected = crspline::test::seed_hermite<0>(p[0], kappa * (p[1] - p[0]), p[1],
                                                            kappa * (p[2] - p[0]), u);
      CHECK(near(curve.position(u), expected, 1e-14));
    }
  }
}

TEST_CASE("A two-point curve is the straight segment between them", "[curve]") {
  glm::dvec3 const a(1, -1, 2);
  glm::dvec3 const b(3, 5, -1);
  CatmullRomCurve<3, double> const curve{a, b};
  REQUIRE(curve.segment_count() == 1);
  for (double x = 0; x <= 1; x += 0.125) {
    glm::dvec3 const p = curve.position(x);
    // Collinear with a and b and between them.
    glm::dvec3 const along = p - a;
    double const s = glm::dot(along, b - a) / glm::dot(b - a, b - a);
    CHECK(near(p, a + s * (b - a), 1e-14));
    CHECK(s >= -1e-15);
    CHECK(s <= 1 + 1e-15);
  }
}

TEMPLATE_TEST_CASE("Centripetal and chordal curves match Barry-Goldman's pyramid", "[curve]",
                   (Config<2, double>), (Config<3, double>), (Config<3, float>),
                   (Config<4, double>)) {
  using T = typename TestType::T;
  constexpr auto L = TestType::L;
  std::mt19937 rng(13);
  auto const p = crspline::test::random_points<L, T>(rng, 10);
  for (T alpha : {T(0.5), T(1), T(0.25), T(0)}) {
    CatmullRomCurve<L, T> const curve(p, {.alpha = alpha});
    auto const k = curve.knots();
    REQUIRE(k.size() == p.size());
    // Knots: t0 = 0, t(j+1) = t(j) + |p(j+1) - p(j)|^alpha.
    CHECK(k[0] == T(0));
    for (std::size_t j = 0; j + 1 < p.size(); ++j) {
      double const step =
          std::pow(glm::length(glm::vec<L, double>(p[j + 1] - p[j])), double(alpha));
      CHECK(std::fabs(double(k[j + 1] - k[j]) - step) <= 1e-5 * step);
    }
    for (std::size_t j = 1; j + 2 < p.size(); ++j) {
      for (T u : {T(0), T(0.2), T(0.5), T(0.75), T(0.95)}) {
        T const x = k[j] + u * (k[j + 1] - k[j]);
        auto const expected = crspline::test::barry_goldman(p[j - 1], p[j], p[j + 1], p[j + 2],
                                                            k[j - 1], k[j], k[j + 1], k[j + 2], x);
        INFO("alpha " << alpha << " segment " << j << " u " << u << " got "
                      << str(curve.position(x)) << " want " << str(expected));
        CHECK(near(curve.position(x), expected, T(16) * tolerance(data_scale(p))));
      }
    }
  }
}

TEMPLATE_TEST_CASE("Every parametrization agrees with the restated rules on every segment",
                   "[curve]", (Config<1, double>), (Config<2, double>), (Config<3, double>),
                   (Config<4, double>), (Config<3, float>)) {
  using T = typename TestType::T;
  constexpr auto L = TestType::L;
  using V = typename TestType::vec;
  std::mt19937 rng(14);
  for (int trial = 0; trial < 20; ++trial) {
    std::size_t const n = 2 + static_cast<std::size_t>(trial % 7);
    bool const closed = trial % 3 == 0 && n >= 3;
    auto const p = crspline::test::random_points<L, T>(rng, n);
    T const kappa = std::uniform_real_distribution<T>(T(0), T(1))(rng);
    T const alpha = T(trial % 4) / T(3);
    auto const explicit_knots =
        crspline::test::random_knots<T>(rng, closed ? n + 1 : n, T(-5), T(0.1), T(4));
    CatmullRomCurve<L, T> const automatic(p, {.kappa = kappa, .alpha = alpha, .closed = closed});
    CatmullRomCurve<L, T> const keyed(explicit_knots, p, {.kappa = kappa, .closed = closed});
    std::vector<T> const auto_knots(automatic.knots().begin(), automatic.knots().end());
    T const tol = T(64) * tolerance(data_scale(p));
    for (int i = 0; i <= 64; ++i) {
      // Rounding must not carry the last sample past t_max: on a loop that
      // wraps to the first segment, where second derivatives differ.
      auto const at = [i](std::vector<T> const& k) {
        return i == 64 ? k.back() : k.front() + (k.back() - k.front()) * T(i) / T(64);
      };
      T const sa = at(auto_knots);
      T const sk = at(explicit_knots);
      INFO("trial " << trial << " n " << n << " closed " << closed << " alpha " << alpha
                    << " kappa " << kappa << " i " << i);
      using crspline::test::spec_curve;
      bool const parabola = alpha != T(0);
      CHECK(near(automatic.position(sa),
                 spec_curve<0, V>(auto_knots, p, kappa, closed, parabola, sa), tol));
      CHECK(near(automatic.derivative(sa),
                 spec_curve<1, V>(auto_knots, p, kappa, closed, parabola, sa), T(4) * tol));
      CHECK(near(keyed.position(sk), spec_curve<0, V>(explicit_knots, p, kappa, closed, false, sk),
                 tol));
      CHECK(near(keyed.template derivative<1>(sk),
                 spec_curve<1, V>(explicit_knots, p, kappa, closed, false, sk), T(4) * tol));
      CHECK(near(keyed.template derivative<2>(sk),
                 spec_curve<2, V>(explicit_knots, p, kappa, closed, false, sk), T(64) * tol));
      CHECK(near(keyed.template derivative<3>(sk),
                 spec_curve<3, V>(explicit_knots, p, kappa, closed, false, sk), T(512) * tol));
    }
  }
}

TEMPLATE_TEST_CASE("Curves pass exactly through every point at its knot", "[curve]",
                   (Config<1, float>), (Config<2, float>), (Config<3, float>), (Config<4, float>),
                   (Config<1, double>), (Config<2, double>), (Config<3, double>),
                   (Config<4, double>)) {
  using T = typename TestType::T;
  constexpr auto L = TestType::L;
  std::mt19937 rng(15);
  auto const p = crspline::test::random_points<L, T>(rng, 9, T(1e4));
  for (bool closed : {false, true}) {
    for (T alpha : {T(0), T(0.5), T(1)}) {
      CatmullRomCurve<L, T> const curve(p, {.alpha = alpha, .closed = closed});
      for (std::size_t j = 0; j < p.size(); ++j) {
        INFO("closed " << closed << " alpha " << alpha << " point " << j);
        CHECK(curve.position(curve.knots()[j]) == p[j]);
      }
      if (closed) {
        CHECK(curve.position(curve.t_max()) == p[0]);
      }
    }
    auto const k = crspline::test::random_knots<T>(rng, closed ? p.size() + 1 : p.size(), T(3));
    CatmullRomCurve<L, T> const keyed(k, p, {.closed = closed});
    for (std::size_t j = 0; j < p.size(); ++j) {
      CHECK(keyed.position(k[j]) == p[j]);
    }
  }
}

TEMPLATE_TEST_CASE("Derivatives of every order agree with finite differences of positions",
                   "[curve]", (Config<1, double>), (Config<2, double>), (Config<3, double>),
                   (Config<4, double>)) {
  constexpr auto L = TestType::L;
  std::mt19937 rng(16);
  auto const p = crspline::test::random_points<L, double>(rng, 8);
  auto const keys = crspline::test::random_knots<double>(rng, 8, 2.0, 0.3, 5.0);
  std::vector<CatmullRomCurve<L, double>> curves;
  curves.emplace_back(p);
  curves.emplace_back(p, CurveOptions<double>{.alpha = 0.5});
  curves.emplace_back(p, CurveOptions<double>{.kappa = 0.7, .alpha = 1.0, .closed = true});
  curves.emplace_back(keys, p);
  for (std::size_t c = 0; c < curves.size(); ++c) {
    auto const& curve = curves[c];
    auto const f = [&](double x) { return curve.position(x); };
    auto const k = curve.knots();
    for (std::size_t j = 0; j + 1 < k.size(); ++j) {
      double const h = k[j + 1] - k[j];
      for (double u : {0.3, 0.5, 0.7}) {
        double const x = k[j] + u * h;
        INFO("curve " << c << " segment " << j << " u " << u);
        using crspline::test::finite_difference;
        double const scale = max_abs(curve.position(x)) + 1;
        CHECK(near(curve.template derivative<1>(x), finite_difference<1>(f, x, 1e-3 * h),
                   1e-8 * scale / h));
        CHECK(near(curve.template derivative<2>(x), finite_difference<2>(f, x, 1e-2 * h),
                   1e-7 * scale / (h * h)));
        CHECK(near(curve.template derivative<3>(x), finite_difference<3>(f, x, 5e-2 * h),
                   1e-7 * scale / (h * h * h)));
      }
    }
  }
}

TEMPLATE_TEST_CASE("Curves are C1 at interior knots: values and first derivatives meet", "[curve]",
                   (Config<2, float>), (Config<3, double>), (Config<4, double>)) {
  using T = typename TestType::T;
  constexpr auto L = TestType::L;
  std::mt19937 rng(17);
  auto const p = crspline::test::random_points<L, T>(rng, 10);
  auto const keys = crspline::test::random_knots<T>(rng, 10, T(0), T(0.01), T(10));
  std::vector<CatmullRomCurve<L, T>> curves;
  curves.emplace_back(p);
  curves.emplace_back(p, CurveOptions<T>{.alpha = T(0.5)});
  curves.emplace_back(p, CurveOptions<T>{.alpha = T(1)});
  curves.emplace_back(keys, p);
  for (auto const& curve : curves) {
    auto const k = curve.knots();
    T const tol = T(64) * tolerance(data_scale(p));
    for (std::size_t j = 1; j + 1 < k.size(); ++j) {
      auto const left = curve.segment(j - 1);
      auto const right = curve.segment(j);
      T const h_left = k[j] - k[j - 1];
      T const h_right = k[j + 1] - k[j];
      INFO("knot " << j);
      CHECK(left.position(T(1)) == right.position(T(0)));
      auto const d_left = left.derivative(T(1)) / h_left;
      auto const d_right = right.derivative(T(0)) / h_right;
      CHECK(near(d_left, d_right, tol / std::min(h_left, h_right)));
      CHECK(near(curve.derivative(k[j]), curve.tangents()[j], tol / h_right));
    }
  }
}

TEST_CASE("Key frames on evenly spaced times are the unit curve re-timed", "[curve]") {
  std::mt19937 rng(18);
  auto const p = crspline::test::random_points<3, double>(rng, 7);
  for (bool closed : {false, true}) {
    double const a = 1e3;   // start time
    double const b = 0.04;  // seconds per key
    std::vector<double> keys(closed ? p.size() + 1 : p.size());
    for (std::size_t j = 0; j < keys.size(); ++j) {
      keys[j] = a + b * double(j);
    }
    CatmullRomCurve<3, double> const unit(p, {.kappa = 0.6, .closed = closed});
    CatmullRomCurve<3, double> const timed(keys, p, {.kappa = 0.6, .closed = closed});
    REQUIRE(timed.segment_count() == unit.segment_count());
    for (double u = 0; u <= unit.t_max(); u += 0.0625) {
      double const x = a + b * u;
      INFO("closed " << closed << " u " << u);
      CHECK(near(timed.position(x), unit.position(u), 1e-9));
      CHECK(near(timed.derivative<1>(x), unit.derivative<1>(u) / b, 1e-9 / b));
      CHECK(near(timed.derivative<2>(x), unit.derivative<2>(u) / (b * b), 1e-8 / (b * b)));
      CHECK(near(timed.derivative<3>(x), unit.derivative<3>(u) / (b * b * b), 1e-7 / (b * b * b)));
    }
  }
}

TEST_CASE("Key-frame interior tangents are 2 kappa (p(j+1) - p(j-1)) / (x(j+1) - x(j-1))",
          "[curve]") {
  std::vector<double> const x{0.0, 0.5, 2.0, 2.25, 4.0};
  std::vector<glm::dvec2> const p{{0, 0}, {1, 3}, {4, 1}, {5, 5}, {2, 8}};
  double const kappa = 0.5;
  CatmullRomCurve<2, double> const curve(x, p, {.kappa = kappa});
  auto const m = curve.tangents();
  CHECK(near(m[0], kappa * (p[1] - p[0]) / (x[1] - x[0]), 1e-15));
  for (std::size_t j = 1; j + 1 < p.size(); ++j) {
    CHECK(near(m[j], 2 * kappa * (p[j + 1] - p[j - 1]) / (x[j + 1] - x[j - 1]), 1e-14));
  }
  CHECK(near(m[4], kappa * (p[4] - p[3]) / (x[4] - x[3]), 1e-15));
  // Segment tangents carry the seed's chain rule: times the interval.
  for (std::size_t j = 0; j + 1 < p.size(); ++j) {
    double const h = x[j + 1] - x[j];
    CHECK(near(curve.segment(j).m0, h * m[j], 1e-14));
    CHECK(near(curve.segment(j).m1, h * m[j + 1], 1e-14));
  }
}

TEMPLATE_TEST_CASE("Closed curves are periodic and C1 at the seam", "[curve]", (Config<2, float>),
                   (Config<3, double>), (Config<4, double>)) {
  using T = typename TestType::T;
  constexpr auto L = TestType::L;
  std::mt19937 rng(19);
  auto const p = crspline::test::random_points<L, T>(rng, 6);
  auto const keys = crspline::test::random_knots<T>(rng, 7, T(-2));
  std::vector<CatmullRomCurve<L, T>> curves;
  curves.emplace_back(p, CurveOptions<T>{.closed = true});
  curves.emplace_back(p, CurveOptions<T>{.alpha = T(0.5), .closed = true});
  curves.emplace_back(keys, p, CurveOptions<T>{.kappa = T(0.4), .closed = true});
  for (auto const& curve : curves) {
    REQUIRE(curve.segment_count() == p.size());
    REQUIRE(curve.knots().size() == p.size() + 1);
    T const period = curve.t_max() - curve.t_min();
    T const tol = T(64) * tolerance(data_scale(p)) * (T(1) + std::fabs(curve.t_max()));
    for (int i = 0; i < 40; ++i) {
      T const x = curve.t_min() + period * T(i) / T(40);
      INFO("i " << i);
      CHECK(near(curve.position(x + period), curve.position(x), T(8) * tol));
      CHECK(near(curve.position(x - T(3) * period), curve.position(x), T(8) * tol));
      CHECK(near(curve.derivative(x + T(2) * period), curve.derivative(x), T(64) * tol));
    }
    auto const last = curve.segment(curve.segment_count() - 1);
    auto const first = curve.segment(0);
    T const h_last = curve.knots()[p.size()] - curve.knots()[p.size() - 1];
    T const h_first = curve.knots()[1] - curve.knots()[0];
    CHECK(last.position(T(1)) == p[0]);
    CHECK(near(last.derivative(T(1)) / h_last, first.derivative(T(0)) / h_first,
               tol / std::min(h_last, h_first)));
    // The first tangent uses the last point as its left neighbour.
    T const kappa = curve.options().kappa;
    if (curve.options().alpha == T(0)) {
      auto const expected = T(2) * kappa * (p[1] - p[p.size() - 1]) / (h_first + h_last);
      CHECK(near(curve.tangents()[0], expected, tol));
    }
  }
}

TEST_CASE("Points-only loops close with the distance from the last point to the first", "[curve]") {
  std::vector<glm::dvec2> const square{{0, 0}, {4, 0}, {4, 4}, {0, 4}};
  CatmullRomCurve<2, double> const chordal(square, {.alpha = 1, .closed = true});
  CHECK(chordal.t_max() == 16.0);
  CHECK(chordal.knots()[3] == 12.0);
  CatmullRomCurve<2, double> const uniform(square, {.closed = true});
  CHECK(uniform.t_max() == 4.0);
  // A square's uniform closed Catmull-Rom curve has the square's symmetry.
  for (double u = 0; u < 1; u += 0.125) {
    glm::dvec2 const a = uniform.position(u);
    glm::dvec2 const b = uniform.position(u + 1);  // rotated by 90 degrees about (2, 2)
    glm::dvec2 const rotated(2 - (a.y - 2), 2 + (a.x - 2));
    CHECK(near(b, rotated, 1e-14));
  }
}

TEST_CASE("Open curves hold their ends by default; NaN in gives NaN out", "[curve]") {
  std::vector<glm::vec3> const p{{0, 0, 0}, {1, 2, 0}, {3, 3, 1}, {4, 1, 2}};
  CatmullRomCurve const curve(p, CurveOptions<float>{.alpha = 0.5f});
  CHECK(curve.position(-10.0f) == p.front());
  CHECK(curve.position(curve.t_max() + 1.0f) == p.back());
  CHECK(curve.position(-std::numeric_limits<float>::infinity()) == p.front());
  CHECK(curve.position(std::numeric_limits<float>::infinity()) == p.back());
  // Held still past the ends (Extrapolation::clamp): no velocity there.
  CHECK(curve.derivative(-1.0f) == glm::vec3(0));
  CHECK(curve.derivative(0.0f) != glm::vec3(0));
  float const nan = std::numeric_limits<float>::quiet_NaN();
  CHECK(crspline::test::is_nan(curve.position(nan)));
  CHECK(crspline::test::is_nan(curve.derivative<2>(nan)));
  CatmullRomCurve<3, float> const loop(p, {.closed = true});
  CHECK(crspline::test::is_nan(loop.position(nan)));
  CHECK(crspline::test::is_nan(loop.position(std::numeric_limits<float>::infinity())));
  CHECK(loop.find_segment(nan) < loop.segment_count());
}

TEST_CASE("find_segment gives half-open segments with the last knot in the last", "[curve]") {
  std::vector<double> const x{0.0, 1.0, 1.5, 4.0};
  std::vector<glm::dvec2> const p{{0, 0}, {1, 1}, {2, 0}, {3, 1}};
  CatmullRomCurve<2, double> const curve(x, p);
  CHECK(curve.find_segment(-1.0) == 0);
  CHECK(curve.find_segment(0.0) == 0);
  CHECK(curve.find_segment(std::nextafter(1.0, 0.0)) == 0);
  CHECK(curve.find_segment(1.0) == 1);
  CHECK(curve.find_segment(1.49) == 1);
  CHECK(curve.find_segment(1.5) == 2);
  CHECK(curve.find_segment(4.0) == 2);
  CHECK(curve.find_segment(9.0) == 2);
  CatmullRomCurve<2, double> const loop(std::vector<double>{0, 1, 1.5, 4, 5}, p, {.closed = true});
  CHECK(loop.find_segment(4.5) == 3);
  CHECK(loop.find_segment(5.0) == 3);
  CHECK(loop.find_segment(5.25) == 0);
  CHECK(loop.find_segment(-0.25) == 3);
}

TEST_CASE("Uniform curves accept holds: repeated consecutive points", "[curve]") {
  std::vector<glm::dvec2> const p{{0, 0}, {1, 1}, {1, 1}, {3, 0}};
  CatmullRomCurve<2, double> const curve(p);
  CHECK(curve.position(1.0) == p[1]);
  CHECK(curve.position(2.0) == p[2]);
  for (double x = 0; x <= 3; x += 0.125) {
    auto const v = curve.position(x);
    CHECK(std::isfinite(v.x));
    CHECK(std::isfinite(v.y));
  }
}

TEST_CASE("Construction reads naturally: CTAD and braced lists", "[curve]") {
  CatmullRomCurve const from_vector(std::vector<glm::vec3>{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}});
  STATIC_REQUIRE(
      std::is_same_v<std::remove_const_t<decltype(from_vector)>, CatmullRomCurve<3, float>>);
  CatmullRomCurve const from_list{glm::dvec2(0, 0), glm::dvec2(1, 2), glm::dvec2(3, 1)};
  STATIC_REQUIRE(
      std::is_same_v<std::remove_const_t<decltype(from_list)>, CatmullRomCurve<2, double>>);
  std::vector<double> const times{0.0, 0.5, 2.0};
  std::vector<glm::dvec4> const keys{glm::dvec4(0), glm::dvec4(1), glm::dvec4(3)};
  CatmullRomCurve const keyed(times, keys);
  STATIC_REQUIRE(std::is_same_v<std::remove_const_t<decltype(keyed)>, CatmullRomCurve<4, double>>);
  CHECK(keyed.t_max() == 2.0);
  CHECK(from_list.segment_count() == 2);
  CHECK(from_vector.position(2.0f) == glm::vec3(1, 1, 0));
}

TEST_CASE("Copies evaluate the same; a moved-from curve returns NaN and never crashes", "[curve]") {
  std::mt19937 rng(20);
  auto const p = crspline::test::random_points<3, double>(rng, 5);
  CatmullRomCurve<3, double> original(p, {.alpha = 0.5});
  CatmullRomCurve<3, double> const copy = original;
  CatmullRomCurve<3, double> const moved = std::move(original);
  for (double x = 0; x < copy.t_max(); x += 0.3) {
    CHECK(copy.position(x) == moved.position(x));
  }
  // NOLINTBEGIN(bugprone-use-after-move): the moved-from state is what is tested.
  CHECK(crspline::test::is_nan(original.position(0.5)));
  CHECK(crspline::test::is_nan(original.derivative<3>(0.5)));
  CHECK(crspline::test::is_nan(original.segment(0).p0));
  CHECK(original.segment_count() == 0);
  CHECK(std::isnan(original.t_max()));
  // NOLINTEND(bugprone-use-after-move)
}

TEST_CASE("to_beziers exports the whole path exactly", "[curve]") {
  std::mt19937 rng(21);
  auto const p = crspline::test::random_points<2, double>(rng, 7);
  for (bool closed : {false, true}) {
    CatmullRomCurve<2, double> const curve(p, {.alpha = 0.5, .closed = closed});
    auto const path = curve.to_beziers();
    REQUIRE(path.size() == curve.segment_count());
    for (std::size_t j = 0; j < path.size(); ++j) {
      CHECK(path[j][0] == p[j]);
      CHECK(path[j][3] == p[(j + 1) % p.size()]);
      // Bernstein form at u against the curve at the matching parameter.
      double const k0 = curve.knots()[j];
      double const k1 = curve.knots()[j + 1];
      for (double u = 0.1; u < 1; u += 0.2) {
        double const v = 1 - u;
        glm::dvec2 const b = v * v * v * path[j][0] + 3 * v * v * u * path[j][1] +
                             3 * v * u * u * path[j][2] + u * u * u * path[j][3];
        CHECK(near(b, curve.position(k0 + u * (k1 - k0)), 1e-12));
      }
    }
  }
}

TEST_CASE("Knots of long curves are the running sums of |p(j+1) - p(j)|^alpha", "[curve]") {
  // Thousands of points, so that the knots are made in many blocks; the
  // sums taken here with std::pow and std::hypot, one step at a time.
  std::mt19937 rng(41);
  auto const p = crspline::test::random_points<3, double>(rng, 2000);
  for (double alpha : {0.5, 1.0, 0.25}) {
    for (bool closed : {false, true}) {
      CatmullRomCurve<3, double> const curve(p, {.alpha = alpha, .closed = closed});
      auto const k = curve.knots();
      REQUIRE(k.size() == (closed ? p.size() + 1 : p.size()));
      double sum = 0;
      for (std::size_t j = 0; j + 1 < k.size(); ++j) {
        glm::dvec3 const d = p[(j + 1) % p.size()] - p[j];
        sum += std::pow(std::hypot(d.x, d.y, d.z), alpha);
        INFO("alpha " << alpha << " closed " << closed << " knot " << j + 1);
        CHECK(std::fabs(k[j + 1] - sum) <= 1e-12 * sum);
      }
    }
  }
}

namespace {

// What is wrong with a curve through points p built with streaming stores:
// points not copied exactly, values of the stored power form (at three
// parameters a segment) away from the Hermite basis applied to the
// segment's points and tangents, segments not found from a parameter
// inside them.
struct StreamedProblems {
  std::size_t points = 0;
  std::size_t values = 0;
  std::size_t segments = 0;
};

template <typename Curve>
StreamedProblems streamed_problems(Curve const& curve, std::vector<glm::dvec3> const& p) {
  StreamedProblems wrong;
  auto const points = curve.points();
  for (std::size_t i = 0; i < p.size(); ++i) {
    wrong.points += static_cast<std::size_t>(i >= points.size() || !(points[i] == p[i]));
  }
  auto const k = curve.knots();
  double const scale = std::max(data_scale(p), 1.0);
  for (std::size_t j = 0; j < curve.segment_count(); ++j) {
    auto const s = curve.segment(j);
    for (double u : {0.125, 0.5, 0.875}) {
      double const x = k[j] + u * (k[j + 1] - k[j]);
      double const t = (x - k[j]) / (k[j + 1] - k[j]);
      glm::dvec3 const expected = crspline::test::seed_hermite<0>(s.p0, s.m0, s.p1, s.m1, t);
      wrong.values +=
          static_cast<std::size_t>(!(max_abs(curve.position(x) - expected) <= 1e-9 * scale));
      wrong.segments += static_cast<std::size_t>(curve.find_segment(x) != j);
    }
  }
  return wrong;
}

}  // namespace

TEST_CASE("Curves larger than the caches, built with streaming stores, hold the same curve",
          "[curve]") {
  // 150,000 points in double: the segments' coefficients (10.8 MB) and the
  // lookup's grid (4.8 MB) pass the size from which the build streams them
  // to memory. Catmull-Rom (a local rule, built block by block from the
  // caller's points) open and closed; a cubic spline (a global rule, whose
  // tangents are all made first) and Kochanek-Bartels (broken tangents).
  std::mt19937 rng(43);
  std::size_t const n = 150000;
  auto const p = crspline::test::random_points<3, double>(rng, n);
  std::uniform_real_distribution<double> gap(0.5, 1.5);
  std::vector<double> knots(n);
  for (std::size_t i = 1; i < n; ++i) {
    knots[i] = knots[i - 1] + gap(rng);
  }
  std::vector<crspline::Tcb<double>> const tcb(n, {0.2, -0.3, 0.4});
  auto const check = [&](auto const& curve, char const* name) {
    StreamedProblems const wrong = streamed_problems(curve, p);
    INFO(name);
    CHECK(wrong.points == 0);
    CHECK(wrong.values == 0);
    CHECK(wrong.segments == 0);
  };
  check(CatmullRomCurve<3, double>(p, {.alpha = 0.5}), "Catmull-Rom");
  check(CatmullRomCurve<3, double>(p, {.alpha = 0.5, .closed = true}), "Catmull-Rom loop");
  check(crspline::cubic_spline(knots, p), "cubic spline");
  check(crspline::kochanek_bartels(knots, p, tcb), "Kochanek-Bartels");
}

#if defined(__linux__) && !defined(CRSPLINE_NO_HUGE_PAGES)
namespace {

// The VmFlags of the mapping that holds address p, from /proc/self/smaps
// (empty if none is found).
std::string mapping_flags(void const* p) {
  auto const at = reinterpret_cast<std::uintptr_t>(p);
  std::ifstream smaps("/proc/self/smaps");
  std::string line;
  bool inside = false;
  while (std::getline(smaps, line)) {
    std::uintptr_t from = 0;
    std::uintptr_t to = 0;
    char dash = 0;
    std::istringstream head(line);
    if (head >> std::hex >> from >> dash >> to && dash == '-') {
      inside = from <= at && at < to;
    } else if (inside && line.rfind("VmFlags:", 0) == 0) {
      return line;
    }
  }
  return {};
}

}  // namespace

TEST_CASE("A curve of 32 MiB and more asks Linux for huge pages; a smaller one does not",
          "[curve]") {
  // The advice shows as the flag "hg" of the mapping that holds the middle
  // of the curve's points (the first whole 2 MiB page on is advised). Only
  // where the kernel has transparent huge pages and leaves them to madvise or
  // always: elsewhere the advice is refused, as it should be.
  std::ifstream mode("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string setting;
  std::getline(mode, setting);
  if (setting.find("[always]") == std::string::npos &&
      setting.find("[madvise]") == std::string::npos) {
    SUCCEED("skipped: no transparent huge pages to advise ('" << setting << "')");
    return;
  }
  std::mt19937 rng(53);
  // 32 bytes a point in the compact layout these sizes take.
  auto const small_points = crspline::test::random_points<3, float>(rng, 100000);   // 3.2 MB
  auto const large_points = crspline::test::random_points<3, float>(rng, 1500000);  // 48 MB
  CatmullRomCurve<3, float> const small(small_points);
  CatmullRomCurve<3, float> const large(large_points);
  std::string const small_flags = mapping_flags(&small.points()[small_points.size() / 2]);
  std::string const large_flags = mapping_flags(&large.points()[large_points.size() / 2]);
  INFO("small: " << small_flags << "\nlarge: " << large_flags);
  REQUIRE(!large_flags.empty());
  CHECK(large_flags.find(" hg") != std::string::npos);
  CHECK(small_flags.find(" hg") == std::string::npos);
}
#endif
