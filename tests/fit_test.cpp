// Smoothing splines against scipy 1.10 (tests/data/smoothing_reference.txt,
// made by make_smoothing_reference.py), against the definition (the
// objective's first-order condition, computed here by its own formula) and
// against a brute-force GCV score (the hat matrix's trace from n unit
// responses, not the library's band recursion).
#include <crspline/cubic_spline.hpp>
#include <crspline/fit.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "test_framework.hpp"

using crspline::HermiteCurve;
using crspline::test::contains;
using crspline::test::read_numbers;
using crspline::test::thrown_message;
using crspline::test::vectors;

namespace {

struct Case {
  int dim = 0;
  std::size_t n = 0;
  bool weighted = false;
  double lambda = 0;
  std::vector<double> x, y, w, params, values, gcv_lambdas;
};

std::vector<Case> read_cases() {
  std::ifstream file(CRSPLINE_TEST_DATA_DIR "/smoothing_reference.txt");
  REQUIRE(file.good());
  std::vector<Case> cases;
  std::string line;
  while (std::getline(file, line)) {
    if (line.empty() || line[0] == '#') {
      continue;
    }
    std::istringstream in(line);
    Case c;
    int weighted = 0;
    in >> c.dim >> c.n >> weighted >> c.lambda;
    c.weighted = weighted != 0;
    auto const dim = static_cast<std::size_t>(c.dim);
    c.x = read_numbers(in, c.n);
    c.y = read_numbers(in, c.n * dim);
    c.w = read_numbers(in, c.n);
    std::size_t q = 0;
    in >> q;
    c.params = read_numbers(in, q);
    c.values = read_numbers(in, q * 3 * dim);
    c.gcv_lambdas = read_numbers(in, dim);
    REQUIRE(!in.fail());
    cases.push_back(std::move(c));
  }
  return cases;
}

HermiteCurve<1, double> smooth_1d(std::vector<double> const& x, std::vector<double> const& y,
                                  std::vector<double> const& w, double lambda) {
  std::vector<glm::dvec1> values(y.size());
  for (std::size_t i = 0; i < y.size(); ++i) {
    values[i].x = y[i];
  }
  return crspline::smoothing_spline(x, values, w, lambda);
}

// The GCV score (1/n) sum (y - f)^2 / (1 - tr A / n)^2 by brute force:
// A's diagonal from the spline of each unit vector (the fit is linear in y).
double brute_gcv(std::vector<double> const& x, std::vector<double> const& y,
                 std::vector<double> const& w, double lambda) {
  std::size_t const n = x.size();
  auto const fit = smooth_1d(x, y, w, lambda);
  double residual2 = 0;
  double trace = 0;
  std::vector<double> unit(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    double const r = y[i] - fit.position(x[i]).x;
    residual2 += r * r;
    unit[i] = 1;
    trace += smooth_1d(x, unit, w, lambda).position(x[i]).x;
    unit[i] = 0;
  }
  double const d = 1 - trace / double(n);
  return residual2 / double(n) / (d * d);
}

template <glm::length_t L>
void check_against_scipy(Case const& c) {
  using V = glm::vec<L, double>;
  auto const y = vectors<L>(c.y);
  auto const curve = crspline::smoothing_spline(c.x, y, c.w, c.lambda);
  // Tolerance: 1e-8 of each order's largest magnitude among scipy's values.
  std::array<double, 3> scale{};
  for (std::size_t i = 0; i < c.params.size(); ++i) {
    for (std::size_t order = 0; order < 3; ++order) {
      for (std::size_t k = 0; k < L; ++k) {
        scale[order] = std::max(scale[order], std::fabs(c.values[(i * 3 + order) * L + k]));
      }
    }
  }
  for (std::size_t i = 0; i < c.params.size(); ++i) {
    double const t = c.params[i];
    std::array<V, 3> const got{curve.position(t), curve.derivative(t),
                               curve.template derivative<2>(t)};
    for (std::size_t order = 0; order < 3; ++order) {
      for (std::size_t k = 0; k < L; ++k) {
        double const want = c.values[(i * 3 + order) * L + k];
        INFO("n " << c.n << " t " << t << " order " << order << " component " << k);
        CHECK(std::fabs(got[order][static_cast<glm::length_t>(k)] - want) <= 1e-8 * scale[order]);
      }
    }
  }
  // GCV: each component's lambda scores no worse than scipy's, both
  // scored here; the GCV curve is the fixed-lambda curve at those lambdas.
  std::vector<double> const no_weights;
  std::vector<double> const& w = c.weighted ? c.w : no_weights;
  std::vector<double> const ones(c.n, 1.0);
  auto const chosen = crspline::smoothing_lambda(std::span<double const>(c.x),
                                                 std::span<V const>(y), std::span<double const>(w));
  auto const gcv_curve =
      c.weighted ? crspline::smoothing_spline(c.x, y, c.w) : crspline::smoothing_spline(c.x, y);
  for (glm::length_t k = 0; k < L; ++k) {
    std::vector<double> yk(c.n);
    for (std::size_t i = 0; i < c.n; ++i) {
      yk[i] = y[i][k];
    }
    std::vector<double> const& wk = c.weighted ? c.w : ones;
    double const ours = brute_gcv(c.x, yk, wk, chosen[k]);
    double const scipy = brute_gcv(c.x, yk, wk, c.gcv_lambdas[static_cast<std::size_t>(k)]);
    INFO("n " << c.n << " component " << k << " lambda " << chosen[k] << " (scipy "
              << c.gcv_lambdas[static_cast<std::size_t>(k)] << ") score " << ours << " (scipy "
              << scipy << ")");
    CHECK(chosen[k] > 0);
    CHECK(chosen[k] <= double(c.n));
    CHECK(ours <= scipy * (1 + 1e-6));
    auto const alone = smooth_1d(c.x, yk, wk, chosen[k]);
    for (double t : c.params) {
      CHECK(std::fabs(gcv_curve.position(t)[k] - alone.position(t).x) <=
            1e-12 * (1 + std::fabs(alone.position(t).x)));
    }
  }
}

// The objective sum w (y - f(x))^2 + lambda int f''^2, by its own formula:
// f'' is linear on each segment, so its square integrates exactly.
double objective(HermiteCurve<1, double> const& f, std::vector<double> const& x,
                 std::vector<double> const& y, std::vector<double> const& w, double lambda) {
  double fit = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    double const r = y[i] - f.position(x[i]).x;
    fit += w[i] * r * r;
  }
  double bend = 0;
  auto const knots = f.knots();
  for (std::size_t j = 0; j + 1 < knots.size(); ++j) {
    double const h = knots[j + 1] - knots[j];
    auto const s = f.segment(j);
    double const a = s.derivative<2>(0.0).x / (h * h);
    double const b = s.derivative<2>(1.0).x / (h * h);
    bend += h * (a * a + a * b + b * b) / 3;
  }
  return fit + lambda * bend;
}

