/// @file
/// @brief Batch evaluation over `HermiteView`: evenly spaced samples, and values at a
/// caller's parameters, sorted or scattered. One strategy per case, stated here:
///
/// - `sample`: segment by segment, each segment's run of samples through one vectorized
///   kernel, with no lookup per sample. Where segments hold fewer than four samples on
///   average, sample by sample instead: on a compact curve of the uniform rule eight at a time
///   from their segments' four points (`evaluate_neighbours`), otherwise from a cursor.
/// - `evaluate`, block by block of 64 parameters: a block in order inside the domain streams
///   (each run inside one segment through the kernel, the cursor carried on); any other block
///   is scattered. Scattered positions on a curve in the caches (fewer than
///   `pipeline_from_points` points) go through one loop with the view's fields in registers
///   (other orders: one by one, as single calls). On a larger curve a software pipeline keeps
///   many lookups in flight: the bucket of the parameter `bucket_ahead` places on is
///   prefetched, the data of the segment the one `segment_ahead` places on can fall in is
///   prefetched, and the value of the current one is computed from data already asked for. A
///   compact curve evaluated from its points alone (HermiteView::neighbour_kappa) needs no
///   bucket: its positions are taken eight at a time, the points of the parameter
///   `bucket_ahead` places on prefetched from `neighbour_prefetch_from_bytes` of points on.
///   Positions on a compact vec3 float curve that reads its tangents go eight at a time in
///   AVX2 builds, the lookups in vector lanes, each block's made while the block before it
///   is computed (evaluate_hermite), through the same pipeline from
///   `hermite_prefetch_from_bytes` of points on, asking for nothing below.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <type_traits>

#include "../concepts.hpp"
#include "../config.hpp"
#include "algorithm.hpp"
#include "batch_kernels.hpp"
#include "hermite_evaluate.hpp"

