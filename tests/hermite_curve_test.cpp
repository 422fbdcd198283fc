// HermiteCurve: the caller's tangents (one per key, or broken in/out),
// glTF CUBICSPLINE samplers, and the relation to CatmullRomCurve. The
// references are the textbook Hermite basis (reference.hpp) and the glTF
// specification's formula, not the library's power form.

#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <random>
#include <span>
#include <type_traits>
#include <vector>

#include <crspline/catmull_rom_curve.hpp>
#include <crspline/frames.hpp>
#include <crspline/hermite_curve.hpp>
#include <crspline/measured.hpp>

#include "reference.hpp"
#include "test_framework.hpp"

using crspline::HermiteCurve;
using crspline::test::Config;
using crspline::test::near;
using crspline::test::str;

namespace {

template <typename V>
using scalar_of = typename crspline::detail::vec_traits<V>::value_type;

// d^order/dx^order of the Hermite piece from p0 (derivative m0) at k0 to p1
// (derivative m1) at k1: the textbook basis polynomials of reference.hpp on
// u = (x - k0) / h, with the chain rule written out.
template <typename V>
V hermite_by_hand(V p0, V m0, V p1, V m1, scalar_of<V> k0, scalar_of<V> k1, scalar_of<V> x,
                  int order) {
  using T = scalar_of<V>;
  using crspline::test::seed_hermite;
  T const h = k1 - k0;
  T const u = (x - k0) / h;
  V const unit = order == 0   ? seed_hermite<0>(p0, h * m0, p1, h * m1, u)
                 : order == 1 ? seed_hermite<1>(p0, h * m0, p1, h * m1, u)
                 : order == 2 ? seed_hermite<2>(p0, h * m0, p1, h * m1, u)
                              : seed_hermite<3>(p0, h * m0, p1, h * m1, u);
  return unit / std::pow(h, T(order));
}

template <typename T>
T tolerance_for(T scale, int order, T h_min) {
  T const eps = std::numeric_limits<T>::epsilon();
  return T(256) * eps * scale * (T(1) + std::pow(T(1) / h_min, T(order)));
}

}  // namespace

TEMPLATE_TEST_CASE("HermiteCurve with broken tangents matches the Hermite basis by hand",
                   "[hermite]", (Config<1, float>), (Config<2, float>), (Config<3, float>),
                   (Config<4, float>), (Config<1, double>), (Config<2, double>),
                   (Config<3, double>), (Config<4, double>)) {
  using T = typename TestType::T;
  using vec = typename TestType::vec;
  constexpr auto L = TestType::L;
  std::mt19937 rng(5);
  for (bool closed : {false, true}) {
    std::size_t const n = 9;
    auto const p = crspline::test::random_points<L, T>(rng, n);
    auto const in = crspline::test::random_points<L, T>(rng, n, T(4));
    auto const out = crspline::test::random_points<L, T>(rng, n, T(4));
    auto const k = crspline::test::random_knots<T>(rng, closed ? n + 1 : n, T(-2));
    HermiteCurve<L, T> const curve(k, p, in, out);
    REQUIRE(curve.closed() == closed);
    REQUIRE(curve.segment_count() == (closed ? n : n - 1));
    for (std::size_t j = 0; j < curve.segment_count(); ++j) {
      std::size_t const next = (j + 1) % n;
      T const h = k[j + 1] - k[j];
      for (T u : {T(0), T(0.2), T(0.5), T(0.77), T(0.999)}) {
        T const x = k[j] + u * h;
        for (int order = 0; order < 4; ++order) {
          vec const want =
              hermite_by_hand(p[j], out[j], p[next], in[next], k[j], k[j + 1], x, order);
          vec const got = order == 0   ? curve.template derivative<0>(x)
                          : order == 1 ? curve.template derivative<1>(x)
                          : order == 2 ? curve.template derivative<2>(x)
                                       : curve.template derivative<3>(x);
          INFO("closed " << closed << " segment " << j << " u " << u << " order " << order
                         << ": got " << str(got) << " want " << str(want));
          CHECK(near(got, want, tolerance_for(T(40), order, h)));
        }
      }
    }
  }
}