HermiteCurve<1, double> plus(HermiteCurve<1, double> const& f, HermiteCurve<1, double> const& g,
                             double sign) {
  std::vector<glm::dvec1> p(f.points().size());
  std::vector<glm::dvec1> m(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    p[i] = f.points()[i] + sign * g.points()[i];
    m[i] = f.out_tangents()[i] + sign * g.out_tangents()[i];
  }
  return HermiteCurve<1, double>(f.knots(), p, m);
}

}  // namespace

TEST_CASE("smoothing_spline matches scipy's make_smoothing_spline", "[fit]") {
  auto const cases = read_cases();
  REQUIRE(cases.size() >= 8);
  for (Case const& c : cases) {
    switch (c.dim) {
      case 1:
        check_against_scipy<1>(c);
        break;
      case 2:
        check_against_scipy<2>(c);
        break;
      default:
        check_against_scipy<3>(c);
        break;
    }
  }
}

TEST_CASE("The smoothing spline minimizes its objective", "[fit]") {
  // The objective is quadratic: f minimizes it exactly when the part of
  // J(f + e) - J(f - e) linear in e vanishes for every natural cubic spline e.
  std::mt19937 rng(71);
  std::uniform_real_distribution<double> noise(-0.3, 0.3);
  std::uniform_real_distribution<double> weight(0.2, 3);
  for (int trial = 0; trial < 6; ++trial) {
    std::size_t const n = 12 + 7 * static_cast<std::size_t>(trial);
    auto const x = crspline::test::random_knots<double>(rng, n, -1.0, 0.3);
    std::vector<double> y(n);
    std::vector<double> w(n);
    for (std::size_t i = 0; i < n; ++i) {
      y[i] = std::sin(x[i]) + noise(rng);
      w[i] = trial % 2 == 0 ? 1.0 : weight(rng);
    }
    if (trial == 5) {
      w[3] = 0;  // a dropped point: no term in the sum, no knot
    }
    double const lambda = std::pow(10.0, trial - 2);
    auto const f = smooth_1d(x, y, w, lambda);
    CHECK(f.knots().size() == (trial == 5 ? n - 1 : n));
    double const base = objective(f, x, y, w, lambda);
    for (int k = 0; k < 5; ++k) {
      std::vector<glm::dvec1> bump(f.knots().size());
      for (auto& b : bump) {
        b.x = noise(rng);
      }
      auto const e = crspline::cubic_spline(f.knots(), bump, crspline::SplineEnd::natural);
      double const up = objective(plus(f, e, 1), x, y, w, lambda);
      double const down = objective(plus(f, e, -1), x, y, w, lambda);
      INFO("trial " << trial << " lambda " << lambda << " J " << base << " up " << up << " down "
                    << down);
      CHECK(std::fabs(up - down) <= 1e-9 * (up + down));
      CHECK(up > base);
      // The same check fails for the spline of another lambda.
      auto const other = smooth_1d(x, y, w, lambda * 1.5);
      double const o_up = objective(plus(other, e, 1), x, y, w, lambda);
      double const o_down = objective(plus(other, e, -1), x, y, w, lambda);
      CHECK(objective(other, x, y, w, lambda) > base);
      CHECK(std::fabs(o_up - o_down) > 1e-6 * (o_up + o_down));
    }
  }
}

