// crspline::Channels: many scalar channels on shared keys, against the
// key-frame Catmull-Rom rule and the seed's Hermite basis written here,
// against the glTF 2.0 formulas for morph-target weights, against the
// separate curves channel(c) returns, and with cursors against calls
// without one.
#include <crspline/crspline.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <random>
#include <span>
#include <vector>

#include "reference.hpp"
#include "test_framework.hpp"

using crspline::Channels;
using crspline::Interpolation;

namespace {

template <typename T>
struct Clip {
  std::vector<T> knots;
  std::vector<T> values;  // row-major, keys x channels
  std::size_t m = 0;
};

template <typename T>
Clip<T> random_clip(std::mt19937& rng, std::size_t keys, std::size_t m) {
  std::uniform_real_distribution<T> u(T(-1), T(1));
  std::uniform_real_distribution<T> step(T(0.05), T(0.5));
  Clip<T> c{{}, {}, m};
  T x = u(rng);
  for (std::size_t k = 0; k < keys; ++k) {
    c.knots.push_back(x);
    x += step(rng);
    for (std::size_t i = 0; i < m; ++i) {
      c.values.push_back(u(rng));
    }
  }
  return c;
}

// Channel i at x by the key-frame Catmull-Rom rule (kappa 0.5) and the seed's
// basis, the segment by std::upper_bound: derivative Order.
template <int Order, typename T>
T catmull_rom_reference(Clip<T> const& c, std::size_t i, T x) {
  std::size_t const n = c.knots.size();
  auto const v = [&](std::size_t k) { return glm::vec<1, T>(c.values[k * c.m + i]); };
  auto const tangent = [&](std::size_t k) {
    if (k == 0) {
      return T(0.5) * (v(1) - v(0)) / (c.knots[1] - c.knots[0]);
    }
    if (k == n - 1) {
      return T(0.5) * (v(n - 1) - v(n - 2)) / (c.knots[n - 1] - c.knots[n - 2]);
    }
    return (v(k + 1) - v(k - 1)) / (c.knots[k + 1] - c.knots[k - 1]);
  };
  auto const above = std::upper_bound(c.knots.begin(), c.knots.end(), x);
  std::size_t const j =
      std::min<std::size_t>(static_cast<std::size_t>(above - c.knots.begin()), n - 1) - 1;
  T const h = c.knots[j + 1] - c.knots[j];
  T scale(1);
  for (int k = 0; k < Order; ++k) {
    scale /= h;
  }
  return scale * crspline::test::seed_hermite<Order>(v(j), h * tangent(j), v(j + 1),
                                                     h * tangent(j + 1), (x - c.knots[j]) / h)
                     .x;
}

}  // namespace

TEMPLATE_TEST_CASE("Channels follow the key-frame Catmull-Rom rule, channel by channel",
                   "[channels]", float, double) {
  using T = TestType;
  std::mt19937 rng(5);
  for (std::size_t m :
       {std::size_t{1}, std::size_t{7}, std::size_t{8}, std::size_t{9}, std::size_t{100}}) {
    Clip<T> const c = random_clip<T>(rng, 30, m);
    Channels<T> const channels(c.knots, c.values, m);
    REQUIRE(channels.channel_count() == m);
    std::uniform_real_distribution<T> u(c.knots.front(), c.knots.back());
    std::vector<T> out(m);
    std::vector<T> slope(m);
    T const tol = T(64) * std::numeric_limits<T>::epsilon();
    for (int s = 0; s < 200; ++s) {
      T const x = s == 0 ? c.knots.front() : (s == 1 ? c.knots.back() : u(rng));
      channels.evaluate(x, out);
      channels.derivative(x, slope);
      for (std::size_t i = 0; i < m; ++i) {
        INFO("m = " << m << " channel " << i << " x = " << x);
        CHECK(std::fabs(out[i] - catmull_rom_reference<0>(c, i, x)) <= tol * 4);
        CHECK(std::fabs(slope[i] - catmull_rom_reference<1>(c, i, x)) <= tol * 200);
      }
    }
  }
}

