// libFuzzer target: bytes become points, knots, options and queries; every
// kind of curve (Catmull-Rom, then with the bytes left a HermiteCurve from
// tangents, broken tangents or glTF, PCHIP, Akima, a cubic spline or
// Kochanek-Bartels, and a RotationCurve) is built and every evaluation and
// geometry function called.
// Invariants:
//   - construction either succeeds or throws std::invalid_argument, and
//     try_create agrees with the constructor;
//   - a valid curve passes exactly through its points at its knots;
//   - every result for a finite query is finite;
//   - lengths are non-negative and additive over a split.
// Oracles, each an independent computation of the same answer:
//   - closest() is no farther than a dense search refined locally;
//   - length() agrees with composite Gauss-Legendre on a fine grid;
//   - parameter_at_length() inverts length();
//   - evaluate() and sample() agree with position();
//   - bounds() contains a dense sampling of the curve;
//   - PCHIP stays between the two keys of each segment.
// Any violation aborts, which libFuzzer reports as a crash.
#include <crspline/crspline.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <span>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include <fuzzer/FuzzedDataProvider.h>
#include <glm/geometric.hpp>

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

template <glm::length_t L, typename T>
T largest(glm::vec<L, T> const& v) {
  T m(0);
  for (glm::length_t i = 0; i < L; ++i) {
    m = std::max(m, std::fabs(v[i]));
  }
  return m;
}

// The dense reference: k points per segment at evenly spaced local
// parameters, written out by evaluating each segment's own Hermite form.
template <typename Curve>
std::vector<typename Curve::vec_type> dense(Curve const& curve, std::size_t k) {
  std::vector<typename Curve::vec_type> out;
  for (std::size_t j = 0; j < curve.segment_count(); ++j) {
    auto const s = curve.segment(j);
    for (std::size_t i = 0; i < k; ++i) {
      out.push_back(s.position(typename Curve::value_type(i) / typename Curve::value_type(k)));
    }
  }
  out.push_back(curve.position(curve.t_max()));
  return out;
}