TEST_CASE("GCV's lambda is the least score over (0, n]", "[fit]") {
  std::mt19937 rng(73);
  std::normal_distribution<double> noise(0, 0.2);
  std::size_t const n = 60;
  auto const x = crspline::test::random_knots<double>(rng, n, 0.0, 0.1, 0.3);
  std::vector<double> y(n);
  std::vector<glm::dvec1> values(n);
  for (std::size_t i = 0; i < n; ++i) {
    y[i] = 2 * std::cos(0.4 * x[i]) + noise(rng);
    values[i].x = y[i];
  }
  std::vector<double> const ones(n, 1.0);
  double const chosen = crspline::smoothing_lambda(x, values).x;
  double const score = brute_gcv(x, y, ones, chosen);
  double best = std::numeric_limits<double>::infinity();
  for (int k = 0; k <= 160; ++k) {
    double const lambda = double(n) * std::pow(10.0, -k / 16.0);
    best = std::min(best, brute_gcv(x, y, ones, lambda));
  }
  INFO("lambda " << chosen << " score " << score << " grid's best " << best);
  CHECK(score <= best * (1 + 1e-9));
  CHECK(score <= brute_gcv(x, y, ones, chosen * 1.01));
  CHECK(score <= brute_gcv(x, y, ones, chosen / 1.01));
}

