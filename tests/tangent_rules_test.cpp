// The tangent rules (cubic_spline, pchip, akima, kochanek_bartels) against
// closed forms and properties: lines and cubics reproduced, C2 joins, end
// conditions, monotonicity, the TCB rule by hand, and every refusal.
// tests/scipy_reference_test.cpp compares the values with scipy's.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <random>
#include <span>
#include <string>
#include <vector>

#include <crspline/akima.hpp>
#include <crspline/catmull_rom_curve.hpp>
#include <crspline/cubic_spline.hpp>
#include <crspline/kochanek_bartels.hpp>
#include <crspline/pchip.hpp>

#include "test_framework.hpp"

using crspline::HermiteCurve;
using crspline::SplineEnd;
using crspline::Tcb;
using crspline::test::Config;
using crspline::test::near;
using crspline::test::str;

namespace {

template <typename T>
T eps() {
  return std::numeric_limits<T>::epsilon();
}

// Uneven knots: gaps from 0.05 to 3, so that the rules' weights matter.
template <typename T>
std::vector<T> uneven_knots(std::mt19937& rng, std::size_t n) {
  return crspline::test::random_knots<T>(rng, n, T(-1), T(0.05), T(3));
}

// p(x) = a + b x + c x^2 + d x^3, component by component, and its derivatives.
template <glm::length_t L, typename T>
struct Cubic {
  glm::vec<L, T> a, b, c, d;
  [[nodiscard]] glm::vec<L, T> at(T x, int order) const {
    switch (order) {
      case 0:
        return a + x * (b + x * (c + x * d));
      case 1:
        return b + x * (T(2) * c + x * T(3) * d);
      case 2:
        return T(2) * c + T(6) * x * d;
      default:
        return T(6) * d;
    }
  }
};

template <glm::length_t L, typename T>
glm::vec<L, T> derivative_of(HermiteCurve<L, T> const& curve, T x, int order) {
  switch (order) {
    case 0:
      return curve.template derivative<0>(x);
    case 1:
      return curve.template derivative<1>(x);
    case 2:
      return curve.template derivative<2>(x);
    default:
      return curve.template derivative<3>(x);
  }
}

// The one-sided derivative of the given order at the end (side 1) or the
// start (side 0) of segment j, from the segment's own Hermite form.
template <glm::length_t L, typename T>
glm::vec<L, T> one_sided(HermiteCurve<L, T> const& curve, std::size_t j, T side, int order) {
  T const h = curve.knots()[j + 1] - curve.knots()[j];
  auto const s = curve.segment(j);
  glm::vec<L, T> const unit = order == 1   ? s.template derivative<1>(side)
                              : order == 2 ? s.template derivative<2>(side)
                                           : s.template derivative<0>(side);
  return unit / std::pow(h, T(order));
}

}  // namespace

TEMPLATE_TEST_CASE("Every rule reproduces a straight line", "[rules]", (Config<1, float>),
                   (Config<2, float>), (Config<3, float>), (Config<4, float>), (Config<1, double>),
                   (Config<2, double>), (Config<3, double>), (Config<4, double>)) {
  using T = typename TestType::T;
  using vec = typename TestType::vec;
  constexpr auto L = TestType::L;
  std::mt19937 rng(3);
  for (std::size_t n : {std::size_t(2), std::size_t(3), std::size_t(4), std::size_t(9)}) {
    auto const k = uneven_knots<T>(rng, n);
    vec const a = crspline::test::random_points<L, T>(rng, 1)[0];
    vec const b = crspline::test::random_points<L, T>(rng, 1, T(2))[0];
    std::vector<vec> p;
    p.reserve(k.size());
    for (T x : k) {
      p.push_back(a + x * b);
    }
    std::vector<HermiteCurve<L, T>> curves = {
        crspline::pchip(k, p),
        crspline::akima(k, p),
        crspline::cubic_spline(k, p, SplineEnd::natural),
        crspline::cubic_spline(k, p, SplineEnd::not_a_knot),
        crspline::cubic_spline(k, p, b, b),
    };
    char const* const names[] = {"pchip", "akima", "natural", "not-a-knot", "given"};
    T const scale = T(20) + T(2) * std::fabs(k.back());
    for (std::size_t r = 0; r < curves.size(); ++r) {
      for (T u : {T(0), T(0.13), T(0.5), T(0.91), T(1)}) {
        T const x = std::min(k.front() + u * (k.back() - k.front()), k.back());
        INFO(names[r] << " n " << n << " x " << x << ": " << str(curves[r].position(x)) << " want "
                      << str(a + x * b));
        CHECK(near(curves[r].position(x), a + x * b, T(256) * eps<T>() * scale));
        CHECK(near(curves[r].derivative(x), b, T(1e5) * eps<T>() * scale));
      }
    }
    // Kochanek-Bartels keeps the Catmull-Rom end rule (half the chord's slope),
    // so only segments between interior keys are on the line.
    std::vector<Tcb<T>> const zero(n);
    auto const kb = crspline::kochanek_bartels(k, p, zero);
    for (std::size_t j = 1; j + 2 < n; ++j) {
      T const x = T(0.5) * (k[j] + k[j + 1]);
      CHECK(near(kb.position(x), a + x * b, T(256) * eps<T>() * scale));
    }
  }
}

