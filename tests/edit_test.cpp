// Edits with local update: after any sequence of set, insert and erase the
// curve equals one built afresh from the edited points (and knots), and a
// refused edit changes nothing. The reference is the constructor itself on
// the edited input, which the rest of the suite checks against closed forms.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <random>
#include <span>
#include <string>
#include <vector>

#include <crspline/catmull_rom_curve.hpp>

#include "test_framework.hpp"

using crspline::CatmullRomCurve;
using crspline::ErrorCode;
using crspline::InvalidCurveError;
using crspline::test::near;

namespace {

template <typename Curve>
void check_same(Curve const& edited, Curve const& fresh, double tolerance) {
  using T = typename Curve::value_type;
  T const tol = static_cast<T>(tolerance);
  REQUIRE(edited.points().size() == fresh.points().size());
  REQUIRE(edited.segment_count() == fresh.segment_count());
  for (std::size_t j = 0; j < fresh.points().size(); ++j) {
    REQUIRE(edited.points()[j] == fresh.points()[j]);
  }
  T const scale = 1 + std::fabs(fresh.t_max());
  for (std::size_t j = 0; j < fresh.knots().size(); ++j) {
    REQUIRE(std::fabs(edited.knots()[j] - fresh.knots()[j]) <= tol * scale);
  }
  for (std::size_t j = 0; j < fresh.tangents().size(); ++j) {
    INFO("tangent " << j);
    REQUIRE(near(edited.tangents()[j], fresh.tangents()[j], tol * 100));
  }
  for (std::size_t j = 0; j < fresh.segment_count(); ++j) {
    auto const a = edited.segment(j);
    auto const b = fresh.segment(j);
    REQUIRE(near(a.m0, b.m0, tol * 100));
    REQUIRE(near(a.m1, b.m1, tol * 100));
  }
  // Positions at the same parameters, a few per segment and the ends.
  std::size_t const steps = 4 * fresh.segment_count();
  for (std::size_t s = 0; s <= steps; ++s) {
    T const x =
        std::min(fresh.t_min() + (fresh.t_max() - fresh.t_min()) * T(s) / T(steps), fresh.t_max());
    REQUIRE(near(edited.position(x), fresh.position(x), tol * 1000));
    if (tolerance == 0) {  // shifted knots may move t_max by an ulp, and a loop wraps past it
      REQUIRE(edited.find_segment(x) == fresh.find_segment(x));
    }
  }
}

}  // namespace

TEST_CASE("Random edit sequences equal fresh builds: points-only, every alpha, open and closed",
          "[edit]") {
  std::mt19937 rng(2024);
  for (double alpha : {0.0, 0.5, 1.0}) {
    for (bool closed : {false, true}) {
      std::uniform_int_distribution<std::size_t> size(closed ? 3 : 2, 12);
      std::vector<glm::dvec3> p = crspline::test::random_points<3, double>(rng, size(rng));
      crspline::CurveOptions<double> const options{.alpha = alpha, .closed = closed};
      CatmullRomCurve<3, double> curve(p, options);
      for (int step = 0; step < 120; ++step) {
        std::size_t const n = p.size();
        glm::dvec3 const q = crspline::test::random_points<3, double>(rng, 1)[0];
        int const what = std::uniform_int_distribution<int>(0, 2)(rng);
        INFO("alpha " << alpha << " closed " << closed << " step " << step << " n " << n << " op "
                      << what);
        if (what == 0) {
          std::size_t const i = std::uniform_int_distribution<std::size_t>(0, n - 1)(rng);
          curve.set_point(i, q);
          p[i] = q;
        } else if (what == 1 && n < 40) {
          std::size_t const i = std::uniform_int_distribution<std::size_t>(0, n)(rng);
          curve.insert_point(i, q);
          p.insert(p.begin() + static_cast<std::ptrdiff_t>(i), q);
        } else if (n > (closed ? 3u : 2u)) {
          std::size_t const i = std::uniform_int_distribution<std::size_t>(0, n - 1)(rng);
          curve.erase_point(i);
          p.erase(p.begin() + static_cast<std::ptrdiff_t>(i));
        }
        CatmullRomCurve<3, double> const fresh(p, options);
        check_same(curve, fresh, 1e-12);
      }
    }
  }
}