TEST_CASE("A float smoothing spline is the double one, rounded; float fits hold", "[fit]") {
  std::mt19937 rng(79);
  std::uniform_real_distribution<double> noise(-0.1, 0.1);
  std::size_t const n = 50;
  std::vector<double> xd(n);
  std::vector<float> xf(n);
  std::vector<glm::dvec2> yd(n);
  std::vector<glm::vec2> yf(n);
  for (std::size_t i = 0; i < n; ++i) {
    xf[i] = static_cast<float>(i) * 0.25f;
    xd[i] = double(xf[i]);
    yf[i] = glm::vec2(glm::dvec2(std::sin(xd[i]), std::cos(xd[i])) +
                      glm::dvec2(noise(rng), noise(rng)));
    yd[i] = glm::dvec2(yf[i]);
  }
  auto const d = crspline::smoothing_spline(xd, yd, 0.05);
  auto const f = crspline::smoothing_spline(xf, yf, 0.05f);
  auto const dg = crspline::smoothing_spline(xd, yd);
  auto const fg = crspline::smoothing_spline(xf, yf);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    float const t = xf[i] + 0.1f;
    CHECK(glm::length(glm::dvec2(f.position(t)) - d.position(double(t))) <= 1e-5);
    CHECK(glm::length(glm::dvec2(fg.position(t)) - dg.position(double(t))) <= 1e-4);
  }
  // fit in float: the tolerance holds at every sample, to float's rounding.
  auto const keyed = crspline::fit(xf, yf, 0.05f);
  auto const path = crspline::fit(yf, 0.05f);
  for (std::size_t i = 0; i < n; ++i) {
    CHECK(glm::length(keyed.position(xf[i]) - yf[i]) <= 0.05f * (1 + 1e-5f));
  }
  CHECK(path.points().front() == yf.front());
  CHECK(keyed.points().size() < n);
}

TEST_CASE("smoothing_spline refuses bad input, naming what and where", "[fit]") {
  std::vector<double> x{0, 1, 2, 3, 4};
  std::vector<glm::dvec2> y{{0, 0}, {1, 0}, {2, 1}, {3, 0}, {4, 0}};
  std::vector<double> w{1, 1, 1, 1, 1};
  auto const message = [&](auto&& build) { return thrown_message([&] { (void)build(); }); };
  auto const lam = [&](double lambda) {
    return message([&] { return crspline::smoothing_spline(x, y, lambda); });
  };
  CHECK(contains(lam(0), "crspline::smoothing_spline: lambda = 0 must be positive and finite"));
  CHECK(contains(lam(-1), "lambda = -1"));
  CHECK(contains(lam(std::numeric_limits<double>::infinity()), "lambda = inf"));
  CHECK(contains(lam(std::numeric_limits<double>::quiet_NaN()), "lambda = nan"));
  auto const with = [&](auto&& edit) {
    auto x2 = x;
    auto y2 = y;
    auto w2 = w;
    edit(x2, y2, w2);
    return message([&] { return crspline::smoothing_spline(x2, y2, w2, 1.0); });
  };
  CHECK(contains(with([](auto& x2, auto&, auto&) { x2.pop_back(); }), "expected 5 knots"));
  CHECK(contains(with([](auto& x2, auto&, auto&) { x2[2] = 1; }),
                 "knot 2 (1) is not greater than knot 1 (1)"));
  CHECK(contains(with([](auto& x2, auto&, auto&) { x2[3] = std::nan(""); }), "knot 3"));
  CHECK(contains(
      with([](auto&, auto& y2, auto&) { y2[4].y = std::numeric_limits<double>::infinity(); }),
      "point 4 has a non-finite coordinate (y = inf)"));
  CHECK(contains(with([](auto&, auto&, auto& w2) { w2.pop_back(); }),
                 "expected 5 weights (one per point), got 4"));
  CHECK(contains(with([](auto&, auto&, auto& w2) { w2[1] = -0.5; }),
                 "weight 1 is -0.5: weights must be zero or more and finite"));
  CHECK(contains(with([](auto&, auto&, auto& w2) { w2[2] = std::nan(""); }), "weight 2 is nan"));
  CHECK(contains(with([](auto&, auto&, auto& w2) {
                   w2 = {0, 1, 0, 1, 0};
                 }),
                 "needs at least 3 points with a positive weight, got 2"));
  CHECK(contains(with([](auto& x2, auto& y2, auto& w2) {
                   x2.resize(2);
                   y2.resize(2);
                   w2.resize(2);
                 }),
                 "needs at least 3 points, got 2"));
  // The non-throwing forms: an empty optional and the same error.
  crspline::CurveError error;
  w[0] = -1;
  CHECK(!crspline::try_smoothing_spline(std::span<double const>(x), std::span<glm::dvec2 const>(y),
                                        std::span<double const>(w), &error));
  CHECK(error.code == crspline::ErrorCode::weight_not_valid);
  CHECK(error.index == 0);
  CHECK(!crspline::try_smoothing_spline(std::span<double const>(x), std::span<glm::dvec2 const>(y),
                                        0.0, &error));
  CHECK(error.code == crspline::ErrorCode::lambda_not_valid);
}

