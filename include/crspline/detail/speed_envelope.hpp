/// @file
/// @brief The speed envelope of a path, one segment at a time: arc-length
/// intervals, each with a speed cap whose square is linear in arc length, and
/// the map from arc length back to the segment's parameter.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <type_traits>

#include <glm/geometric.hpp>

#include "../concepts.hpp"
#include "../config.hpp"
#include "algorithm.hpp"
#include "differential.hpp"
#include "memory.hpp"
#include "vec_math.hpp"

#if CRSPLINE_DETAIL_AVX
#  include <immintrin.h>
#endif

CRSPLINE_NAMESPACE_BEGIN
namespace detail {

// One interval of the envelope: the cap squared runs linearly from c0 at s0
// to c1 at s1. What building the profile reads.
template <scalar T>
struct EnvelopeInterval {
  T s0, s1;
  T c0, c1;
};

// How the same interval maps distance back to a parameter: it is the piece
// [u0, u1] of segment `segment`'s unit parameter, and q holds the
// coefficients of x to x^5 of the quintic guess of u at the fraction x of
// its length (u0 the constant), which one Newton step then makes exact
// (quintic_coefficients). What a query reads of the interval, apart from
// its ends (kept as the interval starts): eight values aligned to their size
// (a 64-byte line in double), so that a lookup reads one line
// (bench/README.md, "Time laws").
template <scalar T>
struct alignas(8 * sizeof(T)) EnvelopeMap {
  T u0, u1;
  std::array<T, 5> q;
  std::uint32_t segment;
};

// 4-point Gauss-Legendre on [-1, 1]: nodes -x1, -x0, x0, x1 with weights
// w1, w0, w0, w1 (exact for degree 7).
template <scalar T>
struct GaussLegendre4 {
  static constexpr T x0 = T(0.3399810435848562648026658);
  static constexpr T x1 = T(0.8611363115940525752239465);
  static constexpr T w0 = T(0.6521451548625461426269361);
  static constexpr T w1 = T(0.3478548451374538573730639);
};

// A segment's power form a0 + a1 u + a2 u^2 + a3 u^3 on u in [0, 1], with its
// derivatives.
template <glm::length_t L, scalar T, glm::qualifier Q>
struct SegmentCubic {
  using V = glm::vec<L, T, Q>;
  std::array<V, 4> a;
  [[nodiscard]] V position(T u) const noexcept { return a[0] + u * (a[1] + u * (a[2] + u * a[3])); }
  [[nodiscard]] V first(T u) const noexcept { return a[1] + u * (T(2) * a[2] + u * (T(3) * a[3])); }
  [[nodiscard]] V second(T u) const noexcept { return T(2) * a[2] + u * (T(6) * a[3]); }
  [[nodiscard]] T speed(T u) const noexcept {
    V const d = first(u);
    return std::sqrt(glm::dot(d, d));
  }
  // The length of [u0, u1] by 4-point Gauss-Legendre (exact for degree 7),
  // for pieces of the envelope's intervals, on which the speed is smooth.
  [[nodiscard]] T length(T u0, T u1) const noexcept {
    using G = GaussLegendre4<T>;
    constexpr T x0 = G::x0;
    constexpr T x1 = G::x1;
    constexpr T w0 = G::w0;
    constexpr T w1 = G::w1;
    T const mid = T(0.5) * (u0 + u1);
    T const half = T(0.5) * (u1 - u0);
    // The four nodes side by side, component by component: one loop the
    // compiler can run in vector lanes.
    std::array<T, 4> const u{mid - half * x1, mid - half * x0, mid + half * x0, mid + half * x1};
    std::array<T, 4> squared{};
    for (glm::length_t c = 0; c < L; ++c) {
      T const b = a[1][c];
      T const b2 = T(2) * a[2][c];
      T const b3 = T(3) * a[3][c];
      for (std::size_t k = 0; k < 4; ++k) {
        T const d = b + u[k] * (b2 + u[k] * b3);
        squared[k] += d * d;
      }
    }
    sqrt_each(squared.data(), squared.size());
    return half * (w1 * (squared[0] + squared[3]) + w0 * (squared[1] + squared[2]));
  }
};

// The SegmentCubic of a GLM vector type.
template <typename V>
struct cubic_of;
template <glm::length_t L, scalar T, glm::qualifier Q>
struct cubic_of<glm::vec<L, T, Q>> {
  using type = SegmentCubic<L, T, Q>;
};

// The quintic Hermite interpolant of u on an interval of length h, from
// both ends' u, du/ds and d^2u/ds^2, in powers of the fraction x of the
// length: the coefficients of x to x^5 (u0 is the constant), so that the
// guess is five multiply-adds where the basis functions were twenty-odd
// operations and a division for every distance.
template <scalar T>
[[nodiscard]] std::array<T, 5> quintic_coefficients(T h, T u0, T u1, T du0, T du1, T ddu0,
                                                    T ddu1) noexcept {
  T const rise = u1 - u0;
  T const m0 = h * du0;
  T const m1 = h * du1;
  T const a0 = h * h * ddu0;
  T const a1 = h * h * ddu1;
  return {m0, T(0.5) * a0, T(10) * rise - T(6) * m0 - T(4) * m1 - T(1.5) * a0 + T(0.5) * a1,
          T(-15) * rise + T(8) * m0 + T(7) * m1 + T(1.5) * a0 - a1,
          T(6) * rise - T(3) * m0 - T(3) * m1 - T(0.5) * a0 + T(0.5) * a1};
}

// The quintic guess at the fraction x, held to [u0, u1].
template <scalar T>
[[nodiscard]] CRSPLINE_DETAIL_INLINE T quintic_map(T x, T u0, T u1, T q1, T q2, T q3, T q4,
                                                   T q5) noexcept {
  return clamp(u0 + x * (q1 + x * (q2 + x * (q3 + x * (q4 + x * q5)))), u0, u1);
}

// u at the fraction x of an interval's length.
template <scalar T>
[[nodiscard]] CRSPLINE_DETAIL_INLINE T quintic_guess(EnvelopeMap<T> const& m, T x) noexcept {
  return quintic_map(x, m.u0, m.u1, m.q[0], m.q[1], m.q[2], m.q[3], m.q[4]);
}

// What the envelope samples at one parameter: the cap squared, the speed
// |c'(u)| and c' . c'' (for d^2u/ds^2).
template <scalar T>
struct EnvelopeSample {
  T cap, speed, along;
};

// Splits segment j into intervals on which
// - the chord of the cap squared g(s) = min(top, lateral / kappa(s)) rises
//   above g, or sags below it, by at most 2e-2 of g at five samples;
// - 4-point Gauss-Legendre on each half (the length) agrees with Boole's
//   rule on the samples to 1e-9 of the length;
// - the quintic map from distance to parameter (quintic_guess) is within
//   1e-6 of the interval's parameter span at its middle.
// Sixteen equal pieces first (from four, most were halved twice anyway, and
// each halving is a piece evaluated for nothing: bench/README.md, "Time
// laws"), each halved down to 1/512 of the segment; the halves reuse the
// three samples their parent took. The cap of an interval
// is that chord lowered by the most it rises above g, and g itself is taken
// 1e-4 below the lateral limit, for what lies between the samples. Appends
// to out, starting at distance at; returns the distance at the segment's end.
template <glm::length_t L, scalar T, glm::qualifier Q>
T envelope_segment(SegmentCubic<L, T, Q> const& c, std::uint32_t j, T top, T lateral, T at,
                   LargeBuffer<EnvelopeInterval<T>>& out, LargeBuffer<EnvelopeMap<T>>& maps) {
  T const margin = lateral * T(0.9999);
  // Four samples at once, component by component, so that the compiler can
  // take them in vector lanes, and their eight roots together.
  // kappa = |d1 x d2| / |d1|^3, with |d1 x d2|^2 = |d1|^2 |d2|^2 - (d1 . d2)^2
  // (nearly parallel d1 and d2 round it to zero or below: straight, no cap).
  using Samples = std::array<EnvelopeSample<T>, 4>;
  auto const samples = [&](std::array<T, 4> const& u) {
    std::array<T, 4> v2{};
    std::array<T, 4> dd{};
    std::array<T, 4> along{};
    for (glm::length_t a = 0; a < L; ++a) {
      T const b1 = c.a[1][a];
      T const b2 = T(2) * c.a[2][a];
      T const b3 = T(3) * c.a[3][a];
      T const e3 = T(6) * c.a[3][a];
      for (std::size_t k = 0; k < 4; ++k) {
        T const d1 = b1 + u[k] * (b2 + u[k] * b3);
        T const d2 = b2 + u[k] * e3;
        v2[k] += d1 * d1;
        dd[k] += d2 * d2;
        along[k] += d1 * d2;
      }
    }
    std::array<T, 8> root{};
    for (std::size_t k = 0; k < 4; ++k) {
      root[k] = v2[k];
      root[4 + k] = v2[k] * dd[k] - along[k] * along[k];
    }
    std::array<T, 8> const cross2 = root;
    sqrt_each(root.data(), root.size());
    Samples taken{};
    for (std::size_t k = 0; k < 4; ++k) {
      T g = top;
      if (cross2[4 + k] > T(0)) {
        T const lateral_cap = margin * (v2[k] * root[k]) / root[4 + k];
        g = lateral_cap < top ? lateral_cap : top;
      }
      taken[k] = EnvelopeSample<T>{g, root[k], along[k]};
    }
    return taken;
  };
  constexpr int start = 16;
  constexpr T smallest = T(1) / T(512);
  // Depth-first over each start piece, earlier length first; the samples of a
  // pending piece are kept beside its ends.
  struct Pending {
    T u0, u1;
    std::array<EnvelopeSample<T>, 5> q;
  };
  // depth <= log2(512 / start) + 1 per start piece. Left unset: each entry
  // is written before it is read, and zeroing it is work in every segment.
  std::array<Pending, 16> stack;
  EnvelopeSample<T> left = samples({T(0), T(0), T(0), T(0)})[0];
  for (int k = 0; k < start; ++k) {
    T const u0 = T(k) / T(start);
    T const u1 = k + 1 == start ? T(1) : T(k + 1) / T(start);
    std::size_t depth = 0;
    Pending& first = stack[depth++];
    first.u0 = u0;
    first.u1 = u1;
    first.q[0] = left;
    Samples const inside = samples({u0 + (u1 - u0) * (T(1) / T(4)), u0 + (u1 - u0) * (T(2) / T(4)),
                                    u0 + (u1 - u0) * (T(3) / T(4)), u1});
    for (std::size_t i = 1; i < 5; ++i) {
      first.q[i] = inside[i - 1];
    }
    left = first.q[4];
    while (depth > 0) {
      Pending const p = stack[--depth];
      std::array<EnvelopeSample<T>, 5> const& q = p.q;
      T const h = p.u1 - p.u0;
      // Distances at the samples: Simpson on each half, the quarters by the
      // trapezoid corrected to the length.
      T const half0 = (q[0].speed + T(4) * q[1].speed + q[2].speed) / T(12);
      T const half1 = (q[2].speed + T(4) * q[3].speed + q[4].speed) / T(12);
      std::array<T, 5> r{};
      T const quarter0 = q[0].speed + T(2) * q[1].speed + q[2].speed;
      T const quarter1 = q[2].speed + T(2) * q[3].speed + q[4].speed;
      r[1] = quarter0 > T(0) ? half0 * (q[0].speed + q[1].speed) / quarter0 : T(0);
      r[2] = half0;
      r[3] = half0 + (quarter1 > T(0) ? half1 * (q[2].speed + q[3].speed) / quarter1 : T(0));
      r[4] = half0 + half1;
      T lowest = smaller(q[0].cap, q[4].cap);
      T rise = T(0);  // how far the chord rises above g (the cap must not)
      T sag = T(0);   // how far it sags below g (time lost)
      for (std::size_t i = 1; i < 4; ++i) {
        T const f = r[4] > T(0) ? r[i] / r[4] : T(i) / T(4);
        T const chord = q[0].cap + (q[4].cap - q[0].cap) * f;
        rise = larger(rise, chord - q[i].cap);
        sag = larger(sag, q[i].cap - chord);
        lowest = smaller(lowest, q[i].cap);
      }
      T const mid = p.u0 + h / T(2);
      bool const splits = h > smallest * T(1.5);
      bool rough = larger(rise, sag) > T(2e-2) * lowest;
      T length = T(0);
      T half = T(0);  // the length of the earlier half
      if (!rough || !splits) {
        // 4-point Gauss-Legendre on each half against Boole's rule on the
        // samples (exact to degree 7 and 5): where they agree to 1e-9,
        // Gauss-Legendre is better still.
        half = c.length(p.u0, mid);
        length = half + c.length(mid, p.u1);
        T const boole = (T(7) * (q[0].speed + q[4].speed) + T(32) * (q[1].speed + q[3].speed) +
                         T(12) * q[2].speed) *
                        (h / T(90));
        rough = std::fabs(length - boole) > T(1e-9) * length;
      }
      // Where the speed vanishes (a cusp, a held key) u(s) has no finite
      // slope: the guess does without, and Newton steps make up for it.
      auto const du = [](EnvelopeSample<T> const& e) {
        T const d = T(1) / e.speed;
        return std::isfinite(d) ? d : T(0);
      };
      auto const ddu = [](EnvelopeSample<T> const& e) {
        T const v2 = e.speed * e.speed;
        T const d = -e.along / (v2 * v2);
        return std::isfinite(d) ? d : T(0);
      };
      EnvelopeMap<T> const map{
          p.u0, p.u1,
          quintic_coefficients(length, p.u0, p.u1, du(q[0]), du(q[4]), ddu(q[0]), ddu(q[4])), j};
      if (!rough && length > T(0)) {
        // The map's guess at the middle parameter, from its distance.
        rough = std::fabs(quintic_guess(map, half / length) - mid) >
                T(1e-6) * h;  // see envelope_parameter
      }
      if (rough && splits) {
        Samples const more = samples(
            {p.u0 + h / T(8), p.u0 + T(3) * h / T(8), mid + h / T(8), mid + T(3) * h / T(8)});
        Pending& later = stack[depth++];
        later.u0 = mid;
        later.u1 = p.u1;
        later.q = {q[2], more[2], q[3], more[3], q[4]};
        Pending& earlier = stack[depth++];
        earlier.u0 = p.u0;
        earlier.u1 = mid;
        earlier.q = {q[0], more[0], q[1], more[1], q[2]};
        continue;
      }
      if (!(length > T(0))) {
        continue;  // a held key or a point: nothing to move along
      }
      out.push_back(
          {at, at + length, larger(q[0].cap - rise, T(0)), larger(q[4].cap - rise, T(0))});
      maps.push_back(map);
      at += length;
    }
  }
  return at;
}

// The Newton step that envelope_parameter takes from u, towards distance d
// from the interval's start; says whether it settled (moved u by at most
// 1e-6 of the interval's span, or could not move it).
template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] bool envelope_step(EnvelopeMap<T> const& m, SegmentCubic<L, T, Q> const& c, T d,
                                 T& u) noexcept {
  T const speed = c.speed(u);
  if (!(speed > T(0))) {
    return true;
  }
  T const next = clamp(u - (c.length(m.u0, u) - d) / speed, m.u0, m.u1);
  bool const settled = std::fabs(next - u) <= T(1e-6) * (m.u1 - m.u0);
  u = next;
  return settled;
}