CRSPLINE_NAMESPACE_BEGIN
namespace detail {

// The prefetch distances of the scattered pipeline, in parameters, and the
// size from which scattered parameters go through it (below, the curve is in
// the caches, and the pipeline's extra work costs more than it hides): chosen
// by measurement (bench/README.md, "The core").
inline constexpr std::size_t bucket_ahead = 32;
inline constexpr std::size_t segment_ahead = 16;
inline constexpr std::size_t pipeline_from_points = 16384;
// The bytes of points from which scattered positions on a compact curve of
// the uniform rule ask for their points ahead: below, the points stay in
// the caches (65,536 vec3 float points, 768 KiB), and asking costs more than
// it hides. Chosen by measurement, as the distances are.
inline constexpr std::size_t neighbour_prefetch_from_bytes = std::size_t(1) << 20;
// The same for scattered positions on a compact curve that reads its
// tangents (evaluate_hermite), whose reads of points, tangents and knots
// keep up without being asked for at 3 MiB of points (262,144 vec3 float
// points) and fall behind from 4.5 MiB (bench/README.md, "The core").
inline constexpr std::size_t hermite_prefetch_from_bytes = std::size_t(4) << 20;
inline constexpr std::size_t sorted_block = 64;

// Calls f with segment j's a1..a3: a reference into the in-cache layout, a
// copy made from the Hermite data in the compact one.
template <glm::length_t L, scalar T, glm::qualifier Q, typename F>
CRSPLINE_DETAIL_INLINE void with_power(HermiteView<L, T, Q> const& v, std::size_t j,
                                       F&& f) noexcept {
  if (!v.power.empty()) {
    f(v.power[j]);
  } else {
    std::array<glm::vec<L, T, Q>, 3> upper;
    write_upper_power(v, j, v.knots[j + 1] - v.knots[j], upper);
    f(upper);
  }
}

// Asks for the lines segment j's value reads: its point and the next, and
// either its power coefficients, or both tangents, or (where the view's rule
// makes the tangents) the points either side too; and its knots. Inlined,
// as prefetch is (memory.hpp), or GCC drops it.
template <glm::length_t L, scalar T, glm::qualifier Q>
CRSPLINE_DETAIL_INLINE void prefetch_segment(HermiteView<L, T, Q> const& v,
                                             std::size_t j) noexcept {
  // The first and the last byte of each: a record may straddle two lines.
  if (v.from_points()) {
    std::size_t const first = j > 0 ? j - 1 : 0;
    std::size_t const end = smaller(j + 3, v.points.size());
    prefetch(&v.points[first]);
    prefetch(reinterpret_cast<char const*>(v.points.data() + end) - 1);
    return;
  }
  prefetch(&v.points[j]);
  prefetch(reinterpret_cast<char const*>(&v.points[j] + 2) - 1);
  if (!v.power.empty()) {
    prefetch(&v.power[j]);
    prefetch(reinterpret_cast<char const*>(&v.power[j] + 1) - 1);
  } else {
    prefetch(&v.tangents[j]);
    prefetch(reinterpret_cast<char const*>(&v.tangents[j] + 2) - 1);
  }
  if (!v.index.unit()) {
    prefetch(&v.knots[j]);
  }
}

// The values at x_at(0 .. count-1), which do not decrease, lie in
// [t_min, t_max) and start in segment j (left on the last one's segment),
// each on its own: a cursor steps along the knots, and jumps through the
// lookup past segments without a parameter. find_near's forward half only:
// the parameters do not decrease, so its test of the cursor's own knot would
// only add work to every sample of this hot loop.
template <int Order, glm::length_t L, scalar T, glm::qualifier Q, typename At>
void each_in_order(HermiteView<L, T, Q> const& v, At&& x_at, std::size_t count,
                   glm::vec<L, T, Q>* out, std::size_t& j) noexcept {
  std::size_t const last = v.segment_count() - 1;
  std::span<T const> const k = v.knots;
  for (std::size_t i = 0; i < count; ++i) {
    T const x = x_at(i);
    if (!(x < k[j + 1])) {
      j = j + 1 < last && x < k[j + 2] ? j + 1 : v.index.find(k, x);
    }
    out[i] = evaluate_in<Order>(v, j, x);
  }
}

// Samples begin..stop-1 at x0 + i step, all in segment j, through the
// vectorized kernel (evaluate_segment: rounded up to whole vectors below
// end). A cubic segment of the compact layout goes into the vec3 kernel from
// its Hermite data directly (an interior one of the uniform rule from its
// four points).
template <int Order, bool Neighbours, glm::length_t L, scalar T, glm::qualifier Q>
CRSPLINE_DETAIL_INLINE void sample_segment(HermiteView<L, T, Q> const& v, std::size_t j, T x0,
                                           T step, std::size_t begin, std::size_t stop,
                                           std::size_t end, glm::vec<L, T, Q>* out) noexcept {
  std::span<T const> const k = v.knots;
#if CRSPLINE_DETAIL_AVX2_FMA
  if constexpr (vec3_kernel<L, T, Q>) {
    if (v.power.empty() && v.mode(j) == Interpolation::cubic && end <= vec3_kernel_samples) {
      auto const run = [&](Vec3Kernel<Order, T> const& kernel) {
        kernel.run(x0, step, static_cast<std::int32_t>(begin),
                   static_cast<std::int32_t>(whole_chunks<T>(begin, stop, end)), &out[0][0]);
      };
      std::span<glm::vec<L, T, Q> const> const p = v.points;
      if (Neighbours && j > 0 && j + 2 < p.size()) {
        run(Vec3Kernel<Order, T>::neighbours(p[j - 1], p[j], p[j + 1], p[j + 2], v.neighbour_kappa,
                                             k[j], k[j + 1]));
      } else {
        std::size_t const next = v.next(j);
        std::array<glm::vec<L, T, Q>, 2> const m = segment_tangents(v, j, next);
        run(Vec3Kernel<Order, T>::hermite(p[j], m[0], p[next], m[1], k[j], k[j + 1]));
      }
      return;
    }
  }
#endif
  with_power(v, j, [&](std::array<glm::vec<L, T, Q>, 3> const& upper) {
    evaluate_segment<Order>(v.points[j], upper, k[j], k[j + 1], x0, step, begin, stop, end, out);
  });
}

// sample_inside's segment by segment loop, for curves whose tangents the
// uniform rule makes from the points (Neighbours) or the others.
template <int Order, bool Neighbours, glm::length_t L, scalar T, glm::qualifier Q>
void segments(HermiteView<L, T, Q> const& v, T x0, T step, std::size_t begin, std::size_t end,
              std::size_t j, glm::vec<L, T, Q>* out) noexcept {
  std::span<T const> const k = v.knots;
  auto const at = [&](std::size_t i) { return x0 + T(i) * step; };
  std::size_t const last = v.segment_count() - 1;
  for (; j <= last && begin < end; ++j) {
    std::size_t stop = end;
    if (j < last) {
      // First sample at or past knot j + 1, from an estimate corrected
      // with the same arithmetic `at` uses.
      T const knot = k[j + 1];
      T const guess = std::ceil((knot - x0) / step);
      stop = guess >= T(end) ? end : (guess > T(0) ? static_cast<std::size_t>(guess) : 0);
      stop = detail::larger(stop, begin);
      while (stop > begin && at(stop - 1) >= knot) {
        --stop;
      }
      while (stop < end && at(stop) < knot) {
        ++stop;
      }
    }
    if (stop > begin) {
      sample_segment<Order, Neighbours>(v, j, x0, step, begin, stop, end, out);
    }
    begin = stop;
  }
}

// Positions at parameters x_at(begin..end-1), in any order, on a compact
// curve whose tangents are the uniform rule's (neighbour_kappa): the knots
// are 0, 1, 2, ..., so a parameter's segment is its integer part (no bucket
// to wait for), and its four points are asked for Ahead parameters early
// (x_at is defined up to n; none asked for at Ahead 0, for parameters in
// order, which the hardware's own prefetch follows). Eight parameters at a
// time: their segments, and the basis weights (neighbour_position's, with
// the tangents folded in) side by side in vector lanes, then each value from
// its four points. A parameter outside [1, n - 2) (n points: an end segment,
// the seam of a loop, outside the domain, NaN) takes the single call's path
// instead; both are evaluate_in's values (to rounding where weighted_vec3
// fuses the weighting differently).
// Out of line: inlined into evaluate_scattered, its loop slowed the
// centripetal pipeline beside it by 15% (bench/README.md, "The core").
template <std::size_t Ahead, glm::length_t L, scalar T, glm::qualifier Q, typename At>
[[gnu::noinline]] void evaluate_neighbours(HermiteView<L, T, Q> const& v, At const& x_at,
                                           std::size_t begin, std::size_t end, std::size_t n,
                                           glm::vec<L, T, Q>* out) noexcept {
  constexpr std::size_t B = 8;
  glm::vec<L, T, Q> const* const p = v.points.data();
  std::size_t const count = v.points.size();
  T const top = T(count) - T(2);  // the first parameter past the interior segments
  [[maybe_unused]] T const last = T(count - 1);
  T const kappa = v.neighbour_kappa;
  for (std::size_t i = begin; i < end; i += B) {
    std::size_t const m = detail::smaller(B, end - i);
    if constexpr (Ahead > 0) {
      bool asked = false;
#if CRSPLINE_DETAIL_AVX2_FMA
      if constexpr (vec3_kernel<L, T, Q> && std::is_same_v<T, float>) {
        // Eight parameters ahead at once, as the loop below takes them one
        // by one (max returns its second operand for NaN, so NaN falls to 1;
        // the points' indexes fit 32 bits, as floats and as ints).
        if (m == B && i + B + Ahead <= n && count <= (std::size_t(1) << 30)) {
          std::array<float, B> x;
          for (std::size_t k = 0; k < B; ++k) {
            x[k] = x_at(i + k + Ahead);
          }
          __m256 const held = _mm256_min_ps(
              _mm256_max_ps(_mm256_loadu_ps(x.data()), _mm256_set1_ps(1.0F)), _mm256_set1_ps(last));
          alignas(32) std::array<std::int32_t, B> at;
          _mm256_store_si256(reinterpret_cast<__m256i*>(at.data()), _mm256_cvttps_epi32(held));
          for (std::size_t k = 0; k < B; ++k) {
            glm::vec<L, T, Q> const* const q = p + static_cast<std::size_t>(at[k]) - 1;
            prefetch(q);
            prefetch(reinterpret_cast<char const*>(detail::smaller(q + 4, p + count)) - 1);
          }
          asked = true;
        }
      }
#endif
      for (std::size_t k = 0; !asked && k < m && i + k + Ahead < n; ++k) {
        // The points of the segment ahead, first and last byte (NaN falls to 1).
        T const x = x_at(i + k + Ahead);
        T const ahead = x >= T(1) ? detail::smaller(x, last) : T(1);
        glm::vec<L, T, Q> const* const q = p + static_cast<std::size_t>(ahead) - 1;
        prefetch(q);
        prefetch(reinterpret_cast<char const*>(detail::smaller(q + 4, p + count)) - 1);
      }
    }
#if CRSPLINE_DETAIL_AVX2_FMA
    if constexpr (vec3_kernel<L, T, Q> && std::is_same_v<T, float>) {
      // A whole block of interior parameters with a value after it (over
      // whose first bytes the last 16-byte store lands): all in vectors.
      if (m == B && i + B < end) {
        std::array<float, B> x;
        for (std::size_t k = 0; k < B; ++k) {
          x[k] = x_at(i + k);
        }
        __m256 const xv = _mm256_loadu_ps(x.data());
        __m256 const interior = _mm256_and_ps(_mm256_cmp_ps(xv, _mm256_set1_ps(1.0F), _CMP_GE_OQ),
                                              _mm256_cmp_ps(xv, _mm256_set1_ps(top), _CMP_LT_OQ));
        if (_mm256_movemask_ps(interior) == 0xFF) [[likely]] {
          __m256 const whole = _mm256_floor_ps(xv);
          std::array<float const*, B> q;
          for (std::size_t k = 0; k < B; ++k) {
            q[k] = &p[static_cast<std::size_t>(x[k]) - 1][0];  // x >= 1: its floor
          }
          neighbours_vec3x8(_mm256_sub_ps(xv, whole), kappa, q.data(), &out[i][0]);
          continue;
        }
      }
    }
#endif
    std::array<std::size_t, B> j{};
    std::array<std::array<T, 4>, B> w{};
    std::uint32_t inside = 0;  // one bit a parameter
    for (std::size_t k = 0; k < B; ++k) {
      T const x = k < m ? x_at(i + k) : T(1);
      bool const interior = x >= T(1) && x < top;
      inside |= static_cast<std::uint32_t>(interior) << k;
      T const whole = interior ? std::floor(x) : T(1);
      j[k] = static_cast<std::size_t>(whole);
      w[k] = neighbour_weights(interior ? x - whole : T(0), kappa);
    }
    for (std::size_t k = 0; k < m; ++k) {
      if ((inside >> k & 1U) != 0) [[likely]] {
        glm::vec<L, T, Q> const* const q = p + j[k] - 1;
#if CRSPLINE_DETAIL_AVX2_FMA
        if constexpr (vec3_kernel<L, T, Q> && std::is_same_v<T, float>) {
          if (i + k + 1 < end) {  // a value follows, over the 16th byte
            weighted_vec3(w[k], &q[0][0], &out[i + k][0]);
            continue;
          }
        }
#endif
        out[i + k] = w[k][0] * q[0] + w[k][1] * q[1] + w[k][2] * q[2] + w[k][3] * q[3];
      } else {
        out[i + k] = derivative<0>(v, x_at(i + k));
      }
    }
  }
}

#if CRSPLINE_DETAIL_AVX2_FMA
// Whether evaluate_hermite serves the view: compact (no power form), every
// segment cubic, tangents read, and 32-bit segment indexes.
template <glm::length_t L, scalar T, glm::qualifier Q>
[[nodiscard]] bool hermite_x8(HermiteView<L, T, Q> const& v) noexcept {
  return v.power.empty() && v.modes.empty() && std::isnan(v.neighbour_kappa) &&
         v.points.size() < (std::size_t(1) << 31);
}

// Positions at parameters begin..end-1, in any order, on a compact vec3
// float curve that reads its tangents (every segment cubic): the pipeline
// of evaluate_scattered, eight parameters at a time with the lookups in
// vector lanes (KnotLookupX8). Block i asks for the buckets of the block
// BucketAhead on, and, from their buckets (asked for a block or more
// before), the data of the first segments the block SegmentAhead on can
// fall in; then finds its own segments, and makes its eight values from
// their Hermite data with the basis weights side by side in lanes
// (hermite_vec3x8), where the scalar path makes each segment's power form
// first. A block with a parameter outside [t_min, t_max) (or NaN), on a
// loop's last segment or in a crowded bucket, and the last block, take
// evaluate_in's path; both are its values to rounding (docs/accuracy.md).
// Out of line, as evaluate_neighbours is.
template <std::size_t BucketAhead, std::size_t SegmentAhead, glm::length_t L, scalar T,
          glm::qualifier Q, typename At, typename AtEight>
[[gnu::noinline]] void evaluate_hermite(HermiteView<L, T, Q> const& v, At const& x_at,
                                        AtEight const& eight_at, std::size_t begin, std::size_t end,
                                        std::size_t n, glm::vec<L, T, Q>* out) noexcept {
  constexpr std::size_t B = 8;
  T const lo = v.knots.front();
  T const hi = v.knots.back();
  auto const grid = v.index.compact();
  KnotLookupX8 const lookup(grid.lo, grid.scale, grid.starts, grid.buckets, v.knots.data(),
                            v.segment_count());
  bool const buckets = !v.index.unit();
  __m256i const count = _mm256_set1_epi32(static_cast<int>(v.points.size()));
  float const* const p = &v.points[0][0];
  float const* const m0 = &v.tangents[0][0];
  float const* const m1 = &v.in_tangents[0][0];
  float const* const k = v.knots.data();
  std::size_t const warm = detail::smaller(begin + BucketAhead, n);
  for (std::size_t i = begin; BucketAhead > 0 && buckets && i < warm; ++i) {
    prefetch(v.index.bucket_address(detail::clamp(x_at(i), lo, hi)));
  }
  KnotLookupX8::Found next{};
  bool found_next = begin + B < end && lookup.find(eight_at(begin), next);
  for (std::size_t i = begin; i < end; i += B) {
    std::size_t const m = detail::smaller(B, end - i);
    // Distances of 0: nothing asked for (in order, the hardware's own
    // prefetch follows).
    if constexpr (BucketAhead > 0) {
      if (buckets && i + BucketAhead + B <= n) {
        alignas(32) std::array<std::int32_t, B> b;
        _mm256_store_si256(reinterpret_cast<__m256i*>(b.data()),
                           lookup.bucket(eight_at(i + BucketAhead)));
        for (std::size_t a = 0; a < B; ++a) {
          prefetch(grid.starts + b[a]);
        }
      } else if (buckets) {
        for (std::size_t a = i + BucketAhead; a < detail::smaller(i + BucketAhead + B, n); ++a) {
          prefetch(v.index.bucket_address(detail::clamp(x_at(a), lo, hi)));
        }
      }
    }
    if constexpr (SegmentAhead > 0) {
      if (i + SegmentAhead + B <= n) {
        std::array<std::int32_t, B> first;
        lookup.first(eight_at(i + SegmentAhead), first);
        // prefetch_segment's lines for this view (knot, first and last byte
        // of two points and of two tangents), written out: its tests of the
        // view, in this loop, cost more than the lines they save.
        for (std::size_t a = 0; a < B; ++a) {
          auto const f = static_cast<std::size_t>(first[a]);
          prefetch(k + f);
          prefetch(p + 3 * f);
          prefetch(p + 3 * f + 5);
          prefetch(m0 + 3 * f);
          prefetch(m0 + 3 * f + 5);
        }
      } else {
        for (std::size_t a = i + SegmentAhead; a < n && a < i + SegmentAhead + B; ++a) {
          prefetch_segment(v, v.index.first_candidate(detail::clamp(x_at(a), lo, hi)));
        }
      }
    }
    // This block's lookup was made by the one before: its gathers overlap
    // that block's values, not this one's.
    KnotLookupX8::Found const found = next;
    bool const have = found_next;
    found_next = i + 2 * B < end && lookup.find(eight_at(i + B), next);
    if (have) [[likely]] {  // a value follows, over the last 16-byte store
      __m256 const x = eight_at(i);
      __m256i const after = _mm256_add_epi32(found.j, _mm256_set1_epi32(1));
      __m256 const inside =
          _mm256_and_ps(_mm256_and_ps(_mm256_cmp_ps(x, _mm256_set1_ps(lo), _CMP_GE_OQ),
                                      _mm256_cmp_ps(x, _mm256_set1_ps(hi), _CMP_LT_OQ)),
                        _mm256_castsi256_ps(_mm256_cmpgt_epi32(count, after)));
      if (_mm256_movemask_ps(inside) == 0xFF) [[likely]] {
        __m256 const h = _mm256_sub_ps(found.k1, found.k0);
        __m256 const t = _mm256_div_ps(_mm256_sub_ps(x, found.k0), h);
        alignas(32) std::array<std::int32_t, B> seg;
        _mm256_store_si256(reinterpret_cast<__m256i*>(seg.data()), found.j);
        hermite_vec3x8(t, h, seg.data(), p, m0, m1, &out[i][0]);
        continue;
      }
    }
    for (std::size_t a = i; a < i + m; ++a) {
      T const x = x_at(a);
      out[a] =
          x >= lo && x <= hi ? evaluate_in<0>(v, v.index.find(v.knots, x), x) : derivative<0>(v, x);
    }
  }
}
#endif

// Samples begin..end-1 at x0 + i step, step > 0, all in [t_min, t_max),
// the first in segment j: each segment's run through the vectorized kernel,
// or, where the segments hold fewer than four samples on average, each
// sample on its own (a segment's set-up then costs more than its samples).
template <int Order, glm::length_t L, scalar T, glm::qualifier Q>
void sample_inside(HermiteView<L, T, Q> const& v, T x0, T step, std::size_t begin, std::size_t end,
                   std::size_t j, glm::vec<L, T, Q>* out) noexcept {
  std::span<T const> const k = v.knots;
  auto const at = [&](std::size_t i) { return x0 + T(i) * step; };
  if (end - begin < 4 * (v.index.find(k, at(end - 1)) - j + 1)) {
    if constexpr (Order == 0) {
      if (v.from_points()) {
        evaluate_neighbours<0>(v, at, begin, end, end, out);
        return;
      }
#if CRSPLINE_DETAIL_AVX2_FMA
      if constexpr (vec3_kernel<L, T, Q> && std::is_same_v<T, float>) {
        if (hermite_x8(v) && end < vec3_kernel_samples) {
          // The parameters as `at` makes them, eight at a time.
          auto const eight_at = [x0, step](std::size_t i) {
            __m256i const index = _mm256_add_epi32(_mm256_set1_epi32(static_cast<std::int32_t>(i)),
                                                   _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7));
            return _mm256_fmadd_ps(_mm256_cvtepi32_ps(index), _mm256_set1_ps(step),
                                   _mm256_set1_ps(x0));
          };
          evaluate_hermite<0, 0>(v, at, eight_at, begin, end, end, out);
          return;
        }
      }
#endif
    }
    each_in_order<Order>(
        v, [&](std::size_t i) { return at(begin + i); }, end - begin, out + begin, j);
    return;
  }
  // The uniform rule's curves and the others each through a loop of their
  // own: the choice of the segment's kernel is made once, not per segment.
  if (!std::isnan(v.neighbour_kappa)) {
    segments<Order, true>(v, x0, step, begin, end, j, out);
  } else {
    segments<Order, false>(v, x0, step, begin, end, j, out);
  }
}