TEMPLATE_TEST_CASE("channel(c) is the same curve: every order, inside, at the knots and outside",
                   "[channels]", float, double) {
  using T = TestType;
  std::mt19937 rng(11);
  Clip<T> const c = random_clip<T>(rng, 50, 13);
  Channels<T> const channels(c.knots, c.values, c.m);
  std::vector<crspline::HermiteCurve<1, T>> curves;
  for (std::size_t i = 0; i < c.m; ++i) {
    curves.push_back(channels.channel(i));
  }
  std::vector<T> xs;
  std::uniform_real_distribution<T> u(c.knots.front() - T(1), c.knots.back() + T(1));
  for (int s = 0; s < 300; ++s) {
    xs.push_back(u(rng));
  }
  xs.insert(xs.end(), c.knots.begin(), c.knots.end());
  xs.push_back(std::numeric_limits<T>::quiet_NaN());
  std::vector<T> out(c.m);
  auto const close = [](T a, T b) {
    if (std::isnan(a) || std::isnan(b)) {
      return std::isnan(a) && std::isnan(b);
    }
    return std::fabs(a - b) <= T(8) * std::numeric_limits<T>::epsilon() * (T(1) + std::fabs(b));
  };
  for (T x : xs) {
    channels.evaluate(x, out);
    for (std::size_t i = 0; i < c.m; ++i) {
      INFO("x = " << x << " channel " << i);
      CHECK(close(out[i], curves[i].position(x).x));
    }
    channels.template derivative<1>(x, out);
    for (std::size_t i = 0; i < c.m; ++i) {
      CHECK(close(out[i], curves[i].template derivative<1>(x).x));
    }
    channels.template derivative<2>(x, out);
    for (std::size_t i = 0; i < c.m; ++i) {
      CHECK(close(out[i], curves[i].template derivative<2>(x).x));
    }
    channels.template derivative<3>(x, out);
    for (std::size_t i = 0; i < c.m; ++i) {
      CHECK(close(out[i], curves[i].template derivative<3>(x).x));
    }
  }
}

TEST_CASE("Channels with cursors give the same values forward, backward and at random",
          "[channels][cursor]") {
  std::mt19937 rng(3);
  Clip<float> const c = random_clip<float>(rng, 200, 21);
  Channels<float> const channels(c.knots, c.values, c.m);
  std::vector<float> forward;
  for (int i = 0; i <= 3000; ++i) {
    forward.push_back(c.knots.front() - 0.1f +
                      (c.knots.back() - c.knots.front() + 0.2f) * float(i) / 3000.0f);
  }
  std::vector<float> backward(forward.rbegin(), forward.rend());
  std::vector<float> random = forward;
  std::shuffle(random.begin(), random.end(), rng);
  std::vector<float> with(c.m);
  std::vector<float> without(c.m);
  for (std::vector<float> const* xs : {&forward, &backward, &random}) {
    crspline::Cursor cursor;
    crspline::Cursor slope_cursor;
    for (float x : *xs) {
      channels.evaluate(x, with, cursor);
      channels.evaluate(x, without);
      CHECK(with == without);
      channels.derivative(x, with, slope_cursor);
      channels.derivative(x, without);
      CHECK(with == without);
    }
    // The batch: row i is evaluate(xs[i]).
    std::vector<float> rows(xs->size() * c.m);
    channels.evaluate(*xs, rows);
    for (std::size_t i = 0; i < xs->size(); i += 97) {
      channels.evaluate((*xs)[i], without);
      CHECK(std::equal(without.begin(), without.end(), rows.begin() + std::ptrdiff_t(i * c.m)));
    }
  }
  std::vector<float> wrong(5);
  CHECK_THROWS_AS(channels.evaluate(forward, wrong), std::invalid_argument);
}

