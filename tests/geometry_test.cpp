// Geometry against closed forms, brute force and defining properties: arc
// length, arc-length parametrization, closest point, bounds, differential
// geometry and frames.
#include <crspline/catmull_rom_curve.hpp>
#include <crspline/frames.hpp>
#include <crspline/hermite_curve.hpp>
#include <crspline/measured.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include <glm/geometric.hpp>

#include "test_framework.hpp"

using crspline::CatmullRomCurve;
using crspline::CurveOptions;
using crspline::Measured;
using crspline::test::near;
using crspline::test::str;

namespace {

// Composite Simpson's rule on a fine grid of every segment: a brute-force
// arc length that shares no code with the library's adaptive quadrature.
// Panels stop at the knots, where the speed has a kink that would cost
// Simpson's rule its order.
template <glm::length_t L, typename T>
double simpson_length(CatmullRomCurve<L, T> const& curve, double x0, double x1,
                      int panels_per_segment = 2000) {
  auto piece = [&](double a, double b, std::size_t j) {
    // The segment's own derivative, even at its closing knot.
    auto const s = curve.segment(j);
    double const k0 = double(curve.knots()[j]);
    double const h = double(curve.knots()[j + 1]) - k0;
    auto speed_in = [&](double x) {
      auto const d = glm::vec<L, double>(s.derivative(T((x - k0) / h))) / h;
      return std::sqrt(glm::dot(d, d));
    };
    int const n = panels_per_segment;
    double const step = (b - a) / n;
    double sum = speed_in(a) + speed_in(b);
    for (int i = 1; i < n; ++i) {
      sum += (i % 2 == 1 ? 4.0 : 2.0) * speed_in(a + i * step);
    }
    return sum * step / 3;
  };
  double total = 0;
  auto const k = curve.knots();
  for (std::size_t j = 0; j + 1 < k.size(); ++j) {
    double const a = std::max(x0, double(k[j]));
    double const b = std::min(x1, double(k[j + 1]));
    if (b > a) {
      total += piece(a, b, j);
    }
  }
  return total;
}

std::vector<glm::dvec3> helix_points(std::size_t n, double turns) {
  std::vector<glm::dvec3> p(n);
  for (std::size_t i = 0; i < n; ++i) {
    double const a = 2 * std::numbers::pi * turns * double(i) / double(n - 1);
    p[i] = {std::cos(a), std::sin(a), 0.3 * a};
  }
  return p;
}

std::vector<glm::dvec2> circle_points(std::size_t n, double radius) {
  std::vector<glm::dvec2> p(n);
  for (std::size_t i = 0; i < n; ++i) {
    double const a = 2 * std::numbers::pi * double(i) / double(n);
    p[i] = {radius * std::cos(a), radius * std::sin(a)};
  }
  return p;
}

}  // namespace

TEST_CASE("Gauss-Kronrod rules integrate polynomials exactly to their degree", "[geometry]") {
  // (10, 21) on [-1, 1]: Kronrod exact to degree 31, Gauss to 19, and
  // neither beyond, which tells these rules from any other pair.
  for (int k = 0; k <= 32; ++k) {
    auto const r = crspline::detail::gauss_kronrod<double>([k](double x) { return std::pow(x, k); },
                                                           -1.0, 1.0);
    INFO("x^" << k);
    double const exact = k % 2 == 0 ? 2.0 / (k + 1) : 0.0;
    if (k <= 31) {
      CHECK(std::fabs(r.kronrod - exact) <= 1e-15);
    } else {
      CHECK(std::fabs(r.kronrod - exact) > 1e-13);
    }
    if (k <= 19) {
      CHECK(std::fabs(r.gauss - exact) <= 1e-15);
    } else if (k == 20) {
      CHECK(std::fabs(r.gauss - exact) > 1e-7);
    }
  }
}

