// Per-key interpolation (HermiteCurve with one Interpolation per key) and the
// glTF 2.0 STEP, LINEAR and CUBICSPLINE samplers for vectors, each against
// its definition written here: the held key, the straight line between keys,
// the seed's Hermite basis, and the glTF specification's formulas, with the
// segment found by std::upper_bound over the knots.
#include <crspline/crspline.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <random>
#include <span>
#include <vector>

#include "reference.hpp"
#include "test_framework.hpp"

using crspline::HermiteCurve;
using crspline::Interpolation;
using crspline::detail::Layout;
using crspline::test::near;
using crspline::test::str;

namespace {

template <glm::length_t L, typename T>
struct Keys {
  std::vector<T> knots;
  std::vector<glm::vec<L, T>> points;
  std::vector<glm::vec<L, T>> in;
  std::vector<glm::vec<L, T>> out;
  std::vector<Interpolation> modes;
};

template <glm::length_t L, typename T>
Keys<L, T> random_keys(std::mt19937& rng, std::size_t n) {
  std::uniform_real_distribution<T> u(T(-2), T(2));
  std::uniform_real_distribution<T> step(T(0.1), T(1.5));
  std::uniform_int_distribution<int> mode(0, 2);
  Keys<L, T> k;
  T x = u(rng);
  for (std::size_t i = 0; i < n; ++i) {
    glm::vec<L, T> p;
    glm::vec<L, T> a;
    glm::vec<L, T> b;
    for (glm::length_t c = 0; c < L; ++c) {
      p[c] = u(rng);
      a[c] = u(rng);
      b[c] = u(rng);
    }
    k.knots.push_back(x);
    k.points.push_back(p);
    k.in.push_back(a);
    k.out.push_back(b);
    k.modes.push_back(static_cast<Interpolation>(mode(rng)));
    x += step(rng);
  }
  return k;
}

// The definition at x inside [knots.front(), knots.back()]: derivative Order.
template <int Order, glm::length_t L, typename T>
glm::vec<L, T> definition(Keys<L, T> const& k, T x) {
  std::size_t const segments = k.knots.size() - 1;
  auto const above = std::upper_bound(k.knots.begin(), k.knots.end(), x);
  std::size_t const j =
      std::min<std::size_t>(static_cast<std::size_t>(above - k.knots.begin()), segments) - 1;
  T const h = k.knots[j + 1] - k.knots[j];
  T const u = (x - k.knots[j]) / h;
  glm::vec<L, T> const& p0 = k.points[j];
  glm::vec<L, T> const& p1 = k.points[j + 1];
  switch (k.modes[j]) {
    case Interpolation::constant:
      if constexpr (Order == 0) {
        return x == k.knots.back() ? p1 : p0;
      } else {
        return glm::vec<L, T>(T(0));
      }
    case Interpolation::linear:
      if constexpr (Order == 0) {
        return (T(1) - u) * p0 + u * p1;
      } else if constexpr (Order == 1) {
        return (p1 - p0) / h;
      } else {
        return glm::vec<L, T>(T(0));
      }
    default: {
      T scale(1);
      for (int i = 0; i < Order; ++i) {
        scale /= h;
      }
      return scale * crspline::test::seed_hermite<Order>(p0, h * k.out[j], p1, h * k.in[j + 1], u);
    }
  }
}

template <int Order, glm::length_t L, typename T>
void check_order(HermiteCurve<L, T> const& curve, Keys<L, T> const& k, std::vector<T> const& xs) {
  T const tol = T(256) * std::numeric_limits<T>::epsilon() * T(Order == 0 ? 8 : 64);
  std::vector<glm::vec<L, T>> batch(xs.size());
  curve.template evaluate<Order>(xs, batch);
  crspline::Cursor cursor;
  for (std::size_t i = 0; i < xs.size(); ++i) {
    glm::vec<L, T> const want = definition<Order>(k, xs[i]);
    glm::vec<L, T> const got = curve.template derivative<Order>(xs[i]);
    INFO("order " << Order << " x = " << xs[i] << " want " << str(want) << " got " << str(got));
    T const scaled = tol * (T(1) + crspline::test::max_abs(want));
    CHECK(near(got, want, scaled));
    CHECK(near(batch[i], want, scaled));
    CHECK(crspline::test::same_bits(curve.template derivative<Order>(xs[i], cursor), got));
  }
}

template <glm::length_t L, typename T>
void check_against_definition(HermiteCurve<L, T> const& curve, Keys<L, T> const& k,
                              std::mt19937& rng) {
  std::uniform_real_distribution<T> u(k.knots.front(), k.knots.back());
  std::vector<T> xs(600);
  for (T& x : xs) {
    x = u(rng);
  }
  // Every knot, and the parameter just before each but the first.
  for (std::size_t j = 0; j < k.knots.size(); ++j) {
    xs.push_back(k.knots[j]);
    if (j > 0) {
      xs.push_back(std::nextafter(k.knots[j], -std::numeric_limits<T>::infinity()));
    }
  }
  for (bool sorted : {false, true}) {
    if (sorted) {
      std::sort(xs.begin(), xs.end());
    }
    check_order<0>(curve, k, xs);
    check_order<1>(curve, k, xs);
    check_order<2>(curve, k, xs);
    check_order<3>(curve, k, xs);
  }
}

}  // namespace