// out.size() values evenly spaced over [t_min, t_max], the last exactly at t_max.
template <int Order, glm::length_t L, scalar T, glm::qualifier Q>
void sample(HermiteView<L, T, Q> const& view, std::span<glm::vec<L, T, Q>> out) noexcept {
  HermiteView<L, T, Q> const v = view;  // as in evaluate: no alias of the stores
  std::size_t const n = out.size();
  if (n == 0) {
    return;
  }
  if (v.knots.empty() || n == 1) {
    out[0] =
        v.knots.empty() ? glm::vec<L, T, Q>(quiet_nan<T>()) : derivative<Order>(v, v.knots.front());
    detail::fill(out.begin() + 1, out.end(), glm::vec<L, T, Q>(quiet_nan<T>()));
    return;
  }
  T const lo = v.knots.front();
  T const hi = v.knots.back();
  sample_inside<Order>(v, lo, (hi - lo) / T(n - 1), 0, n - 1, 0, out.data());
  out[n - 1] = evaluate_in<Order>(v, v.segment_count() - 1, hi);
}

// out.size() values at x0 + i (x1 - x0) / (n - 1), the last exactly at x1:
// the samples inside [t_min, t_max) segment by segment, as `sample` does,
// the others (and every sample of a descending or non-finite range) one by one.
template <int Order, glm::length_t L, scalar T, glm::qualifier Q>
void sample(HermiteView<L, T, Q> const& view, std::span<glm::vec<L, T, Q>> out, T x0,
            T x1) noexcept {
  HermiteView<L, T, Q> const v = view;  // as in evaluate: no alias of the stores
  std::size_t const n = out.size();
  if (n == 0) {
    return;
  }
  if (v.knots.empty() || n == 1) {
    out[0] = derivative<Order>(v, x0);
    detail::fill(out.begin() + 1, out.end(), glm::vec<L, T, Q>(quiet_nan<T>()));
    return;
  }
  T const lo = v.knots.front();
  T const hi = v.knots.back();
  T const step = (x1 - x0) / T(n - 1);
  // The first sample is x0 itself, even where 0 * step is NaN (x1 infinite).
  auto const at = [&](std::size_t i) { return i == 0 ? x0 : x0 + T(i) * step; };
  std::size_t begin = 0;
  std::size_t end = 0;
  if (step > T(0) && std::isfinite(step) && std::isfinite(x0)) {
    // The samples in [lo, hi): at() is monotonic, so two binary searches.
    auto const first_at_least = [&](T bound) {
      std::size_t a = 0;
      std::size_t b = n - 1;
      while (a < b) {
        std::size_t const m = a + (b - a) / 2;
        if (at(m) < bound) {
          a = m + 1;
        } else {
          b = m;
        }
      }
      return a;
    };
    begin = first_at_least(lo);
    end = detail::larger(begin, first_at_least(hi));
  }
  for (std::size_t i = 0; i < begin; ++i) {
    out[i] = derivative<Order>(v, at(i));
  }
  if (end > begin) {
    sample_inside<Order>(v, x0, step, begin, end, v.index.find(v.knots, at(begin)), out.data());
  }
  for (std::size_t i = end; i + 1 < n; ++i) {
    out[i] = derivative<Order>(v, at(i));
  }
  out[n - 1] = derivative<Order>(v, x1);
}

