// The curve kinds against scipy: every case of tests/data/scipy_reference.txt
// (written by tests/data/make_scipy_reference.py with scipy's CubicSpline,
// PchipInterpolator, Akima1DInterpolator and CubicHermiteSpline) is rebuilt
// with crspline in double, and its positions and derivatives 1 to 3 must
// agree to 1e-9 of each order's scale: its largest value on that curve, or
// the positions' scale S over h^order on a segment of width h, whichever is
// larger (rounding at the scale of the points grows as 1/h^order).

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <crspline/akima.hpp>
#include <crspline/cubic_spline.hpp>
#include <crspline/hermite_curve.hpp>
#include <crspline/pchip.hpp>

#include "test_framework.hpp"

using crspline::test::read_numbers;
using crspline::test::vectors;

namespace {

struct Case {
  std::string rule;
  std::string end;
  int dim = 0;
  std::size_t n = 0;
  std::vector<double> knots;
  std::vector<double> points;  // n * dim
  std::vector<double> extra;
  std::vector<double> params;
  std::vector<double> values;  // params.size() * 4 * dim
};

std::vector<Case> read_cases() {
  std::ifstream file(CRSPLINE_TEST_DATA_DIR "/scipy_reference.txt");
  REQUIRE(file.good());
  std::vector<Case> cases;
  std::string line;
  while (std::getline(file, line)) {
    if (line.empty() || line[0] == '#') {
      continue;
    }
    std::istringstream in(line);
    Case c;
    in >> c.rule >> c.end >> c.dim >> c.n;
    auto const dim = static_cast<std::size_t>(c.dim);
    c.knots = read_numbers(in, c.end == "periodic" ? c.n + 1 : c.n);
    c.points = read_numbers(in, c.n * dim);
    if (c.end == "given") {
      c.extra = read_numbers(in, 2 * dim);
    } else if (c.rule == "hermite") {
      c.extra = read_numbers(in, c.n * dim);
    }
    std::size_t q = 0;
    in >> q;
    c.params = read_numbers(in, q);
    c.values = read_numbers(in, q * 4 * dim);
    REQUIRE(!in.fail());
    cases.push_back(std::move(c));
  }
  return cases;
}

template <glm::length_t L>
std::optional<crspline::HermiteCurve<L, double>> build(Case const& c) {
  using vec = glm::vec<L, double>;
  std::vector<vec> const p = vectors<L>(c.points);
  std::span<double const> const k(c.knots);
  std::span<vec const> const pts(p);
  if (c.rule == "pchip") {
    return crspline::pchip(k, pts);
  }
  if (c.rule == "akima") {
    return crspline::akima(k, pts);
  }
  if (c.rule == "hermite") {
    std::vector<vec> const t = vectors<L>(c.extra);
    return crspline::HermiteCurve<L, double>(k, pts, std::span<vec const>(t));
  }
  if (c.end == "given") {
    std::vector<vec> const d = vectors<L>(c.extra);
    return crspline::cubic_spline(k, pts, d[0], d[1]);
  }
  crspline::SplineEnd end = crspline::SplineEnd::natural;
  if (c.end == "not-a-knot") {
    end = crspline::SplineEnd::not_a_knot;
  } else if (c.end == "clamped") {
    end = crspline::SplineEnd::clamped;
  } else if (c.end == "periodic") {
    end = crspline::SplineEnd::periodic;
  }
  return crspline::cubic_spline(k, pts, end);
}

template <glm::length_t L>
void check(Case const& c, std::size_t number) {
  std::optional<crspline::HermiteCurve<L, double>> const curve = build<L>(c);
  REQUIRE(curve.has_value());
  auto const dim = static_cast<std::size_t>(L);
  // The scale of each order on this curve: its largest magnitude, at least 1.
  std::array<double, 4> scale{1, 1, 1, 1};
  for (std::size_t i = 0; i < c.params.size(); ++i) {
    for (std::size_t order = 0; order < 4; ++order) {
      for (std::size_t d = 0; d < dim; ++d) {
        scale[order] = std::max(scale[order], std::fabs(c.values[(i * 4 + order) * dim + d]));
      }
    }
  }
  for (std::size_t i = 0; i < c.params.size(); ++i) {
    double const x = c.params[i];
    auto const after = std::upper_bound(c.knots.begin(), c.knots.end() - 1, x);
    auto const j =
        static_cast<std::size_t>(std::max<std::ptrdiff_t>(after - c.knots.begin(), 1)) - 1;
    double const h = c.knots[j + 1] - c.knots[j];
    std::array<glm::vec<L, double>, 4> const got = {
        curve->template derivative<0>(x), curve->template derivative<1>(x),
        curve->template derivative<2>(x), curve->template derivative<3>(x)};
    for (std::size_t order = 0; order < 4; ++order) {
      // Both take the segment that starts at a knot (the last knot excepted),
      // but scipy first reduces every parameter of a periodic spline modulo
      // the period, which can move a knot an ulp into the segment before:
      // there a C2 spline's third derivative is one of two values.
      bool const at_knot = std::find(c.knots.begin(), c.knots.end(), x) != c.knots.end();
      if (order == 3 && c.end == "periodic" && at_knot) {
        continue;
      }
      double const tolerance =
          1e-9 * std::max(scale[order], scale[0] / std::pow(h, static_cast<double>(order)));
      for (std::size_t d = 0; d < dim; ++d) {
        double const want = c.values[(i * 4 + order) * dim + d];
        double const error = std::fabs(got[order][static_cast<glm::length_t>(d)] - want);
        INFO("case " << number << ": " << c.rule << " " << c.end << " dim " << L << " n " << c.n
                     << " x " << x << " order " << order << " component " << d << ": crspline "
                     << got[order][static_cast<glm::length_t>(d)] << ", scipy " << want);
        CHECK(error <= tolerance);
      }
    }
  }
}

}  // namespace

TEST_CASE("every curve kind agrees with scipy to 1e-9 on random curves", "[scipy]") {
  std::vector<Case> const cases = read_cases();
  REQUIRE(cases.size() >= 200);
  std::size_t rules[4] = {};
  for (std::size_t i = 0; i < cases.size(); ++i) {
    Case const& c = cases[i];
    rules[c.rule == "cubic_spline" ? 0 : c.rule == "pchip" ? 1 : c.rule == "akima" ? 2 : 3]++;
    switch (c.dim) {
      case 1:
        check<1>(c, i);
        break;
      case 2:
        check<2>(c, i);
        break;
      default:
        check<3>(c, i);
        break;
    }
  }
  // Every rule was exercised, not skipped by a parsing slip.
  for (std::size_t count : rules) {
    CHECK(count >= 40);
  }
}
