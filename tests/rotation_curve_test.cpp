// RotationCurve against independent references: glm::squad with
// glm::intermediate on uniform knots, slerp for two keys, central
// differences of the orientation for the angular velocity (and of the
// angular velocity for the acceleration), the key-frame rule written out
// with GLM's own log, sign invariance, wrapping, and the closed form of a
// rotation about one fixed axis (a 1D Catmull-Rom curve of the angle).

#define GLM_ENABLE_EXPERIMENTAL  // glm::squad, glm::intermediate (gtx)
#include <cmath>
#include <cstddef>
#include <limits>
#include <random>
#include <span>
#include <type_traits>
#include <vector>

#include <crspline/catmull_rom_curve.hpp>
#include <crspline/frames.hpp>
#include <crspline/path_orientation.hpp>
#include <crspline/pchip.hpp>
#include <crspline/rotation_curve.hpp>
#include <glm/gtc/constants.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/quaternion.hpp>

#include "test_framework.hpp"

using crspline::RotationCurve;

namespace {

template <typename T>
std::vector<glm::qua<T>> random_keys(std::mt19937& rng, std::size_t n, T spread = T(1)) {
  std::normal_distribution<T> g;
  std::vector<glm::qua<T>> keys;
  glm::qua<T> q(T(1), T(0), T(0), T(0));
  for (std::size_t i = 0; i < n; ++i) {
    // Steps of moderate size, so that consecutive keys are less than pi apart.
    glm::vec<3, T> const axis = glm::normalize(glm::vec<3, T>(g(rng), g(rng), g(rng)));
    q = glm::normalize(glm::angleAxis(spread * (T(0.3) + std::fabs(g(rng))), axis) * q);
    // Random signs: the curve must not care.
    keys.push_back(g(rng) < 0 ? -q : q);
  }
  return keys;
}

// Same rotation: q == +-r.
template <typename T>
T rotation_distance(glm::qua<T> const& a, glm::qua<T> const& b) {
  return std::min(glm::length(a - b), glm::length(a + b));
}

// The rotation vector of r (angle times axis), from GLM's functions.
template <typename T>
glm::vec<3, T> rotation_vector(glm::qua<T> r) {
  if (r.w < T(0)) {
    r = -r;
  }
  return glm::axis(r) * glm::angle(r);
}

// omega by a central difference: the rotation from q(x - e) to q(x + e) in
// the world frame, over 2e.
template <typename T>
glm::vec<3, T> omega_by_difference(RotationCurve<T> const& c, T x, T e) {
  glm::qua<T> const r = c.orientation(x + e) * glm::inverse(c.orientation(x - e));
  glm::qua<T> const s = r.w < T(0) ? -r : r;
  glm::vec<3, T> const v(s.x, s.y, s.z);
  T const len = glm::length(v);
  glm::vec<3, T> const rv = len > T(0) ? v * (T(2) * std::atan2(len, s.w) / len) : v;
  return rv / (T(2) * e);
}

}  // namespace

TEST_CASE("On uniform knots a RotationCurve is glm::squad with glm::intermediate", "[rotation]") {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 20; ++trial) {
    auto const keys = random_keys<double>(rng, 7);
    RotationCurve<double> const curve(keys);
    auto const q = curve.keys();  // normalized, hemisphere-consistent
    for (std::size_t j = 0; j + 1 < q.size(); ++j) {
      // An open curve's end key stands in for its missing neighbour.
      glm::dquat const s0 = glm::intermediate(q[j == 0 ? 0 : j - 1], q[j], q[j + 1]);
      glm::dquat const s1 = glm::intermediate(q[j], q[j + 1], q[std::min(j + 2, q.size() - 1)]);
      for (double t : {0.0, 0.13, 0.5, 0.71, 0.999}) {
        glm::dquat const want = glm::squad(q[j], q[j + 1], s0, s1, t);
        glm::dquat const got = curve.orientation(double(j) + t);
        INFO("trial " << trial << " segment " << j << " t " << t);
        CHECK(glm::length(got - want) < 1e-12);
      }
    }
  }
}

TEST_CASE("Two keys: slerp with kappa = 1, and the slerp arc for other kappa", "[rotation]") {
  glm::dquat const a = glm::angleAxis(0.3, glm::normalize(glm::dvec3(1, 2, 0)));
  glm::dquat const b = glm::angleAxis(2.1, glm::normalize(glm::dvec3(-1, 0.5, 1)));
  std::vector<glm::dquat> const keys{a, b};
  RotationCurve<double> const exact(keys, {.kappa = 1.0});
  RotationCurve<double> const eased(keys);
  glm::dvec3 const axis = glm::normalize(rotation_vector(glm::inverse(a) * b));
  for (double t = 0; t <= 1.0; t += 0.0625) {
    CHECK(glm::length(exact.orientation(t) - glm::slerp(a, b, t)) < 1e-12);
    // Constant angular speed with kappa = 1.
    CHECK(std::fabs(glm::length(exact.angular_velocity(t)) - glm::angle(glm::inverse(a) * b)) <
          1e-12);
    // On the arc: the body rotation from a is about the one axis.
    glm::dvec3 const v = rotation_vector(glm::inverse(a) * eased.orientation(t));
    CHECK(glm::length(glm::cross(v, axis)) < 1e-12);
  }
}