TEMPLATE_TEST_CASE("Broken tangents give the two one-sided derivatives at a key", "[hermite]",
                   (Config<2, float>), (Config<3, double>)) {
  using T = typename TestType::T;
  using vec = typename TestType::vec;
  constexpr auto L = TestType::L;
  std::vector<T> const k{T(0), T(1), T(3), T(3.5)};
  std::vector<vec> const p{vec(T(0)), vec(T(1)), vec(T(-1)), vec(T(2))};
  std::vector<vec> const in{vec(T(9)), vec(T(2)), vec(T(-3)), vec(T(1))};
  std::vector<vec> const out{vec(T(-5)), vec(T(0.5)), vec(T(4)), vec(T(7))};
  HermiteCurve<L, T> const curve(k, p, in, out);
  for (std::size_t j = 1; j + 1 < k.size(); ++j) {
    // At the key: the segment that starts there.
    CHECK(near(curve.derivative(k[j]), out[j], T(64) * std::numeric_limits<T>::epsilon()));
    // From the left: a backward difference just before the key.
    T const e = std::is_same_v<T, float> ? T(1e-3) : T(1e-6);
    vec const left = (curve.position(k[j]) - curve.position(k[j] - e)) / e;
    INFO("key " << j << ": left difference " << str(left));
    CHECK(near(left, in[j], T(50) * e));
  }
  // The last key: the last segment's arriving tangent.
  CHECK(near(curve.derivative(k.back()), in.back(), T(64) * std::numeric_limits<T>::epsilon()));
  CHECK(curve.in_tangents()[2] == in[2]);
  CHECK(curve.out_tangents()[2] == out[2]);
}

TEMPLATE_TEST_CASE("from_gltf equals the glTF 2.0 CUBICSPLINE formula", "[hermite][gltf]",
                   (Config<1, float>), (Config<3, float>), (Config<4, double>)) {
  using T = typename TestType::T;
  using vec = typename TestType::vec;
  constexpr auto L = TestType::L;
  std::mt19937 rng(21);
  std::size_t const keys = 7;
  auto const times = crspline::test::random_knots<T>(rng, keys, T(0.5), T(0.05), T(1));
  auto const values = crspline::test::random_points<L, T>(rng, 3 * keys, T(3));
  HermiteCurve<L, T> const curve = HermiteCurve<L, T>::from_gltf(times, values);
  REQUIRE(curve.segment_count() == keys - 1);
  for (std::size_t k = 0; k + 1 < keys; ++k) {
    for (T s : {T(0), T(0.3), T(0.5), T(0.95)}) {
      // The specification: t = (t_c - t_k) / t_d, with a_k, v_k, b_k the
      // in-tangent, value and out-tangent of key k.
      T const td = times[k + 1] - times[k];
      T const tc = times[k] + s * td;
      T const t = (tc - times[k]) / td;
      vec const vk = values[3 * k + 1];
      vec const bk = values[3 * k + 2];
      vec const vk1 = values[3 * (k + 1) + 1];
      vec const ak1 = values[3 * (k + 1)];
      vec const want = (2 * t * t * t - 3 * t * t + 1) * vk +
                       td * (t * t * t - 2 * t * t + t) * bk + (-2 * t * t * t + 3 * t * t) * vk1 +
                       td * (t * t * t - t * t) * ak1;
      INFO("key " << k << " s " << s << ": got " << str(curve.position(tc)) << " want "
                  << str(want));
      CHECK(near(curve.position(tc), want, T(64) * std::numeric_limits<T>::epsilon() * T(20)));
    }
  }
  // Clamped outside the keys; the last key exactly.
  CHECK(curve.position(times.back() + 5) == values[3 * (keys - 1) + 1]);
  CHECK(curve.position(times.front() - 5) == values[1]);
}