TEST_CASE("Arc length of straight curves is the distance travelled", "[geometry]") {
  glm::dvec3 const a(1, 2, 3);
  glm::dvec3 const b(-2, 6, 15);
  Measured const two{CatmullRomCurve<3, double>{a, b}};
  CHECK(std::fabs(two.length() - glm::length(b - a)) <= 1e-12 * glm::length(b - a));
  // Evenly spaced collinear points: the curve runs along the line, monotonically.
  std::vector<glm::dvec2> line;
  line.reserve(7);
  for (int i = 0; i < 7; ++i) {
    line.emplace_back(2.0 * i, -1.0 * i);
  }
  for (double alpha : {0.0, 0.5, 1.0}) {
    Measured const curve{CatmullRomCurve<2, double>(line, {.alpha = alpha})};
    CHECK(std::fabs(curve.length() - 6 * std::sqrt(5.0)) <= 1e-10 * curve.length());
  }
}

TEST_CASE("Arc length of a reproduced parabola matches its closed form", "[geometry]") {
  // Uniform Catmull-Rom tangents are exact central differences, so interior
  // segments through points of y = x^2 reproduce the parabola exactly.
  std::vector<glm::dvec2> p;
  for (int i = -4; i <= 4; ++i) {
    p.emplace_back(i * 0.5, (i * 0.5) * (i * 0.5));
  }
  Measured const curve{CatmullRomCurve<2, double>(p)};
  auto const closed_form = [](double x) {
    return x * std::sqrt(1 + 4 * x * x) / 2 + std::asinh(2 * x) / 4;
  };
  // Parameters 1 .. 7 are x = -1.5 .. 1.5.
  for (auto [u0, u1] : {std::pair{1.0, 7.0}, std::pair{2.0, 3.5}, std::pair{4.0, 4.25}}) {
    double const expected = closed_form(-2 + u1 * 0.5) - closed_form(-2 + u0 * 0.5);
    INFO("u " << u0 << " .. " << u1);
    CHECK(std::fabs(curve.length(u0, u1) - expected) <= 1e-10 * expected);
    CHECK(std::fabs(curve.length(u0, u1, 1e-13) - expected) <= 1e-12 * expected);
    CHECK(curve.length(u1, u0) == -curve.length(u0, u1));
  }
  // Curvature of y = x^2 is 2 / (1 + 4x^2)^(3/2).
  for (double u = 1; u < 7; u += 0.25) {  // the interior segments
    double const x = -2 + u * 0.5;
    CHECK(std::fabs(crspline::curvature(curve, u) - 2 / std::pow(1 + 4 * x * x, 1.5)) <= 1e-12);
  }
}

TEMPLATE_TEST_CASE("Arc lengths agree with brute force to the stated tolerance", "[geometry]",
                   float, double) {
  using T = TestType;
  std::mt19937 rng(41);
  auto const p = crspline::test::random_points<3, T>(rng, 12);
  double const tol = std::is_same_v<T, float> ? 1e-5 : 1e-9;
  std::vector<Measured<CatmullRomCurve<3, T>>> curves;
  curves.emplace_back(CatmullRomCurve<3, T>(p));
  curves.emplace_back(CatmullRomCurve<3, T>(p, CurveOptions<T>{.alpha = T(0.5)}));
  curves.emplace_back(CatmullRomCurve<3, T>(p, CurveOptions<T>{.alpha = T(1), .closed = true}));
  curves.emplace_back(CatmullRomCurve<3, T>(crspline::test::random_knots<T>(rng, 12), p));
  for (auto const& curve : curves) {
    double const total = simpson_length(curve, double(curve.t_min()), double(curve.t_max()));
    INFO("length " << curve.length() << " brute force " << total);
    CHECK(std::fabs(double(curve.length()) - total) <= tol * total);
    // Additive over a split anywhere.
    T const mid = curve.t_min() + T(0.37) * (curve.t_max() - curve.t_min());
    T const a = curve.length(curve.t_min(), mid);
    T const b = curve.length(mid, curve.t_max());
    CHECK(std::fabs(double(a + b) - double(curve.length())) <= tol * total);
    CHECK(std::fabs(double(a) - simpson_length(curve, double(curve.t_min()), double(mid))) <=
          tol * total);
  }
}