TEMPLATE_TEST_CASE("Angular velocity and acceleration are the derivatives of the orientation",
                   "[rotation]", float, double) {
  using T = TestType;
  std::mt19937 rng(11);
  std::normal_distribution<T> g;
  for (bool closed : {false, true}) {
    std::size_t const n = 8;
    auto const keys = random_keys<T>(rng, n);
    auto const knots =
        crspline::test::random_knots<T>(rng, closed ? n + 1 : n, T(-1), T(0.4), T(2));
    RotationCurve<T> const curve(knots, keys, {.kappa = T(0.6), .closed = closed});
    T const e = std::is_same_v<T, float> ? T(1e-2) : T(1e-5);
    T const tol = std::is_same_v<T, float> ? T(2e-2) : T(1e-7);
    for (std::size_t j = 0; j + 1 < knots.size(); ++j) {
      for (T u : {T(0.2), T(0.5), T(0.8)}) {
        T const x = knots[j] + u * (knots[j + 1] - knots[j]);
        glm::vec<3, T> const omega = curve.angular_velocity(x);
        INFO("closed " << closed << " segment " << j << " u " << u);
        CHECK(glm::length(omega - omega_by_difference(curve, x, e)) <
              tol * (T(1) + glm::length(omega)));
        glm::vec<3, T> const alpha =
            (curve.angular_velocity(x + e) - curve.angular_velocity(x - e)) / (T(2) * e);
        CHECK(glm::length(curve.angular_acceleration(x) - alpha) <
              T(10) * tol * (T(1) + glm::length(alpha)));
        CHECK(std::fabs(glm::length(curve.orientation(x)) - T(1)) <
              T(8) * std::numeric_limits<T>::epsilon());
      }
    }
  }
}

TEST_CASE("At every key: the key itself, and the key-frame rule's angular velocity from both sides",
          "[rotation]") {
  std::mt19937 rng(23);
  for (bool closed : {false, true}) {
    std::size_t const n = 9;
    auto const keys = random_keys<double>(rng, n);
    auto const x = crspline::test::random_knots<double>(rng, closed ? n + 1 : n, 0.0, 0.3, 2.0);
    double const kappa = 0.45;
    RotationCurve<double> const curve(x, keys, {.kappa = kappa, .closed = closed});
    auto const q = curve.keys();
    for (std::size_t j = 0; j < n; ++j) {
      CHECK(rotation_distance(curve.orientation(x[j]), glm::normalize(keys[j])) < 1e-15);
      // The rule, with GLM's log: body rate 4 kappa (L+ - L-) / (x(j+1) - x(j-1)),
      // L the half-angle logs; the ends kappa 2 L / h.
      auto const rel = [&](std::size_t from, std::size_t to) {
        glm::dquat r = glm::inverse(q[from]) * q[to];
        return r.w < 0 ? -r : r;
      };
      auto const half_log = [&](glm::dquat const& r) {
        glm::dquat const l = glm::log(r);
        return glm::dvec3(l.x, l.y, l.z);
      };
      glm::dvec3 body;
      if (!closed && j == 0) {
        body = kappa * 2.0 * half_log(rel(0, 1)) / (x[1] - x[0]);
      } else if (!closed && j == n - 1) {
        body = kappa * 2.0 * half_log(rel(n - 2, n - 1)) / (x[n - 1] - x[n - 2]);
      } else {
        std::size_t const prev = j == 0 ? n - 1 : j - 1;
        std::size_t const next = (j + 1) % n;
        double const before = j == 0 ? x[n] - x[n - 1] : x[j] - x[j - 1];
        double const span = before + (x[j + 1] - x[j]);
        body = 4.0 * kappa * (half_log(rel(j, next)) - half_log(rel(j, prev))) / span;
      }
      glm::dvec3 const world = q[j] * body;  // rotate into the world frame
      INFO("closed " << closed << " key " << j);
      CHECK(glm::length(curve.angular_velocity(x[j]) - world) < 1e-10 * (1 + glm::length(world)));
      if (j > 0) {
        // From the left: the previous segment at its end.
        double const left = std::nextafter(x[j], -1e300);
        CHECK(glm::length(curve.angular_velocity(left) - world) < 1e-6 * (1 + glm::length(world)));
      }
    }
    if (closed) {
      // C1 across the seam: the end of the last segment meets the start.
      double const end = std::nextafter(x[n], -1e300);
      CHECK(rotation_distance(curve.orientation(end), curve.orientation(x[0])) < 1e-9);
      CHECK(glm::length(curve.angular_velocity(end) - curve.angular_velocity(x[0])) < 1e-6);
      // Wrapping by the period.
      double const period = x[n] - x[0];
      CHECK(rotation_distance(curve.orientation(x[2] + 0.3 + 3 * period),
                              curve.orientation(x[2] + 0.3)) < 1e-12);
    }
  }
}