// True when xs[0 .. sorted_block-1] do not decrease (and none is NaN): a
// count of the steps down, of fixed length, so that it vectorizes and its
// loop is predicted.
template <scalar T>
[[nodiscard]] bool in_order(T const* xs) noexcept {
  std::size_t up = 0;
  for (std::size_t b = 0; b + 1 < sorted_block; ++b) {
    up += static_cast<std::size_t>(xs[b] <= xs[b + 1]);
  }
  return up == sorted_block - 1;
}

// sorted_block parameters that run in order inside [knots[j], t_max): the
// runs' ends found all at once, each from a count of the block's parameters
// below a knot (branch-free and vectorized), and each run through the
// vectorized kernel; over more than a segment in four parameters, each
// parameter from the cursor instead. j is left on the block's last segment.
template <int Order, glm::length_t L, scalar T, glm::qualifier Q>
void evaluate_sorted_block(HermiteView<L, T, Q> const& v, T const* xs, glm::vec<L, T, Q>* out,
                           std::size_t& j) noexcept {
  std::span<T const> const k = v.knots;
  std::size_t const j_end = v.index.find(k, xs[sorted_block - 1]);
  if (j_end - j > sorted_block / 4) {
    auto const x_at = [xs](std::size_t b) { return xs[b]; };
    if constexpr (Order == 0) {
      // Positions as scattered ones are made, without asking ahead: in
      // order, the hardware's own prefetch follows.
      if (v.from_points()) {
        evaluate_neighbours<0>(v, x_at, 0, sorted_block, sorted_block, out);
        j = j_end;
        return;
      }
#if CRSPLINE_DETAIL_AVX2_FMA
      if constexpr (vec3_kernel<L, T, Q> && std::is_same_v<T, float>) {
        if (hermite_x8(v)) {
          evaluate_hermite<0, 0>(
              v, x_at, [xs](std::size_t b) { return _mm256_loadu_ps(xs + b); }, 0, sorted_block,
              sorted_block, out);
          j = j_end;
          return;
        }
      }
#endif
    }
    each_in_order<Order>(v, x_at, sorted_block, out, j);
    return;
  }
  std::size_t s = 0;
  for (std::size_t segment = j; segment <= j_end; ++segment) {
    std::size_t e = sorted_block;
    if (segment < j_end) {
      T const knot = k[segment + 1];
      e = 0;
      for (std::size_t b = 0; b < sorted_block; ++b) {
        e += static_cast<std::size_t>(xs[b] < knot);
      }
    }
    if (e > s) {
      // Rounded up to whole vectors inside the block: the block's later
      // runs overwrite the values past e, computed at their parameters.
      with_power(v, segment, [&](std::array<glm::vec<L, T, Q>, 3> const& upper) {
        evaluate_run<Order>(v.points[segment], upper, k[segment], k[segment + 1], xs + s,
                            whole_chunks<T>(s, e, sorted_block) - s, out + s);
      });
      s = e;
    }
  }
  j = j_end;
}