// Where a first step did not settle: Newton from u towards distance d from
// the interval's start, safeguarded. The length from u0 rises with u, so the
// sign of each step's error narrows a bracket around the answer, and a step
// that would leave the bracket (or a speed of zero) halves it instead. Near
// a point where the curve nearly stops the quintic guess can be far off
// (its derivatives grow without bound there), and two plain steps left the
// answer 1.5e-8 of the curve's length off on timing_test's "near a stop"
// path, 1e-7 with its points beside the stop 1e-6 apart. Until a step moves
// u by at most 1e-12 of the span (Newton's steps shrink quadratically, so
// that is one step past 1e-6), or the bracket closes; at most 64 steps, each
// at least a halving once Newton fails.
template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] T envelope_solve(EnvelopeMap<T> const& m, SegmentCubic<L, T, Q> const& c, T d,
                               T u) noexcept {
  T lo = m.u0;
  T hi = m.u1;
  T const close = T(1e-12) * (m.u1 - m.u0);
  for (int step = 0; step < 64; ++step) {
    T const error = c.length(m.u0, u) - d;
    if (error == T(0)) {
      break;
    }
    (error < T(0) ? lo : hi) = u;
    T next = u - error / c.speed(u);
    if (!(next > lo && next < hi)) {  // outside the bracket, or no speed (NaN)
      next = T(0.5) * (lo + hi);
    }
    bool const done = std::fabs(next - u) <= close || !(hi - lo > close);
    u = next;
    if (done) {
      break;
    }
  }
  return u;
}