TEST_CASE("Flipping the sign of any key changes no rotation", "[rotation]") {
  std::mt19937 rng(31);
  auto keys = random_keys<double>(rng, 6);
  RotationCurve<double> const base(keys);
  for (std::size_t j = 0; j < keys.size(); ++j) {
    auto flipped = keys;
    flipped[j] = -flipped[j];
    RotationCurve<double> const other(flipped);
    for (double x = 0; x <= 5; x += 0.1) {
      CHECK(rotation_distance(base.orientation(x), other.orientation(x)) < 1e-14);
      CHECK(glm::length(base.angular_velocity(x) - other.angular_velocity(x)) < 1e-12);
    }
  }
}

TEST_CASE("A rotation about one axis is the Catmull-Rom curve of its angle", "[rotation]") {
  glm::dvec3 const axis = glm::normalize(glm::dvec3(0.3, -1, 0.5));
  std::vector<double> const knots{0, 0.5, 1.7, 2.0, 3.1, 4.0};
  std::vector<double> const angles{0.1, 1.2, 0.4, 2.9, 2.0, -0.5};
  std::vector<glm::dquat> keys;
  std::vector<glm::dvec1> angle_points;
  for (double a : angles) {
    keys.push_back(glm::angleAxis(a, axis));
    angle_points.emplace_back(a);
  }
  RotationCurve<double> const curve(knots, keys, {.kappa = 0.5});
  crspline::CatmullRomCurve<1, double> const angle(knots, angle_points);
  for (double x = 0; x <= 4.0; x += 0.05) {
    glm::dquat const want = glm::angleAxis(angle.position(x).x, axis);
    INFO("x " << x);
    CHECK(rotation_distance(curve.orientation(x), want) < 1e-13);
    CHECK(glm::length(curve.angular_velocity(x) - angle.derivative(x).x * axis) < 1e-12);
    CHECK(glm::length(curve.angular_acceleration(x) - angle.derivative<2>(x).x * axis) < 1e-9);
  }
}

TEST_CASE("RotationCurve refuses bad keys and options; NaN gives NaN", "[rotation][errors]") {
  crspline::CurveError e;
  std::vector<glm::quat> keys{glm::quat(1, 0, 0, 0), glm::quat(0, 1, 0, 0), glm::quat(0, 0, 1, 0)};
  keys[1].y = std::numeric_limits<float>::infinity();
  CHECK_FALSE(RotationCurve<float>::try_create(keys, {}, &e));
  CHECK(e.code == crspline::ErrorCode::key_not_finite);
  CHECK(e.message() == "crspline::RotationCurve: key 1 has a non-finite component (y = inf)");
  keys[1] = glm::quat(0, 0, 0, 0);
  CHECK_FALSE(RotationCurve<float>::try_create(keys, {}, &e));
  CHECK(e.code == crspline::ErrorCode::key_zero_length);
  CHECK(e.index == 1);
  keys[1] = glm::quat(0, 3, 0, 0);  // not unit: normalized
  CHECK_FALSE(RotationCurve<float>::try_create(keys, {.alpha = 0.5f}, &e));
  CHECK(e.code == crspline::ErrorCode::alpha_with_rotations);
  CHECK_FALSE(RotationCurve<float>::try_create(std::span(keys).first(2), {.closed = true}, &e));
  CHECK(e.code == crspline::ErrorCode::too_few_points);
  std::vector<float> const knots{0, 1, 1};
  CHECK_FALSE(RotationCurve<float>::try_create(knots, keys, {}, &e));
  CHECK(e.code == crspline::ErrorCode::knots_not_increasing);
  CHECK(crspline::test::thrown_message([&] { RotationCurve<float> c(knots, keys); }) ==
        e.message());
  // Knots whose span overflows (each step is finite) are refused, not evaluated to NaN.
  std::vector<float> const wide{-3e38f, 0.0f, 3e38f};
  CHECK_FALSE(RotationCurve<float>::try_create(wide, keys, {}, &e));
  CHECK(e.code == crspline::ErrorCode::not_representable);
  RotationCurve<float> const curve(keys);
  CHECK(glm::length(curve.orientation(1.0f) - glm::quat(0, 1, 0, 0)) == 0.0f);
  float const nan = std::numeric_limits<float>::quiet_NaN();
  CHECK(std::isnan(curve.orientation(nan).w));
  CHECK(std::isnan(curve.angular_velocity(nan).x));
  CHECK(std::isnan(curve.angular_acceleration(nan).z));
  // Clamped outside the domain.
  CHECK(curve.orientation(-5.0f) == curve.orientation(0.0f));
  CHECK(curve.orientation(9.0f) == curve.orientation(2.0f));
  // Copies evaluate alike; a moved-from curve gives NaN.
  RotationCurve<float> copy = curve;
  CHECK(copy.orientation(0.7f) == curve.orientation(0.7f));
  RotationCurve<float> moved = std::move(copy);
  CHECK(moved.orientation(0.7f) == curve.orientation(0.7f));
  CHECK(std::isnan(copy.orientation(0.7f).x));  // NOLINT(bugprone-use-after-move)
  std::vector<float> xs{0.0f, 0.5f, 2.0f};
  std::vector<glm::quat> out(3);
  curve.evaluate(xs, out);
  CHECK(out[1] == curve.orientation(0.5f));
  std::vector<glm::quat> many(5);
  curve.sample(many);
  CHECK(many[4] == curve.orientation(2.0f));
  CHECK(many[2] == curve.orientation(1.0f));
}

