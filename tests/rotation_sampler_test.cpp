// glTF 2.0 rotation samplers (RotationCurve::from_gltf, RotationSampler)
// against the specification's formulas written here: STEP holds the key,
// LINEAR is slerp by its sine formula the shorter way, CUBICSPLINE the
// Hermite formula on the stored x, y, z, w, then normalized.
#include <crspline/crspline.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <random>
#include <span>
#include <vector>

#include "test_framework.hpp"

using crspline::Interpolation;
using crspline::RotationCurve;

namespace {

using Q4 = std::array<double, 4>;  // x, y, z, w, as glTF stores them

Q4 normalized(Q4 q) {
  double const n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  for (double& c : q) {
    c /= n;
  }
  return q;
}

Q4 key(std::vector<double> const& xyzw, std::size_t i) {
  return {xyzw[4 * i], xyzw[4 * i + 1], xyzw[4 * i + 2], xyzw[4 * i + 3]};
}

// The specification, at t inside the key range.
Q4 spec(std::vector<double> const& times, std::vector<double> const& xyzw, Interpolation mode,
        double t) {
  std::size_t const n = times.size();
  std::size_t const per_key = mode == Interpolation::cubic ? 3 : 1;
  std::size_t const value = per_key == 3 ? 1 : 0;
  if (t >= times.back()) {
    return normalized(key(xyzw, per_key * (n - 1) + value));
  }
  std::size_t k = 0;
  while (times[k + 1] <= t) {
    ++k;
  }
  double const td = times[k + 1] - times[k];
  double const u = (t - times[k]) / td;
  if (mode == Interpolation::constant) {
    return normalized(key(xyzw, k));
  }
  if (mode == Interpolation::linear) {
    Q4 const a = normalized(key(xyzw, k));
    Q4 b = normalized(key(xyzw, k + 1));
    double d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
    double const s = d < 0 ? -1.0 : 1.0;
    d = std::fabs(d);
    Q4 out{};
    if (d > 1 - 1e-12) {
      for (std::size_t c = 0; c < 4; ++c) {
        out[c] = (1 - u) * a[c] + u * s * b[c];
      }
      return normalized(out);
    }
    double const angle = std::acos(d);
    for (std::size_t c = 0; c < 4; ++c) {
      out[c] =
          (std::sin(angle * (1 - u)) * a[c] + s * std::sin(angle * u) * b[c]) / std::sin(angle);
    }
    return out;
  }
  Q4 const vk = key(xyzw, 3 * k + 1);
  Q4 const bk = key(xyzw, 3 * k + 2);
  Q4 const ak1 = key(xyzw, 3 * (k + 1));
  Q4 const vk1 = key(xyzw, 3 * (k + 1) + 1);
  double const u2 = u * u;
  double const u3 = u2 * u;
  Q4 out{};
  for (std::size_t c = 0; c < 4; ++c) {
    out[c] = (2 * u3 - 3 * u2 + 1) * vk[c] + td * (u3 - 2 * u2 + u) * bk[c] +
             (-2 * u3 + 3 * u2) * vk1[c] + td * (u3 - u2) * ak1[c];
  }
  return normalized(out);
}

double distance(glm::dquat const& q, Q4 const& want) {
  Q4 const got{q.x, q.y, q.z, q.w};
  double d = 0;
  for (std::size_t c = 0; c < 4; ++c) {
    d = std::max(d, std::fabs(got[c] - want[c]));
  }
  return d;
}

std::vector<double> random_keys(std::mt19937& rng, std::size_t count) {
  std::normal_distribution<double> g;
  std::vector<double> out;
  for (std::size_t i = 0; i < count; ++i) {
    for (std::size_t c = 0; c < 4; ++c) {
      out.push_back(g(rng));
    }
  }
  return out;
}

}  // namespace

TEST_CASE("glTF rotation samplers play as the specification in every interpolation",
          "[rotation][gltf]") {
  std::mt19937 rng(29);
  std::vector<double> times{0.0};
  for (int k = 1; k < 10; ++k) {
    times.push_back(times.back() + 0.1 + 0.2 * (k % 3));
  }
  for (Interpolation mode :
       {Interpolation::constant, Interpolation::linear, Interpolation::cubic}) {
    std::size_t const per_key = mode == Interpolation::cubic ? 3 : 1;
    // Random signs and lengths: consecutive keys often on opposite hemispheres.
    std::vector<double> xyzw = random_keys(rng, per_key * times.size());
    if (per_key == 3) {
      for (double& c : xyzw) {
        c *= 0.5;
      }
    }
    auto const sampler = RotationCurve<double>::from_gltf(times, xyzw, mode);
    CHECK(sampler.interpolation() == mode);
    for (int i = -20; i <= 1020; ++i) {
      double const t = times.back() * i / 1000.0;
      double const inside = std::clamp(t, times.front(), times.back());
      Q4 const want = spec(times, xyzw, mode, inside);
      INFO("mode " << int(mode) << " t = " << t);
      CHECK(distance(sampler.orientation(t), want) < 1e-12);
    }
    for (std::size_t k = 0; k < times.size(); ++k) {
      CHECK(distance(sampler.orientation(times[k]),
                     normalized(key(xyzw, per_key * k + (per_key == 3 ? 1 : 0)))) < 1e-15);
    }
  }
}