TEST_CASE("A closed curve through points of a circle is nearly the circle", "[geometry]") {
  double const radius = 3.0;
  Measured const curve{
      CatmullRomCurve<2, double>(circle_points(64, radius), {.alpha = 0.5, .closed = true})};
  CHECK(std::fabs(curve.length() - 2 * std::numbers::pi * radius) <= 1e-5 * radius);
  for (double x = 0; x < curve.t_max(); x += curve.t_max() / 97) {
    CHECK(std::fabs(crspline::curvature(curve, x) - 1 / radius) <= 1e-2 / radius);
  }
  auto const centre = curve.closest(glm::dvec2(0, 0));
  CHECK(std::fabs(centre.distance - radius) <= 1e-5 * radius);
}

TEST_CASE("parameter_at_length inverts length", "[geometry]") {
  std::mt19937 rng(42);
  auto const p = crspline::test::random_points<3, double>(rng, 20);
  Measured const curve{CatmullRomCurve<3, double>(p, {.alpha = 0.5})};
  double const total = curve.length();
  CHECK(curve.parameter_at_length(0) == curve.t_min());
  CHECK(curve.parameter_at_length(total) == curve.t_max());
  CHECK(curve.parameter_at_length(-1) == curve.t_min());
  CHECK(curve.parameter_at_length(2 * total) == curve.t_max());
  CHECK(std::isnan(curve.parameter_at_length(std::numeric_limits<double>::quiet_NaN())));
  double previous = curve.t_min();
  std::uniform_real_distribution<double> s_of(0, total);
  std::vector<double> targets(500);
  for (double& s : targets) {
    s = s_of(rng);
  }
  std::sort(targets.begin(), targets.end());
  for (double s : targets) {
    double const x = curve.parameter_at_length(s);
    INFO("s " << s << " x " << x);
    CHECK(std::fabs(curve.length(curve.t_min(), x, 1e-13) - s) <= 1e-9 * total);
    CHECK(x >= previous);
    previous = x;
  }
}

TEMPLATE_TEST_CASE("sample_by_length spaces points evenly by arc length", "[geometry]", float,
                   double) {
  using T = TestType;
  std::mt19937 rng(43);
  auto p = crspline::test::random_points<3, T>(rng, 15);
  p[6] = p[5];  // a hold: two coincident points (uniform knots accept it)
  double const tol = std::is_same_v<T, float> ? 2e-4 : 1e-8;
  for (bool closed : {false, true}) {
    Measured const curve{CatmullRomCurve<3, T>(p, {.closed = closed})};
    std::vector<glm::vec<3, T>> out(301);
    curve.sample_by_length(out);
    CHECK(out.front() == curve.position(curve.t_min()));
    CHECK(out.back() == curve.position(curve.t_max()));
    double const step = double(curve.length()) / double(out.size() - 1);
    auto previous = double(curve.t_min());
    for (std::size_t i = 1; i < out.size(); ++i) {
      // The parameter of point i, found independently of the library's
      // length solver by the exact closest point (the points are on the
      // curve); the last is the end, which on a loop is also the start.
      T const x = i + 1 == out.size() ? curve.t_max() : curve.closest(out[i]).parameter;
      INFO("closed " << closed << " i " << i << " got " << str(out[i]) << " want "
                     << str(curve.position(x)));
      CHECK(near(out[i], curve.position(x), T(tol * double(curve.length()))));
      double const spacing = simpson_length(curve, previous, double(x), 2000);
      CHECK(std::fabs(spacing - step) <= tol * double(curve.length()));
      previous = double(x);
    }
  }
}

