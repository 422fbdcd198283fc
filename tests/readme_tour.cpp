// The README's code, compiled and run as pasted: CMake copies every ```cpp
// block of README.md, each in its own scope and followed by
// CRSPLINE_README_CHECK_<n> (n = 1, 2, ...), into readme_tour.inc, included
// here inside main(). Each check, in the block's scope, asserts what the
// block's comments claim, from independent facts (the points, a finite
// difference, a brute-force distance). A new block needs a new check: the
// tour does not compile without it.
// The blocks' own #include lines are no-ops there: the headers are already included.
#include <crspline/crspline.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

namespace {

int failures = 0;

void expect(bool claim, char const* what) {
  if (!claim) {
    std::fprintf(stderr, "README tour: not true: %s\n", what);
    ++failures;
  }
}

template <typename V>
bool near(V const& a, V const& b, float tolerance) {
  return glm::length(a - b) <= tolerance;
}

// The distance from q to the polyline through `line`, by brute force.
float polyline_distance(std::vector<glm::vec2> const& line, glm::vec2 q) {
  float best = glm::length(q - line.front());
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    glm::vec2 const d = line[i + 1] - line[i];
    float const u = std::clamp(glm::dot(q - line[i], d) / glm::dot(d, d), 0.0f, 1.0f);
    best = std::min(best, glm::length(q - (line[i] + u * d)));
  }
  return best;
}

}  // namespace

// A tour of the API.
#define CRSPLINE_README_CHECK_1                                                                    \
  expect(uniform.knots()[2] == 2.0f, "uniform knots are 0, 1, 2, ...");                            \
  expect(                                                                                          \
      std::fabs(centripetal.knots()[1] - std::sqrt(glm::length(points[1] - points[0]))) < 1e-6f,   \
      "centripetal knots step by the square root of the distances");                               \
  expect(near(loop.position(loop.t_max()), loop.position(loop.t_min()), 1e-5f) &&                  \
             near(loop.position(loop.t_min() - 0.5f), loop.position(loop.t_max() - 0.5f), 1e-5f),  \
         "a loop closes and wraps");                                                               \
  expect(centripetal.position(-1.0f) == points.front(), "ends held outside the domain");           \
  expect(                                                                                          \
      near(v, (centripetal.position(1.25f + 1e-3f) - centripetal.position(1.25f - 1e-3f)) / 2e-3f, \
           1e-2f) &&                                                                               \
          near(p, centripetal.position(1.25f), 0.0f),                                              \
      "derivative is d/dt of position");                                                           \
  expect(near(camera.position(seconds[2]), points[2], 1e-6f), "point j at time seconds[j]");       \
  expect(path.front() == points.front() && path.back() == points.back(),                           \
         "sample and sample_by_length: both ends included");                                       \
  expect(near(velocities[1], camera.derivative(times[1]), 1e-5f), "evaluate<1> is derivative");    \
  expect(bezier[0] == s.p0 && bezier[3] == s.p1 && whole.size() == camera.segment_count(),         \
         "Beziers from the segments");                                                             \
  expect(std::fabs(measured.length(measured.t_min(), t_half) - metres / 2) < 1e-5f * metres,       \
         "parameter_at_length inverts the length");                                                \
  for (std::size_t i = 1; i < path.size(); ++i) {                                                  \
    float const step = metres / float(path.size() - 1);                                            \
    expect(std::fabs(glm::length(path[i] - path[i - 1]) - step) < 4e-6f * metres,                  \
           "sample_by_length: evenly spaced along the curve (to the length tolerance)");           \
    for (glm::length_t c = 0; c < 3; ++c) {                                                        \
      expect(path[i][c] >= box.min[c] - 1e-5f && path[i][c] <= box.max[c] + 1e-5f,                 \
             "bounds hold the curve");                                                             \
    }                                                                                              \
    expect(hit.distance <= glm::length(path[i] - glm::vec3(2, 2, 0)) + 1e-5f,                      \
           "closest: no point of the curve is nearer");                                            \
  }                                                                                                \
  expect(                                                                                          \
      std::fabs(k - crspline::curvature(s, (1.0f - seconds[1]) / (seconds[2] - seconds[1]))) <     \
              1e-3f * k &&                                                                         \
          std::fabs(k_segment - crspline::curvature(camera, 0.5f * (seconds[1] + seconds[2]))) <   \
              1e-3f * k_segment,                                                                   \
      "curvature: the same point gives the same curvature, whatever the parametrization");         \
  expect(near(frames.front().tangent, frames.back().tangent, 1e-4f) &&                             \
             near(frames.front().normal, frames.back().normal, 1e-3f),                             \
         "frames of a loop meet at the seam");                                                     \
  expect(near(at_times[2].tangent, crspline::unit_tangent(camera, times[2]), 1e-5f),               \
         "frames at the given parameters");

