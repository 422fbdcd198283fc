// TimedPath (timing.hpp) against a dense forward-backward reference written
// here: the speed cap sqrt(lateral / kappa) at every one of 200,000 equal
// arc-length steps, an acceleration pass forward and a braking pass
// backward, and the time of each step at constant acceleration. Then the
// limits, sampled densely in time, and the queries against one another.
#include <crspline/crspline.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <random>
#include <utility>
#include <vector>

#include "test_framework.hpp"

using crspline::Boundary;
using crspline::CatmullRomCurve;
using crspline::Measured;
using crspline::MotionLimits;
using crspline::TimedPath;
using Curve = CatmullRomCurve<3, double>;

namespace {

Curve random_curve(std::mt19937& rng, std::size_t n, bool closed) {
  std::uniform_real_distribution<double> u(-5, 5);
  std::vector<glm::dvec3> points(n);
  for (glm::dvec3& p : points) {
    p = {u(rng), u(rng), 0.3 * u(rng)};
  }
  return Curve(points, crspline::CurveOptions<double>{.alpha = 0.5, .closed = closed});
}

// The reference duration: 200,000 steps, caps at the steps' ends.
double reference_duration(Measured<Curve> const& m, MotionLimits<double> const& l,
                          Boundary<double> const& b) {
  constexpr std::size_t steps = 200000;
  double const total = m.length();
  double const ds = total / steps;
  std::vector<double> w(steps + 1);
  for (std::size_t k = 0; k <= steps; ++k) {
    double const kappa = crspline::curvature(m, m.parameter_at_length(ds * double(k)));
    double const lateral =
        kappa > 0 ? l.lateral_acceleration / kappa : std::numeric_limits<double>::infinity();
    w[k] = std::min(l.speed * l.speed, lateral);
  }
  bool const periodic = b.periodic;
  if (periodic) {
    w[0] = w[steps] = std::min(w[0], w[steps]);
    // Twice round in each direction settles every node.
    for (int lap = 0; lap < 2; ++lap) {
      for (std::size_t k = 0; k < steps; ++k) {
        w[k + 1] = std::min(w[k + 1], w[k] + 2 * l.acceleration * ds);
      }
      w[0] = std::min(w[0], w[steps]);
    }
    for (int lap = 0; lap < 2; ++lap) {
      for (std::size_t k = steps; k-- > 0;) {
        w[k] = std::min(w[k], w[k + 1] + 2 * l.deceleration * ds);
      }
      w[steps] = std::min(w[steps], w[0]);
    }
  } else {
    w[0] = b.start_speed * b.start_speed;
    w[steps] = b.end_speed * b.end_speed;
    for (std::size_t k = 0; k < steps; ++k) {
      w[k + 1] = std::min(w[k + 1], w[k] + 2 * l.acceleration * ds);
    }
    for (std::size_t k = steps; k-- > 0;) {
      w[k] = std::min(w[k], w[k + 1] + 2 * l.deceleration * ds);
    }
  }
  double time = 0;
  for (std::size_t k = 0; k < steps; ++k) {
    time += 2 * ds / (std::sqrt(w[k]) + std::sqrt(w[k + 1]));
  }
  return time;
}

void check_limits_and_queries(TimedPath<Curve> const& path, MotionLimits<double> const& l) {
  Measured<Curve> const& m = path.measured();
  double const T = path.duration();
  double last = -1;
  constexpr int samples = 20000;
  double worst_lateral = 0;
  for (int i = 0; i <= samples; ++i) {
    double const t = T * i / samples;
    auto const st = path.state(t);
    INFO("t = " << t << " s = " << st.distance << " v = " << st.speed);
    REQUIRE(std::isfinite(st.speed));
    CHECK(st.speed <= l.speed * (1 + 1e-3));
    CHECK(st.acceleration <= l.acceleration * (1 + 1e-3));
    CHECK(st.acceleration >= -l.deceleration * (1 + 1e-3));
    double const kappa = crspline::curvature(m, st.parameter);
    worst_lateral = std::max(worst_lateral, st.speed * st.speed * kappa / l.lateral_acceleration);
    CHECK(st.distance >= last);
    last = st.distance;
    CHECK(crspline::test::near(st.position, m.position(st.parameter), 1e-12));
    // The profile's own map from distance to parameter: the arc length up to
    // its parameter, integrated tightly, is the distance.
    if (i % 20 == 0) {
      CHECK(std::fabs(m.length(m.t_min(), st.parameter, 1e-14) - st.distance) <=
            crspline::default_length_tolerance<double> * m.length());
    }
    // The queries agree: time from distance, speed from distance, d s / d t.
    if (st.speed > 1e-3) {  // where the motion stops, time is ill-conditioned in s
      CHECK(std::fabs(path.time_at_distance(st.distance) - t) <= 1e-9 * (1 + T));
    }
    CHECK(std::fabs(path.speed_at_distance(st.distance) - st.speed) <= 1e-6 * (1 + l.speed));
    if (i > 0 && i < samples) {
      double const h = 1e-6 * T;
      double const slope = (path.distance_at(t + h) - path.distance_at(t - h)) / (2 * h);
      CHECK(std::fabs(slope - st.speed) <= 1e-4 * (1 + st.speed));
      CHECK(std::fabs(glm::length(st.velocity) - st.speed) <= 1e-9 * (1 + st.speed));
      // d v / d t is the acceleration, away from the pieces' ends.
      double const dv = (path.state(t + h).speed - path.state(t - h).speed) / (2 * h);
      double const a0 = path.state(t - h).acceleration;
      double const a1 = path.state(t + h).acceleration;
      if (std::fabs(a1 - a0) < 1e-9 && st.speed > 1e-3) {
        CHECK(std::fabs(dv - st.acceleration) <= 1e-4 * (1 + std::fabs(st.acceleration)));
      }
    }
  }
  INFO("largest v^2 kappa / lateral limit: " << worst_lateral);
  CHECK(worst_lateral <= 1 + 1e-3);
  CHECK(path.distance_at(T) == m.length());
  CHECK(path.distance_at(0) == 0);
}

// The jerk-free optimum's mean |d a / d t|: the total variation of its
// acceleration (its jumps) over its duration.
double mean_jerk(TimedPath<Curve> const& path) {
  constexpr int samples = 200000;
  double total = 0;
  double last = path.state(0).acceleration;
  for (int i = 1; i <= samples; ++i) {
    double const a = path.state(path.duration() * i / samples).acceleration;
    total += std::fabs(a - last);
    last = a;
  }
  return total / path.duration();
}

// Under a jerk limit the acceleration changes by at most jerk dt between
// any two samples dt apart (which also makes it continuous).
void check_jerk(TimedPath<Curve> const& path, double jerk) {
  constexpr int samples = 100000;
  double const dt = path.duration() / samples;
  double worst = 0;
  double last = path.state(0).acceleration;
  for (int i = 1; i <= samples; ++i) {
    double const a = path.state(dt * i).acceleration;
    worst = std::max(worst, std::fabs(a - last) / (jerk * dt));
    last = a;
  }
  INFO("largest |d a / d t| / jerk limit: " << worst);
  CHECK(worst <= 1 + 1e-3);
}

}  // namespace