// Positions at parameters begin..end-1, in any order, on a curve in the
// caches with its power form stored: each parameter's segment from the
// lookup (on the knots 0, 1, 2, ... its integer part), its value one Horner
// pass on the stored coefficients, with the view's fields held in registers
// (a loop of single calls reloads them); parameters outside [t_min, t_max)
// take the single call's path. Both are evaluate_in's values.
template <glm::length_t L, scalar T, glm::qualifier Q>
void evaluate_in_cache(HermiteView<L, T, Q> const& v, T const* xs, std::size_t begin,
                       std::size_t end, glm::vec<L, T, Q>* out) noexcept {
  glm::vec<L, T, Q> const* const p = v.points.data();
  auto const* const a = v.power.data();
  std::span<T const> const k = v.knots;
  T const lo = k.front();
  T const hi = k.back();
  bool const unit = v.index.unit();
  for (std::size_t i = begin; i < end; ++i) {
    T const x = xs[i];
    if (x >= lo && x < hi) [[likely]] {
      if (unit) {
        auto const j = static_cast<std::size_t>(x);
        out[i] = evaluate_power<0>(p[j], a[j], x - T(j));
      } else {
        std::size_t const j = v.index.find(k, x);
        out[i] = evaluate_power<0>(p[j], a[j], (x - k[j]) / (k[j + 1] - k[j]));
      }
    } else {
      out[i] = derivative<0>(v, x);
    }
  }
}