// Editors, clips and renderers.
#define CRSPLINE_README_CHECK_2                                                             \
  {                                                                                         \
    std::vector<glm::vec2> const edited(rail.points().begin(), rail.points().end());        \
    crspline::CatmullRomCurve<2> const afresh(edited, {.alpha = 0.5f});                     \
    expect(edited.size() == 5 && edited[1] == glm::vec2(6.5f, 5.5f) &&                      \
               near(rail.position(2.3f), afresh.position(2.3f), 1e-5f),                     \
           "edits leave the curve equal to one built afresh");                              \
  }                                                                                         \
  expect(near(again, clip.position(1.25f), 1e-5f), "the clip repeats after its last key");  \
  expect(frames[0] == clip.position(0.5f) && near(frames[120], clip.position(2.5f), 1e-5f), \
         "sample(out, x0, x1): fixed steps through the extrapolation");                     \
  for (int i = 0; i <= 400; ++i) {                                                          \
    float const x = rail.t_max() * float(i) / 400.0f;                                       \
    expect(polyline_distance(polyline, rail.position(x)) <= 0.001f * 1.01f,                 \
           "flatten: the curve within 0.001 of the polyline");                              \
  }                                                                                         \
  expect(std::fabs(lap.length(lap.t_min(), driven) - 1000.0f) < 1e-2f,                      \
         "a car 1,000 units along the track");                                              \
  expect(std::fabs(laps_2 - 2 * lap.length()) < 1e-4f * laps_2, "lengths count laps");

// Animation curves.
#define CRSPLINE_README_CHECK_3                                                                  \
  expect(level >= 0.2 && level <= 1.0, "pchip stays between the keys it joins");                 \
  expect(std::fabs(spline.derivative<2>(0.0).x) < 1e-9 && std::isfinite(rate),                   \
         "a natural spline has no curvature at its ends");                                       \
  expect(local.position(1.5).x > 1.0, "akima swings past a hold of two keys");                   \
  {                                                                                              \
    std::vector<glm::dvec1> held{glm::dvec1(0), glm::dvec1(1),   glm::dvec1(1),                  \
                                 glm::dvec1(1), glm::dvec1(0.9), glm::dvec1(1)};                 \
    expect(std::fabs(crspline::akima(t, held).position(1.5).x - 1.0) < 1e-12,                    \
           "akima is flat where three keys in a row are equal");                                 \
  }                                                                                              \
  expect(std::fabs(monotone.position(1.5).x - 1.0) < 1e-12, "pchip is flat on a hold");          \
  expect(std::fabs(tcb_curve.position(3.0).x - 0.2) < 1e-12, "kochanek_bartels meets its keys"); \
  expect(near(corner.derivative(0.999f), in[1], 1e-2f) &&                                        \
             near(corner.derivative(1.001f), out[1], 1e-2f),                                     \
         "broken tangents: arriving with in, leaving with out");                                 \
  expect(near(sampler.position(0.7f), corner.position(0.7f), 1e-6f) &&                           \
             near(sampler.position(1.6f), corner.position(1.6f), 1e-6f),                         \
         "from_gltf: the same curve");                                                           \
  expect(near(as_hermite.position(1.3f), crspline::CatmullRomCurve(keys).position(1.3f), 1e-6f), \
         "to_hermite: the same values");                                                         \
  expect(frame_position == sampler.position(0.5f) && cursor.segment == 0,                        \
         "a cursor: the same value, and left on its segment");