TEST_CASE("TimedPath is within 0.2% of a dense reference and keeps its limits, open curves",
          "[timing]") {
  std::mt19937 rng(41);
  for (int c = 0; c < 3; ++c) {
    Measured<Curve> const m(random_curve(rng, 12, false));
    MotionLimits<double> const limits{
        .speed = 4, .acceleration = 2, .deceleration = 3, .lateral_acceleration = 1.5};
    Boundary<double> const ends{.start_speed = c == 1 ? 1.0 : 0.0, .end_speed = 0.5 * c};
    TimedPath const path(m, limits, ends);
    double const reference = reference_duration(m, limits, ends);
    INFO("curve " << c << ": duration " << path.duration() << ", reference " << reference);
    CHECK(std::fabs(path.duration() - reference) <= 2e-3 * reference);
    CHECK(std::fabs(path.state(0).speed - ends.start_speed) <= 1e-12);
    CHECK(std::fabs(path.state(path.duration()).speed - ends.end_speed) <= 1e-9);
    check_limits_and_queries(path, limits);
  }
}

TEST_CASE("TimedPath laps a closed curve periodically, within 0.2% of the reference", "[timing]") {
  std::mt19937 rng(43);
  for (int c = 0; c < 2; ++c) {
    Measured<Curve> const m(random_curve(rng, 10, true));
    MotionLimits<double> const limits{
        .speed = 3, .acceleration = 1.5, .deceleration = 2, .lateral_acceleration = 2};
    Boundary<double> const lap{.periodic = true};
    TimedPath const path(m, limits, lap);
    double const reference = reference_duration(m, limits, lap);
    INFO("duration " << path.duration() << ", reference " << reference);
    CHECK(std::fabs(path.duration() - reference) <= 2e-3 * reference);
    CHECK(std::fabs(path.state(0).speed - path.state(path.duration()).speed) <= 1e-9);
    CHECK(path.state(0).speed > 0);
    check_limits_and_queries(path, limits);
  }
}