// u at distance d from the start of an interval of length h with map m:
// the quintic guess, then a Newton step on the exact length from u0. The
// envelope made the guess good to 1e-6 of the interval at its middle, so one
// step is exact to rounding; where the step moved u further than that,
// envelope_solve goes on from it.
template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] T envelope_parameter(EnvelopeMap<T> const& m, SegmentCubic<L, T, Q> const& c, T d,
                                   T h) noexcept {
  if (!(h > T(0))) {
    return m.u1;  // an interval rounded to no length: its end
  }
  T u = quintic_guess(m, clamp(d / h, T(0), T(1)));
  if (!envelope_step(m, c, d, u)) {
    u = envelope_solve(m, c, d, u);
  }
  return u;
}

// How many distances envelope_parameters takes at once: a block's lanes are
// staged through memory, and 32 (against 8 and 16) hides the wait of the
// vector loads on the staging stores (bench/README.md, "Time laws").
inline constexpr std::size_t parameter_block = 32;

// A block of up to parameter_block distances for envelope_parameters, lane
// by lane: each distance from its interval's start and the interval's
// length, its map and its segment's derivative coefficients, written by the
// caller as it finds them (set), so that they are staged once. Left unset:
// envelope_parameters writes the lanes past the block's count, and zeroing
// them is work in every block.
template <glm::length_t L, scalar T, glm::qualifier Q>
struct EnvelopeLanes {
  static constexpr std::size_t size = parameter_block;
  static constexpr auto dims = static_cast<std::size_t>(L);
  std::array<EnvelopeMap<T> const*, size> map;
  std::array<SegmentCubic<L, T, Q> const*, size> cubic;
  std::array<T, size> d, h, u0, u1, q1, q2, q3, q4, q5;
  std::array<std::array<T, size>, dims> b1, b2, b3;