TEST_CASE("Random edit sequences equal fresh builds: key-frame curves, open and closed", "[edit]") {
  std::mt19937 rng(7);
  for (bool closed : {false, true}) {
    std::vector<glm::dvec3> p = crspline::test::random_points<3, double>(rng, 6);
    std::vector<double> k = crspline::test::random_knots<double>(rng, closed ? 7 : 6, -2.0);
    crspline::CurveOptions<double> const options{.kappa = 0.4, .closed = closed};
    CatmullRomCurve<3, double> curve(k, p, options);
    CHECK(curve.keyed());
    for (int step = 0; step < 150; ++step) {
      std::size_t const n = p.size();
      glm::dvec3 const q = crspline::test::random_points<3, double>(rng, 1)[0];
      int const what = std::uniform_int_distribution<int>(0, 2)(rng);
      INFO("closed " << closed << " step " << step << " op " << what);
      if (what == 0) {
        std::size_t const i = std::uniform_int_distribution<std::size_t>(0, n - 1)(rng);
        curve.set_point(i, q);
        p[i] = q;
      } else if (what == 1 && n < 30) {
        std::size_t const i = std::uniform_int_distribution<std::size_t>(0, n)(rng);
        double const lo = i > 0 ? k[i - 1] : k[0] - 2;
        double const hi = i < k.size() ? k[i] : k.back() + 2;
        double const knot = lo + (hi - lo) * std::uniform_real_distribution<double>(0.1, 0.9)(rng);
        curve.insert_point(i, knot, q);
        p.insert(p.begin() + static_cast<std::ptrdiff_t>(i), q);
        k.insert(k.begin() + static_cast<std::ptrdiff_t>(i), knot);
      } else if (n > (closed ? 3u : 2u)) {
        std::size_t const i = std::uniform_int_distribution<std::size_t>(0, n - 1)(rng);
        curve.erase_point(i);
        p.erase(p.begin() + static_cast<std::ptrdiff_t>(i));
        k.erase(k.begin() + static_cast<std::ptrdiff_t>(i));
      }
      CatmullRomCurve<3, double> const fresh(k, p, options);
      check_same(curve, fresh, 0.0);
    }
  }
}