TEST_CASE(
    "TimedPath under a jerk limit: continuous acceleration, never faster than without, "
    "at most 1.25x it",
    "[timing][jerk]") {
  std::mt19937 rng(53);
  for (int c = 0; c < 4; ++c) {
    bool const closed = c >= 2;
    Measured<Curve> const m(random_curve(rng, 10, closed));
    MotionLimits<double> limits{
        .speed = 4, .acceleration = 2, .deceleration = 3, .lateral_acceleration = 1.5};
    Boundary<double> const ends{
        .start_speed = c == 1 ? 0.5 : 0.0, .end_speed = c == 1 ? 0.3 : 0.0, .periodic = closed};
    TimedPath const free(m, limits, ends);
    double const reference = reference_duration(m, limits, ends);
    // The condition: at least twice the jerk-free optimum's mean
    // |d a / d t| and at least acceleration^2 / speed.
    double const least =
        std::max(2 * mean_jerk(free), limits.acceleration * limits.acceleration / limits.speed);
    for (double const factor : {1.0, 3.0}) {
      limits.jerk = least * factor;
      TimedPath const path(m, limits, ends);
      INFO("curve " << c << ", jerk " << limits.jerk << ": duration " << path.duration()
                    << ", jerk-free " << free.duration() << ", reference " << reference);
      CHECK(path.duration() >= reference * (1 - 2e-3));
      CHECK(path.duration() >= free.duration());
      CHECK(path.duration() <= 1.25 * reference);
      if (!closed) {
        CHECK(std::fabs(path.state(0).speed - ends.start_speed) <= 1e-9);
        CHECK(std::fabs(path.state(path.duration()).speed - ends.end_speed) <= 1e-6);
        // A jerk-limited motion starts and ends without acceleration.
        CHECK(std::fabs(path.state(0).acceleration) <= 1e-9);
        CHECK(std::fabs(path.state(path.duration()).acceleration) <= 1e-9);
      } else {
        CHECK(std::fabs(path.state(0).acceleration - path.state(path.duration()).acceleration) <=
              1e-6);
        CHECK(std::fabs(path.state(0).speed - path.state(path.duration()).speed) <= 1e-9);
      }
      check_jerk(path, limits.jerk);
      check_limits_and_queries(path, limits);
    }
  }
}

