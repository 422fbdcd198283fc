/// @file
/// @brief Batch kernels: many samples of one segment in a branch-free, vectorizable loop.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "../concepts.hpp"
#include "power_form.hpp"

#if defined(__AVX2__) && defined(__FMA__)
#  include <immintrin.h>
#  define CRSPLINE_DETAIL_AVX2_KERNEL 1
#else
#  define CRSPLINE_DETAIL_AVX2_KERNEL 0
#endif

namespace crspline::detail {

// Asks for the cache line holding p ahead of its use (a hint: nothing where
// the compiler has no such builtin).
inline void prefetch([[maybe_unused]] void const* p) noexcept {
#if defined(__GNUC__) || defined(__clang__)
  __builtin_prefetch(p);
#endif
}

// One segment prepared for many samples: the derivative factors and the
// chain rule folded into per-component coefficients, so each sample is one
// Horner pass per component. Stores write components one by one: GCC does
// not vectorize whole-struct copies.
template <int Order, glm::length_t L, scalar T, glm::qualifier Q>
class SegmentKernel {
 public:
  SegmentKernel(PowerSegment<L, T, Q> const& a, T k0, T k1) noexcept
      : k0_(k0), inv_h_(T(1) / (k1 - k0)) {
    for (std::size_t p = 0; p <= top; ++p) {
      T const f = T(falling_factorial<Order>(static_cast<int>(p) + Order));
      for (std::size_t d = 0; d < dims; ++d) {
        c_[p][d] = chain_rule<Order>(f * a[p + Order][static_cast<glm::length_t>(d)], k1 - k0);
      }
    }
  }

  void store(T x, glm::vec<L, T, Q>& out) const noexcept {
    T const t = (x - k0_) * inv_h_;
    for (std::size_t d = 0; d < dims; ++d) {
      T v = c_[top][d];
      for (std::size_t p = top; p-- > 0;) {
        v = v * t + c_[p][d];
      }
      out[static_cast<glm::length_t>(d)] = v;
    }
  }

 private:
  static constexpr auto top = static_cast<std::size_t>(3 - Order);
  static constexpr auto dims = static_cast<std::size_t>(L);
  std::array<std::array<T, dims>, 4> c_{};
  T k0_;
  T inv_h_;
};

// Samples a chunk holds: a 256-bit vector's worth of one component.
template <scalar T>
inline constexpr std::size_t chunk_samples = 32 / sizeof(T);

// The end of a run begin..stop-1 rounded up to whole chunks, where that stays
// within `limit`: the samples past stop belong to later runs, which
// overwrite them, and a run of a few samples then takes one or two vector
// iterations instead of a scalar remainder (a quarter less time for
// segments of 15 samples in a timing loop).
template <scalar T>
[[nodiscard]] constexpr std::size_t whole_chunks(std::size_t begin, std::size_t stop,
                                                 std::size_t limit) noexcept {
  constexpr std::size_t w = chunk_samples<T>;
  std::size_t const whole = begin + (stop - begin + w - 1) / w * w;
  return whole <= limit ? whole : stop;
}

#if CRSPLINE_DETAIL_AVX2_KERNEL
// SegmentKernel for vec3 float with AVX2 and FMA, eight samples a step: three
// vectors hold their 24 components in memory order (x y z x y z x y, then
// z x y ..., then y z x ...), so that each step is three whole stores and
// no sample is shuffled, and the coefficient vectors repeat the segment's
// coefficients in the same three phases, made once a segment with one
// permute each. (The compiler's own vectorization of SegmentKernel's loop
// builds those vectors from single floats, some fifty instructions a
// segment, and leaves a scalar remainder.) The same arithmetic as
// SegmentKernel, with the fused multiply-add GCC and Clang contract
// SegmentKernel's lo + i * step into.
template <int Order>
class Vec3FloatKernel {
 public:
  // The segment's coefficients read from the curve itself (a0 its point,
  // a1..a3 `upper`), each into a register with two loads that stay inside
  // it, and scaled as SegmentKernel scales them. (Read from a copy just
  // made, as SegmentKernel's PowerSegment, the wide loads waited for the
  // copy's narrow stores: a failed store forwarding a coefficient.)
  template <glm::qualifier Q>
  Vec3FloatKernel(glm::vec<3, float, Q> const& a0,
                  std::array<glm::vec<3, float, Q>, 3> const& upper, float k0, float k1) noexcept
      : k0_(_mm256_set1_ps(k0)), inv_h_(_mm256_set1_ps(1.0F / (k1 - k0))) {
    __m128 const inverse = _mm_set1_ps(1.0F / (k1 - k0));
    for (std::size_t p = 0; p <= top; ++p) {
      std::size_t const q = p + Order;  // the power whose coefficient this is
      float const* const from = q == 0 ? &a0[0] : &upper[q - 1][0];
      auto const f = static_cast<float>(falling_factorial<Order>(static_cast<int>(q)));
      __m128 v = _mm_setr_ps(from[0], from[1], from[2], 0.0F);
      v = _mm_mul_ps(_mm_set1_ps(f), v);
      for (int k = 0; k < Order; ++k) {
        v = _mm_mul_ps(inverse, v);
      }
      for (std::size_t r = 0; r < 3; ++r) {
        c_[p][r] = _mm256_permutevar8x32_ps(_mm256_castps128_ps256(v), phase(r));
      }
    }
  }