// Parameters begin..end-1, in any order, through the prefetching pipeline,
// whose three stages never wait on one another: the bucket of parameter
// i + BucketAhead is asked for; from the bucket of i + SegmentAhead (asked
// for earlier), the data of the first segment it can fall in; and the value
// at i is computed from data asked for earlier, the lookup included. xs has
// n parameters (the pipeline looks ahead up to n). The distances are
// template parameters only so that the benchmarks can measure others.
template <int Order, std::size_t BucketAhead = bucket_ahead,
          std::size_t SegmentAhead = segment_ahead,
          std::size_t NeighbourPrefetchFrom = neighbour_prefetch_from_bytes,
          std::size_t HermitePrefetchFrom = hermite_prefetch_from_bytes, glm::length_t L, scalar T,
          glm::qualifier Q>
void evaluate_scattered(HermiteView<L, T, Q> const& v, T const* xs, std::size_t begin,
                        std::size_t end, std::size_t n, glm::vec<L, T, Q>* out) noexcept {
  static_assert(BucketAhead >= SegmentAhead);
  if constexpr (Order == 0) {
    if (v.from_points()) {
      auto const x_at = [xs](std::size_t i) { return xs[i]; };
      if (v.points.size_bytes() < NeighbourPrefetchFrom) {
        evaluate_neighbours<0>(v, x_at, begin, end, n, out);
      } else {
        evaluate_neighbours<BucketAhead>(v, x_at, begin, end, n, out);
      }
      return;
    }
  }
#if CRSPLINE_DETAIL_AVX2_FMA
  if constexpr (Order == 0 && vec3_kernel<L, T, Q> && std::is_same_v<T, float>) {
    if (hermite_x8(v)) {
      auto const x_at = [xs](std::size_t i) { return xs[i]; };
      auto const eight_at = [xs](std::size_t i) { return _mm256_loadu_ps(xs + i); };
      if (v.points.size_bytes() < HermitePrefetchFrom) {
        evaluate_hermite<0, 0>(v, x_at, eight_at, begin, end, n, out);
      } else {
        evaluate_hermite<BucketAhead, SegmentAhead>(v, x_at, eight_at, begin, end, n, out);
      }
      return;
    }
  }
#endif
  T const lo = v.knots.front();
  T const hi = v.knots.back();
  bool const buckets = !v.index.unit();
  // Written out in the loop, not as lambdas: GCC 12 drops a call whose only
  // effect is a prefetch (batch_kernels.hpp).
  std::size_t const warm = detail::smaller(begin + BucketAhead, n);
  for (std::size_t i = begin; buckets && i < warm; ++i) {
    prefetch(v.index.bucket_address(detail::clamp(xs[i], lo, hi)));
  }
  for (std::size_t i = begin; i < end; ++i) {
    if (buckets && i + BucketAhead < n) {
      prefetch(v.index.bucket_address(detail::clamp(xs[i + BucketAhead], lo, hi)));
    }
    if (i + SegmentAhead < n) {
      T const ahead = detail::clamp(xs[i + SegmentAhead], lo, hi);
      prefetch_segment(v, v.index.first_candidate(ahead));
    }
    // Inside the domain, derivative's value without its own prefetch
    // (asked for above, long before).
    T const x = xs[i];
    out[i] = x >= lo && x <= hi ? evaluate_in<Order>(v, v.index.find(v.knots, x), x)
                                : derivative<Order>(v, x);
  }
}