namespace {

// A smooth channel: a sum of sines, with uniform noise of the given amplitude.
std::vector<glm::dvec2> channel(std::mt19937& rng, std::vector<double> const& times, double noise) {
  std::uniform_real_distribution<double> u(-1, 1);
  std::uniform_real_distribution<double> frequency(0.2, 2.5);
  std::array<double, 6> f{};
  for (double& v : f) {
    v = frequency(rng);
  }
  std::vector<glm::dvec2> out(times.size());
  for (std::size_t i = 0; i < times.size(); ++i) {
    double const t = times[i];
    out[i] =
        glm::dvec2(std::sin(f[0] * t) + 0.4 * std::sin(f[1] * t + 1) + 0.1 * std::cos(f[2] * t),
                   0.5 * std::cos(f[3] * t) + 0.3 * std::sin(f[4] * t) + 0.2 * f[5] * t) +
        noise * glm::dvec2(u(rng), u(rng));
  }
  return out;
}

}  // namespace

TEST_CASE("fit of a channel: every sample within tolerance, keys on sample times", "[fit]") {
  std::mt19937 rng(83);
  for (double rate : {30.0, 60.0, 120.0}) {
    for (double tolerance : {0.003, 0.02}) {
      std::vector<double> times(static_cast<std::size_t>(rate * 8));
      for (std::size_t i = 0; i < times.size(); ++i) {
        times[i] = double(i) / rate;
      }
      auto const values = channel(rng, times, tolerance / 4);
      auto const curve = crspline::fit(times, values, tolerance);
      double worst = 0;
      for (std::size_t i = 0; i < times.size(); ++i) {
        worst = std::max(worst, glm::length(curve.position(times[i]) - values[i]));
      }
      INFO("rate " << rate << " tolerance " << tolerance << " keys " << curve.points().size()
                   << " of " << times.size() << " worst " << worst);
      CHECK(worst <= tolerance);
      CHECK(curve.points().size() * 5 <= times.size());
      for (double k : curve.knots()) {
        CHECK(std::binary_search(times.begin(), times.end(), k));
      }
      CHECK(curve.position(times.front()) == values.front());
      CHECK(curve.position(times.back()) == values.back());
    }
  }
}