TEST_CASE("closest agrees with brute force on thousands of queries", "[geometry]") {
  std::mt19937 rng(44);
  auto const p = crspline::test::random_points<3, double>(rng, 25);
  std::vector<Measured<CatmullRomCurve<3, double>>> curves;
  curves.emplace_back(CatmullRomCurve<3, double>(p, CurveOptions<double>{.alpha = 0.5}));
  curves.emplace_back(
      CatmullRomCurve<3, double>(p, CurveOptions<double>{.kappa = 0.8, .closed = true}));
  curves.emplace_back(
      CatmullRomCurve<3, double>(helix_points(30, 3), CurveOptions<double>{.alpha = 0.5}));
  for (auto const& curve : curves) {
    // Dense samples: the brute-force reference.
    std::vector<glm::dvec3> dense(200 * curve.segment_count() + 1);
    curve.sample(dense);
    double spacing = 0;
    for (std::size_t i = 1; i < dense.size(); ++i) {
      spacing = std::max(spacing, glm::length(dense[i] - dense[i - 1]));
    }
    std::uniform_real_distribution<double> coord(-15, 15);
    std::uniform_real_distribution<double> param(curve.t_min(), curve.t_max());
    for (int k = 0; k < 1500; ++k) {
      glm::dvec3 q(coord(rng), coord(rng), coord(rng));
      if (k % 3 == 1) {
        q = curve.position(param(rng));  // on the curve
      } else if (k % 3 == 2) {
        q *= 100.0;  // far away
      }
      auto const found = curve.closest(q);
      double brute = std::numeric_limits<double>::infinity();
      for (auto const& d : dense) {
        brute = std::min(brute, glm::length(d - q));
      }
      INFO("query " << str(q) << " found " << found.distance << " brute " << brute);
      CHECK(found.distance <= brute + 1e-12 * (1 + brute));  // never worse than brute force
      CHECK(found.distance >= brute - spacing);              // and within its resolution
      CHECK(near(found.point, curve.position(found.parameter), 1e-12 * (1 + brute)));
      CHECK(std::fabs(found.distance - glm::length(found.point - q)) <= 1e-12 * (1 + brute));
      if (k % 3 == 1) {
        CHECK(found.distance <= 1e-9);
      }
    }
  }
  Measured const curve{CatmullRomCurve<3, double>(p)};
  CHECK(std::isnan(curve.closest(glm::dvec3(std::numeric_limits<double>::quiet_NaN())).distance));
}

TEMPLATE_TEST_CASE("bounds is the exact box of the curve", "[geometry]", float, double) {
  using T = TestType;
  std::mt19937 rng(45);
  auto const p = crspline::test::random_points<3, T>(rng, 10);
  for (T alpha : {T(0), T(0.5)}) {
    Measured const curve{CatmullRomCurve<3, T>(p, {.kappa = T(0.9), .alpha = alpha})};
    auto const box = curve.bounds();
    std::vector<glm::vec<3, T>> dense(100000);
    curve.sample(dense);
    glm::vec<3, T> lo = dense[0];
    glm::vec<3, T> hi = dense[0];
    for (auto const& d : dense) {
      lo = glm::min(lo, d);
      hi = glm::max(hi, d);
    }
    T const slack = std::is_same_v<T, float> ? T(1e-4) : T(1e-10);
    for (glm::length_t c = 0; c < 3; ++c) {
      INFO("axis " << c << " box " << box.min[c] << " .. " << box.max[c] << " samples " << lo[c]
                   << " .. " << hi[c]);
      CHECK(box.min[c] <= lo[c] + slack);  // contains every sample
      CHECK(box.max[c] >= hi[c] - slack);
      CHECK(box.min[c] >= lo[c] - T(1e-3));  // and is no larger than the curve
      CHECK(box.max[c] <= hi[c] + T(1e-3));
    }
  }
}