TEST_CASE("TimedPath: a jerk-limited straight line from rest to rest adds (a + d) / jerk",
          "[timing][jerk]") {
  // Straight, long enough to reach the speed limit: the jerk-free motion
  // takes L / v + v / (2 a) + v / (2 d); an optimal jerk-limited one adds
  // a / j + d / j (each ramp costs half its time twice), as does the moving
  // average of width (a + d) / j.
  std::vector<glm::dvec3> const line{{0, 0, 0}, {10, 0, 0}, {20, 0, 0}, {30, 0, 0}};
  Measured<Curve> const m{Curve(line)};
  MotionLimits<double> const limits{.speed = 4, .acceleration = 2, .deceleration = 1, .jerk = 3};
  TimedPath const path(m, limits);
  double const free = 30.0 / 4 + 4.0 / (2 * 2) + 4.0 / (2 * 1);
  CHECK(std::fabs(path.duration() - (free + (2.0 + 1.0) / 3)) <= 1e-9 * free);
  check_jerk(path, limits.jerk);
}

TEST_CASE("TimedPath: samples, NaN and clamped times", "[timing][sample]") {
  std::mt19937 rng(47);
  Measured<Curve> const m(random_curve(rng, 8, false));
  TimedPath const path(m, MotionLimits<double>{.speed = 2, .acceleration = 1, .deceleration = 1});
  std::vector<glm::dvec3> frames(101);
  path.sample(std::span<glm::dvec3>(frames));
  CHECK(crspline::test::near(frames.front(), m.position(m.t_min()), 1e-12));
  CHECK(crspline::test::near(frames.back(), m.position(m.t_max()), 1e-9));
  std::vector<crspline::MotionState<glm::dvec3>> states(101);
  path.sample_states(std::span<crspline::MotionState<glm::dvec3>>(states));
  for (std::size_t i = 0; i < states.size(); i += 10) {
    CHECK(crspline::test::near(states[i].position, frames[i], 1e-12));
  }
  CHECK(std::isnan(path.state(std::numeric_limits<double>::quiet_NaN()).speed));
  CHECK(path.state(-5).distance == 0);
  CHECK(path.state(path.duration() + 5).distance == m.length());
  // Without a lateral limit, straight up to the speed limit and down again.
  CHECK(path.duration() >= m.length() / 2);
  // A moved-from motion answers NaN everywhere, and reads nothing.
  TimedPath moved = path;
  TimedPath const taken = std::move(moved);
  CHECK(taken.duration() == path.duration());
  // NOLINTBEGIN(bugprone-use-after-move,clang-analyzer-cplusplus.Move): what a moved-from one does
  CHECK(std::isnan(moved.duration()));
  CHECK(std::isnan(moved.state(1).speed));
  moved.sample(std::span<glm::dvec3>(frames));
  CHECK(std::isnan(frames[3].x));
  moved.sample_states(std::span<crspline::MotionState<glm::dvec3>>(states));
  CHECK(std::isnan(states[3].distance));
  // NOLINTEND(bugprone-use-after-move,clang-analyzer-cplusplus.Move)
}

// sample works through its frames a block of 32 at a time, in three stages
// a block apart (pieces, distances and intervals, parameters): every count
// around the blocks' edges gives the frames state gives at the same times,
// and writes nothing past them.
TEST_CASE("TimedPath: sample of any count equals state frame by frame", "[timing][sample]") {
  std::mt19937 rng(53);
  Measured<Curve> const m(random_curve(rng, 12, false));
  TimedPath const path(
      m, MotionLimits<double>{
             .speed = 3, .acceleration = 2, .deceleration = 2, .lateral_acceleration = 1.5});
  glm::dvec3 const untouched(12345.0);
  for (std::size_t const n :
       std::vector<std::size_t>{0, 1, 2, 3, 31, 32, 33, 63, 64, 65, 96, 97, 129}) {
    INFO("count " << n);
    std::vector<glm::dvec3> frames(n + 1, untouched);
    path.sample(std::span<glm::dvec3>(frames.data(), n));
    CHECK(frames[n] == untouched);
    for (std::size_t i = 0; i < n; ++i) {
      double const t = n == 1       ? 0.0
                       : i + 1 == n ? path.duration()
                                    : double(i) * (path.duration() / double(n - 1));
      INFO("frame " << i);
      CHECK(crspline::test::near(frames[i], path.state(t).position, 1e-12));
    }
  }
}