TEMPLATE_TEST_CASE("A not-a-knot spline reproduces a cubic polynomial, as do given derivatives",
                   "[rules][spline]", (Config<1, double>), (Config<2, double>), (Config<3, double>),
                   (Config<3, float>)) {
  using T = typename TestType::T;
  using vec = typename TestType::vec;
  constexpr auto L = TestType::L;
  std::mt19937 rng(17);
  for (std::size_t n : {std::size_t(4), std::size_t(5), std::size_t(11)}) {
    std::vector<T> const k = crspline::test::random_knots<T>(rng, n, T(-1), T(0.3), T(1));
    auto const coeffs = crspline::test::random_points<L, T>(rng, 4, T(1));
    Cubic<L, T> const f{coeffs[0], coeffs[1], coeffs[2], coeffs[3]};
    std::vector<vec> p;
    p.reserve(k.size());
    for (T x : k) {
      p.push_back(f.at(x, 0));
    }
    auto const nak = crspline::cubic_spline(k, p, SplineEnd::not_a_knot);
    auto const given = crspline::cubic_spline(k, p, f.at(k.front(), 1), f.at(k.back(), 1));
    T const span = k.back() - k.front();
    T const scale = T(10) * std::pow(T(1) + std::fabs(k.front()) + span, T(3));
    for (T u : {T(0), T(0.21), T(0.5), T(0.68), T(1)}) {
      T const x = std::min(k.front() + u * span, k.back());
      for (int order = 0; order < 4; ++order) {
        INFO("n " << n << " x " << x << " order " << order << ": not-a-knot "
                  << str(derivative_of(nak, x, order)) << " given "
                  << str(derivative_of(given, x, order)) << " want " << str(f.at(x, order)));
        T const relative = std::is_same_v<T, float> ? T(2e-4) : T(1e-11);
        T const tol = relative * scale;
        CHECK(near(derivative_of(nak, x, order), f.at(x, order), tol));
        CHECK(near(derivative_of(given, x, order), f.at(x, order), tol));
      }
    }
  }
}