TEMPLATE_TEST_CASE("per-key modes follow their definitions, in both layouts", "[interpolation]",
                   (crspline::test::Config<1, float>), (crspline::test::Config<3, float>),
                   (crspline::test::Config<3, double>), (crspline::test::Config<4, double>)) {
  constexpr glm::length_t L = TestType::L;
  using T = typename TestType::T;
  std::mt19937 rng(23);
  for (std::size_t n : {std::size_t{2}, std::size_t{3}, std::size_t{40}, std::size_t{300}}) {
    Keys<L, T> const k = random_keys<L, T>(rng, n);
    HermiteCurve<L, T> const curve(k.knots, k.points, k.in, k.out, k.modes);
    for (Layout layout : {Layout::in_cache, Layout::compact}) {
      INFO("n = " << n << (layout == Layout::compact ? " compact" : " in cache"));
      HermiteCurve<L, T> const c = crspline::detail::with_layout(curve, layout);
      for (std::size_t j = 0; j + 1 < n; ++j) {
        CHECK(c.interpolation(j) == k.modes[j]);
      }
      check_against_definition(c, k, rng);
    }
  }
}

TEST_CASE("a held segment steps at the next knot: right-continuous, the last key at t_max",
          "[interpolation]") {
  std::vector<float> const knots{0, 1, 2};
  std::vector<glm::vec2> const points{{0, 0}, {1, 2}, {3, -1}};
  std::vector<glm::vec2> const zero(3, glm::vec2(9, 9));  // tangents a held curve ignores
  std::vector<Interpolation> const held(3, Interpolation::constant);
  HermiteCurve<2> const curve(knots, points, zero, zero, held);
  CHECK(curve.position(0.0f) == points[0]);
  CHECK(curve.position(std::nextafter(1.0f, 0.0f)) == points[0]);
  CHECK(curve.position(1.0f) == points[1]);
  CHECK(curve.position(1.999f) == points[1]);
  CHECK(curve.position(2.0f) == points[2]);
  CHECK(curve.position(5.0f) == points[2]);   // held after the end
  CHECK(curve.position(-5.0f) == points[0]);  // and before the start
  CHECK(curve.derivative(0.5f) == glm::vec2(0));
  CHECK(curve.out_tangents()[0] == glm::vec2(0));  // the segment's own tangents are reported
  std::vector<glm::vec2> sampled(5);
  curve.sample(sampled);
  std::vector<glm::vec2> const want{points[0], points[0], points[1], points[1], points[2]};
  CHECK(sampled == want);
}

