// HermiteSegment against the seed lecture's closed-form basis polynomials and
// against finite differences.
#include <crspline/hermite_segment.hpp>

#include <random>

#include "reference.hpp"
#include "test_framework.hpp"

using crspline::HermiteSegment;
using crspline::test::Config;
using crspline::test::near;
using crspline::test::str;

TEMPLATE_TEST_CASE("HermiteSegment matches the seed's basis polynomials", "[segment]",
                   (Config<1, float>), (Config<2, float>), (Config<3, float>), (Config<4, float>),
                   (Config<1, double>), (Config<2, double>), (Config<3, double>),
                   (Config<4, double>)) {
  using T = typename TestType::T;
  constexpr auto L = TestType::L;
  std::mt19937 rng(42);
  auto const controls = crspline::test::random_points<L, T>(rng, 400);
  T const tol = T(64) * std::numeric_limits<T>::epsilon() * T(10);
  for (std::size_t i = 0; i + 4 <= controls.size(); i += 4) {
    HermiteSegment<L, T> const s{controls[i], controls[i + 1], controls[i + 2], controls[i + 3]};
    for (T t : {T(0), T(0.125), T(0.3), T(0.5), T(0.77), T(1), T(-0.5), T(1.5)}) {
      using crspline::test::seed_hermite;
      INFO("segment " << i / 4 << " t = " << t);
      CHECK(near(s.position(t), seed_hermite<0>(s.p0, s.m0, s.p1, s.m1, t), tol));
      CHECK(near(s.template derivative<0>(t), s.position(t), T(0)));
      CHECK(near(s.template derivative<1>(t), seed_hermite<1>(s.p0, s.m0, s.p1, s.m1, t),
                 T(4) * tol));
      CHECK(near(s.template derivative<2>(t), seed_hermite<2>(s.p0, s.m0, s.p1, s.m1, t),
                 T(8) * tol));
      CHECK(near(s.template derivative<3>(t), seed_hermite<3>(s.p0, s.m0, s.p1, s.m1, t),
                 T(8) * tol));
    }
  }
}

TEMPLATE_TEST_CASE("HermiteSegment meets its end conditions exactly", "[segment]",
                   (Config<2, float>), (Config<3, double>), (Config<4, float>)) {
  using T = typename TestType::T;
  constexpr auto L = TestType::L;
  std::mt19937 rng(7);
  auto const c = crspline::test::random_points<L, T>(rng, 4, T(1000));
  HermiteSegment<L, T> const s{c[0], c[1], c[2], c[3]};
  // The basis weights at 0 and 1 are exact integers, so these are exact.
  CHECK(s.position(T(0)) == c[0]);
  CHECK(s.position(T(1)) == c[2]);
  CHECK(s.derivative(T(0)) == c[1]);
  CHECK(s.derivative(T(1)) == c[3]);
}

TEST_CASE("HermiteSegment derivatives agree with finite differences", "[segment]") {
  std::mt19937 rng(3);
  auto const c = crspline::test::random_points<3, double>(rng, 4);
  HermiteSegment<3, double> const s{c[0], c[1], c[2], c[3]};
  auto const f = [&](double t) { return s.position(t); };
  auto const f1 = [&](double t) { return s.derivative<1>(t); };
  for (double t = 0.05; t < 1.0; t += 0.1) {
    INFO("t = " << t);
    using crspline::test::finite_difference;
    CHECK(near(s.derivative<1>(t), finite_difference<1>(f, t, 1e-3), 1e-9));
    CHECK(near(s.derivative<2>(t), finite_difference<2>(f, t, 1e-2), 1e-8));
    CHECK(near(s.derivative<3>(t), finite_difference<3>(f, t, 1e-2), 1e-8));
    // A third derivative taken from the first derivative: a second route.
    CHECK(near(s.derivative<3>(t), finite_difference<2>(f1, t, 1e-2), 1e-8));
  }
}

TEST_CASE("A straight constant-speed segment reproduces the line", "[segment]") {
  glm::dvec3 const a(1, 2, 3);
  glm::dvec3 const b(4, -2, 8);
  HermiteSegment<3, double> const s{a, b - a, b, b - a};
  for (double t = 0; t <= 1.0; t += 1.0 / 16) {
    INFO("t = " << t << " got " << str(s.position(t)));
    CHECK(near(s.position(t), a + t * (b - a), 1e-14));
    CHECK(near(s.derivative<1>(t), b - a, 1e-14));
    CHECK(near(s.derivative<2>(t), glm::dvec3(0), 1e-13));
    CHECK(near(s.derivative<3>(t), glm::dvec3(0), 1e-13));
  }
}

namespace {

// Bezier evaluation by de Casteljau's repeated interpolation: no Hermite basis.
template <typename V, typename T>
V de_casteljau(std::array<V, 4> b, T t) {
  for (int level = 3; level > 0; --level) {
    for (int i = 0; i < level; ++i) {
      b[static_cast<std::size_t>(i)] =
          (T(1) - t) * b[static_cast<std::size_t>(i)] + t * b[static_cast<std::size_t>(i) + 1];
    }
  }
  return b[0];
}

}  // namespace

TEMPLATE_TEST_CASE("to_bezier, to_power and subsegment describe the same cubic", "[segment]",
                   (Config<2, float>), (Config<3, double>), (Config<4, double>)) {
  using T = typename TestType::T;
  constexpr auto L = TestType::L;
  std::mt19937 rng(5);
  T const tol = T(64) * std::numeric_limits<T>::epsilon() * T(10);
  for (int trial = 0; trial < 50; ++trial) {
    auto const c = crspline::test::random_points<L, T>(rng, 4);
    HermiteSegment<L, T> const s{c[0], c[1], c[2], c[3]};
    auto const bezier = s.to_bezier();
    auto const power = s.to_power();
    CHECK(bezier[0] == s.p0);
    CHECK(bezier[3] == s.p1);
    CHECK(power[0] == s.p0);
    // A Bezier's end tangents are 3 (b1 - b0) and 3 (b3 - b2).
    CHECK(near(T(3) * (bezier[1] - bezier[0]), s.m0, tol));
    CHECK(near(T(3) * (bezier[3] - bezier[2]), s.m1, tol));
    T const t0 = std::uniform_real_distribution<T>(T(0), T(0.5))(rng);
    T const t1 = std::uniform_real_distribution<T>(T(0.5), T(1))(rng);
    auto const sub = s.subsegment(t0, t1);
    for (T t : {T(0), T(0.2), T(0.5), T(0.9), T(1)}) {
      INFO("trial " << trial << " t " << t);
      CHECK(near(de_casteljau(bezier, t), s.position(t), T(4) * tol));
      auto const by_power = ((power[3] * t + power[2]) * t + power[1]) * t + power[0];
      CHECK(near(by_power, s.position(t), T(4) * tol));
      T const u = t0 + t * (t1 - t0);
      CHECK(near(sub.position(t), s.position(u), T(4) * tol));
      CHECK(near(sub.derivative(t), (t1 - t0) * s.derivative(u), T(8) * tol));
    }
  }
}