TEMPLATE_TEST_CASE("Cubic splines are C2 at every knot and keep their end conditions",
                   "[rules][spline]", (Config<1, float>), (Config<2, double>), (Config<3, double>),
                   (Config<4, float>)) {
  using T = typename TestType::T;
  using vec = typename TestType::vec;
  constexpr auto L = TestType::L;
  std::mt19937 rng(29);
  std::size_t const n = 8;
  auto const k = crspline::test::random_knots<T>(rng, n + 1, T(0), T(0.4), T(2));
  auto const p = crspline::test::random_points<L, T>(rng, n);
  std::span<T const> const open(k.data(), n);
  T const tol = std::is_same_v<T, float> ? T(2e-3) : T(1e-10);
  for (SplineEnd end :
       {SplineEnd::natural, SplineEnd::not_a_knot, SplineEnd::clamped, SplineEnd::periodic}) {
    bool const periodic = end == SplineEnd::periodic;
    auto const curve =
        periodic ? crspline::cubic_spline(std::span<T const>(k), std::span<vec const>(p), end)
                 : crspline::cubic_spline(open, std::span<vec const>(p), end);
    REQUIRE(curve.closed() == periodic);
    std::size_t const segments = curve.segment_count();
    for (std::size_t j = 1; j <= (periodic ? segments : segments - 1); ++j) {
      std::size_t const right = j == segments ? 0 : j;  // the seam of a periodic spline
      for (int order = 0; order < 3; ++order) {
        vec const left_side = one_sided(curve, j - 1, T(1), order);
        vec const right_side = one_sided(curve, right, T(0), order);
        INFO("end " << static_cast<int>(end) << " knot " << j << " order " << order << ": "
                    << str(left_side) << " vs " << str(right_side));
        CHECK(near(left_side, right_side, tol * (T(1) + crspline::test::max_abs(left_side))));
      }
    }
    vec const zero(T(0));
    if (end == SplineEnd::natural) {
      CHECK(near(one_sided(curve, 0, T(0), 2), zero, T(100) * tol));
      CHECK(near(one_sided(curve, segments - 1, T(1), 2), zero, T(100) * tol));
    } else if (end == SplineEnd::clamped) {
      CHECK(near(curve.derivative(curve.t_min()), zero, tol));
      CHECK(near(curve.derivative(curve.t_max()), zero, tol));
    } else if (end == SplineEnd::not_a_knot) {
      // The third derivative is one constant over the first two segments.
      CHECK(near(
          curve.template derivative<3>(T(0.5) * (k[0] + k[1])),
          curve.template derivative<3>(T(0.5) * (k[1] + k[2])),
          T(100) * tol * (T(1) + crspline::test::max_abs(curve.template derivative<3>(k[0])))));
    }
  }
}

TEMPLATE_TEST_CASE("PCHIP is monotone on monotone data and never overshoots a key",
                   "[rules][pchip]", (Config<1, float>), (Config<1, double>), (Config<3, double>)) {
  using T = typename TestType::T;
  using vec = typename TestType::vec;
  constexpr auto L = TestType::L;
  std::mt19937 rng(41);
  std::uniform_real_distribution<T> rise(T(0), T(2));
  std::size_t const n = 40;
  auto const k = uneven_knots<T>(rng, n);
  // Rising data with flat holds (every fifth step is zero) and sharp steps.
  std::vector<vec> p(n, vec(T(0)));
  for (std::size_t i = 1; i < n; ++i) {
    for (glm::length_t c = 0; c < L; ++c) {
      T const step = i % 5 == 0 ? T(0) : (i % 7 == 0 ? T(50) : rise(rng));
      p[i][c] = p[i - 1][c] + step;
    }
  }
  auto const curve = crspline::pchip(k, p);
  std::vector<vec> dense(20001);
  curve.sample(dense);
  for (std::size_t i = 1; i < dense.size(); ++i) {
    for (glm::length_t c = 0; c < L; ++c) {
      INFO("sample " << i << " component " << c);
      CHECK(dense[i][c] >= dense[i - 1][c] - T(8) * eps<T>() * std::fabs(dense[i][c]));
    }
  }
  // No overshoot: every segment stays between its two keys, and a hold is flat.
  for (std::size_t j = 0; j + 1 < n; ++j) {
    for (T u : {T(0.1), T(0.3), T(0.5), T(0.7), T(0.9)}) {
      vec const v = curve.position(k[j] + u * (k[j + 1] - k[j]));
      for (glm::length_t c = 0; c < L; ++c) {
        T const lo = std::min(p[j][c], p[j + 1][c]);
        T const hi = std::max(p[j][c], p[j + 1][c]);
        T const slack = T(8) * eps<T>() * (T(1) + hi);
        CHECK(v[c] >= lo - slack);
        CHECK(v[c] <= hi + slack);
        if (p[j][c] == p[j + 1][c]) {
          CHECK(v[c] == p[j][c]);
        }
      }
    }
  }
  // A key-frame Catmull-Rom curve on the same data overshoots (the contrast
  // the rule exists for): a check that the data can show overshoot at all.
  crspline::CatmullRomCurve<L, T> const cr(k, p);
  bool overshoots = false;
  for (std::size_t j = 0; j + 1 < n; ++j) {
    vec const v = cr.position(T(0.5) * (k[j] + k[j + 1]));
    overshoots = overshoots || v[0] > std::max(p[j][0], p[j + 1][0]) ||
                 v[0] < std::min(p[j][0], p[j + 1][0]);
  }
  CHECK(overshoots);
}