TEST_CASE("mixed curves: Beziers, flatten and arc length follow each segment's mode",
          "[interpolation]") {
  std::vector<double> const knots{0, 1, 3, 4};
  std::vector<glm::dvec2> const points{{0, 0}, {1, 0}, {1, 2}, {4, 6}};
  std::vector<glm::dvec2> const tangents{{1, 1}, {1, 1}, {0, 3}, {1, 0}};
  std::vector<Interpolation> const modes{Interpolation::constant, Interpolation::linear,
                                         Interpolation::cubic, Interpolation::cubic};
  HermiteCurve<2, double> const curve(knots, points, tangents, tangents, modes);
  auto const beziers = curve.to_beziers();
  REQUIRE(beziers.size() == 3);
  for (glm::dvec2 const& b : beziers[0]) {
    CHECK(b == points[0]);  // a held segment is its key four times
  }
  // A straight Bezier at thirds of the chord.
  CHECK(near(beziers[1][1], points[1] + (points[2] - points[1]) / 3.0, 1e-15));
  CHECK(near(beziers[1][2], points[1] + 2.0 * (points[2] - points[1]) / 3.0, 1e-15));

  std::vector<glm::dvec2> const line = curve.flatten(1e-3);
  // The held key, then the jump: point 1 follows point 0 directly.
  REQUIRE(line.size() > 4);
  CHECK(line[0] == points[0]);
  auto const jump = std::find(line.begin(), line.end(), points[1]);
  REQUIRE(jump != line.end());
  CHECK(*(jump - 1) == points[0]);
  CHECK(std::find(line.begin(), line.end(), points[2]) != line.end());
  CHECK(line.back() == points[3]);

  // Arc length: nothing on the held segment, the chord on the linear one,
  // and the cubic one by a fine polyline of the seed's basis.
  crspline::Measured const measured(curve);
  double cubic = 0;
  glm::dvec2 previous = points[2];
  for (int i = 1; i <= 200000; ++i) {
    double const u = i / 200000.0;
    glm::dvec2 const p =
        crspline::test::seed_hermite<0>(points[2], tangents[2], points[3], tangents[3], u);
    cubic += glm::length(p - previous);
    previous = p;
  }
  CHECK(measured.length(0.0, 1.0) == 0.0);
  CHECK(std::fabs(measured.length(1.0, 3.0) - 2.0) < 1e-12);
  CHECK(std::fabs(measured.length() - (2.0 + cubic)) < 1e-8);
}

TEST_CASE("rotation-minimizing frames stay finite and orthonormal across held segments",
          "[interpolation][frames]") {
  std::vector<float> const knots{0, 1, 2, 3};
  std::vector<glm::vec3> const points{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {2, 1, 1}};
  std::vector<glm::vec3> const tangents{{1, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 0, 1}};
  std::vector<Interpolation> const modes{Interpolation::cubic, Interpolation::constant,
                                         Interpolation::cubic, Interpolation::cubic};
  HermiteCurve<3> const curve(knots, points, tangents, tangents, modes);
  std::vector<crspline::Frame<float>> frames(61);
  crspline::rotation_minimizing_frames(curve, std::span<crspline::Frame<float>>(frames),
                                       glm::vec3(0, 0, 1));
  for (crspline::Frame<float> const& f : frames) {
    INFO("tangent " << str(f.tangent) << " normal " << str(f.normal));
    REQUIRE(crspline::detail::all_finite(f.tangent));
    CHECK(std::fabs(glm::length(f.tangent) - 1.0f) < 1e-4f);
    CHECK(std::fabs(glm::length(f.normal) - 1.0f) < 1e-4f);
    CHECK(std::fabs(glm::dot(f.tangent, f.normal)) < 1e-4f);
  }
}