TEST_CASE("Channels::from_gltf plays morph-target weights as the glTF 2.0 formulas",
          "[channels][gltf]") {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<double> const times{0.0, 0.3, 0.5, 1.25, 2.0};
  std::size_t const m = 6;
  for (Interpolation mode :
       {Interpolation::constant, Interpolation::linear, Interpolation::cubic}) {
    std::size_t const per_key = mode == Interpolation::cubic ? 3 : 1;
    std::vector<double> values(times.size() * per_key * m);
    for (double& v : values) {
      v = u(rng);
    }
    Channels<double> const weights = Channels<double>::from_gltf(times, values, m, mode);
    CHECK(weights.interpolation() == mode);
    std::vector<double> out(m);
    for (int s = -50; s <= 2050; ++s) {
      double const t = 2.0 * s / 2000.0;
      weights.evaluate(t, out);
      double const inside = std::clamp(t, 0.0, 2.0);
      std::size_t k = 0;
      while (k + 2 < times.size() && times[k + 1] <= inside) {
        ++k;
      }
      double const td = times[k + 1] - times[k];
      double const w = (inside - times[k]) / td;
      for (std::size_t i = 0; i < m; ++i) {
        double want = 0;
        // Output element of channel i, in row r of key q.
        auto const at = [&](std::size_t q, std::size_t r) {
          return values[(q * per_key + r) * m + i];
        };
        if (inside == times.back()) {
          want = at(times.size() - 1, per_key == 3 ? 1 : 0);
        } else if (mode == Interpolation::constant) {
          want = at(k, 0);
        } else if (mode == Interpolation::linear) {
          want = (1 - w) * at(k, 0) + w * at(k + 1, 0);
        } else {
          double const w2 = w * w;
          double const w3 = w2 * w;
          want = (2 * w3 - 3 * w2 + 1) * at(k, 1) + td * (w3 - 2 * w2 + w) * at(k, 2) +
                 (-2 * w3 + 3 * w2) * at(k + 1, 1) + td * (w3 - w2) * at(k + 1, 0);
        }
        INFO("mode " << int(mode) << " t = " << t << " weight " << i);
        CHECK(std::fabs(out[i] - want) <= 1e-14);
      }
    }
  }
}

TEST_CASE("Channels refuse bad input with the key and the channel, and copy cleanly",
          "[channels][errors]") {
  std::vector<float> const knots{0, 1, 2};
  std::vector<float> values(6, 0.5f);
  crspline::CurveError error;
  CHECK_FALSE(Channels<float>::try_create(knots, values, 0, 0.5f, &error));
  CHECK(error.code == crspline::ErrorCode::channel_count_not_valid);
  CHECK_FALSE(Channels<float>::try_create(knots, values, 4, 0.5f, &error));
  CHECK(error.code == crspline::ErrorCode::channel_count_not_valid);
  CHECK_FALSE(Channels<float>::try_create(knots, values, 3, 0.5f, &error));
  CHECK(error.code == crspline::ErrorCode::value_count_mismatch);
  values[3] = std::numeric_limits<float>::infinity();
  CHECK_FALSE(Channels<float>::try_create(knots, values, 2, 0.5f, &error));
  CHECK(error.code == crspline::ErrorCode::channel_value_not_finite);
  CHECK(error.index == 1);
  CHECK(error.count == 1);
  CHECK(crspline::test::contains(error.message(),
                                 "crspline::Channels: key 1, channel 1: the value is not finite"));
  values[3] = 0.5f;
  std::vector<float> const unordered{0, 2, 1};
  CHECK_FALSE(Channels<float>::try_create(unordered, values, 2, 0.5f, &error));
  CHECK(error.code == crspline::ErrorCode::knots_not_increasing);
  CHECK_FALSE(Channels<float>::try_from_gltf(knots, values, 2, Interpolation::cubic, &error));
  CHECK(error.code == crspline::ErrorCode::value_count_mismatch);
  CHECK(crspline::test::contains(error.message(), "crspline::Channels::from_gltf: expected 18"));
  CHECK_THROWS_AS(Channels<float>(knots, values, 5), crspline::InvalidCurveError);

  // One key: a constant everywhere.
  std::vector<float> const one_time{0.25f};
  std::vector<float> const one_key{1, 2, 3};
  Channels<float> const still =
      Channels<float>::from_gltf(one_time, one_key, 3, Interpolation::linear);
  std::vector<float> out(3);
  for (float t : {-1.0f, 0.25f, 0.5f, 9.0f}) {
    still.evaluate(t, out);
    CHECK(out == one_key);
  }

  // A copy reads its own lookup after the original is gone.
  std::optional<Channels<float>> original(Channels<float>(knots, values, 2));
  std::vector<float> before(2);
  original->evaluate(1.3f, before);
  Channels<float> const copy = *original;
  original.reset();
  std::vector<float> after(2);
  copy.evaluate(1.3f, after);
  CHECK(after == before);
}