TEST_CASE("PCHIP on thousands of keys has every tangent of a short curve over its neighbours",
          "[rules][pchip]") {
  // A PCHIP tangent reads only its neighbouring keys, and the given knots
  // give the same intervals bit for bit in any window of them: so each
  // segment of a long curve (built block by block) equals the segment of a
  // 6-key curve around it, built in one piece. Every segment is compared,
  // the end ones against the windows at the ends.
  std::mt19937 rng(47);
  std::size_t const n = 3000;
  auto const k = uneven_knots<double>(rng, n);
  auto const p = crspline::test::random_points<3, double>(rng, n);
  auto const curve = crspline::pchip(k, p);
  std::size_t const width = 6;
  std::size_t differ = 0;
  for (std::size_t j = 0; j + 1 < n; ++j) {
    std::size_t const a = std::min(j < 2 ? 0 : j - 2, n - width);
    std::span<double const> const wk(&k[a], width);
    std::span<glm::dvec3 const> const wp(&p[a], width);
    auto const window = crspline::pchip(wk, wp);
    auto const s = curve.segment(j);
    auto const w = window.segment(j - a);
    differ +=
        static_cast<std::size_t>(!(s.p0 == w.p0 && s.m0 == w.m0 && s.p1 == w.p1 && s.m1 == w.m1));
  }
  CHECK(differ == 0);
}