  // Lane k: distance into from the start of an interval of length span with
  // map m, on segment c; the lane's map and coefficients are copied in by
  // fill.
  void set(std::size_t k, EnvelopeMap<T> const& m, SegmentCubic<L, T, Q> const& c, T into,
           T span) noexcept {
    map[k] = &m;
    cubic[k] = &c;
    d[k] = into;
    h[k] = span;
  }

  // Copies the maps and coefficients of lanes [0, n) in, and makes the
  // lanes past n copies of the first. Staged value by value, a lane is
  // sixteen stores (the cost of staging grew with its stores, one by one:
  // bench/README.md, "Time laws"); where four lanes' records can be read as
  // rows of four values, they are transposed in registers and stored four
  // lanes at a time (in AVX-512 builds too: eight lanes at a time were 1-2%
  // faster there, not worth a second path).
  void fill(std::size_t n) noexcept {
    for (std::size_t k = n; k < size; ++k) {
      set(k, *map[0], *cubic[0], d[0], h[0]);
    }
    std::size_t k = 0;
#if CRSPLINE_DETAIL_AVX
    if constexpr (in_rows) {
      for (; k < size; k += 4) {
        fill_four(k);
      }
    }
#endif
    for (; k < size; ++k) {
      fill_one(k);
    }
  }