// A path that runs out to (2, 0), nearly stops there (the points on either
// side nearly coincide, so the tangent nearly vanishes) and comes back just
// beside itself. Near such a point the map from distance to parameter is
// steep, the quintic guess can be far off, and one or two Newton steps
// left frames up to 2.1e-7 m of arc length from their distance on this
// 14.3 m path (1.5e-8 of its length; 1.45e-6 m, 1e-7 of it, with the points
// beside the stop 1e-6 apart: a throwaway harness against
// Measured::parameter_at_length). Every frame of `sample` and every
// `state` lands on the parameter whose arc length, integrated tightly, is
// its distance: to 1e-9 of the length here (the envelope's smallest
// intervals, 1/512 of a segment, are integrated to about 5e-5 of their own
// length beside the stop), where random curves keep default_length_tolerance.
TEST_CASE("TimedPath near a stop: frames and states at their distances' parameters",
          "[timing][sample]") {
  double const e = 1e-3;
  std::vector<glm::dvec3> const points{{0, 0, 0},     {1, 0, 0},      {2, 0, 0},  {1, e, 0},
                                       {0, 2 * e, 0}, {-1, 3 * e, 0}, {-1, 5, 0}, {3, 5, 0}};
  for (double alpha : {0.0, 0.5}) {
    INFO("alpha " << alpha);
    Measured<Curve> const m{Curve(points, crspline::CurveOptions<double>{.alpha = alpha})};
    TimedPath const path(
        m, MotionLimits<double>{
               .speed = 4, .acceleration = 2, .deceleration = 3, .lateral_acceleration = 1.5});
    std::vector<glm::dvec3> frames(8001);
    path.sample(std::span<glm::dvec3>(frames));
    double worst = 0;
    for (std::size_t i = 0; i < frames.size(); ++i) {
      double const t =
          i + 1 == frames.size() ? path.duration() : path.duration() * double(i) / 8000.0;
      auto const st = path.state(t);
      INFO("frame " << i << " t " << t << " distance " << st.distance);
      CHECK(crspline::test::near(st.position, frames[i], 1e-12));
      CHECK(crspline::test::near(st.position, m.position(st.parameter), 1e-12));
      worst = std::max(worst, std::fabs(m.length(m.t_min(), st.parameter, 1e-14) - st.distance));
    }
    CHECK(worst <= 1e-9 * m.length());
  }
}

