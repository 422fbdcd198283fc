// Cursors: every call with a cursor gives exactly the value of the call
// without one, whatever the order of the parameters (forward playback,
// backward, random, jumps, knots themselves, outside the domain, NaN), on
// both layouts, open and closed curves, and RotationCurve.
#include <crspline/crspline.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <random>
#include <vector>

#include "test_framework.hpp"

using crspline::CatmullRomCurve;
using crspline::Cursor;
using crspline::CurveOptions;
using crspline::HermiteCurve;

namespace {

// Parameters in the orders a player makes: forward at a frame rate, backward,
// random, each knot exactly and beside it, the ends, outside, NaN.
template <typename T>
std::vector<T> sequences(std::span<T const> knots, std::mt19937& rng) {
  T const lo = knots.front();
  T const hi = knots.back();
  std::vector<T> xs;
  std::size_t const frames = 4 * knots.size() + 7;
  for (std::size_t i = 0; i <= frames; ++i) {
    xs.push_back(lo + (hi - lo) * T(i) / T(frames));  // forward
  }
  for (std::size_t i = frames + 1; i-- > 0;) {
    xs.push_back(lo + (hi - lo) * T(i) / T(frames));  // backward
  }
  for (T k : knots) {
    xs.push_back(k);
    xs.push_back(std::nextafter(k, hi + T(1)));
    xs.push_back(std::nextafter(k, lo - T(1)));
  }
  std::uniform_real_distribution<T> u(lo - (hi - lo) / T(4), hi + (hi - lo) / T(4));
  for (int i = 0; i < 400; ++i) {
    xs.push_back(u(rng));  // random, some outside
  }
  xs.push_back(T(NAN));
  xs.push_back(hi);
  xs.push_back(lo);
  return xs;
}

template <typename Curve>
void check_curve(Curve const& curve, std::mt19937& rng) {
  using T = typename Curve::value_type;
  std::vector<T> const xs = sequences<T>(curve.knots(), rng);
  Cursor cursor;
  std::size_t differ = 0;
  for (T x : xs) {
    auto const p = curve.position(x, cursor);
    auto const d1 = curve.template derivative<1>(x, cursor);
    auto const d3 = curve.template derivative<3>(x, cursor);
    bool const same = crspline::test::same_bits(p, curve.position(x)) &&
                      crspline::test::same_bits(d1, curve.template derivative<1>(x)) &&
                      crspline::test::same_bits(d3, curve.template derivative<3>(x));
    if (!same) {
      INFO("x " << x);
      CHECK(same);
      ++differ;
    }
  }
  CHECK(differ == 0);
}

}  // namespace

TEMPLATE_TEST_CASE("position and derivatives from a cursor equal the calls without one", "[cursor]",
                   float, double) {
  using T = TestType;
  std::mt19937 rng(91);
  for (std::size_t n : {std::size_t(2), std::size_t(3), std::size_t(50), std::size_t(400)}) {
    auto const p = crspline::test::random_points<3, T>(rng, n);
    for (bool closed : {false, true}) {
      if (closed && n < 3) {
        continue;
      }
      for (T alpha : {T(0), T(0.5)}) {
        CatmullRomCurve<3, T> const curve(p, CurveOptions<T>{.alpha = alpha, .closed = closed});
        INFO("n " << n << " closed " << closed << " alpha " << alpha);
        check_curve(curve, rng);
        for (auto layout :
             {crspline::detail::Layout::in_cache, crspline::detail::Layout::compact}) {
          check_curve(crspline::detail::with_layout(curve.to_hermite(), layout), rng);
        }
      }
    }
    // Clustered key-frame knots: buckets that hold several knots.
    std::vector<T> k(n);
    for (std::size_t i = 0; i < n; ++i) {
      k[i] = T(i / 8) + T(i % 8) * T(1e-3);
    }
    HermiteCurve<3, T> const keyed(k, p, p);
    check_curve(keyed, rng);
    check_curve(crspline::detail::with_layout(keyed, crspline::detail::Layout::compact), rng);
  }
}

TEST_CASE("A cursor left on another curve's segment only costs a lookup", "[cursor]") {
  std::mt19937 rng(92);
  CatmullRomCurve<3, float> const big(crspline::test::random_points<3, float>(rng, 500));
  CatmullRomCurve<3, float> const small(crspline::test::random_points<3, float>(rng, 5));
  Cursor cursor;
  static_cast<void>(big.position(400.5F, cursor));
  REQUIRE(cursor.segment == 400);
  CHECK(crspline::test::same_bits(small.position(2.25F, cursor), small.position(2.25F)));
  CHECK(cursor.segment == 2);
}

TEST_CASE("orientation from a cursor equals orientation without one", "[cursor]") {
  std::mt19937 rng(93);
  std::uniform_real_distribution<float> u(-1.0F, 1.0F);
  for (bool closed : {false, true}) {
    std::vector<glm::quat> keys;
    for (int i = 0; i < 40; ++i) {
      keys.push_back(glm::normalize(glm::quat(u(rng), u(rng), u(rng), u(rng))));
    }
    crspline::RotationCurve<float> const curve(keys, {.closed = closed});
    std::vector<float> const xs = sequences<float>(curve.knots(), rng);
    Cursor cursor;
    std::size_t differ = 0;
    for (float x : xs) {
      glm::quat const a = curve.orientation(x, cursor);
      glm::quat const b = curve.orientation(x);
      bool const same =
          crspline::test::same_bits(glm::vec4(a.x, a.y, a.z, a.w), glm::vec4(b.x, b.y, b.z, b.w));
      differ += same ? 0 : 1;
    }
    INFO("closed " << closed);
    CHECK(differ == 0);
  }
}
