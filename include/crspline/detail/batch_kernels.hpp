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

// Samples begin..stop-1 at parameters lo + i * step, all inside the segment
// on [k0, k1), and those up to whole_chunks' end (below `limit`), which
// later segments overwrite. No branches and no lookups: the compiler
// vectorizes it.
template <int Order, glm::length_t L, scalar T, glm::qualifier Q>
void evaluate_segment(PowerSegment<L, T, Q> const& a, T k0, T k1, T lo, T step, std::size_t begin,
                      std::size_t stop, std::size_t limit, glm::vec<L, T, Q>* out) noexcept {
  SegmentKernel<Order, L, T, Q> const kernel(a, k0, k1);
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
void evaluate_run(PowerSegment<L, T, Q> const& a, T k0, T k1, T const* xs, std::size_t count,
                  glm::vec<L, T, Q>* out) noexcept {
  SegmentKernel<Order, L, T, Q> const kernel(a, k0, k1);
  for (std::size_t i = 0; i < count; ++i) {
    kernel.store(xs[i], out[i]);
  }
}

}  // namespace crspline::detail