TEST_CASE("from_gltf refuses a malformed sampler with the accessor's index", "[hermite][gltf]") {
  std::vector<float> const times{0, 1, 2};
  std::vector<glm::vec2> values(8, glm::vec2(1));
  crspline::CurveError error;
  CHECK_FALSE(HermiteCurve<2>::try_from_gltf(times, values, &error));
  CHECK(error.code == crspline::ErrorCode::value_count_mismatch);
  CHECK(error.index == 9);
  CHECK(error.count == 8);
  CHECK(crspline::test::contains(error.message(), "crspline::from_gltf: expected 9 values"));
  values.resize(9, glm::vec2(1));
  values[6].y = std::numeric_limits<float>::infinity();  // in-tangent of key 2
  CHECK_FALSE(HermiteCurve<2>::try_from_gltf(times, values, &error));
  CHECK(error.code == crspline::ErrorCode::in_tangent_not_finite);
  CHECK(error.index == 2);
  CHECK(error.count == 1);
  values[6].y = 0;
  values[4].x = std::numeric_limits<float>::quiet_NaN();  // value of key 1
  CHECK_FALSE(HermiteCurve<2>::try_from_gltf(times, values, &error));
  CHECK(error.code == crspline::ErrorCode::point_not_finite);
  CHECK(error.index == 1);
  values[4].x = 0;
  values[5].x = std::numeric_limits<float>::quiet_NaN();  // out-tangent of key 1
  CHECK_FALSE(HermiteCurve<2>::try_from_gltf(times, values, &error));
  CHECK(error.code == crspline::ErrorCode::tangent_not_finite);
  CHECK(error.index == 1);
  values[5].x = 0;
  std::vector<float> const late{0, 2, 1};
  CHECK_FALSE(HermiteCurve<2>::try_from_gltf(late, values, &error));
  CHECK(error.code == crspline::ErrorCode::knots_not_increasing);
  CHECK(error.index == 2);
  CHECK(HermiteCurve<2>::try_from_gltf(times, values, &error).has_value());
}

TEST_CASE("HermiteCurve refuses bad tangents and knots, naming itself and the index",
          "[hermite][errors]") {
  std::vector<double> const k{0, 1, 2, 4};
  std::vector<glm::dvec3> const p{glm::dvec3(0), glm::dvec3(1), glm::dvec3(0, 2, 1), glm::dvec3(3)};
  std::vector<glm::dvec3> t(4, glm::dvec3(1));
  crspline::CurveError error;
  std::vector<glm::dvec3> const short_t(3, glm::dvec3(1));
  CHECK_FALSE(HermiteCurve<3, double>::try_create(k, p, short_t, &error));
  CHECK(error.code == crspline::ErrorCode::tangent_count_mismatch);
  CHECK(error.message() == "crspline::HermiteCurve: expected 4 tangents (one per point), got 3");
  t[2].z = std::numeric_limits<double>::quiet_NaN();
  CHECK_FALSE(HermiteCurve<3, double>::try_create(k, p, t, &error));
  CHECK(error.code == crspline::ErrorCode::tangent_not_finite);
  CHECK(error.index == 2);
  CHECK(error.count == 2);
  CHECK(crspline::test::contains(error.message(), "tangent 2 has a non-finite coordinate (z"));
  std::vector<glm::dvec3> const good(4, glm::dvec3(1));
  CHECK_FALSE(HermiteCurve<3, double>::try_create(k, p, t, good, &error));
  CHECK(error.code == crspline::ErrorCode::in_tangent_not_finite);
  CHECK(error.index == 2);
  CHECK_FALSE(HermiteCurve<3, double>::try_create(k, p, good, t, &error));
  CHECK(error.code == crspline::ErrorCode::tangent_not_finite);
  std::vector<double> const flat{0, 1, 1, 4};
  CHECK_FALSE(HermiteCurve<3, double>::try_create(flat, p, good, &error));
  CHECK(error.code == crspline::ErrorCode::knots_not_increasing);
  CHECK(crspline::test::contains(error.message(), "crspline::HermiteCurve: knot 2"));
  std::vector<double> const many{0, 1, 2, 3, 4, 5};
  CHECK_FALSE(HermiteCurve<3, double>::try_create(many, p, good, &error));
  CHECK(error.code == crspline::ErrorCode::knot_count_mismatch);
  std::vector<double> const one{0};
  std::vector<glm::dvec3> const p1{glm::dvec3(0)};
  CHECK_FALSE(
      HermiteCurve<3, double>::try_create(one, p1, std::span<glm::dvec3 const>(p1), &error));
  CHECK(error.code == crspline::ErrorCode::too_few_points);
  // The throwing constructor says the same.
  REQUIRE_FALSE(HermiteCurve<3, double>::try_create(flat, p, good, &error));
  CHECK(crspline::test::thrown_message([&] { HermiteCurve<3, double> c(flat, p, good); }) ==
        error.message());
}