 private:
  // Whether eight doubles from a map's start, and from a cubic's a[1], are
  // its values in order (a vec3 of doubles without padding).
  static constexpr bool in_rows = std::is_same_v<T, double> && L == 3 &&
                                  sizeof(glm::vec<L, T, Q>) == 3 * sizeof(T) &&
                                  sizeof(EnvelopeMap<T>) == 8 * sizeof(T);

  void fill_one(std::size_t k) noexcept {
    EnvelopeMap<T> const& m = *map[k];
    SegmentCubic<L, T, Q> const& c = *cubic[k];
    u0[k] = m.u0;
    u1[k] = m.u1;
    q1[k] = m.q[0];
    q2[k] = m.q[1];
    q3[k] = m.q[2];
    q4[k] = m.q[3];
    q5[k] = m.q[4];
    for (std::size_t a = 0; a < dims; ++a) {
      auto const at = static_cast<glm::length_t>(a);
      b1[a][k] = c.a[1][at];
      b2[a][k] = T(2) * c.a[2][at];
      b3[a][k] = T(3) * c.a[3][at];
    }
  }

#if CRSPLINE_DETAIL_AVX
  // Rows r[0..3] of four doubles into columns, in place.
  static void transpose(__m256d (&r)[4]) noexcept {
    __m256d const t0 = _mm256_unpacklo_pd(r[0], r[1]);
    __m256d const t1 = _mm256_unpackhi_pd(r[0], r[1]);
    __m256d const t2 = _mm256_unpacklo_pd(r[2], r[3]);
    __m256d const t3 = _mm256_unpackhi_pd(r[2], r[3]);
    r[0] = _mm256_permute2f128_pd(t0, t2, 0x20);
    r[1] = _mm256_permute2f128_pd(t1, t3, 0x20);
    r[2] = _mm256_permute2f128_pd(t0, t2, 0x31);
    r[3] = _mm256_permute2f128_pd(t1, t3, 0x31);
  }