TEST_CASE("Torsion and frames follow their definitions", "[geometry]") {
  Measured const helix{CatmullRomCurve<3, double>(helix_points(60, 2), {.alpha = 0.5})};
  // A circular helix of radius 1 and pitch 0.3 per radian: curvature
  // 1 / (1 + 0.09), torsion 0.3 / (1 + 0.09). The spline is close to it.
  double const x = helix.t_max() / 2;
  CHECK(std::fabs(crspline::curvature(helix, x) - 1 / 1.09) <= 3e-2);
  // Torsion from the third derivative against a second route: the rate at
  // which the Frenet binormal (first and second derivatives only) turns,
  // -dB/ds . N, by central differences inside one segment.
  for (std::size_t j = 5; j < 50; j += 7) {
    double const at = 0.5 * (helix.knots()[j] + helix.knots()[j + 1]);
    double const h = 1e-5 * (helix.knots()[j + 1] - helix.knots()[j]);
    auto const before = crspline::frenet_frame(helix, at - h);
    auto const after = crspline::frenet_frame(helix, at + h);
    double const ds = helix.length(at - h, at + h, 1e-14);
    double const by_frames =
        -glm::dot(after.binormal - before.binormal, crspline::frenet_frame(helix, at).normal) / ds;
    INFO("segment " << j << " torsion " << crspline::torsion(helix, at) << " from frames "
                    << by_frames);
    CHECK(std::fabs(crspline::torsion(helix, at) - by_frames) <= 1e-5 * (1 + std::fabs(by_frames)));
  }
  // The Frenet frame is orthonormal and its normal is the curvature direction.
  auto const f = crspline::frenet_frame(helix, x);
  CHECK(std::fabs(glm::dot(f.tangent, f.normal)) <= 1e-12);
  CHECK(std::fabs(glm::length(f.normal) - 1) <= 1e-12);
  CHECK(near(f.binormal, glm::cross(f.tangent, f.normal), 1e-15));
  CHECK(near(f.normal, glm::normalize(crspline::curvature_vector(helix, x)), 1e-12));

  // Rotation-minimizing frames do not spin about the tangent; Frenet frames
  // on a helix spin at the torsion's rate.
  std::vector<crspline::Frame<double>> rmf(4000);
  crspline::rotation_minimizing_frames(helix, rmf);
  double const dx = (helix.t_max() - helix.t_min()) / double(rmf.size() - 1);
  double worst_rmf = 0;
  double least_frenet = std::numeric_limits<double>::infinity();
  for (std::size_t i = 100; i + 100 < rmf.size(); ++i) {
    double const ds =
        helix.length(helix.t_min() + dx * double(i), helix.t_min() + dx * double(i + 1));
    CHECK(std::fabs(glm::dot(rmf[i].tangent, rmf[i].normal)) <= 1e-12);
    CHECK(std::fabs(glm::length(rmf[i].normal) - 1) <= 1e-12);
    worst_rmf = std::max(
        worst_rmf, std::fabs(glm::dot(rmf[i + 1].normal - rmf[i].normal, rmf[i].binormal)) / ds);
    auto const a = crspline::frenet_frame(helix, helix.t_min() + dx * double(i));
    auto const b = crspline::frenet_frame(helix, helix.t_min() + dx * double(i + 1));
    least_frenet =
        std::min(least_frenet, std::fabs(glm::dot(b.normal - a.normal, a.binormal)) / ds);
  }
  CHECK(worst_rmf <= 1e-3);

  // Relative to the Frenet frame, a rotation-minimizing frame turns back by
  // the integral of the torsion: the frames (reflections of first
  // derivatives) against the torsion (third derivatives), two routes. Within
  // one segment only: at knots the second derivative, hence the Frenet
  // normal, jumps.
  for (std::size_t j = 3; j < 55; j += 9) {
    double const k0 = helix.knots()[j];
    double const k1 = helix.knots()[j + 1];
    auto const first = static_cast<std::size_t>(std::ceil((k0 - helix.t_min()) / dx)) + 1;
    auto const last = static_cast<std::size_t>(std::floor((k1 - helix.t_min()) / dx)) - 1;
    auto angle_at = [&](std::size_t i) {
      auto const frenet = crspline::frenet_frame(helix, helix.t_min() + dx * double(i));
      return std::atan2(glm::dot(glm::cross(frenet.normal, rmf[i].normal), frenet.tangent),
                        glm::dot(frenet.normal, rmf[i].normal));
    };
    double turned = angle_at(last) - angle_at(first);
    turned -= 2 * std::numbers::pi * std::round(turned / (2 * std::numbers::pi));
    double const a = helix.t_min() + dx * double(first);
    double const b = helix.t_min() + dx * double(last);
    auto g = [&](double u) {
      return crspline::torsion(helix, u) * glm::length(helix.derivative(u));
    };
    int const n = 200;
    double sum = g(a) + g(b);
    for (int i = 1; i < n; ++i) {
      sum += (i % 2 == 1 ? 4.0 : 2.0) * g(a + (b - a) * i / n);
    }
    double const integral = sum * (b - a) / (3 * n);
    INFO("segment " << j << " turned " << turned << " integral of torsion " << integral);
    CHECK(std::fabs(turned + integral) <= 1e-5);
  }
  CHECK(least_frenet >= 0.2);  // about the torsion, 0.275

  // A loop's frames meet at the seam.
  Measured const loop{CatmullRomCurve<3, double>(
      std::vector<glm::dvec3>{{0, 0, 0}, {4, 0, 1}, {4, 3, -1}, {1, 4, 2}, {-1, 2, 0}},
      {.alpha = 0.5, .closed = true})};
  std::vector<crspline::Frame<double>> frames(500);
  crspline::rotation_minimizing_frames(loop, frames);
  CHECK(near(frames.front().normal, frames.back().normal, 1e-9));
  CHECK(near(frames.front().tangent, frames.back().tangent, 1e-9));
}