TEST_CASE("A refused edit throws, names the problem and leaves the curve unchanged", "[edit]") {
  std::vector<glm::vec2> const p{{0, 0}, {1, 2}, {3, 1}, {4, 4}};
  float const nan = std::numeric_limits<float>::quiet_NaN();
  auto const refused = [](auto& curve, auto&& edit, ErrorCode code) {
    auto const before = curve;
    try {
      edit(curve);
      FAIL("no exception");
    } catch (InvalidCurveError const& e) {
      CHECK(e.error().code == code);
      INFO(e.what());
      CHECK(std::string(e.what()).find("crspline::CatmullRomCurve") == 0);
    }
    check_same(curve, before, 0.0);
    CHECK(curve.points().data() != nullptr);
  };
  for (bool closed : {false, true}) {
    CatmullRomCurve<2> curve(p, {.alpha = 0.5f, .closed = closed});
    refused(
        curve,
        [&](auto& c) {
          c.set_point(1, {nan, 0});
        },
        ErrorCode::point_not_finite);
    refused(
        curve,
        [&](auto& c) {
          c.set_point(4, {0, 0});
        },
        ErrorCode::point_index_out_of_range);
    refused(
        curve, [&](auto& c) { c.set_point(2, p[1]); }, ErrorCode::zero_knot_interval);
    refused(
        curve, [&](auto& c) { c.insert_point(2, p[1]); }, ErrorCode::zero_knot_interval);
    refused(
        curve,
        [&](auto& c) {
          c.insert_point(5, {9, 9});
        },
        ErrorCode::point_index_out_of_range);
    refused(
        curve,
        [&](auto& c) {
          c.insert_point(1, 0.5f, {9, 9});
        },
        ErrorCode::insert_knot_mismatch);
    // A far point: refused as a fresh build of the edited points refuses it.
    std::vector<glm::vec2> far = p;
    far[0] = {3e38f, 0};
    crspline::CurveError fresh;
    CHECK_FALSE(CatmullRomCurve<2>::try_create(far, curve.options(), &fresh));
    refused(
        curve, [&](auto& c) { c.set_point(0, far[0]); }, fresh.code);
    far[0] = {3e38f, 3e38f};
    CHECK_FALSE(CatmullRomCurve<2>::try_create(far, curve.options(), &fresh));
    refused(
        curve, [&](auto& c) { c.set_point(0, far[0]); }, fresh.code);
    // Erasing point 2 leaves points 1 and 3 side by side; make them coincide first.
    CatmullRomCurve<2> twins(std::vector<glm::vec2>{{0, 0}, {1, 1}, {5, 5}, {1, 1}, {2, 0}},
                             {.alpha = 0.5f, .closed = closed});
    refused(
        twins, [&](auto& c) { c.erase_point(2); }, ErrorCode::zero_knot_interval);
  }
  // Uniform knots: the tangents overflow, which only the segment check sees.
  CatmullRomCurve<2> uniform(p);
  refused(
      uniform,
      [&](auto& c) {
        c.set_point(2, {3e38f, -3e38f});
      },
      ErrorCode::not_representable);
  refused(
      uniform,
      [&](auto& c) {
        c.insert_point(2, {-3e38f, 3e38f});
      },
      ErrorCode::not_representable);
  CatmullRomCurve<2> two(std::vector<glm::vec2>{{0, 0}, {1, 1}});
  refused(
      two, [&](auto& c) { c.erase_point(0); }, ErrorCode::too_few_points);
  CatmullRomCurve<2> loop(p, {.closed = true});
  loop.erase_point(0);
  refused(
      loop, [&](auto& c) { c.erase_point(0); }, ErrorCode::too_few_points);

  std::vector<float> const k{0, 1, 2, 3};
  CatmullRomCurve<2> keys(k, p);
  refused(
      keys,
      [&](auto& c) {
        c.insert_point(2, 1.0f, {9, 9});
      },
      ErrorCode::insert_knot_out_of_order);
  refused(
      keys,
      [&](auto& c) {
        c.insert_point(2, 2.5f, {9, 9});
      },
      ErrorCode::insert_knot_out_of_order);
  // The message gives the knot as passed and the two it must lie between.
  CHECK(crspline::test::thrown_message([&] {
          keys.insert_point(2, 2.5f, {9, 9});
        }) ==
        "crspline::CatmullRomCurve: insert_point(2, 2.5, ...): the new knot must lie strictly "
        "between knot 1 (1) and knot 2 (2)");
  CHECK(crspline::test::thrown_message([&] {
          keys.insert_point(0, 0.0f, {9, 9});
        }) ==
        "crspline::CatmullRomCurve: insert_point(0, 0, ...): the new first knot must be below "
        "knot 0 (0)");
  CHECK(crspline::test::thrown_message([&] {
          keys.insert_point(4, 3.0f, {9, 9});
        }) ==
        "crspline::CatmullRomCurve: insert_point(4, 3, ...): the new last knot must be above "
        "knot 3 (3)");
  refused(
      keys,
      [&](auto& c) {
        c.insert_point(2, nan, {9, 9});
      },
      ErrorCode::knot_not_finite);
  refused(
      keys,
      [&](auto& c) {
        c.insert_point(2, {9, 9});
      },
      ErrorCode::insert_knot_mismatch);
  // Key-frame curves may repeat points: only the knots space them.
  keys.set_point(1, p[0]);
  CHECK(keys.position(1.0f) == p[0]);
}

TEST_CASE("Edits grow the room by half and keep copies independent", "[edit]") {
  std::vector<glm::vec3> p{{0, 0, 0}, {1, 0, 0}};
  CatmullRomCurve<3> curve(p);
  for (int i = 2; i < 200; ++i) {
    glm::vec3 const q(float(i), float(i % 3), 0);
    curve.insert_point(curve.points().size(), q);
    p.push_back(q);
  }
  CatmullRomCurve<3> const copy = curve;
  curve.set_point(100, {0, 50, 0});
  CHECK(copy.points()[100] == p[100]);
  CatmullRomCurve<3> const fresh(p);
  check_same(copy, fresh, 0.0);
  CHECK(curve.t_max() == 199.0f);
}
