// Edits through crspline::Measured keep its tables true: after every
// set_point, insert_point and erase_point, each query equals that of a
// Measured built afresh from the edited curve's points (and knots), on open
// and closed, uniform and centripetal, points-only and key-frame curves.
// Run under ASan too (the asan preset), which catches a table read past its end.
#include <crspline/catmull_rom_curve.hpp>
#include <crspline/measured.hpp>

#include <cmath>
#include <cstddef>
#include <limits>
#include <random>
#include <span>
#include <vector>

#include "test_framework.hpp"

using crspline::CatmullRomCurve;
using crspline::CurveOptions;
using crspline::Measured;

namespace {

// A Measured built afresh from what `m` holds now.
template <typename T>
Measured<CatmullRomCurve<2, T>> fresh(Measured<CatmullRomCurve<2, T>> const& m) {
  std::span<glm::vec<2, T> const> const points = m.points();
  CurveOptions<T> const options = m.options();
  if (m.keyed()) {
    std::span<T const> const knots = m.knots().first(points.size());
    return Measured{CatmullRomCurve<2, T>(knots, points, options)};
  }
  return Measured{CatmullRomCurve<2, T>(points, options)};
}

// Every query of the edited `m` against the fresh one `f`.
template <typename T>
void check_same(Measured<CatmullRomCurve<2, T>> const& m, Measured<CatmullRomCurve<2, T>> const& f,
                std::mt19937& rng) {
  T const tol = std::is_same_v<T, float> ? T(2e-5) : T(1e-9);
  T const total = f.length();
  REQUIRE(m.segment_count() == f.segment_count());
  CHECK(std::fabs(m.length() - total) <= tol * total);
  T const scale = glm::length(f.bounds().max - f.bounds().min);
  CHECK(crspline::test::max_abs_diff(m.bounds().min, f.bounds().min) <= tol * scale);
  CHECK(crspline::test::max_abs_diff(m.bounds().max, f.bounds().max) <= tol * scale);
  std::uniform_real_distribution<T> u(T(0), T(1));
  for (int k = 0; k < 20; ++k) {
    T const x0 = f.t_min() + u(rng) * (f.t_max() - f.t_min());
    T const x1 = f.t_min() + u(rng) * (f.t_max() - f.t_min());
    CHECK(std::fabs(m.length(x0, x1) - f.length(x0, x1)) <= tol * total);
    T const s = u(rng) * total;
    // The same parameter (both reach s), up to the tolerance in length.
    CHECK(std::fabs(f.length(f.t_min(), m.parameter_at_length(s)) - s) <= tol * total);
    glm::vec<2, T> const q =
        f.bounds().min + glm::vec<2, T>(u(rng), u(rng)) * (f.bounds().max - f.bounds().min);
    CHECK(std::fabs(m.closest(q).distance - f.closest(q).distance) <= tol * scale);
  }
}

template <typename T>
void edit_many(CatmullRomCurve<2, T> const& start, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<T> coordinate(T(-10), T(10));
  Measured m{start};
  for (int edit = 0; edit < 60; ++edit) {
    std::size_t const n = m.points().size();
    std::size_t const i = std::uniform_int_distribution<std::size_t>(0, n - 1)(rng);
    glm::vec<2, T> const p(coordinate(rng), coordinate(rng));
    int const kind = n <= 5 ? 1 : n >= 40 ? 2 : static_cast<int>(rng() % 3);
    if (kind == 0) {
      m.set_point(i, p);
    } else if (kind == 1) {
      std::size_t const at = std::uniform_int_distribution<std::size_t>(0, n)(rng);
      if (m.keyed()) {
        // A knot between its neighbours (or beyond the ends).
        std::span<T const> const k = m.knots();
        T const lo = at == 0 ? k[0] - T(1) : k[at - 1];
        T const hi = at == n ? k[n - 1] + T(1) : k[at];
        m.insert_point(at, lo + (hi - lo) * T(0.5), p);
      } else {
        m.insert_point(at, p);
      }
    } else {
      m.erase_point(i);
    }
    check_same(m, fresh(m), rng);
  }
}

template <typename T>
std::vector<glm::vec<2, T>> wiggle(int n) {
  std::vector<glm::vec<2, T>> p;
  p.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    p.emplace_back(T(i), T(3) * std::sin(T(0.9) * T(i)));
  }
  return p;
}

}  // namespace

TEST_CASE("A straight curve whose last point moves up: length and bounds follow", "[measured]") {
  std::vector<glm::dvec2> const p{{0, 0}, {1, 0}, {2, 0}, {3, 0}};
  Measured m{CatmullRomCurve<2, double>(p)};
  CHECK(std::fabs(m.length() - 3.0) <= 1e-12);
  m.set_point(3, {3, 30});
  Measured const f{
      CatmullRomCurve<2, double>(std::vector<glm::dvec2>{{0, 0}, {1, 0}, {2, 0}, {3, 30}})};
  CHECK(m.length() > 30.0);
  CHECK(std::fabs(m.length() - f.length()) <= 1e-9 * f.length());
  CHECK(m.bounds().max.y == f.bounds().max.y);
  CHECK(m.bounds().max.y >= 30.0);
  // An insertion adds a segment whose length the table must hold.
  m.insert_point(4, {3, 40});
  CHECK(m.segment_count() == 4);
  CHECK(std::fabs(m.length() - m.length(m.t_min(), m.t_max())) <= 1e-9 * m.length());
  CHECK(m.length() > 40.0);
}

TEMPLATE_TEST_CASE("Edits through Measured equal a fresh Measured", "[measured]", float, double) {
  using T = TestType;
  std::vector<glm::vec<2, T>> const p = wiggle<T>(12);
  SECTION("uniform, open") { edit_many(CatmullRomCurve<2, T>(p), 1); }
  SECTION("centripetal, open") { edit_many(CatmullRomCurve<2, T>(p, {.alpha = T(0.5)}), 2); }
  SECTION("chordal, closed") {
    edit_many(CatmullRomCurve<2, T>(p, {.alpha = T(1), .closed = true}), 3);
  }
  SECTION("uniform, closed") { edit_many(CatmullRomCurve<2, T>(p, {.closed = true}), 4); }
  SECTION("key frames, open") {
    std::vector<T> knots;
    knots.reserve(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) {
      knots.push_back(T(i) * T(0.5) + T(i * i) * T(0.01));
    }
    edit_many(CatmullRomCurve<2, T>(knots, p), 5);
  }
}

TEST_CASE("An edit whose curve's length overflows is refused and changes nothing", "[measured]") {
  // Back and forth over 1e37 in float, 20 times: 2e38 long. Moving one
  // point to 3e38 would make it longer than float holds.
  std::vector<glm::vec2> p;
  p.reserve(21);
  for (int i = 0; i <= 20; ++i) {
    p.emplace_back(i % 2 == 0 ? 0.0f : 1e37f, 0.0f);
  }
  Measured m{CatmullRomCurve<2, float>(p)};
  float const before = m.length();
  auto const box = m.bounds();
  CHECK_THROWS_AS(m.set_point(10, {0.0f, 3e38f}), crspline::InvalidCurveError);
  CHECK(m.points()[10] == p[10]);
  CHECK(m.length() == before);
  CHECK(m.bounds().max.y == box.max.y);
  // A refused edit of the curve itself leaves the tables as they were.
  CHECK_THROWS_AS(m.set_point(3, {std::numeric_limits<float>::quiet_NaN(), 0.0f}),
                  crspline::InvalidCurveError);
  CHECK(m.length() == before);
}