// The values at xs: block by block of sorted_block parameters, a block in
// order inside the domain streamed from the cursor, the others scattered.
template <int Order, glm::length_t L, scalar T, glm::qualifier Q>
void evaluate(HermiteView<L, T, Q> const& view, std::span<T const> xs,
              std::span<glm::vec<L, T, Q>> out) noexcept {
  // A local copy: the stores to out could alias the view's own scalars (its
  // lookup's origin and scale), which would be reloaded after every value.
  HermiteView<L, T, Q> const v = view;
  if (v.knots.empty()) {
    detail::fill(out.begin(), out.end(), glm::vec<L, T, Q>(quiet_nan<T>()));
    return;
  }
  std::size_t const n = xs.size();
  T const* const x = xs.data();
  T const lo = v.knots.front();
  T const hi = v.knots.back();
  std::size_t j = 0;  // the cursor: the segment of the last sorted block's last parameter
  // Three steps checked first turn most scattered blocks away before the
  // whole count of in_order.
  auto const streams = [&](std::size_t i) {
    return i + sorted_block <= n && x[i] >= lo && x[i + sorted_block - 1] < hi &&
           x[i] <= x[i + 1] && x[i + sorted_block / 2 - 1] <= x[i + sorted_block / 2] &&
           x[i + sorted_block - 2] <= x[i + sorted_block - 1] && in_order(x + i);
  };
  std::size_t i = 0;
  while (i < n) {
    if (streams(i)) {
      static_cast<void>(find_near(v.knots, v.index, x[i], j));
      evaluate_sorted_block<Order>(v, x + i, out.data() + i, j);
      i += sorted_block;
      continue;
    }
    // Scattered up to the next block that streams (or to the end).
    std::size_t e = detail::smaller(i + sorted_block, n);
    while (e < n && !streams(e)) {
      e = detail::smaller(e + sorted_block, n);
    }
    if (v.points.size() >= pipeline_from_points) {
      evaluate_scattered<Order>(v, x, i, e, n, out.data());
    } else if (Order == 0 && !v.power.empty()) {
      evaluate_in_cache(v, x, i, e, out.data());
    } else {
      for (; i < e; ++i) {
        out[i] = derivative<Order>(v, x[i]);
      }
    }
    i = e;
  }
}

}  // namespace detail
CRSPLINE_NAMESPACE_END