TEST_CASE("TimedPath refuses bad limits and boundaries, naming the field and the value",
          "[timing][errors]") {
  std::vector<glm::dvec3> const points{{0, 0, 0}, {1, 0, 0}, {2, 1, 0}, {3, 1, 0}};
  Measured<Curve> const m{Curve(points)};
  MotionLimits<double> const good{
      .speed = 2, .acceleration = 1, .deceleration = 1, .lateral_acceleration = 1};
  crspline::CurveError error;
  auto refused = [&](MotionLimits<double> const& l, Boundary<double> const& b) {
    return !TimedPath<Curve>::try_create(m, l, b, &error).has_value();
  };
  MotionLimits<double> l = good;
  l.speed = std::numeric_limits<double>::quiet_NaN();
  CHECK(refused(l, {}));
  CHECK(error.code == crspline::ErrorCode::limit_not_valid);
  CHECK(crspline::test::contains(
      error.message(), "crspline::TimedPath: limits.speed = nan must be positive and finite"));
  l = good;
  l.deceleration = -1;
  CHECK(refused(l, {}));
  CHECK(crspline::test::contains(error.message(), "limits.deceleration = -1"));
  l = good;
  l.lateral_acceleration = 0;
  CHECK(refused(l, {}));
  CHECK(crspline::test::contains(error.message(), "limits.lateral_acceleration = 0"));
  l = good;
  l.jerk = 0;
  CHECK(refused(l, {}));
  CHECK(crspline::test::contains(error.message(), "limits.jerk = 0 must be positive"));
  // Under a jerk limit of 0.01 the motion would have to cruise at its start
  // speed for 100 s (half of (1 + 1) / 0.01) before accelerating: the path
  // is 3.3 long.
  l = good;
  l.jerk = 0.01;
  CHECK(refused(l, {.start_speed = 0.4}));
  CHECK(error.code == crspline::ErrorCode::boundary_speed_too_high);
  CHECK(crspline::test::contains(error.message(),
                                 "boundary.start_speed = 0.4: under limits.jerk the motion starts "
                                 "with no acceleration"));
  CHECK(refused(good, {.start_speed = -1}));
  CHECK(crspline::test::contains(error.message(), "boundary.start_speed = -1"));
  // The path bends at its start: the lateral limit allows 0.5 there, the speed limit 2.
  CHECK(refused(good, {.start_speed = 3}));
  CHECK(error.code == crspline::ErrorCode::boundary_speed_too_high);
  CHECK(crspline::test::contains(error.message(), "boundary.start_speed = 3 is 2.50"));
  CHECK(crspline::test::contains(
      error.message(), "that limits.lateral_acceleration at the path's curvature allows"));
  l = good;
  l.lateral_acceleration = std::numeric_limits<double>::infinity();
  CHECK(refused(l, {.end_speed = 3}));
  CHECK(crspline::test::contains(error.message(),
                                 "boundary.end_speed = 3 is 1 above the 2 that limits.speed "
                                 "allows at that end"));
  // Too fast to brake for the end: 2 at the start of a path about 3.3 long,
  // braking at 0.1 needs 20.
  l = good;
  l.deceleration = 0.1;
  l.lateral_acceleration = std::numeric_limits<double>::infinity();
  CHECK(refused(l, {.start_speed = 2}));
  CHECK(error.code == crspline::ErrorCode::boundary_speed_too_high);
  CHECK(crspline::test::contains(error.message(), "braking within limits.deceleration"));
  CHECK_THROWS_AS(TimedPath(m, l, Boundary<double>{.start_speed = 2}), crspline::InvalidCurveError);
  // A lap on an open path is refused, not run as an open motion.
  CHECK(refused(good, {.periodic = true}));
  CHECK(error.code == crspline::ErrorCode::periodic_on_open_path);
  CHECK(crspline::test::contains(error.message(), "boundary.periodic: a lap needs a closed curve"));
  std::vector<glm::dvec3> const still(3, glm::dvec3(1, 2, 3));
  Measured<Curve> const point{Curve(still)};
  CHECK_FALSE(TimedPath<Curve>::try_create(point, good, {}, &error));
  CHECK(error.code == crspline::ErrorCode::path_too_short);
}

TEST_CASE("TimedPath in float and in 2-D, with and without a jerk limit", "[timing][jerk]") {
  using Curve2 = CatmullRomCurve<2, float>;
  std::vector<glm::vec2> const points{{0, 0}, {4, 1}, {6, 5}, {2, 7}, {-1, 4}};
  Measured<Curve2> const m{Curve2(points, crspline::CurveOptions<float>{.alpha = 0.5f})};
  MotionLimits<float> limits{
      .speed = 3, .acceleration = 1.5f, .deceleration = 2, .lateral_acceleration = 1};
  TimedPath const free(m, limits);
  limits.jerk = 4;
  TimedPath const smooth(m, limits);
  CHECK(smooth.duration() >= free.duration());
  CHECK(smooth.duration() <= 1.25f * free.duration());
  CHECK(smooth.distance_at(smooth.duration()) == m.length());
  float worst = 0;
  float last = smooth.state(0).acceleration;
  float const dt = smooth.duration() / 5000;
  for (int i = 1; i <= 5000; ++i) {
    auto const st = smooth.state(dt * static_cast<float>(i));
    worst = std::max(worst, std::fabs(st.acceleration - last) / (limits.jerk * dt));
    last = st.acceleration;
    CHECK(st.speed * st.speed * crspline::curvature(m, st.parameter) <=
          limits.lateral_acceleration * 1.001f);
  }
  CHECK(worst <= 1.001f);
}