// Orientation.
#define CRSPLINE_README_CHECK_4                                                                  \
  expect(std::fabs(glm::length(q) - 1.0f) < 1e-5f, "orientation is a unit quaternion");          \
  expect(std::fabs(std::fabs(glm::dot(turn.orientation(when[2]), facing[2])) - 1.0f) < 1e-5f,    \
         "key j exactly at when[j]");                                                            \
  {                                                                                              \
    glm::quat const dq =                                                                         \
        (turn.orientation(1.7f + 1e-3f) - turn.orientation(1.7f - 1e-3f)) * (1.0f / 2e-3f);      \
    glm::quat const expected = glm::quat(0.0f, omega.x, omega.y, omega.z) * q * 0.5f;            \
    expect(std::fabs(dq.w - expected.w) +                                                        \
                   glm::length(glm::vec3(dq.x, dq.y, dq.z) -                                     \
                               glm::vec3(expected.x, expected.y, expected.z)) <                  \
               1e-2f,                                                                            \
           "dq/dt = omega q / 2");                                                               \
  }                                                                                              \
  for (glm::quat const& b : bank) {                                                              \
    expect(std::fabs(glm::length(b) - 1.0f) < 1e-5f, "path_orientation gives unit quaternions"); \
  }                                                                                              \
  {                                                                                              \
    glm::vec3 const z(0, 0, 1);                                                                  \
    glm::vec3 const t = glm::normalize(path.derivative(0.0f));                                   \
    expect(std::fabs(glm::dot(camera[0] * glm::vec3(0, 1, 0), z) -                               \
                     glm::length(z - glm::dot(z, t) * t)) < 1e-5f,                               \
           "upright: the first up is world up made perpendicular to the tangent");               \
  }

// Animation clips.
#define CRSPLINE_README_CHECK_5                                                                   \
  expect(held == 0.0f && keyed.position(1.0f).x == 1.0f, "a held key steps at the next knot");    \
  expect(std::fabs(ramp - 1.5f) < 1e-6f, "linear: a quarter of the way from 1 to 3");             \
  expect(near(translation.position(0.25f), glm::vec3(0.5f, 0, 0), 1e-6f), "LINEAR translation");  \
  expect(std::fabs(std::fabs(glm::dot(halfway, glm::angleAxis(1.5707963f, glm::vec3(0, 0, 1)))) - \
                   1.0f) < 1e-5f,                                                                 \
         "slerp halfway: a quarter turn about z");                                                \
  expect(pose[0] == 1.0f && pose[1] == 0.0f, "STEP weights hold key 0");

// Motion along a path.
#define CRSPLINE_README_CHECK_6                                                                    \
  expect(seconds > rail.length() / 6.0 && std::isfinite(seconds), "slower than the speed limit");  \
  expect(now.speed <= 6.0 * (1 + 1e-9) && now.speed > 0.0, "within the speed limit");              \
  expect(std::fabs(drive.distance_at(when) - 0.5 * rail.length()) < 1e-9,                          \
         "time_at_distance inverts distance_at");                                                  \
  expect(drive.state(0.0).speed == 0.0 && drive.state(seconds).speed < 1e-9, "from rest to rest"); \
  expect(slower > 0.0 && slower < 0.25 * seconds, "the jerk limit costs a little time");           \
  expect(std::fabs(smooth.state(0.0).acceleration) < 1e-9, "a jerk-limited start ramps up");

// Curves from measured data.
#define CRSPLINE_README_CHECK_7                                                                \
  for (std::size_t i = 0; i < t.size(); ++i) {                                                 \
    expect(glm::length(keyed.position(t[i]) - noisy[i]) <= 0.01, "every sample within 0.01");  \
    expect(glm::length(smooth.position(t[i]) - noisy[i]) < 0.01, "smoothing stays near");      \
  }                                                                                            \
  expect(keyed.points().size() * 10 < t.size(), "few keys");                                   \
  expect(simpler.points().front() == noisy.front() && simpler.points().back() == noisy.back(), \
         "the path keeps its ends");

int main() {
  try {
#include "readme_tour.inc"
  } catch (std::exception const& e) {
    std::fprintf(stderr, "README tour: %s\n", e.what());
    return 1;
  }
  return failures == 0 ? 0 : 1;
}
