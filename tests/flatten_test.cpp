// flatten(tolerance): a polyline within the tolerance of the curve, checked
// by brute force (every point of a dense sampling against every polyline
// piece), with no more vertices than Wang's formula, computed here from the
// curve's public Bezier form.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <random>
#include <stdexcept>
#include <vector>

#include <crspline/catmull_rom_curve.hpp>
#include <crspline/pchip.hpp>

#include "test_framework.hpp"

using crspline::CatmullRomCurve;

namespace {

template <typename V, typename T>
T distance_to_polyline(V const& q, std::vector<V> const& line) {
  T best = std::numeric_limits<T>::infinity();
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    V const d = line[i + 1] - line[i];
    T const dd = glm::dot(d, d);
    T const u = dd > T(0) ? std::clamp(glm::dot(q - line[i], d) / dd, T(0), T(1)) : T(0);
    best = std::min(best, glm::length(q - (line[i] + u * d)));
  }
  return best;
}

// Wang's count for uniform subdivision of every segment, plus the first point.
template <typename Curve, typename T>
std::size_t wang_bound(Curve const& curve, T tolerance) {
  std::size_t total = 1;
  for (auto const& b : curve.to_beziers()) {
    T const m =
        std::max(glm::length(b[0] - T(2) * b[1] + b[2]), glm::length(b[1] - T(2) * b[2] + b[3]));
    total += std::max<std::size_t>(
        1, static_cast<std::size_t>(std::ceil(std::sqrt(T(0.75) * m / tolerance))));
  }
  return total;
}

template <typename Curve, typename T>
void check_flattening(Curve const& curve, T tolerance, std::size_t& produced, std::size_t& wang) {
  using V = typename Curve::vec_type;
  std::vector<V> const line = curve.flatten(tolerance);
  REQUIRE(line.size() >= 2);
  CHECK(line.front() == curve.points().front());
  CHECK(line.back() == (curve.closed() ? curve.points().front() : curve.points().back()));
  // The curve's points are vertices, in order.
  std::size_t at = 0;
  for (V const& p : curve.points()) {
    while (at < line.size() && line[at] != p) {
      ++at;
    }
    REQUIRE(at < line.size());
  }
  std::size_t const bound = wang_bound(curve, tolerance);
  CHECK(line.size() <= bound);
  produced += line.size();
  wang += bound;
  // Dense check: 150 points a segment, from the segment's own Hermite form.
  T worst(0);
  for (std::size_t j = 0; j < curve.segment_count(); ++j) {
    auto const s = curve.segment(j);
    for (int i = 0; i <= 150; ++i) {
      worst = std::max(worst, distance_to_polyline<V, T>(s.position(T(i) / T(150)), line));
    }
  }
  INFO("worst " << worst << " tolerance " << tolerance << " vertices " << line.size());
  CHECK(worst <= tolerance * T(1.0001) + T(64) * std::numeric_limits<T>::epsilon() * T(20));
  // The allocation-free form writes the same points.
  std::vector<V> buffer(line.size() + 3, V(T(-7)));
  auto const end = curve.flatten(tolerance, buffer.begin());
  CHECK(static_cast<std::size_t>(end - buffer.begin()) == line.size());
  CHECK(std::equal(line.begin(), line.end(), buffer.begin()));
  CHECK(buffer.back() == V(T(-7)));
}

}  // namespace

TEMPLATE_TEST_CASE("flatten stays within the tolerance with no more points than Wang's formula",
                   "[flatten]", float, double) {
  using T = TestType;
  std::mt19937 rng(31);
  std::size_t produced = 0;
  std::size_t wang = 0;
  for (int trial = 0; trial < 12; ++trial) {
    auto const p3 = crspline::test::random_points<3, T>(rng, 4 + static_cast<std::size_t>(trial));
    auto const p2 = crspline::test::random_points<2, T>(rng, 5);
    for (T tolerance : {T(0.5), T(0.05), T(0.005)}) {
      INFO("trial " << trial << " tolerance " << tolerance);
      check_flattening(CatmullRomCurve<3, T>(p3, {.alpha = T(0.5)}), tolerance, produced, wang);
      check_flattening(CatmullRomCurve<3, T>(p3, {.closed = true}), tolerance, produced, wang);
      check_flattening(CatmullRomCurve<2, T>(p2, {.kappa = T(1.5)}), tolerance, produced, wang);
    }
  }
  // Adaptive: far fewer than uniform subdivision needs.
  INFO("flatten " << produced << " points, Wang " << wang);
  CHECK(double(produced) < 0.8 * double(wang));
}

TEST_CASE("flatten: straight pieces need no inner points; bad tolerances throw", "[flatten]") {
  std::vector<glm::vec2> const line{{0, 0}, {1, 1}, {2, 2}, {3, 3}};
  std::vector<float> const k{0, 1, 2, 3};
  auto const pchip = crspline::pchip(k, line);
  CHECK(pchip.flatten(1e-4f) == line);
  CatmullRomCurve<2> const curve(line);
  CHECK_THROWS_AS(curve.flatten(0.0f), std::invalid_argument);
  CHECK_THROWS_AS(curve.flatten(-1.0f), std::invalid_argument);
  CHECK_THROWS_AS(curve.flatten(std::nanf("")), std::invalid_argument);
  CHECK(crspline::test::contains(crspline::test::thrown_message([&] { (void)curve.flatten(0.0f); }),
                                 "tolerance"));
  // Finer tolerances take more points: about 1/sqrt(tolerance).
  CatmullRomCurve<2> const bend(std::vector<glm::vec2>{{0, 0}, {1, 3}, {2, -3}, {3, 0}});
  std::size_t const coarse = bend.flatten(1e-2f).size();
  std::size_t const fine = bend.flatten(1e-4f).size();
  CHECK(fine > 5 * coarse);
  CHECK(fine < 20 * coarse);
}