// The arc length by composite 3-point Gauss-Legendre on `panels` equal
// panels per segment, in double, from each segment's Hermite form (not the
// library's power form, scaling or adaptive quadrature). Where the speed dips
// sharply (the curve nearly stops and turns back) a fixed grid converges
// slowly; the change from one grid to one twice as fine bounds its error.
template <typename Curve>
double gauss_length(Curve const& curve, std::size_t panels) {
  constexpr glm::length_t L = Curve::vec_type::length();
  double const node = std::sqrt(0.6);
  double total = 0;
  for (std::size_t j = 0; j < curve.segment_count(); ++j) {
    auto const s = curve.segment(j);
    // Moved to the origin and scaled to its size, so that squares stay in
    // range (the speed depends on neither); scaled back below.
    double const size =
        std::max({largest(glm::vec<L, double>(s.m0)), largest(glm::vec<L, double>(s.m1)),
                  largest(glm::vec<L, double>(s.p1) - glm::vec<L, double>(s.p0)), 1e-300});
    crspline::HermiteSegment<L, double> const d{
        glm::vec<L, double>(0), glm::vec<L, double>(s.m0) / size,
        (glm::vec<L, double>(s.p1) - glm::vec<L, double>(s.p0)) / size,
        glm::vec<L, double>(s.m1) / size};
    double piece = 0;
    double const h = 1.0 / double(panels);
    for (std::size_t i = 0; i < panels; ++i) {
      double const mid = (double(i) + 0.5) * h;
      double const w = h / 2;
      piece += w * (5.0 / 9.0) * glm::length(d.derivative(mid - node * w)) +
               w * (8.0 / 9.0) * glm::length(d.derivative(mid)) +
               w * (5.0 / 9.0) * glm::length(d.derivative(mid + node * w));
    }
    total += piece * size;
  }
  return total;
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

// Every invariant and oracle above, on a curve of any kind through points.
template <typename Curve>
void check_measured(FuzzedDataProvider& in, Curve const& made,
                    std::vector<typename Curve::vec_type> const& points) {
  constexpr glm::length_t L = Curve::vec_type::length();
  using T = typename Curve::value_type;
  using V = typename Curve::vec_type;
  crspline::CurveError error{};
  auto const measured = crspline::Measured<Curve>::try_create(made, &error);
  if (!measured) {
    require(error.code == crspline::ErrorCode::length_not_representable,
            "Measured refuses only a length that overflows");
    return;
  }
  crspline::Measured<Curve> const& curve = *measured;

  for (std::size_t j = 0; j < points.size(); ++j) {
    if (!(curve.position(curve.knots()[j]) == points[j])) {
      std::fprintf(stderr, "point %zu of %zu at knot %.17g: %.17g, given %.17g (%zu knots)\n", j,
                   points.size(), double(curve.knots()[j]),
                   double(curve.position(curve.knots()[j])[0]), double(points[j][0]),
                   curve.knots().size());
      require(false, "the curve passes through point j");
    }
  }
  T const total = curve.length();
  require(std::isfinite(total) && total >= T(0), "length() is finite and non-negative");
  auto const box = curve.bounds();
  require(finite(box.min) && finite(box.max), "bounds are finite");
  T const eps = std::numeric_limits<T>::epsilon();
  T const extent = std::max(largest(box.min), largest(box.max));
  // S of docs/accuracy.md: rounding is relative to the segments' data, the
  // unit-parameter tangents included, which can dwarf the points.
  T data_scale = extent;
  T speed_scale(0);  // bounds |dc/dx|: the unit-parameter data over the interval
  for (std::size_t j = 0; j < curve.segment_count(); ++j) {
    auto const s = curve.segment(j);
    data_scale = std::max({data_scale, largest(s.m0), largest(s.m1)});
    T const h = curve.knots()[j + 1] - curve.knots()[j];
    speed_scale = std::max(
        speed_scale, T(4) * std::max({largest(s.m0), largest(s.m1), largest(s.p1 - s.p0)}) / h);
  }
  T const knot_scale = std::max(std::fabs(curve.t_min()), std::fabs(curve.t_max()));
  auto const reference = dense(curve, 64);
  for (auto const& p : reference) {
    for (glm::length_t c = 0; c < L; ++c) {
      T const slack = T(16) * eps * extent;
      require(p[c] >= box.min[c] - slack && p[c] <= box.max[c] + slack,
              "bounds contain a dense sampling");
    }
  }
  // Chord sums lose digits to rounding only when the curve is small against
  // its position; skip the length oracle there.
  if (total > T(1e3) * eps * extent) {
    double const coarse = gauss_length(curve, 1024);
    double const reference_length = gauss_length(curve, 2048);
    double const tolerance = (std::is_same_v<T, float> ? 1e-4 : 1e-7) * reference_length +
                             2 * std::fabs(reference_length - coarse);
    if (!(std::fabs(double(total) - reference_length) <= tolerance)) {
      std::fprintf(stderr, "length %.17g, reference %.17g, %zu segments of dimension %d\n",
                   double(total), reference_length, curve.segment_count(), int(L));
      for (std::size_t j = 0; j < curve.segment_count(); ++j) {
        std::fprintf(stderr, "segment %zu: ", j);
        for (auto const& v : curve.segment(j).to_power()) {
          for (glm::length_t c = 0; c < L; ++c) {
            std::fprintf(stderr, "%.17g ", double(v[c]));
          }
          std::fprintf(stderr, "| ");
        }
        std::fprintf(stderr, "\n");
      }
      require(false, "length agrees with composite Gauss-Legendre on a fine grid");
    }
  }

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
    // Split inside the domain: on a loop a parameter beyond it counts laps.
    T const split = std::clamp(x, curve.t_min(), curve.t_max());
    T const a = curve.length(curve.t_min(), split);
    T const b = curve.length(split, curve.t_max());
    require(std::isfinite(a) && std::isfinite(b), "partial lengths are finite");
    require(a >= T(0) && b >= T(0), "partial lengths are non-negative");
    T const slack = T(1e-4) * total + T(1e3) * std::numeric_limits<T>::min();
    require(std::fabs(a + b - total) <= slack, "length is additive over a split");
    T const s = in.ConsumeProbability<T>() * total;
    T const at = curve.parameter_at_length(s);
    require(std::isfinite(at), "parameter_at_length is finite");
    // As for closest below: the parameter is rounded to the ulp of the knots.
    T const quantum = T(4) * eps * knot_scale * speed_scale;
    if (!(std::fabs(curve.length(curve.t_min(), at) - s) <= T(1e-3) * total + slack + quantum)) {
      std::fprintf(stderr, "s %.17g total %.17g at %.17g length there %.17g, %zu segments\n",
                   double(s), double(total), double(at), double(curve.length(curve.t_min(), at)),
                   curve.segment_count());
      require(false, "parameter_at_length inverts length");
    }
    V q;
    for (glm::length_t i2 = 0; i2 < L; ++i2) {
      q[i2] = in.ConsumeFloatingPointInRange<T>(T(-200), T(200));
    }
    auto const near = curve.closest(q);
    require(std::isfinite(near.parameter) && finite(near.point) && std::isfinite(near.distance),
            "closest is finite");
    // The dense search, refined by golden sections around its best sample:
    // an upper bound on the true distance, found without root finding.
    std::size_t best = 0;
    for (std::size_t k = 1; k < reference.size(); ++k) {
      if (glm::length(reference[k] - q) < glm::length(reference[best] - q)) {
        best = k;
      }
    }
    std::size_t const j = std::min(best / 64, curve.segment_count() - 1);
    auto const segment = curve.segment(j);
    T lo = best == reference.size() - 1 ? T(1) - T(1) / T(64) : T(best % 64) / T(64) - T(1) / T(64);
    T hi = lo + T(2) / T(64);
    lo = std::max(lo, T(0));
    hi = std::min(hi, T(1));
    for (int k = 0; k < 60; ++k) {
      T const left = lo + (hi - lo) * T(0.381966);
      T const right = lo + (hi - lo) * T(0.618034);
      if (glm::length(segment.position(left) - q) < glm::length(segment.position(right) - q)) {
        hi = right;
      } else {
        lo = left;
      }
    }
    T const refined = std::min(glm::length(reference[best] - q),
                               glm::length(segment.position((lo + hi) / T(2)) - q));
    // The answer is reported at a curve parameter, itself rounded to the
    // ulp of the knots: that moves the point by up to speed x ulp.
    // Where the curve turns back at q's distance the roots are nearly
    // double and lose a few more bits: 1024 eps of the data, far below the
    // misses this oracle is for (a root dropped, a segment pruned).
    T const reach = T(1024) * eps * (data_scale + largest(q)) + quantum;
    if (!(near.distance <= refined + reach)) {
      std::fprintf(stderr, "closest %.17g at %.17g, search %.17g at segment %zu, q %s\n",
                   double(near.distance), double(near.parameter), double(refined), j,
                   std::to_string(double(q[0])).c_str());
      for (glm::length_t c = 0; c < L; ++c) {
        std::fprintf(stderr, "q[%d] = %.9g\n", int(c), double(q[c]));
      }
      for (std::size_t k = 0; k < curve.segment_count(); ++k) {
        auto const seg = curve.segment(k);
        std::fprintf(stderr, "knot %.9g\n", double(curve.knots()[k]));
        for (auto const& v : {seg.p0, seg.m0, seg.p1, seg.m1}) {
          for (glm::length_t c = 0; c < L; ++c) {
            std::fprintf(stderr, "%.9g ", double(v[c]));
          }
          std::fprintf(stderr, "| ");
        }
        std::fprintf(stderr, "\n");
      }
      require(false, "closest is no farther than a refined dense search");
    }
    if constexpr (L == 3) {
      require(std::isfinite(crspline::torsion(curve, x)), "torsion is finite");
      auto const f = crspline::frenet_frame(curve, x);
      require(finite(f.tangent) && finite(f.normal) && finite(f.binormal),
              "Frenet frame is finite");
    }
  }
  std::vector<V> out(xs.size());
  curve.evaluate(xs, out);
  // Batch kernels fold the chain rule into the coefficients: equal to the
  // single-point values up to rounding of the data's scale.
  T const same = T(64) * eps * (data_scale + T(1));
  for (std::size_t k = 0; k < xs.size(); ++k) {
    require(finite(out[k]), "evaluate is finite");
    require(largest(out[k] - curve.position(xs[k])) <= same, "evaluate agrees with position");
  }
  std::vector<V> samples(in.ConsumeIntegralInRange<std::size_t>(0, 40));
  curve.sample(samples);
  for (std::size_t k = 0; k < samples.size(); ++k) {
    require(finite(samples[k]), "sample is finite");
    T const step =
        samples.size() > 1 ? (curve.t_max() - curve.t_min()) / T(samples.size() - 1) : T(0);
    T const x = k + 1 == samples.size() && k > 0 ? curve.t_max() : curve.t_min() + T(k) * step;
    require(largest(samples[k] - curve.position(x)) <= same, "sample agrees with position");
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

// The other curve kinds, from the same points (and knots, or 0, 1, 2, ...)
// with what bytes remain: after the Catmull-Rom curve, so that the corpus
// recorded before them replays as it did. The throwing and non-throwing
// forms must agree; PCHIP must stay between the two keys of each segment.
template <glm::length_t L, typename T>
void exercise_kinds(FuzzedDataProvider& in, std::vector<glm::vec<L, T>> const& points,
                    std::vector<T> knots) {
  using V = glm::vec<L, T>;
  using Hermite = crspline::HermiteCurve<L, T>;
  if (in.remaining_bytes() == 0) {
    return;
  }
  std::size_t const n = points.size();
  bool const closed = in.ConsumeBool();
  if (knots.empty()) {
    for (std::size_t i = 0; i < n + (closed ? 1 : 0); ++i) {
      knots.push_back(T(i));
    }
  }
  std::size_t const count = in.ConsumeBool() ? n : in.ConsumeIntegralInRange<std::size_t>(0, 26);
  std::vector<V> in_t(count);
  std::vector<V> out_t(count);
  for (std::size_t i = 0; i < count; ++i) {
    for (glm::length_t c = 0; c < L; ++c) {
      in_t[i][c] = any_value<T>(in);
      out_t[i][c] = in.ConsumeBool() ? in_t[i][c] : any_value<T>(in);
    }
  }
  std::vector<crspline::Tcb<T>> tcb(in.ConsumeBool() ? n : count);
  for (auto& q : tcb) {
    q = {in.ConsumeBool() ? T(0) : any_value<T>(in) / T(64),
         in.ConsumeBool() ? T(0) : any_value<T>(in) / T(64),
         in.ConsumeBool() ? T(0) : any_value<T>(in) / T(64)};
  }
  std::span<T const> const k(knots);
  std::span<V const> const p(points);
  int const kind = in.ConsumeIntegralInRange<int>(0, 6);
  auto const end = static_cast<crspline::SplineEnd>(in.ConsumeIntegralInRange<int>(0, 3));
  auto const build = [&](crspline::CurveError* e) -> std::optional<Hermite> {
    switch (kind) {
      case 0:
        return Hermite::try_create(k, p, std::span<V const>(out_t), e);
      case 1:
        return Hermite::try_create(k, p, std::span<V const>(in_t), std::span<V const>(out_t), e);
      case 2:
        return crspline::try_pchip(k, p, e);
      case 3:
        return crspline::try_akima(k, p, e);
      case 4:
        return crspline::try_cubic_spline(k, p, end, e);
      case 5:
        return crspline::try_kochanek_bartels(k, p, std::span<crspline::Tcb<T> const>(tcb), closed,
                                              e);
      default: {
        std::vector<V> gltf;
        for (std::size_t i = 0; i < std::min(count, n); ++i) {
          gltf.insert(gltf.end(), {in_t[i], points[i], out_t[i]});
        }
        return Hermite::try_from_gltf(k, std::span<V const>(gltf), e);
      }
    }
  };
  crspline::CurveError error{};
  std::optional<Hermite> const made = build(&error);
  std::optional<Hermite> const again = build(nullptr);
  require(made.has_value() == again.has_value(), "the error pointer does not change the answer");
  if (!made) {
    require(!error.message().empty(), "a refusal has a message");
    return;
  }
  if (kind == 2) {
    for (std::size_t j = 0; j < made->segment_count(); ++j) {
      for (int i = 1; i < 16; ++i) {
        T const x = knots[j] + (knots[j + 1] - knots[j]) * (T(i) / T(16));
        V const v = made->position(x);
        for (glm::length_t c = 0; c < L; ++c) {
          T const lo = std::min(points[j][c], points[j + 1][c]);
          T const hi = std::max(points[j][c], points[j + 1][c]);
          T const slack =
              T(64) * std::numeric_limits<T>::epsilon() * std::max(std::fabs(lo), std::fabs(hi));
          if (!(v[c] >= lo - slack && v[c] <= hi + slack)) {
            std::fprintf(stderr, "segment %zu of %zu, x %.17g: %.17g outside [%.17g, %.17g]\n", j,
                         made->segment_count(), double(x), double(v[c]), double(lo), double(hi));
            for (std::size_t i2 = 0; i2 < n; ++i2) {
              std::fprintf(stderr, "knot %.17g point %.17g tangent %.17g\n", double(knots[i2]),
                           double(points[i2][c]), double(made->tangents()[i2][c]));
            }
            require(false, "PCHIP stays between its keys");
          }
        }
      }
    }
  }
  // glTF keys are the first min(count, n) points (one key: held on two
  // knots, so twice); every other kind keeps all.
  std::vector<V> const kept(made->points().begin(), made->points().end());
  bool const one_key =
      kind == 6 && kept.size() == 2 && kept[0] == points[0] && kept[1] == points[0];
  require(kind == 6 ? one_key ||
                          (kept.size() <= n && std::equal(kept.begin(), kept.end(), points.begin()))
                    : kept == points,
          "a curve keeps the points it was given");
  check_measured(in, *made, kept);
}

// Curves from measured data on the same points and knots: a smoothing
// spline at a lambda from the bytes, and fits within a tolerance from the
// bytes. A refusal carries a message; a result is finite at its knots; a
// channel fit of data of moderate size (below 1e6, tolerance above 1e-6 of
// it) holds every sample within its tolerance, to the rounding of the
// scalar type.
template <glm::length_t L, typename T>
void exercise_fit(FuzzedDataProvider& in, std::vector<glm::vec<L, T>> const& points,
                  std::vector<T> const& knots) {
  using V = glm::vec<L, T>;
  std::size_t const n = std::min(points.size(), knots.size());
  std::span<T const> const x(knots.data(), n);
  std::span<V const> const y(points.data(), n);
  crspline::CurveError error{};
  T const lambda = any_value<T>(in);
  auto const smooth = crspline::try_smoothing_spline(x, y, lambda, &error);
  require(smooth.has_value() || !error.message().empty(), "a refused smoothing has a message");
  if (smooth) {
    for (T const k : smooth->knots()) {
      require(finite(smooth->position(k)), "a smoothing spline is finite at its knots");
    }
  }
  T const tolerance = any_value<T>(in);
  auto const channel = crspline::try_fit(x, y, tolerance, {}, &error);
  require(channel.has_value() || !error.message().empty(), "a refused fit has a message");
  if (channel) {
    T scale(0);
    for (V const& p : y) {
      scale = std::max(scale, largest(p));
    }
    bool const moderate = scale < T(1e6) && tolerance > T(1e-6) * (T(1) + scale);
    T const slack = T(256) * std::numeric_limits<T>::epsilon() * (scale + tolerance);
    for (std::size_t i = 0; i < n; ++i) {
      V const f = channel->position(x[i]);
      require(finite(f), "a channel fit is finite at the sample times");
      if (moderate && !(glm::length(f - y[i]) <= tolerance + slack)) {
        std::fprintf(stderr, "sample %zu of %zu: %.17g from the fit, tolerance %.17g\n", i, n,
                     double(glm::length(f - y[i])), double(tolerance));
        require(false, "a channel fit holds every sample within its tolerance");
      }
    }
  }
  auto const path = crspline::try_fit(y, tolerance, {}, &error);
  require(path.has_value() || !error.message().empty(), "a refused path fit has a message");
  if (path) {
    for (V const& p : path->points()) {
      require(finite(p), "a path fit's keys are finite");
    }
  }
}

// TimedPath over the Catmull-Rom curve, with limits, boundary speeds and a
// jerk limit (or none) from the bytes left: after everything else, so that
// the corpus recorded before it replays as it did. A refusal has a message;
// a motion has a finite positive duration, covers the path, and keeps its
// speed and acceleration limits at the times sampled.
template <typename Curve>
void exercise_timing(FuzzedDataProvider& in, Curve const& made) {
  using T = typename Curve::value_type;
  auto const measured = crspline::Measured<Curve>::try_create(made);
  if (!measured || in.remaining_bytes() == 0) {
    return;
  }
  auto const limit = [&in] {
    return in.ConsumeBool() ? T(in.ConsumeIntegralInRange<int>(1, 8)) : std::fabs(any_value<T>(in));
  };
  crspline::MotionLimits<T> limits{
      .speed = limit(), .acceleration = limit(), .deceleration = limit()};
  if (in.ConsumeBool()) {
    limits.lateral_acceleration = limit();
  }
  if (in.ConsumeBool()) {
    limits.jerk = limit();
  }
  crspline::Boundary<T> ends;
  ends.periodic = in.ConsumeBool();
  if (in.ConsumeBool()) {
    ends.start_speed = std::fabs(any_value<T>(in)) / T(16);
    ends.end_speed = std::fabs(any_value<T>(in)) / T(16);
  }
  crspline::CurveError error{};
  auto const path = crspline::TimedPath<Curve>::try_create(*measured, limits, ends, &error);
  require(path.has_value() || !error.message().empty(), "a refused TimedPath has a message");
  if (!path) {
    return;
  }
  T const duration = path->duration();
  if (!(std::isfinite(duration) && duration > T(0))) {
    std::fprintf(stderr,
                 "duration %.9g (limits %g %g %g %g %g, ends %g %g%s, %zu pieces, length %.9g, "
                 "%zu-byte scalar)\n",
                 double(duration), double(limits.speed), double(limits.acceleration),
                 double(limits.deceleration), double(limits.lateral_acceleration),
                 double(limits.jerk), double(ends.start_speed), double(ends.end_speed),
                 ends.periodic ? " periodic" : "", path->piece_count(), double(measured->length()),
                 sizeof(T));
  }
  require(std::isfinite(duration) && duration > T(0), "a motion's duration is finite and positive");
  if (!(path->distance_at(duration) == measured->length())) {
    std::fprintf(stderr,
                 "ends at %.9g of %.9g after %.9g s (%zu pieces, jerk %g, %zu-byte scalar)\n",
                 double(path->distance_at(duration)), double(measured->length()), double(duration),
                 path->piece_count(), double(limits.jerk), sizeof(T));
    std::fprintf(stderr, "  limits %g %g %g %g, ends %g %g%s; time at L %.9g, at L/2 %.9g\n",
                 double(limits.speed), double(limits.acceleration), double(limits.deceleration),
                 double(limits.lateral_acceleration), double(ends.start_speed),
                 double(ends.end_speed), ends.periodic ? " periodic" : "",
                 double(path->time_at_distance(measured->length())),
                 double(path->time_at_distance(measured->length() / 2)));
    for (int k = 0; k <= 8; ++k) {
      std::fprintf(stderr, "  t %.9g: s %.9g\n", double(duration * T(k) / T(8)),
                   double(path->distance_at(duration * T(k) / T(8))));
    }
  }
  require(path->distance_at(duration) == measured->length(), "a motion ends at the path's end");
  T last(0);
  T const slack = T(1e-3);
  for (int i = 0; i <= 16; ++i) {
    auto const st = path->state(duration * T(i) / T(16));
    bool const is_finite = std::isfinite(st.speed) && finite(st.position);
    bool const keeps_speed = st.speed <= limits.speed * (T(1) + slack);
    bool const keeps_acceleration =
        st.acceleration <= limits.acceleration * (T(1) + slack) + slack * limits.speed &&
        st.acceleration >= -limits.deceleration * (T(1) + slack) - slack * limits.speed;
    if (!is_finite || !keeps_speed || !keeps_acceleration || st.distance < last) {
      std::fprintf(stderr,
                   "t %.9g of %.9g: s %.9g v %.9g a %.9g x %.9g (limits %g %g %g %g %g, ends %g "
                   "%g%s, %zu pieces, length %.9g, %zu-byte scalar)\n",
                   double(st.time), double(duration), double(st.distance), double(st.speed),
                   double(st.acceleration), double(st.parameter), double(limits.speed),
                   double(limits.acceleration), double(limits.deceleration),
                   double(limits.lateral_acceleration), double(limits.jerk),
                   double(ends.start_speed), double(ends.end_speed),
                   ends.periodic ? " periodic" : "", path->piece_count(),
                   double(measured->length()), sizeof(T));
    }
    require(is_finite, "a motion's states are finite");
    require(st.distance >= last, "a motion never goes back");
    require(keeps_speed, "a motion keeps its speed limit");
    require(keeps_acceleration, "a motion keeps its acceleration limits");
    last = st.distance;
  }
}

// RotationCurve from the bytes left: keys (sometimes repeated, negated or
// huge), knots, kappa. It must agree with its throwing form, pass exactly
// through its (normalized) keys, and give unit quaternions and finite
// angular velocities for finite parameters.
template <typename T>
void exercise_rotation(FuzzedDataProvider& in) {
  using Q = glm::qua<T>;
  if (in.remaining_bytes() == 0) {
    return;
  }
  auto const n = in.ConsumeIntegralInRange<std::size_t>(0, 12);
  std::vector<Q> keys(n);
  for (auto& q : keys) {
    q = Q(any_value<T>(in), any_value<T>(in), any_value<T>(in), any_value<T>(in));
    if (in.ConsumeBool() && &q != keys.data()) {
      q = in.ConsumeBool() ? *(&q - 1) : -*(&q - 1);
    }
  }
  crspline::CurveOptions<T> options;
  options.kappa = in.ConsumeBool() ? T(0.5) : any_value<T>(in);
  options.closed = in.ConsumeBool();
  std::vector<T> knots;
  bool const keyed = in.ConsumeBool();
  if (keyed) {
    T x = any_value<T>(in);
    for (std::size_t i = 0; i < n + (options.closed ? 1 : 0); ++i) {
      knots.push_back(x);
      x += in.ConsumeBool() ? any_value<T>(in) : std::fabs(any_value<T>(in));
    }
  }
  using Curve = crspline::RotationCurve<T>;
  crspline::CurveError error{};
  auto const made = keyed ? Curve::try_create(knots, keys, options, &error)
                          : Curve::try_create(keys, options, &error);
  bool threw = false;
  try {
    if (keyed) {
      Curve const c(knots, keys, options);
    } else {
      Curve const c(keys, options);
    }
  } catch (std::invalid_argument const& e) {
    threw = true;
    require(error.message() == e.what(), "RotationCurve::try_create reports the message");
  }
  require(threw != made.has_value(), "RotationCurve::try_create agrees with the constructor");
  if (!made) {
    return;
  }
  for (std::size_t j = 0; j < n; ++j) {
    if (!(made->orientation(made->knots()[j]) == made->keys()[j])) {
      Q const got = made->orientation(made->knots()[j]);
      Q const want = made->keys()[j];
      std::fprintf(
          stderr,
          "key %zu of %zu at %.17g: got %.17g %.17g %.17g %.17g, key %.17g %.17g %.17g %.17g\n", j,
          n, double(made->knots()[j]), double(got.w), double(got.x), double(got.y), double(got.z),
          double(want.w), double(want.x), double(want.y), double(want.z));
      require(false, "a rotation curve passes through key j");
    }
  }
  for (int i = 0; i < 8 && in.remaining_bytes() > 0; ++i) {
    T x = any_value<T>(in);
    if (!std::isfinite(x)) {
      x = made->t_min();
    }
    Q const q = made->orientation(x);
    T const length = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
    require(std::fabs(length - T(1)) <= T(64) * std::numeric_limits<T>::epsilon(),
            "orientation is a unit quaternion");
    require(finite(made->angular_velocity(x)), "angular velocity is finite");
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
  if (made) {
    check_measured(in, *made, points);
  }
  exercise_kinds<L, T>(in, points, knots);
  exercise_rotation<T>(in);
  exercise_fit<L, T>(in, points, knots);
  if (made) {
    exercise_timing(in, *made);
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
