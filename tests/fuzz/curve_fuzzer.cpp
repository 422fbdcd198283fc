// libFuzzer target: bytes become points, knots, options and queries; every
// kind of curve is built and every evaluation and geometry function called.
// Invariants:
//   - construction either succeeds or throws std::invalid_argument, and
//     try_create agrees with the constructor;
//   - a valid curve passes exactly through its points at its knots;
//   - every result for a finite query is finite;
//   - lengths are non-negative and additive over a split.
// Any violation aborts, which libFuzzer reports as a crash.
#include <crspline/crspline.hpp>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <vector>

#include <fuzzer/FuzzedDataProvider.h>

namespace {

void require(bool ok, char const* what) {
  if (!ok) {
    std::fprintf(stderr, "crspline fuzzer: invariant broken: %s\n", what);
    std::abort();
  }
}

template <glm::length_t L, typename T>
bool finite(glm::vec<L, T> const& v) {
  for (glm::length_t i = 0; i < L; ++i) {
    if (!std::isfinite(v[i])) {
      return false;
    }
  }
  return true;
}

template <typename T>
T any_value(FuzzedDataProvider& in) {
  // Mostly moderate numbers, sometimes anything at all (NaN, inf, huge).
  switch (in.ConsumeIntegralInRange<int>(0, 7)) {
    case 0:
      return in.ConsumeFloatingPoint<T>();
    case 1:
      return T(in.ConsumeIntegralInRange<int>(-3, 3));
    default:
      return in.ConsumeFloatingPointInRange<T>(T(-100), T(100));
  }
}

template <glm::length_t L, typename T>
void exercise(FuzzedDataProvider& in) {
  using Curve = crspline::CatmullRomCurve<L, T>;
  using V = glm::vec<L, T>;
  auto const n = in.ConsumeIntegralInRange<std::size_t>(0, 24);
  std::vector<V> points(n);
  for (auto& p : points) {
    for (glm::length_t i = 0; i < L; ++i) {
      p[i] = any_value<T>(in);
    }
    if (in.ConsumeBool() && &p != points.data()) {
      p = *(&p - 1);  // coincident neighbours: holds, and zero intervals
    }
  }
  crspline::CurveOptions<T> options;
  options.kappa = in.ConsumeBool() ? T(0.5) : any_value<T>(in);
  options.alpha =
      in.ConsumeBool() ? T(in.ConsumeIntegralInRange<int>(0, 2)) / T(2) : any_value<T>(in);
  options.closed = in.ConsumeBool();
  bool const keyed = in.ConsumeBool();
  std::vector<T> knots;
  if (keyed) {
    auto const k = in.ConsumeIntegralInRange<std::size_t>(0, 26);
    T x = any_value<T>(in);
    for (std::size_t i = 0; i < k; ++i) {
      knots.push_back(x);
      x += in.ConsumeBool() ? any_value<T>(in) : std::fabs(any_value<T>(in));
    }
  }

  crspline::CurveError error{};
  auto const made = keyed ? Curve::try_create(knots, points, options, &error)
                          : Curve::try_create(points, options, &error);
  bool threw = false;
  try {
    if (keyed) {
      Curve const c(knots, points, options);
    } else {
      Curve const c(points, options);
    }
  } catch (std::invalid_argument const& e) {
    threw = true;
    require(error.message() == e.what(), "try_create reports the constructor's message");
  }
  require(threw != made.has_value(), "try_create succeeds exactly when the constructor does");
  if (!made) {
    return;
  }
  auto const measured = crspline::Measured<Curve>::try_create(*made, &error);
  if (!measured) {
    require(error.code == crspline::ErrorCode::length_not_representable,
            "Measured refuses only a length that overflows");
    return;
  }
  crspline::Measured<Curve> const& curve = *measured;

  for (std::size_t j = 0; j < points.size(); ++j) {
    require(curve.position(curve.knots()[j]) == points[j], "the curve passes through point j");
  }
  T const total = curve.length();
  require(std::isfinite(total) && total >= T(0), "length() is finite and non-negative");
  auto const box = curve.bounds();
  require(finite(box.min) && finite(box.max), "bounds are finite");

  std::vector<T> xs;
  auto const queries = in.ConsumeIntegralInRange<std::size_t>(1, 16);
  for (std::size_t i = 0; i < queries; ++i) {
    T x = in.ConsumeBool()
              ? curve.t_min() + (curve.t_max() - curve.t_min()) * in.ConsumeProbability<T>()
              : any_value<T>(in);
    if (!std::isfinite(x)) {
      x = curve.t_min();
    }
    xs.push_back(x);
    require(finite(curve.position(x)), "position is finite");
    require(finite(curve.derivative(x)), "first derivative is finite");
    require(finite(curve.template derivative<2>(x)), "second derivative is finite");
    require(finite(curve.template derivative<3>(x)), "third derivative is finite");
    require(finite(crspline::unit_tangent(curve, x)), "unit tangent is finite");
    require(std::isfinite(crspline::curvature(curve, x)), "curvature is finite");
    T const a = curve.length(curve.t_min(), x);
    T const b = curve.length(x, curve.t_max());
    require(std::isfinite(a) && std::isfinite(b), "partial lengths are finite");
    require(a >= T(0) && b >= T(0), "partial lengths are non-negative");
    T const slack = T(1e-4) * total + T(1e3) * std::numeric_limits<T>::min();
    require(std::fabs(a + b - total) <= slack, "length is additive over a split");
    T const s = in.ConsumeProbability<T>() * total;
    require(std::isfinite(curve.parameter_at_length(s)), "parameter_at_length is finite");
    V q;
    for (glm::length_t i2 = 0; i2 < L; ++i2) {
      q[i2] = in.ConsumeFloatingPointInRange<T>(T(-200), T(200));
    }
    auto const near = curve.closest(q);
    require(std::isfinite(near.parameter) && finite(near.point) && std::isfinite(near.distance),
            "closest is finite");
    if constexpr (L == 3) {
      require(std::isfinite(crspline::torsion(curve, x)), "torsion is finite");
      auto const f = crspline::frenet_frame(curve, x);
      require(finite(f.tangent) && finite(f.normal) && finite(f.binormal),
              "Frenet frame is finite");
    }
  }
  std::vector<V> out(xs.size());
  curve.evaluate(xs, out);
  for (auto const& v : out) {
    require(finite(v), "evaluate is finite");
  }
  std::vector<V> samples(in.ConsumeIntegralInRange<std::size_t>(0, 40));
  curve.sample(samples);
  for (auto const& v : samples) {
    require(finite(v), "sample is finite");
  }
  curve.sample_by_length(samples);
  for (auto const& v : samples) {
    require(finite(v), "sample_by_length is finite");
  }
  if constexpr (L == 3) {
    std::vector<crspline::Frame<T>> frames(in.ConsumeIntegralInRange<std::size_t>(0, 12));
    crspline::rotation_minimizing_frames(curve, frames);
    for (auto const& f : frames) {
      require(finite(f.normal) && finite(f.tangent), "rotation-minimizing frames are finite");
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(std::uint8_t const* data, std::size_t size) {
  FuzzedDataProvider in(data, size);
  switch (in.ConsumeIntegralInRange<int>(0, 3)) {
    case 0:
      exercise<3, double>(in);
      break;
    case 1:
      exercise<2, float>(in);
      break;
    case 2:
      exercise<1, double>(in);
      break;
    default:
      exercise<3, float>(in);
      break;
  }
  return 0;
}