TEST_CASE("per-key modes are checked: one per key, each a mode", "[interpolation][errors]") {
  std::vector<float> const knots{0, 1, 2};
  std::vector<glm::vec2> const points{{0, 0}, {1, 2}, {3, -1}};
  std::vector<glm::vec2> const t(3, glm::vec2(0));
  crspline::CurveError error;
  std::vector<Interpolation> two(2, Interpolation::linear);
  CHECK_FALSE(HermiteCurve<2>::try_create(knots, points, t, t, two, &error));
  CHECK(error.code == crspline::ErrorCode::mode_count_mismatch);
  CHECK(crspline::test::contains(error.message(),
                                 "crspline::HermiteCurve: expected 3 interpolation modes (one per "
                                 "key), got 2"));
  std::vector<Interpolation> bad(3, Interpolation::linear);
  bad[1] = static_cast<Interpolation>(7);
  CHECK_FALSE(HermiteCurve<2>::try_create(knots, points, t, t, bad, &error));
  CHECK(error.code == crspline::ErrorCode::mode_not_valid);
  CHECK(error.index == 1);
  CHECK(crspline::test::contains(error.message(), "key 1: interpolation mode 7"));
  CHECK_THROWS_AS(HermiteCurve<2>(knots, points, t, t, bad), crspline::InvalidCurveError);
  std::vector<glm::vec2> nan_tangent = t;
  nan_tangent[2].y = std::numeric_limits<float>::quiet_NaN();
  CHECK_FALSE(HermiteCurve<2>::try_create(knots, points, t, nan_tangent, two, &error));
  CHECK(error.code == crspline::ErrorCode::mode_count_mismatch);
  std::vector<Interpolation> const three(3, Interpolation::cubic);
  CHECK_FALSE(HermiteCurve<2>::try_create(knots, points, t, nan_tangent, three, &error));
  CHECK(error.code == crspline::ErrorCode::tangent_not_finite);
  CHECK(error.index == 2);
}

// ---- glTF 2.0 samplers for vectors ------------------------------------------

namespace {

// The specification's interpolation of a vector sampler at time t (inside the
// key range): STEP holds v_k, LINEAR is (1 - u) v_k + u v_(k+1), CUBICSPLINE
// the Hermite formula with td times the out- and in-tangents.
glm::dvec3 gltf_spec(std::vector<double> const& times, std::vector<glm::dvec3> const& values,
                     Interpolation mode, double t) {
  std::size_t const keys = times.size();
  if (t >= times.back()) {
    return mode == Interpolation::cubic ? values[3 * (keys - 1) + 1] : values[keys - 1];
  }
  std::size_t k = 0;
  while (times[k + 1] <= t) {
    ++k;
  }
  double const td = times[k + 1] - times[k];
  double const u = (t - times[k]) / td;
  switch (mode) {
    case Interpolation::constant:
      return values[k];
    case Interpolation::linear:
      return (1 - u) * values[k] + u * values[k + 1];
    default: {
      glm::dvec3 const& vk = values[3 * k + 1];
      glm::dvec3 const& bk = values[3 * k + 2];
      glm::dvec3 const& ak1 = values[3 * (k + 1)];
      glm::dvec3 const& vk1 = values[3 * (k + 1) + 1];
      double const u2 = u * u;
      double const u3 = u2 * u;
      return (2 * u3 - 3 * u2 + 1) * vk + td * (u3 - 2 * u2 + u) * bk + (-2 * u3 + 3 * u2) * vk1 +
             td * (u3 - u2) * ak1;
    }
  }
}

}  // namespace