TEST_CASE(
    "path_orientation: the rotation-minimizing frames as quaternions, rolled about the tangent",
    "[rotation][frames]") {
  // A closed, tilted loop: its frames twist, and the seam must close.
  std::vector<glm::dvec3> points;
  for (int i = 0; i < 12; ++i) {
    double const a = 6.283185307179586 * i / 12;
    points.emplace_back(3 * std::cos(a), 2 * std::sin(a), std::sin(2 * a));
  }
  crspline::CatmullRomCurve<3, double> const loop(points, {.alpha = 0.5, .closed = true});
  std::size_t const n = 97;
  std::vector<double> xs(n);
  for (std::size_t i = 0; i < n; ++i) {
    xs[i] = loop.t_min() + (loop.t_max() - loop.t_min()) * double(i) / double(n - 1);
  }
  xs.back() = loop.t_max();
  std::vector<crspline::Frame<double>> frames(n);
  crspline::rotation_minimizing_frames(loop, std::span<double const>(xs),
                                       std::span<crspline::Frame<double>>(frames));
  std::vector<glm::dquat> plain(n);
  crspline::path_orientation(loop, std::span<double const>(xs), std::span<glm::dquat>(plain));
  // A constant roll of 0.4 rad, from a two-key PCHIP channel.
  std::vector<double> const ends{loop.t_min(), loop.t_max()};
  std::vector<glm::dvec1> const angle{glm::dvec1(0.4), glm::dvec1(0.4)};
  auto const roll = crspline::pchip(ends, angle);
  std::vector<glm::dquat> rolled(n);
  crspline::path_orientation(loop, std::span<double const>(xs), std::span<glm::dquat>(rolled),
                             roll);
  glm::dquat const to_minus_z = glm::angleAxis(-glm::half_pi<double>(), glm::dvec3(0, 1, 0));
  for (std::size_t i = 0; i < n; ++i) {
    crspline::Frame<double> const& f = frames[i];
    INFO("sample " << i);
    CHECK(glm::length(plain[i] * glm::dvec3(1, 0, 0) - f.tangent) < 1e-12);
    CHECK(glm::length(plain[i] * glm::dvec3(0, 1, 0) - f.normal) < 1e-12);
    CHECK(glm::length(plain[i] * glm::dvec3(0, 0, 1) - f.binormal) < 1e-12);
    // The documented mapping for -Z-forward, Y-up engines.
    CHECK(glm::length((plain[i] * to_minus_z) * glm::dvec3(0, 0, -1) - f.tangent) < 1e-12);
    CHECK(glm::length((plain[i] * to_minus_z) * glm::dvec3(0, 1, 0) - f.normal) < 1e-12);
    // Rolled: forward unchanged, up turned towards the binormal.
    CHECK(glm::length(rolled[i] * glm::dvec3(1, 0, 0) - f.tangent) < 1e-12);
    glm::dvec3 const up = std::cos(0.4) * f.normal + std::sin(0.4) * f.binormal;
    CHECK(glm::length(rolled[i] * glm::dvec3(0, 1, 0) - up) < 1e-12);
  }
  // On a loop sampled from t_min to t_max, the last orientation meets the first.
  CHECK(rotation_distance(plain.front(), plain.back()) < 1e-9);
  std::vector<glm::dquat> wrong(n - 1);
  CHECK(crspline::test::contains(crspline::test::thrown_message([&] {
                                   crspline::path_orientation(loop, std::span<double const>(xs),
                                                              std::span<glm::dquat>(wrong));
                                 }),
                                 "path_orientation"));
}