TEST_CASE("Akima follows the local trend: an outlier moves only its neighbours", "[rules][akima]") {
  // Akima's property: the tangent at key i depends on keys i-2 .. i+2 only.
  std::vector<double> const k{0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  std::vector<glm::dvec1> p(k.size(), glm::dvec1(0));
  for (std::size_t i = 0; i < k.size(); ++i) {
    p[i].x = std::sin(0.7 * k[i]);
  }
  auto const base = crspline::akima(k, p);
  p[5].x += 10;
  auto const moved = crspline::akima(k, p);
  for (std::size_t i = 0; i < k.size(); ++i) {
    bool const near_outlier = i >= 3 && i <= 7;
    INFO("key " << i);
    CHECK((base.tangents()[i] != moved.tangents()[i]) == near_outlier);
  }
}

TEMPLATE_TEST_CASE("Kochanek-Bartels with zero TCB is the key-frame Catmull-Rom curve",
                   "[rules][tcb]", (Config<2, float>), (Config<3, double>), (Config<4, double>)) {
  using T = typename TestType::T;
  using vec = typename TestType::vec;
  constexpr auto L = TestType::L;
  std::mt19937 rng(53);
  std::size_t const n = 12;
  auto const p = crspline::test::random_points<L, T>(rng, n);
  for (bool closed : {false, true}) {
    auto const k = uneven_knots<T>(rng, closed ? n + 1 : n);
    std::vector<Tcb<T>> const zero(n);
    auto const kb = crspline::kochanek_bartels(k, p, zero, closed);
    crspline::CatmullRomCurve<L, T> const cr(k, p, {.closed = closed});
    REQUIRE(kb.closed() == closed);
    for (std::size_t i = 0; i < n; ++i) {
      T const tol = T(64) * eps<T>() * (T(1) + crspline::test::max_abs(cr.tangents()[i]));
      CHECK(near(kb.in_tangents()[i], cr.tangents()[i], tol));
      CHECK(near(kb.out_tangents()[i], cr.tangents()[i], tol));
    }
    std::vector<vec> a(301);
    std::vector<vec> b(301);
    kb.sample(a);
    cr.sample(b);
    for (std::size_t i = 0; i < a.size(); ++i) {
      CHECK(near(a[i], b[i], T(512) * eps<T>() * T(10)));
    }
  }
}

TEST_CASE("Kochanek-Bartels tangents follow the published rule, key by key", "[rules][tcb]") {
  std::mt19937 rng(61);
  std::uniform_real_distribution<double> unit(-1, 1);
  std::size_t const n = 9;
  auto const p = crspline::test::random_points<3, double>(rng, n);
  auto const k = uneven_knots<double>(rng, n);
  std::vector<Tcb<double>> params(n);
  for (auto& q : params) {
    q = {unit(rng), unit(rng), unit(rng)};
  }
  auto const kb = crspline::kochanek_bartels(k, p, params);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    // Kochanek and Bartels' source and destination tangents TS, TD as their
    // paper writes them for unit spacing, then as derivatives per unit of
    // the parameter over the mean of the two intervals.
    auto const [t, c, b] = params[i];
    glm::dvec3 const before = p[i] - p[i - 1];
    glm::dvec3 const after = p[i + 1] - p[i];
    glm::dvec3 const ts_unit =
        0.5 * (1 - t) * (1 + b) * (1 - c) * before + 0.5 * (1 - t) * (1 - b) * (1 + c) * after;
    glm::dvec3 const td_unit =
        0.5 * (1 - t) * (1 + b) * (1 + c) * before + 0.5 * (1 - t) * (1 - b) * (1 - c) * after;
    double const mean = 0.5 * ((k[i] - k[i - 1]) + (k[i + 1] - k[i]));
    CHECK(near(kb.in_tangents()[i], ts_unit / mean, 1e-12));
    CHECK(near(kb.out_tangents()[i], td_unit / mean, 1e-12));
  }
  // The ends: (1 - t) kappa (p1 - p0) / h with kappa = 1/2.
  CHECK(near(kb.out_tangents()[0], (1 - params[0].tension) * 0.5 * (p[1] - p[0]) / (k[1] - k[0]),
             1e-12));
  CHECK(near(kb.in_tangents()[n - 1],
             (1 - params[n - 1].tension) * 0.5 * (p[n - 1] - p[n - 2]) / (k[n - 1] - k[n - 2]),
             1e-12));
  // Tension 1 stops the curve at every key; continuity makes a corner.
  std::vector<Tcb<double>> tight(n, Tcb<double>{1, 0, 0});
  auto const stops = crspline::kochanek_bartels(k, p, tight);
  for (std::size_t i = 0; i < n; ++i) {
    CHECK(stops.derivative(k[i]) == glm::dvec3(0));
  }
  std::vector<Tcb<double>> corner(n, Tcb<double>{0, -1, 0});
  auto const sharp = crspline::kochanek_bartels(k, p, corner);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    // c = -1: each side of the key takes its own chord's slope over the mean interval.
    double const mean = 0.5 * (k[i + 1] - k[i - 1]);
    CHECK(near(sharp.in_tangents()[i], (p[i] - p[i - 1]) / mean, 1e-12));
    CHECK(near(sharp.out_tangents()[i], (p[i + 1] - p[i]) / mean, 1e-12));
  }
}