TEST_CASE("rotation samplers: cursors, batches and samples give the calls' values",
          "[rotation][gltf][cursor]") {
  std::mt19937 rng(31);
  std::vector<float> times;
  for (int k = 0; k < 64; ++k) {
    times.push_back(0.05f * float(k));
  }
  for (Interpolation mode :
       {Interpolation::constant, Interpolation::linear, Interpolation::cubic}) {
    std::size_t const per_key = mode == Interpolation::cubic ? 3 : 1;
    std::vector<double> const d = random_keys(rng, per_key * times.size());
    std::vector<float> const xyzw(d.begin(), d.end());
    auto const sampler = crspline::RotationSampler<float>::from_gltf(times, xyzw, mode);
    std::vector<float> forward;
    for (int i = 0; i <= 1000; ++i) {
      forward.push_back(-0.1f + 3.4f * float(i) / 1000.0f);
    }
    std::vector<float> backward(forward.rbegin(), forward.rend());
    std::vector<float> random = forward;
    std::shuffle(random.begin(), random.end(), rng);
    for (std::vector<float> const* xs : {&forward, &backward, &random}) {
      crspline::Cursor cursor;
      std::vector<glm::quat> batch(xs->size());
      sampler.evaluate(*xs, batch);
      for (std::size_t i = 0; i < xs->size(); ++i) {
        glm::quat const plain = sampler.orientation((*xs)[i]);
        glm::quat const with = sampler.orientation((*xs)[i], cursor);
        CHECK(plain == with);
        CHECK(batch[i] == plain);
        CHECK(std::fabs(glm::length(plain) - 1.0f) < 1e-6f);
      }
    }
    std::vector<glm::quat> samples(7);
    sampler.sample(samples);
    CHECK(samples.front() == sampler.orientation(sampler.t_min()));
    CHECK(samples.back() == sampler.orientation(sampler.t_max()));
  }
}

TEST_CASE("rotation samplers refuse what glTF does not allow, naming the key",
          "[rotation][gltf][errors]") {
  std::vector<float> const times{0, 1, 2};
  std::vector<float> xyzw{0, 0, 0, 1, 0, 0, 1, 0, 1, 0, 0, 0};
  crspline::CurveError error;
  CHECK_FALSE(RotationCurve<float>::try_from_gltf(times, xyzw, Interpolation::cubic, &error));
  CHECK(error.code == crspline::ErrorCode::value_count_mismatch);
  CHECK(crspline::test::contains(error.message(),
                                 "crspline::RotationCurve::from_gltf: expected 36 values"));
  std::vector<float> nan = xyzw;
  nan[6] = std::numeric_limits<float>::quiet_NaN();  // key 1's z
  CHECK_FALSE(RotationCurve<float>::try_from_gltf(times, nan, Interpolation::linear, &error));
  CHECK(error.code == crspline::ErrorCode::key_not_finite);
  CHECK(crspline::test::contains(error.message(), "key 1 has a non-finite component (z = nan)"));
  std::vector<float> zero = xyzw;
  std::fill(zero.begin() + 8, zero.end(), 0.0f);
  CHECK_FALSE(RotationCurve<float>::try_from_gltf(times, zero, Interpolation::constant, &error));
  CHECK(error.code == crspline::ErrorCode::key_zero_length);
  CHECK(error.index == 2);
  std::vector<float> const late{0, 2, 2};
  CHECK_FALSE(RotationCurve<float>::try_from_gltf(late, xyzw, Interpolation::linear, &error));
  CHECK(error.code == crspline::ErrorCode::knots_not_increasing);
  CHECK_THROWS_AS(RotationCurve<float>::from_gltf(late, xyzw, Interpolation::linear),
                  crspline::InvalidCurveError);
  // One key: a constant.
  std::vector<float> const one_time{3};
  std::vector<float> const one{0, 0, 2, 0};
  auto const still = RotationCurve<float>::from_gltf(one_time, one, Interpolation::linear);
  for (float t : {0.0f, 3.0f, 3.5f, 10.0f}) {
    CHECK(still.orientation(t) == glm::quat(0, 0, 0, 1));
  }
}