TEST_CASE("Straight pieces, inflections and cusps give no NaN", "[geometry]") {
  // Collinear: zero curvature everywhere. An S: an inflection. A point
  // repeated twice around another: a stationary point of the uniform curve.
  std::vector<std::vector<glm::dvec3>> const sets{
      {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {3, 3, 3}},
      {{0, 0, 0}, {1, 1, 0}, {2, 0, 0}, {3, -1, 0}, {4, 0, 0}},
      {{0, 0, 0}, {1, 0, 0}, {0, 0, 0}, {1, 0, 0}}};
  for (auto const& p : sets) {
    Measured const curve{CatmullRomCurve<3, double>(p)};
    std::vector<crspline::Frame<double>> frames(64);
    crspline::rotation_minimizing_frames(curve, frames);
    for (double x = 0; x <= curve.t_max(); x += 1.0 / 64) {
      INFO("x " << x);
      auto const t = crspline::unit_tangent(curve, x);
      auto const f = crspline::frenet_frame(curve, x);
      CHECK(std::isfinite(crspline::curvature(curve, x)));
      CHECK(std::isfinite(crspline::torsion(curve, x)));
      CHECK(std::isfinite(glm::dot(t, t)));
      CHECK(std::isfinite(glm::dot(f.normal, f.binormal)));
      CHECK(std::fabs(glm::length(f.normal) - 1) <= 1e-12);
    }
    for (auto const& f : frames) {
      CHECK(std::fabs(glm::length(f.normal) - 1) <= 1e-9);
    }
    CHECK(std::isfinite(curve.length()));
  }
  Measured const line{CatmullRomCurve<3, double>(sets[0])};
  for (double x = 0; x <= 3; x += 0.125) {
    CHECK(crspline::curvature(line, x) == 0.0);  // parallel derivatives, up to rounding
    CHECK(crspline::torsion(line, x) == 0.0);
  }
}