TEST_CASE("fit of a path: every point within tolerance by true distance", "[fit]") {
  std::mt19937 rng(89);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 4; ++trial) {
    double const tolerance = trial % 2 == 0 ? 0.05 : 0.2;
    std::vector<glm::dvec2> points;
    std::size_t const n = 400 + 300 * static_cast<std::size_t>(trial);
    for (std::size_t i = 0; i < n; ++i) {
      double const s = 10.0 * double(i) / double(n);
      points.emplace_back(std::cos(s) * (3 + std::sin(2 * s + trial)),
                          std::sin(s) * (3 + std::sin(2 * s + trial)));
      points.back() += tolerance / 3 * glm::dvec2(u(rng), u(rng));
    }
    if (trial >= 2) {
      // A corner: a straight run at right angles to the end.
      glm::dvec2 const end = points.back();
      glm::dvec2 const away =
          glm::normalize(glm::dvec2(-(end - points[n - 20]).y, (end - points[n - 20]).x));
      for (int k = 1; k <= 200; ++k) {
        points.push_back(end + 0.01 * k * away + tolerance / 3 * glm::dvec2(u(rng), u(rng)));
      }
    }
    auto const curve = crspline::fit(points, tolerance);
    // The brute-force distance: dense samples of every segment give an
    // upper bound on the true distance.
    std::vector<glm::dvec2> dense(400 * curve.segment_count() + 1);
    for (std::size_t k = 0; k < dense.size(); ++k) {
      dense[k] = curve.position(curve.t_min() + (curve.t_max() - curve.t_min()) * double(k) /
                                                    double(dense.size() - 1));
    }
    double worst = 0;
    for (auto const& p : points) {
      double best = std::numeric_limits<double>::infinity();
      for (auto const& d : dense) {
        best = std::min(best, glm::length(d - p));
      }
      worst = std::max(worst, best);
    }
    INFO("trial " << trial << " keys " << curve.points().size() << " of " << points.size()
                  << " worst " << worst);
    CHECK(worst <= tolerance * 1.001);
    CHECK(curve.points().size() * 10 <= points.size());
    CHECK(curve.points().front() == points.front());
    CHECK(curve.points().back() == points.back());
    bool broken = false;
    for (std::size_t k = 1; k + 1 < curve.points().size(); ++k) {
      auto const in = glm::normalize(curve.in_tangents()[k]);
      auto const out = glm::normalize(curve.out_tangents()[k]);
      broken = broken || glm::dot(in, out) < 0.5;
    }
    CHECK(broken == (trial >= 2));
  }
}

TEST_CASE("fit stops at max_keys", "[fit]") {
  std::mt19937 rng(97);
  std::vector<double> times(600);
  for (std::size_t i = 0; i < times.size(); ++i) {
    times[i] = double(i) / 60;
  }
  auto const values = channel(rng, times, 0.0);
  auto const curve =
      crspline::fit(times, values, 1e-6, crspline::FitOptions<double>{.max_keys = 7});
  CHECK(curve.points().size() <= 7);
}

TEST_CASE("fit refuses bad input, naming what and where", "[fit]") {
  std::vector<double> times{0, 1, 2, 3};
  std::vector<glm::dvec2> values{{0, 0}, {1, 0}, {2, 1}, {3, 0}};
  auto const channel_message = [&](double tolerance, crspline::FitOptions<double> options = {}) {
    return thrown_message([&] { (void)crspline::fit(times, values, tolerance, options); });
  };
  CHECK(contains(channel_message(0), "crspline::fit: tolerance = 0 must be positive and finite"));
  CHECK(contains(channel_message(std::nan("")), "tolerance = nan"));
  CHECK(contains(channel_message(std::numeric_limits<double>::infinity()), "tolerance = inf"));
  CHECK(contains(channel_message(0.1, {.corner_angle = 0}),
                 "options.corner_angle must be in (0, pi] radians (got 0)"));
  CHECK(contains(channel_message(0.1, {.corner_angle = 4}), "(got 4)"));
  CHECK(contains(channel_message(0.1, {.max_keys = 1}),
                 "options.max_keys must be at least 2 (got 1)"));
  times[2] = 0.5;
  CHECK(contains(channel_message(0.1), "knot 2 (0.5) is not greater than knot 1 (1)"));
  times.pop_back();
  CHECK(contains(channel_message(0.1), "expected 4 knots"));
  values[1].x = std::numeric_limits<double>::quiet_NaN();
  CHECK(contains(thrown_message([&] { (void)crspline::fit(values, 0.1); }),
                 "crspline::fit: point 1 has a non-finite coordinate (x = nan)"));
  std::vector<glm::dvec2> const same(5, glm::dvec2(1, 2));
  CHECK(contains(thrown_message([&] { (void)crspline::fit(same, 0.1); }),
                 "crspline::fit: the path's length is 0"));
  crspline::CurveError error;
  CHECK(!crspline::try_fit(std::span<glm::dvec2 const>(same), 0.1, {}, &error));
  CHECK(error.code == crspline::ErrorCode::path_too_short);
}
