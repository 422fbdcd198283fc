// The free frame functions over every kind of curve: geometric quantities
// agree between a segment and the same point of its curve, rotation-
// minimizing frames at caller-given parameters agree with a fine reference
// walk, and NaN in gives NaN out.
#include <crspline/catmull_rom_curve.hpp>
#include <crspline/frames.hpp>
#include <crspline/measured.hpp>

#include <cmath>
#include <limits>
#include <span>
#include <stdexcept>
#include <utility>
#include <vector>

#include <glm/geometric.hpp>

#include "test_framework.hpp"

using crspline::CatmullRomCurve;
using crspline::Frame;
using crspline::test::near;

namespace {

using Curve = CatmullRomCurve<3, double>;

static_assert(crspline::curve<crspline::HermiteSegment<3, float>>);
static_assert(crspline::curve<Curve>);
static_assert(crspline::piecewise_curve<crspline::Measured<Curve>>);
static_assert(!crspline::piecewise_curve<crspline::HermiteSegment<3, double>>);
static_assert(!crspline::curve<glm::dvec3>);
static_assert(crspline::curve3<Curve> && !crspline::curve3<CatmullRomCurve<2, double>>);

// A curve in the state a move leaves behind (moving it on keeps that state).
Curve moved_from(Curve copy) {
  Curve const taken(std::move(copy));
  (void)taken;
  // NOLINTNEXTLINE(bugprone-use-after-move,clang-analyzer-cplusplus.Move): wanted here
  return copy;  // cppcheck-suppress accessMoved
}

std::vector<glm::dvec3> const& wiggle() {
  static std::vector<glm::dvec3> const p{{0, 0, 0},  {1, 2, 0.5}, {3, 1, 1},  {4, 4, 2},
                                         {6, 3, -1}, {7, 5, 0},   {9, 4, 1.5}};
  return p;
}

}  // namespace

TEST_CASE("Frame functions on a segment equal those at the same point of its curve", "[frames]") {
  Curve const curve(wiggle(), {.alpha = 0.5});
  for (std::size_t j = 0; j < curve.segment_count(); ++j) {
    auto const segment = curve.segment(j);
    double const k0 = curve.knots()[j];
    double const h = curve.knots()[j + 1] - k0;
    for (double t : {0.1, 0.37, 0.5, 0.9}) {
      double const x = k0 + t * h;
      INFO("segment " << j << " t " << t);
      // Derivatives differ by powers of h; the geometry does not.
      CHECK(near(crspline::unit_tangent(segment, t), crspline::unit_tangent(curve, x), 1e-12));
      double const k = crspline::curvature(curve, x);
      CHECK(std::fabs(crspline::curvature(segment, t) - k) <= 1e-11 * (1 + k));
      double const tau = crspline::torsion(curve, x);
      CHECK(std::fabs(crspline::torsion(segment, t) - tau) <= 1e-9 * (1 + std::fabs(tau)));
      auto const a = crspline::frenet_frame(segment, t);
      auto const b = crspline::frenet_frame(curve, x);
      CHECK(near(a.normal, b.normal, 1e-10));
      CHECK(near(a.binormal, b.binormal, 1e-10));
      // The curvature vector is the derivative of the unit tangent by arc
      // length: a central difference of the curve's own unit tangent.
      double const dx = 1e-5 * h;
      double const ds = glm::length(curve.position(x + dx) - curve.position(x - dx));
      glm::dvec3 const dt =
          (crspline::unit_tangent(curve, x + dx) - crspline::unit_tangent(curve, x - dx)) / ds;
      CHECK(near(crspline::curvature_vector(curve, x), dt, 1e-6 * (1 + k)));
    }
  }
}