  // Lanes [k, k + 4): each map's values in two rows of four (u0, u1, q[0],
  // q[1]; q[2], q[3], q[4], the segment), and each cubic's a[1], a[2] and
  // a[3].xy in two, transposed; a[3].z one by one.
  void fill_four(std::size_t k) noexcept {
    std::array<T*, 8> const maps{&u0[k], &u1[k], &q1[k], &q2[k], &q3[k], &q4[k], &q5[k], nullptr};
    std::array<T*, 8> const cubics{&b1[0][k], &b1[1][k], &b1[2][k], &b2[0][k],
                                   &b2[1][k], &b2[2][k], &b3[0][k], &b3[1][k]};
    // Where each record's two rows start: the map's at u0 and q[2], the
    // cubic's at a[1].x and a[2].y; in_rows says that the values lie in a
    // row. The segment's lane is read and not stored.
    auto const map_row = [](EnvelopeMap<T> const& m, std::size_t half) {
      return half == 0 ? &m.u0 : &m.q[2];
    };
    auto const cubic_row = [](SegmentCubic<L, T, Q> const& c, std::size_t half) {
      return half == 0 ? &c.a[1][0] : &c.a[2][1];
    };
    for (std::size_t half = 0; half < 2; ++half) {
      __m256d r[4];
      for (std::size_t i = 0; i < 4; ++i) {
        r[i] = _mm256_load_pd(map_row(*map[k + i], half));
      }
      transpose(r);
      for (std::size_t i = 0; i < 4; ++i) {
        if (T* const to = maps[4 * half + i]) {
          _mm256_storeu_pd(to, r[i]);
        }
      }
      for (std::size_t i = 0; i < 4; ++i) {
        r[i] = _mm256_loadu_pd(cubic_row(*cubic[k + i], half));
      }
      transpose(r);
      for (std::size_t i = 0; i < 4; ++i) {
        std::size_t const at = 4 * half + i;  // a[1].x, ..., a[3].y
        __m256d const scale = _mm256_set1_pd(at < 3 ? 1.0 : (at < 6 ? 2.0 : 3.0));
        _mm256_storeu_pd(cubics[at], _mm256_mul_pd(scale, r[i]));
      }
    }
    for (std::size_t i = 0; i < 4; ++i) {
      b3[2][k + i] = T(3) * cubic[k + i]->a[3].z;
    }
  }
#endif
};