TEST_CASE("Every rule refuses bad input, naming the rule, the index and the value",
          "[rules][errors]") {
  std::vector<double> const k{0, 1, 2, 3};
  std::vector<glm::dvec2> const p{glm::dvec2(0), glm::dvec2(1), glm::dvec2(2, 0), glm::dvec2(3)};
  std::vector<double> const bad_k{0, 1, 0.5, 3};
  crspline::CurveError e;
  CHECK_FALSE(crspline::try_pchip(bad_k, p, &e));
  CHECK(e.code == crspline::ErrorCode::knots_not_increasing);
  CHECK(e.message() ==
        "crspline::pchip: knot 2 (0.5) is not greater than knot 1 (1): knots must be strictly "
        "increasing");
  CHECK_FALSE(crspline::try_akima(std::vector<double>{0, 1, 2}, p, &e));
  CHECK(e.code == crspline::ErrorCode::knot_count_mismatch);
  CHECK(crspline::test::contains(e.message(), "crspline::akima: expected 4 knots"));
  std::vector<glm::dvec2> nan_p = p;
  nan_p[3].y = std::numeric_limits<double>::quiet_NaN();
  CHECK_FALSE(crspline::try_cubic_spline(k, nan_p, SplineEnd::natural, &e));
  CHECK(e.code == crspline::ErrorCode::point_not_finite);
  CHECK(e.index == 3);
  CHECK(crspline::test::contains(e.message(), "crspline::cubic_spline: point 3"));
  // Periodic takes the closing knot.
  CHECK_FALSE(crspline::try_cubic_spline(k, p, SplineEnd::periodic, &e));
  CHECK(e.code == crspline::ErrorCode::knot_count_mismatch);
  CHECK(e.index == 5);
  std::vector<double> const closing{0, 1, 2, 3, 4};
  CHECK(crspline::try_cubic_spline(closing, p, SplineEnd::periodic).has_value());
  CHECK_FALSE(crspline::try_cubic_spline(closing, p, SplineEnd::natural, &e));
  CHECK(e.code == crspline::ErrorCode::knot_count_mismatch);
  // Given end derivatives must be finite.
  glm::dvec2 const inf(0, std::numeric_limits<double>::infinity());
  CHECK(crspline::test::thrown_message([&] {
          (void)crspline::cubic_spline(std::span<double const>(k), std::span<glm::dvec2 const>(p),
                                       glm::dvec2(0), inf);
        }) == "crspline::cubic_spline: the end derivative has a non-finite coordinate (y = inf)");
  std::vector<glm::dvec2> const one{glm::dvec2(0)};
  CHECK_FALSE(crspline::try_pchip(std::vector<double>{0}, one, &e));
  CHECK(e.code == crspline::ErrorCode::too_few_points);
  // Kochanek-Bartels: one Tcb per key, each in [-1, 1].
  std::vector<Tcb<double>> params(4);
  CHECK_FALSE(crspline::try_kochanek_bartels(k, p, std::vector<Tcb<double>>(3), false, &e));
  CHECK(e.code == crspline::ErrorCode::tcb_count_mismatch);
  CHECK(e.index == 4);
  CHECK(e.count == 3);
  params[2].bias = 1.5;
  CHECK_FALSE(crspline::try_kochanek_bartels(k, p, params, false, &e));
  CHECK(e.code == crspline::ErrorCode::tcb_out_of_range);
  CHECK(e.message() == "crspline::kochanek_bartels: key 2: bias = 1.5 is outside [-1, 1]");
  params[2].bias = 0;
  params[1].continuity = std::numeric_limits<double>::quiet_NaN();
  CHECK_FALSE(crspline::try_kochanek_bartels(k, p, params, false, &e));
  CHECK(e.code == crspline::ErrorCode::tcb_out_of_range);
  CHECK(e.index == 1);
  CHECK(e.count == 1);
  params[1].continuity = -1;
  CHECK(crspline::try_kochanek_bartels(k, p, params).has_value());
  // A loop takes the closing knot and at least 3 points.
  CHECK_FALSE(crspline::try_kochanek_bartels(k, p, params, true, &e));
  CHECK(e.code == crspline::ErrorCode::knot_count_mismatch);
  CHECK(crspline::try_kochanek_bartels(closing, p, params, true).has_value());
}

TEST_CASE("Coincident points: the uniform curve runs forward and back, PCHIP holds", "[rules]") {
  // Through (0,0), (1,0), (1,0), (2,0): the uniform segment between the
  // duplicates keeps its neighbours' tangents (0.5, 0), so by the Hermite
  // basis x(t) = 1 + (h10(t) + h11(t)) / 2 = 1 + (2t^3 - 3t^2 + t) / 2.
  std::vector<glm::dvec2> const p{{0, 0}, {1, 0}, {1, 0}, {2, 0}};
  crspline::CatmullRomCurve<2, double> const uniform(p);
  std::vector<double> const knots{0, 1, 2, 3};
  auto const held = crspline::pchip(knots, p);
  for (double t : {0.0, 0.25, 0.5, 0.75, 1.0}) {
    double const x = 1 + (2 * t * t * t - 3 * t * t + t) / 2;
    CHECK(std::fabs(uniform.position(1 + t).x - x) < 1e-15);
    CHECK(held.position(1 + t) == glm::dvec2(1, 0));
  }
  CHECK(uniform.position(1.25).x > 1.04);
  CHECK(uniform.position(1.75).x < 0.96);
}