  // Samples begin..end-1 at lo + i step into out, the components of vec3s.
  void run(float lo, float step, std::int32_t begin, std::int32_t end, float* out) const noexcept {
    __m256 const lo_v = _mm256_set1_ps(lo);
    __m256 const step_v = _mm256_set1_ps(step);
    auto const x_at = [&](std::int32_t i, std::size_t r) {
      __m256i const index = _mm256_add_epi32(_mm256_set1_epi32(i), offset(r));
      return _mm256_fmadd_ps(_mm256_cvtepi32_ps(index), step_v, lo_v);
    };
    std::int32_t i = begin;
    for (; i + 8 <= end; i += 8) {
      for (std::size_t r = 0; r < 3; ++r) {
        _mm256_storeu_ps(out + 3 * static_cast<std::ptrdiff_t>(i) + 8 * r, value(x_at(i, r), r));
      }
    }
    if (i < end) {
      tail(end - i, out + 3 * static_cast<std::ptrdiff_t>(i),
           [&](std::size_t r) { return x_at(i, r); });
    }
  }

  // The values at xs[0 .. count-1] into out.
  void run(float const* xs, std::size_t count, float* out) const noexcept {
    std::size_t i = 0;
    for (; i + 8 <= count; i += 8) {
      __m256 const x = _mm256_loadu_ps(xs + i);
      for (std::size_t r = 0; r < 3; ++r) {
        _mm256_storeu_ps(out + 3 * i + 8 * r, value(_mm256_permutevar8x32_ps(x, offset(r)), r));
      }
    }
    if (i < count) {
      auto const m = static_cast<std::int32_t>(count - i);
      // Only the parameters there are: the others read as 0.
      __m256 const x = _mm256_maskload_ps(xs + i, below(m, 0, 1));
      tail(m, out + 3 * i, [&](std::size_t r) { return _mm256_permutevar8x32_ps(x, offset(r)); });
    }
  }

 private:
  static constexpr auto top = static_cast<std::size_t>(3 - Order);

  // Components 8r .. 8r+7 of eight vec3s: which component each is, and
  // which of the eight samples.
  static __m256i phase(std::size_t r) noexcept {
    return r == 0 ? _mm256_setr_epi32(0, 1, 2, 0, 1, 2, 0, 1)
                  : (r == 1 ? _mm256_setr_epi32(2, 0, 1, 2, 0, 1, 2, 0)
                            : _mm256_setr_epi32(1, 2, 0, 1, 2, 0, 1, 2));
  }
  static __m256i offset(std::size_t r) noexcept {
    return r == 0 ? _mm256_setr_epi32(0, 0, 0, 1, 1, 1, 2, 2)
                  : (r == 1 ? _mm256_setr_epi32(2, 3, 3, 3, 4, 4, 4, 5)
                            : _mm256_setr_epi32(5, 5, 6, 6, 6, 7, 7, 7));
  }

  // Lanes l with first + l * stride < limit.
  static __m256i below(std::int32_t limit, std::int32_t first, std::int32_t stride) noexcept {
    __m256i const lanes = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
    __m256i const at = _mm256_add_epi32(_mm256_set1_epi32(first),
                                        _mm256_mullo_epi32(lanes, _mm256_set1_epi32(stride)));
    return _mm256_cmpgt_epi32(_mm256_set1_epi32(limit), at);
  }

  [[nodiscard]] __m256 value(__m256 x, std::size_t r) const noexcept {
    __m256 const t = _mm256_mul_ps(_mm256_sub_ps(x, k0_), inv_h_);
    __m256 v = c_[top][r];
    for (std::size_t p = top; p-- > 0;) {
      v = _mm256_fmadd_ps(v, t, c_[p][r]);
    }
    return v;
  }

  // The last m < 8 samples, with masked stores: nothing past them is written.
  template <typename X>
  void tail(std::int32_t m, float* out, X&& x_of) const noexcept {
    for (std::size_t r = 0; r < 3; ++r) {
      __m256i const mask = below(3 * m, 8 * static_cast<std::int32_t>(r), 1);
      _mm256_maskstore_ps(out + 8 * r, mask, value(x_of(r), r));
    }
  }