TEST_CASE("Root isolation finds every root, also one on a subdivision point", "[geometry]") {
  auto roots_of = [](std::array<double, 4> const& c) {
    std::vector<double> found;
    crspline::detail::roots_in_unit_interval(c, [&](double t) {
      if (found.empty() || t > found.back() + 1e-9) {
        found.push_back(t);
      }
    });
    return found;
  };
  // (t - a)(t - b)(t - c), with roots where the subdivision splits.
  for (auto [a, b, c] : {std::array{0.2, 0.5, 0.8}, std::array{0.25, 0.5, 0.75},
                         std::array{0.1, 0.125, 0.9}, std::array{0.5, 0.6, 0.95}}) {
    std::array<double, 4> const p{-a * b * c, a * b + a * c + b * c, -(a + b + c), 1.0};
    auto const found = roots_of(p);
    INFO("roots " << a << " " << b << " " << c);
    REQUIRE(found.size() == 3);
    CHECK(std::fabs(found[0] - a) <= 1e-12);
    CHECK(std::fabs(found[1] - b) <= 1e-12);
    CHECK(std::fabs(found[2] - c) <= 1e-12);
  }
  // From the fuzzer: c' . c'' of a curve that turns back on itself twice, with
  // a root at 0.5 whose Horner value at the split has the wrong sign.
  std::vector<glm::vec3> const pf{{2, 3, 3}, {63.3270264f, 100, -2}};
  std::vector<glm::dvec3> const pd(pf.begin(), pf.end());
  Measured const curve{CatmullRomCurve<3, double>(pd, {.kappa = -59.3755, .alpha = 1.0})};
  auto const minima =
      crspline::detail::speed_minima(crspline::detail::Velocity(curve.segment(0).to_power()));
  CHECK(std::fabs(minima[0] - 0.2065824903457685) <= 1e-9);
  CHECK(std::fabs(minima[1] - 0.5) <= 1e-9);
  CHECK(std::fabs(minima[2] - 0.7934175096542315) <= 1e-9);
  double const x = 84.3229218;
  CHECK(std::fabs(curve.length(0, x) + curve.length(x, curve.t_max()) - curve.length()) <=
        1e-9 * curve.length());
}

TEST_CASE("closest finds the turnaround of a hold, on the subdivision point", "[geometry]") {
  // Two holds on a closed uniform loop: each hold segment turns back exactly
  // at its middle, t = 0.5, where root isolation splits.
  std::vector<glm::dvec2> const p{{0, 0}, {0, 0}, {10, 0}, {10, 0}};
  Measured const loop{CatmullRomCurve<2, double>(p, {.closed = true})};
  auto const found = loop.closest({-2, -0.5});
  // The hold segment 0 runs from (0,0) out to x = -1.25 at t = 0.5 and back.
  CHECK(std::fabs(loop.position(0.5).x + 1.25) <= 1e-12);
  CHECK(found.distance <= std::hypot(0.75, 0.5) + 1e-12);
  // A grid around the loop against brute force on dense samples.
  std::vector<glm::dvec2> dense(4000 * loop.segment_count() + 1);
  loop.sample(dense);
  int wrong = 0;
  for (int i = 0; i <= 100; ++i) {
    for (int k = 0; k <= 100; ++k) {
      glm::dvec2 const q(-4 + 0.18 * i, -4 + 0.08 * k);
      double brute = std::numeric_limits<double>::infinity();
      for (auto const& d : dense) {
        brute = std::min(brute, glm::length(d - q));
      }
      wrong += static_cast<int>(loop.closest(q).distance > brute + 1e-12 * (1 + brute));
    }
  }
  CHECK(wrong == 0);
}

TEST_CASE("closest on a 1-D curve: a query on the curve is at distance zero", "[geometry]") {
  // A 1-D curve passes through every value between its extremes, so a query
  // made as position(x) is on it. The fuzzer found a segment falling 154 with
  // flat ends where the expanded quintic's rounding left the root 1e-10 off;
  // here that segment, then random segments with tangents up to 200.
  std::mt19937 rng(61);
  std::uniform_real_distribution<double> value(-100, 100);
  std::uniform_real_distribution<double> slope(-200, 200);
  for (int c = 0; c < 20; ++c) {
    std::vector<double> knots{0, 1};
    std::vector<glm::dvec1> points{glm::dvec1(99.9972381), glm::dvec1(-54.5098039)};
    std::vector<glm::dvec1> tangents{glm::dvec1(0), glm::dvec1(0)};
    if (c > 0) {
      knots = {0, 1, 2.5, 3};
      points.assign(4, glm::dvec1(0));
      tangents.assign(4, glm::dvec1(0));
      for (std::size_t i = 0; i < 4; ++i) {
        points[i].x = value(rng);
        tangents[i].x = slope(rng);
      }
    }
    Measured const curve{crspline::HermiteCurve<1, double>(knots, points, tangents)};
    std::uniform_real_distribution<double> x(0, knots.back());
    double worst = 0;
    for (int k = 0; k < 2000; ++k) {
      worst = std::max(worst, curve.closest(curve.position(x(rng))).distance);
    }
    INFO("curve " << c);
    // The curve's own rounding: a few ulps of values up to about 400.
    CHECK(worst <= 64 * std::numeric_limits<double>::epsilon() * 400);
  }
}