TEMPLATE_TEST_CASE("A CatmullRomCurve is the HermiteCurve of its tangents, value for value",
                   "[hermite]", (Config<2, float>), (Config<3, double>)) {
  using T = typename TestType::T;
  using vec = typename TestType::vec;
  constexpr auto L = TestType::L;
  static_assert(std::is_base_of_v<HermiteCurve<L, T>, crspline::CatmullRomCurve<L, T>>);
  std::mt19937 rng(8);
  auto const p = crspline::test::random_points<L, T>(rng, 10);
  for (bool closed : {false, true}) {
    crspline::CatmullRomCurve<L, T> const cr(p, {.alpha = T(0.5), .closed = closed});
    HermiteCurve<L, T> const copy = cr.to_hermite();
    HermiteCurve<L, T> const rebuilt(cr.knots(), cr.points(), cr.tangents());
    REQUIRE(rebuilt.closed() == closed);
    std::vector<vec> a(257);
    std::vector<vec> b(257);
    std::vector<vec> c(257);
    cr.template sample<1>(a);
    copy.template sample<1>(b);
    rebuilt.template sample<1>(c);
    CHECK(a == b);
    CHECK(a == c);
    for (T x : {cr.t_min(), T(0.37) * cr.t_max(), cr.t_max()}) {
      CHECK(cr.template derivative<2>(x) == rebuilt.template derivative<2>(x));
    }
  }
}

TEST_CASE("Measured and the frame functions work on a HermiteCurve", "[hermite]") {
  // A quarter of the unit circle by a single Hermite segment: the classic
  // cubic approximation, tangents 4 (sqrt(2) - 1) = 1.657 long, which stays
  // within 2.7e-4 of the circle.
  std::vector<double> const k{0, 1};
  std::vector<glm::dvec3> const p{glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0)};
  double const s = 4 * (std::sqrt(2.0) - 1);
  std::vector<glm::dvec3> const t{glm::dvec3(0, s, 0), glm::dvec3(-s, 0, 0)};
  crspline::Measured<HermiteCurve<3, double>> const m(HermiteCurve<3, double>(k, p, t));
  // The midpoint rule on the speed, 4096 points (error about 1e-8).
  double reference = 0;
  for (int i = 0; i < 4096; ++i) {
    double const x = (i + 0.5) / 4096;
    reference += glm::length(m.derivative(x)) / 4096;
  }
  CHECK(std::fabs(m.length() - reference) < 1e-7);
  CHECK(std::fabs(m.length() - 3.14159265358979 / 2) < 1e-3);
  auto const closest = m.closest(glm::dvec3(2, 2, 0));
  CHECK(std::fabs(closest.parameter - 0.5) < 1e-9);  // by symmetry
  CHECK(std::fabs(crspline::curvature(m, 0.5) - 1) < 0.01);
}