  __m256 c_[4][3]{};
  __m256 k0_;
  __m256 inv_h_;
};
#endif

// True where Vec3FloatKernel serves: vec3 float (the floating-point type of
// four bytes) laid out as three floats, and a build with AVX2 and FMA.
template <glm::length_t L, scalar T, glm::qualifier Q>
inline constexpr bool vec3_float_kernel = CRSPLINE_DETAIL_AVX2_KERNEL != 0 && L == 3 &&
                                          sizeof(T) == sizeof(float) &&
                                          sizeof(glm::vec<L, T, Q>) == 3 * sizeof(float);

// Samples begin..stop-1 at parameters lo + i * step, all inside the segment
// on [k0, k1), and those up to whole_chunks' end (below `limit`), which
// later segments overwrite. No branches and no lookups: the compiler
// vectorizes it.
template <int Order, glm::length_t L, scalar T, glm::qualifier Q>
void evaluate_segment(glm::vec<L, T, Q> const& a0, std::array<glm::vec<L, T, Q>, 3> const& upper,
                      T k0, T k1, T lo, T step, std::size_t begin, std::size_t stop,
                      std::size_t limit, glm::vec<L, T, Q>* out) noexcept {
#if CRSPLINE_DETAIL_AVX2_KERNEL
  if constexpr (vec3_float_kernel<L, T, Q>) {
    if (stop <= static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max())) {
      Vec3FloatKernel<Order>(a0, upper, k0, k1)
          .run(lo, step, static_cast<std::int32_t>(begin),
               static_cast<std::int32_t>(whole_chunks<T>(begin, stop, limit)), &out[0][0]);
      return;
    }
  }
#endif
  SegmentKernel<Order, L, T, Q> const kernel({a0, upper[0], upper[1], upper[2]}, k0, k1);
  std::size_t const end = whole_chunks<T>(begin, stop, limit);
  // The index converts to T exactly either way; a 32-bit one converts in
  // vector registers without AVX-512, a 64-bit one does not.
  if (end <= static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max())) {
    auto const until = static_cast<std::int32_t>(end);
    for (auto i = static_cast<std::int32_t>(begin); i < until; ++i) {
      kernel.store(lo + T(i) * step, out[i]);
    }
    return;
  }
  for (std::size_t i = begin; i < end; ++i) {
    kernel.store(lo + T(i) * step, out[i]);
  }
}

// True when every xs[i], i < count, lies in [lo, hi). A counting reduction
// with no branch and no early exit, so it vectorizes; NaN fails it.
template <scalar T>
[[nodiscard]] bool all_in(T const* xs, std::size_t count, T lo, T hi) noexcept {
  std::size_t inside = 0;
  for (std::size_t i = 0; i < count; ++i) {
    inside += static_cast<std::size_t>((xs[i] >= lo) & (xs[i] < hi));
  }
  return inside == count;
}

// The end of the run of parameters from xs[i] on that lie in [lo, hi), for
// xs[i] itself in it. Sorted input finds it by galloping and binary search,
// then checks the run in one vectorized pass; input that fails the check
// (unsorted, or NaN inside) is walked element by element instead.
template <scalar T>
[[nodiscard]] std::size_t run_length(T const* xs, std::size_t i, std::size_t n, T lo,
                                     T hi) noexcept {
  std::size_t inside = i;  // xs[inside] < hi
  std::size_t step = 1;
  std::size_t probe = i + 1;
  while (probe < n && xs[probe] < hi) {
    inside = probe;
    step *= 2;
    probe = inside + step;
  }
  probe = std::min(probe, n);
  T const* const end = std::lower_bound(xs + inside + 1, xs + probe, hi);
  auto const e = static_cast<std::size_t>(end - xs);
  if (all_in(xs + i, e - i, lo, hi)) [[likely]] {
    return e;
  }
  std::size_t walk = i;
  while (walk < n && xs[walk] >= lo && xs[walk] < hi) {
    ++walk;
  }
  return walk;
}

// The same for caller-given parameters xs[0 .. count-1], all inside
// [k0, k1): the run of a sorted batch that falls in one segment. (Rounded
// up to whole chunks like evaluate_segment's, it measured no faster, and it
// would compute on the caller's parameters past the run, whatever they are.)
template <int Order, glm::length_t L, scalar T, glm::qualifier Q>
void evaluate_run(glm::vec<L, T, Q> const& a0, std::array<glm::vec<L, T, Q>, 3> const& upper, T k0,
                  T k1, T const* xs, std::size_t count, glm::vec<L, T, Q>* out) noexcept {
#if CRSPLINE_DETAIL_AVX2_KERNEL
  if constexpr (vec3_float_kernel<L, T, Q>) {
    Vec3FloatKernel<Order>(a0, upper, k0, k1).run(xs, count, &out[0][0]);
    return;
  }
#endif
  SegmentKernel<Order, L, T, Q> const kernel({a0, upper[0], upper[1], upper[2]}, k0, k1);
  for (std::size_t i = 0; i < count; ++i) {
    kernel.store(xs[i], out[i]);
  }
}

}  // namespace crspline::detail