TEMPLATE_TEST_CASE("closest on a polyline traced with zero tangents (kappa = 0)", "[geometry]",
                   float, double) {
  // With kappa = 0 every segment is its chord, run with zero speed at both
  // ends: the curve is the polyline through the points, and the nearest
  // point is the closed-form nearest point on the nearest chord. The speed
  // vanishing at both ends makes both ends roots of the closest-point
  // polynomial, which must not hide the root between them.
  using T = TestType;
  using V = glm::vec<3, T>;
  std::mt19937 rng(47);
  auto const p = crspline::test::random_points<3, T>(rng, 8);
  Measured const curve{CatmullRomCurve<3, T>(p, {.kappa = T(0)})};
  std::uniform_real_distribution<T> coord(T(-30), T(30));
  T const scale = T(100);
  for (int k = 0; k < 2000; ++k) {
    V const q(coord(rng), coord(rng), coord(rng));
    T best = std::numeric_limits<T>::infinity();
    for (std::size_t j = 0; j + 1 < p.size(); ++j) {
      V const d = p[j + 1] - p[j];
      T const u = std::clamp(glm::dot(q - p[j], d) / glm::dot(d, d), T(0), T(1));
      best = std::min(best, glm::length(p[j] + u * d - q));
    }
    auto const found = curve.closest(q);
    INFO("query " << str(q) << " found " << found.distance << " closed form " << best);
    CHECK(std::fabs(found.distance - best) <= T(64) * std::numeric_limits<T>::epsilon() * scale);
  }
}

TEMPLATE_TEST_CASE("closest on mirror-symmetric curves, queried on their axis", "[geometry]", float,
                   double) {
  // Points mirrored about x = 0 (an odd count puts one on the axis): the
  // nearest point of an axis query is often exactly at a segment's middle,
  // where root isolation splits. Brute force on dense samples is the reference.
  using T = TestType;
  using V = glm::vec<2, T>;
  std::mt19937 rng(53);
  std::uniform_real_distribution<T> coord(T(0.5), T(10));
  int wrong = 0;
  int queries = 0;
  for (int c = 0; c < 30; ++c) {
    std::vector<V> half;
    half.reserve(3);
    for (int i = 0; i < 3; ++i) {
      half.emplace_back(coord(rng), coord(rng) - T(5));
    }
    std::vector<V> p;
    p.reserve(7);
    for (auto it = half.rbegin(); it != half.rend(); ++it) {
      p.emplace_back(-it->x, it->y);
    }
    if (c % 2 == 0) {
      p.emplace_back(T(0), coord(rng) - T(5));
    }
    p.insert(p.end(), half.begin(), half.end());
    bool const closed = c % 3 == 0;
    Measured const curve{CatmullRomCurve<2, T>(p, {.closed = closed})};
    std::vector<V> dense(2000 * curve.segment_count() + 1);
    curve.sample(dense);
    for (int k = 0; k <= 80; ++k) {
      V const q(T(0), T(-12) + T(0.3) * T(k));
      T brute = std::numeric_limits<T>::infinity();
      for (auto const& d : dense) {
        brute = std::min(brute, glm::length(d - q));
      }
      T const found = curve.closest(q).distance;
      T const slack = T(64) * std::numeric_limits<T>::epsilon() * T(20);
      wrong += static_cast<int>(found > brute + slack);
      ++queries;
    }
  }
  INFO(wrong << " of " << queries << " farther than brute force");
  CHECK(wrong == 0);
}