TEST_CASE("Rotation-minimizing frames at given parameters follow a fine reference walk",
          "[frames]") {
  crspline::Measured const curve{Curve(wiggle(), {.alpha = 0.5})};
  // The reference: evenly spaced frames on a fine grid (the walk converges
  // as its steps shrink), compared where the grids meet.
  std::size_t const fine = 6001;
  std::vector<Frame<double>> reference(fine);
  crspline::rotation_minimizing_frames(curve, reference);
  double const dx = (curve.t_max() - curve.t_min()) / double(fine - 1);
  std::vector<double> xs;
  for (std::size_t i = 0; i < fine; i += 250) {
    xs.push_back(curve.t_min() + dx * double(i));
  }
  std::vector<Frame<double>> frames(xs.size());
  crspline::rotation_minimizing_frames(curve, xs, frames);
  for (std::size_t k = 0; k < xs.size(); ++k) {
    Frame<double> const& f = frames[k];
    Frame<double> const& r = reference[k * 250];
    INFO("frame " << k << " at " << xs[k]);
    CHECK(near(f.tangent, r.tangent, 1e-9));
    CHECK(near(f.normal, r.normal, 1e-4));
    CHECK(std::fabs(glm::dot(f.normal, f.tangent)) <= 1e-12);
    CHECK(std::fabs(glm::length(f.normal) - 1) <= 1e-12);
    CHECK(near(f.binormal, glm::cross(f.tangent, f.normal), 1e-12));
  }
  // Frames at arc-length positions: parameters from parameter_at_length.
  std::vector<double> by_length(9);
  for (std::size_t i = 0; i < by_length.size(); ++i) {
    by_length[i] = curve.parameter_at_length(curve.length() * double(i) / 8.0);
  }
  std::vector<Frame<double>> spaced(by_length.size());
  crspline::rotation_minimizing_frames(curve, by_length, spaced);
  for (std::size_t i = 0; i < by_length.size(); ++i) {
    CHECK(near(spaced[i].tangent, crspline::unit_tangent(curve, by_length[i]), 1e-12));
  }
  std::vector<Frame<double>> wrong(3);
  CHECK_THROWS_AS(crspline::rotation_minimizing_frames(curve, by_length, wrong),
                  std::invalid_argument);
}

TEST_CASE("Evenly spaced frames equal frames at the same parameters given, also on a loop",
          "[frames]") {
  for (bool closed : {false, true}) {
    Curve const curve(wiggle(), {.closed = closed});
    std::size_t const n = 37;
    std::vector<Frame<double>> even(n);
    crspline::rotation_minimizing_frames(curve, even);
    double const dx = (curve.t_max() - curve.t_min()) / double(n - 1);
    std::vector<double> xs(n);
    for (std::size_t i = 0; i < n; ++i) {
      xs[i] = i + 1 == n ? curve.t_max() : curve.t_min() + double(i) * dx;
    }
    std::vector<Frame<double>> given(n);
    crspline::rotation_minimizing_frames(curve, xs, given);
    for (std::size_t i = 0; i < n; ++i) {
      INFO("closed " << closed << " frame " << i);
      CHECK(near(even[i].normal, given[i].normal, 1e-15));
    }
    if (closed) {
      // The seam's twist is spread: the last frame meets the first.
      CHECK(near(given.back().normal, given.front().normal, 1e-9));
    }
  }
}

TEST_CASE("Frame functions give NaN for NaN and on a moved-from curve", "[frames]") {
  double const nan = std::numeric_limits<double>::quiet_NaN();
  Curve const curve(wiggle());
  auto const segment = curve.segment(2);
  for (double x : {nan}) {
    CHECK(std::isnan(crspline::unit_tangent(curve, x).x));
    CHECK(std::isnan(crspline::curvature_vector(curve, x).y));
    CHECK(std::isnan(crspline::curvature(curve, x)));
    CHECK(std::isnan(crspline::torsion(curve, x)));
    CHECK(std::isnan(crspline::frenet_frame(curve, x).normal.z));
    CHECK(std::isnan(crspline::unit_tangent(segment, x).x));
    CHECK(std::isnan(crspline::torsion(segment, x)));
    CHECK(std::isnan(crspline::frenet_frame(segment, x).tangent.x));
  }
  Curve const empty = moved_from(curve);
  CHECK(std::isfinite(crspline::curvature(curve, 1.5)));
  CHECK(std::isnan(crspline::unit_tangent(empty, 1.0).x));
  CHECK(std::isnan(crspline::curvature(empty, 1.0)));
  CHECK(std::isnan(crspline::frenet_frame(empty, 1.0).binormal.x));
  std::vector<Frame<double>> frames(4);
  crspline::rotation_minimizing_frames(empty, frames);
  CHECK(std::isnan(frames[0].normal.x));
}