TEST_CASE("from_gltf plays STEP, LINEAR and CUBICSPLINE vector samplers as the specification",
          "[interpolation][gltf]") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-3, 3);
  std::vector<double> times{0.25};
  for (int k = 1; k < 12; ++k) {
    times.push_back(times.back() + 0.05 + (u(rng) + 3) / 6);
  }
  for (Interpolation mode :
       {Interpolation::constant, Interpolation::linear, Interpolation::cubic}) {
    std::size_t const per_key = mode == Interpolation::cubic ? 3 : 1;
    std::vector<glm::dvec3> values(per_key * times.size());
    for (glm::dvec3& v : values) {
      v = {u(rng), u(rng), u(rng)};
    }
    auto const curve = HermiteCurve<3, double>::from_gltf(times, values, mode);
    for (int i = 0; i <= 2000; ++i) {
      double const t = times.front() - 0.5 + (times.back() - times.front() + 1.0) * i / 2000.0;
      double const inside = std::clamp(t, times.front(), times.back());
      glm::dvec3 const want = gltf_spec(times, values, mode, inside);
      INFO("mode " << static_cast<int>(mode) << " t = " << t);
      CHECK(near(curve.position(t), want, 1e-13));
    }
    for (std::size_t k = 0; k < times.size(); ++k) {
      CHECK(curve.position(times[k]) == values[per_key * k + (per_key == 3 ? 1 : 0)]);
    }
  }
}

TEST_CASE("a one-key glTF sampler is a constant", "[interpolation][gltf]") {
  std::vector<float> const time{0.5f};
  std::vector<glm::vec3> const value{{1, 2, 3}};
  std::vector<glm::vec3> const cubic{{9, 9, 9}, {1, 2, 3}, {-9, 9, -9}};
  for (Interpolation mode : {Interpolation::constant, Interpolation::linear}) {
    auto const curve = HermiteCurve<3>::from_gltf(time, value, mode);
    CHECK(curve.t_min() == 0.5f);
    for (float t : {-1.0f, 0.5f, 0.75f, 3.0f}) {
      CHECK(curve.position(t) == value[0]);
      CHECK(curve.derivative(t) == glm::vec3(0));
    }
  }
  auto const curve = HermiteCurve<3>::from_gltf(time, cubic);
  CHECK(curve.position(0.9f) == value[0]);
}

TEST_CASE("from_gltf refuses samplers glTF does not allow, naming the key",
          "[interpolation][gltf]") {
  std::vector<float> const times{0, 1, 2};
  std::vector<glm::vec3> const values(3, glm::vec3(1));
  crspline::CurveError error;
  CHECK_FALSE(HermiteCurve<3>::try_from_gltf(times, std::span<glm::vec3 const>(values.data(), 2),
                                             Interpolation::linear, &error));
  CHECK(error.code == crspline::ErrorCode::value_count_mismatch);
  CHECK(crspline::test::contains(error.message(),
                                 "crspline::from_gltf: expected 3 values (1 for each key), got 2"));
  CHECK_FALSE(
      HermiteCurve<3>::try_from_gltf(times, values, Interpolation::cubic, &error));  // 3 per key
  CHECK(crspline::test::contains(error.message(), "expected 9 values (in-tangent"));
  std::vector<float> const unordered{0, 2, 1};
  CHECK_FALSE(HermiteCurve<3>::try_from_gltf(unordered, values, Interpolation::constant, &error));
  CHECK(error.code == crspline::ErrorCode::knots_not_increasing);
  CHECK(error.index == 2);
  std::vector<glm::vec3> nan_value = values;
  nan_value[1].z = std::numeric_limits<float>::quiet_NaN();
  CHECK_FALSE(HermiteCurve<3>::try_from_gltf(times, nan_value, Interpolation::linear, &error));
  CHECK(error.code == crspline::ErrorCode::point_not_finite);
  CHECK(error.index == 1);
  CHECK_FALSE(HermiteCurve<3>::try_from_gltf(std::span<float const>(), std::span<glm::vec3 const>(),
                                             Interpolation::linear, &error));
  CHECK(error.code == crspline::ErrorCode::value_count_mismatch);
  CHECK_THROWS_AS(HermiteCurve<3>::from_gltf(unordered, values, Interpolation::linear),
                  crspline::InvalidCurveError);
}