// The EnvelopeLanes of a GLM vector type.
template <typename V>
struct lanes_of;
template <glm::length_t L, scalar T, glm::qualifier Q>
struct lanes_of<glm::vec<L, T, Q>> {
  using type = EnvelopeLanes<L, T, Q>;
};

// envelope_parameter for the first n (1 to parameter_block) lanes of a
// block, into u[k], the distances side by side: one distance's guess and
// step wait on each other, a block's distances do not, so the block's first
// steps run as loops across it (in vector lanes where the compiler can),
// and only a step that did not settle is taken again one distance at a
// time. Lanes past n become copies of the first.
template <glm::length_t L, scalar T, glm::qualifier Q>
void envelope_parameters(EnvelopeLanes<L, T, Q>& lanes, T* u, std::size_t n) noexcept {
  constexpr std::size_t B = parameter_block;
  using G = GaussLegendre4<T>;
  constexpr T x0 = G::x0;
  constexpr T x1 = G::x1;
  constexpr T w0 = G::w0;
  constexpr T w1 = G::w1;
  lanes.fill(n);
  constexpr std::size_t dims = EnvelopeLanes<L, T, Q>::dims;
  auto const& [map, cubic, d, h, u0, u1, q1, q2, q3, q4, q5, b1, b2, b3] = lanes;
  // The guesses (quintic_guess, lane by lane).
  std::array<T, B> g;
  for (std::size_t k = 0; k < B; ++k) {
    g[k] = quintic_map(clamp(d[k] / h[k], T(0), T(1)), u0[k], u1[k], q1[k], q2[k], q3[k], q4[k],
                       q5[k]);
  }
  // One Newton step (envelope_step): the squared speeds at the four
  // Gauss-Legendre nodes of [u0, g] and at g, their roots, the step. The
  // lanes innermost, so that each loop runs across the block in vector
  // lanes (with the lanes outermost, GCC at -O2 ran them one at a time).
  std::array<std::array<T, B>, 5> at;
  for (std::size_t k = 0; k < B; ++k) {
    T const mid = T(0.5) * (u0[k] + g[k]);
    T const half = T(0.5) * (g[k] - u0[k]);
    at[0][k] = mid - half * x1;
    at[1][k] = mid - half * x0;
    at[2][k] = mid + half * x0;
    at[3][k] = mid + half * x1;
    at[4][k] = g[k];
  }
  std::array<T, 5 * B> root;
  for (std::size_t q = 0; q < 5; ++q) {
    T* const sum = root.data() + q * B;
    for (std::size_t k = 0; k < B; ++k) {
      sum[k] = T(0);
    }
    for (std::size_t a = 0; a < dims; ++a) {
      for (std::size_t k = 0; k < B; ++k) {
        T const v = b1[a][k] + at[q][k] * (b2[a][k] + at[q][k] * b3[a][k]);
        sum[k] += v * v;
      }
    }
  }
  sqrt_each(root.data(), root.size());
  // The step, across the block without a branch; then, one distance at a
  // time, envelope_solve where it did not settle.
  std::array<T, B> v, moved;
  for (std::size_t k = 0; k < B; ++k) {
    T const speed = root[4 * B + k];
    T const half = T(0.5) * (g[k] - u0[k]);
    T const length =
        half * (w1 * (root[k] + root[3 * B + k]) + w0 * (root[B + k] + root[2 * B + k]));
    T const next = clamp(g[k] - (length - d[k]) / speed, u0[k], u1[k]);
    // An interval rounded to no length: its end; no speed to step by: the guess.
    bool const steps = h[k] > T(0) && speed > T(0);
    v[k] = h[k] > T(0) ? (speed > T(0) ? next : g[k]) : u1[k];
    // Settled where it moved u by at most 1e-6 of the span.
    moved[k] = steps ? std::fabs(next - g[k]) - T(1e-6) * (u1[k] - u0[k]) : T(0);
  }
  for (std::size_t k = 0; k < n; ++k) {
    u[k] = v[k];
    if (!(moved[k] <= T(0))) {
      u[k] = envelope_solve(*map[k], *cubic[k], d[k], u[k]);
    }
  }
}

}  // namespace detail
CRSPLINE_NAMESPACE_END