// Double reflection is linear in the carried normal, so frames started from
// another normal are the default frames turned by one constant angle about
// the tangent (a loop's seam correction is the same turn for both): the
// upright frames checked against that, and their start against its definition.
TEST_CASE("Frames started upright carry the up vector made perpendicular to the tangent",
          "[frames]") {
  std::vector<glm::dvec3> const rail{{0, 0, 0}, {4, 1, 1}, {8, 3, -2}, {12, 2, -6}, {16, 0, -8}};
  glm::dvec3 const up(0, 1, 0);
  for (bool closed : {false, true}) {
    Curve const curve(rail, {.alpha = 0.5, .closed = closed});
    std::vector<Frame<double>> frames(200);
    std::vector<Frame<double>> upright(200);
    crspline::rotation_minimizing_frames(curve, std::span<Frame<double>>(frames));
    crspline::rotation_minimizing_frames(curve, std::span<Frame<double>>(upright), up);
    glm::dvec3 const t = frames[0].tangent;
    glm::dvec3 const want = glm::normalize(up - glm::dot(up, t) * t);
    INFO("closed " << closed);
    CHECK(near(upright[0].normal, want, 1e-12));
    // The start is as close to up as a normal can be.
    CHECK(std::abs(glm::dot(upright[0].normal, up) - glm::length(up - glm::dot(up, t) * t)) <
          1e-12);
    double const angle = std::atan2(glm::dot(glm::cross(frames[0].normal, want), t),
                                    glm::dot(frames[0].normal, want));
    for (std::size_t i = 0; i < frames.size(); ++i) {
      Frame<double> const& f = frames[i];
      glm::dvec3 const turned = std::cos(angle) * f.normal + std::sin(angle) * f.binormal;
      INFO("frame " << i);
      CHECK(near(upright[i].tangent, f.tangent, 1e-12));
      CHECK(near(upright[i].normal, turned, 1e-9));
      CHECK(near(upright[i].binormal, glm::cross(f.tangent, turned), 1e-9));
    }
    // The same at given parameters.
    std::vector<double> xs;
    for (int i = 0; i <= 50; ++i) {
      xs.push_back(curve.t_min() + (curve.t_max() - curve.t_min()) * i / 50.0);
    }
    std::vector<Frame<double>> at(xs.size());
    crspline::rotation_minimizing_frames(curve, std::span<double const>(xs),
                                         std::span<Frame<double>>(at), up);
    CHECK(near(at[0].normal, want, 1e-12));
  }
}

TEST_CASE("An up vector along the tangent, zero or NaN starts as documented", "[frames]") {
  Curve const line(std::vector<glm::dvec3>{{0, 0, 0}, {1, 2, 0}, {2, 3, 1}, {3, 3, 3}});
  std::vector<Frame<double>> frenet(10);
  std::vector<Frame<double>> along(10);
  std::vector<Frame<double>> zero(10);
  std::vector<Frame<double>> nan(10);
  crspline::rotation_minimizing_frames(line, std::span<Frame<double>>(frenet));
  glm::dvec3 const t = frenet[0].tangent;
  crspline::rotation_minimizing_frames(line, std::span<Frame<double>>(along), 3.0 * t);
  crspline::rotation_minimizing_frames(line, std::span<Frame<double>>(zero), glm::dvec3(0));
  crspline::rotation_minimizing_frames(line, std::span<Frame<double>>(nan),
                                       glm::dvec3(std::numeric_limits<double>::quiet_NaN()));
  CHECK(near(along[9].normal, frenet[9].normal, 0.0));
  CHECK(near(zero[9].normal, frenet[9].normal, 0.0));
  CHECK(crspline::test::is_nan(nan[0].normal));
  CHECK(crspline::test::is_nan(nan[9].normal));
}
