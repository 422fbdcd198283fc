/// @file
/// @brief Batch kernels: many samples of one segment in a branch-free, vectorizable loop.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <type_traits>

#include "../concepts.hpp"
#include "../config.hpp"
#include "algorithm.hpp"
#include "memory.hpp"
#include "power_form.hpp"

#if CRSPLINE_DETAIL_AVX2_FMA
#  include <immintrin.h>
#endif

CRSPLINE_NAMESPACE_BEGIN
namespace detail {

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
// iterations instead of a scalar remainder, whose per-sample cost is the
// vector loop's several times over.
template <scalar T>
[[nodiscard]] constexpr std::size_t whole_chunks(std::size_t begin, std::size_t stop,
                                                 std::size_t limit) noexcept {
  constexpr std::size_t w = chunk_samples<T>;
  std::size_t const whole = begin + (stop - begin + w - 1) / w * w;
  return whole <= limit ? whole : stop;
}

#if CRSPLINE_DETAIL_AVX2_FMA
// The AVX register of T (std::conditional_t would drop the registers'
// alignment attributes, and GCC warns that it does).
template <scalar T>
struct AvxVector;
template <>
struct AvxVector<float> {
  using type = __m256;
};
template <>
struct AvxVector<double> {
  using type = __m256d;
};

// SegmentKernel for vec3 with AVX2 and FMA, a vector's worth of samples a
// step (eight floats or four doubles): three vectors hold their components
// in memory order (for float x y z x y z x y, then z x y ..., then y z x ...),
// so that each step is three whole stores and no sample is shuffled, and
// the coefficient vectors repeat the segment's coefficients in the same
// three phases, made once a segment with one permute each. (The compiler's
// own vectorization of SegmentKernel's loop builds those vectors from single
// values, some fifty instructions a segment, and leaves a scalar remainder.)
// The same arithmetic as SegmentKernel, with the fused multiply-add GCC and
// Clang contract SegmentKernel's lo + i * step into.
template <int Order, scalar T>
class Vec3Kernel {
  static constexpr bool single = sizeof(T) == sizeof(float);
  using V = typename AvxVector<T>::type;

 public:
  static constexpr std::int32_t step_samples = 32 / sizeof(T);

  // The segment's coefficients read from the curve itself (a0 its point,
  // a1..a3 `upper`), scaled as SegmentKernel scales them. (Read from a copy
  // just made, as SegmentKernel's PowerSegment, the wide loads waited for
  // the copy's narrow stores: a failed store forwarding a coefficient.)
  template <glm::qualifier Q>
  Vec3Kernel(glm::vec<3, T, Q> const& a0, std::array<glm::vec<3, T, Q>, 3> const& upper, T k0,
             T k1) noexcept
      : Vec3Kernel(Power{{xyz(&a0[0]), xyz(&upper[0][0]), xyz(&upper[1][0]), xyz(&upper[2][0])}},
                   k0, k1) {}

  // The same from the segment's Hermite data (points p0, p1, tangents m0,
  // m1 on the knot interval [k0, k1]): the power form made in the vectors
  // themselves, by hermite_to_power's rows, where the compact layout would
  // otherwise write it to memory value by value for the constructor above
  // to read back.
  template <glm::qualifier Q>
  [[nodiscard]] static Vec3Kernel hermite(glm::vec<3, T, Q> const& p0, glm::vec<3, T, Q> const& m0,
                                          glm::vec<3, T, Q> const& p1, glm::vec<3, T, Q> const& m1,
                                          T k0, T k1) noexcept {
    return from_hermite(xyz(&p0[0]), xyz(&m0[0]), xyz(&p1[0]), xyz(&m1[0]), k0, k1);
  }
  // The same for an interior segment whose tangents the uniform rule makes
  // from its neighbours, kappa (p1 - before) and kappa (after - p0), as
  // rule_tangent makes them.
  template <glm::qualifier Q>
  [[nodiscard]] static Vec3Kernel neighbours(glm::vec<3, T, Q> const& before,
                                             glm::vec<3, T, Q> const& p0,
                                             glm::vec<3, T, Q> const& p1,
                                             glm::vec<3, T, Q> const& after, T kappa, T k0,
                                             T k1) noexcept {
    V const a = xyz(&p0[0]);
    V const b = xyz(&p1[0]);
    V const k = splat(kappa);
    return from_hermite(a, mul(k, sub(b, xyz(&before[0]))), b, mul(k, sub(xyz(&after[0]), a)), k0,
                        k1);
  }

  // Samples begin..end-1 at lo + i step into out, the components of vec3s.
  // The segment's parameter of sample i is (lo + i step - k0) / h, taken as
  // i (step / h) + (lo - k0) / h. A step's first phase makes it with one
  // fused multiply-add, the lanes' offsets from i folded into the constant
  // term once a segment; the other two phases add their lanes' distance
  // from the first's. The kernel runs at the rate of its multiply-adds
  // (three a vector for the cubic), and additions take other ports.
  void run(T lo, T step, std::int32_t begin, std::int32_t end, T* out) const noexcept {
    T const scaled = step * inv_h_;
    T const start = (lo - k0_) * inv_h_;
    V const scaled_v = splat(scaled);
    V const first = fmadd(index_values(0, 0), scaled_v, splat(start));
    V const apart1 = mul(sub(index_values(0, 1), index_values(0, 0)), scaled_v);
    V const apart2 = mul(sub(index_values(0, 2), index_values(0, 0)), scaled_v);
    auto const phases = [&](std::int32_t i, auto&& use) {
      V const t = fmadd(splat(static_cast<T>(i)), scaled_v, first);
      use(0, t);
      use(1, add(t, apart1));
      use(2, add(t, apart2));
    };
    std::int32_t i = begin;
    for (; i + step_samples <= end; i += step_samples) {
      T* const at = out + 3 * static_cast<std::ptrdiff_t>(i);
      phases(i, [&](std::size_t r, V t) { store(at + step_samples * r, horner(t, r)); });
    }
    if (i < end) {
      T* const at = out + 3 * static_cast<std::ptrdiff_t>(i);
      std::int32_t const m = end - i;
      phases(i,
             [&](std::size_t r, V t) { masked_store(at + step_samples * r, m, r, horner(t, r)); });
    }
  }

  // The values at xs[0 .. count-1] into out.
  void run(T const* xs, std::size_t count, T* out) const noexcept {
    std::size_t i = 0;
    for (; i + step_samples <= count; i += step_samples) {
      V const x = load(xs + i);
      for (std::size_t r = 0; r < 3; ++r) {
        store(out + 3 * i + step_samples * r, value(spread(x, r), r));
      }
    }
    if (i < count) {
      auto const m = static_cast<std::int32_t>(count - i);
      // Only the parameters there are: the others read as 0.
      V const x = masked_load(xs + i, m);
      tail(m, out + 3 * i, [&](std::size_t r) { return spread(x, r); });
    }
  }

 private:
  static constexpr auto top = static_cast<std::size_t>(3 - Order);

  // The power form's four coefficients, each as xyz() holds a vec3.
  struct Power {
    V a[4];
  };
  // The coefficients of the derivative Order, scaled by the chain rule, in
  // the three phases.
  Vec3Kernel(Power const& power, T k0, T k1) noexcept : k0_(k0), inv_h_(T(1) / (k1 - k0)) {
    V const inverse = splat(inv_h_);
    for (std::size_t p = 0; p <= top; ++p) {
      std::size_t const q = p + Order;  // the power whose coefficient this is
      V v = mul(splat(T(falling_factorial<Order>(static_cast<int>(q)))), power.a[q]);
      for (int k = 0; k < Order; ++k) {
        v = mul(inverse, v);
      }
      for (std::size_t r = 0; r < 3; ++r) {
        c_[p][r] = phase(v, r);
      }
    }
  }

  static Vec3Kernel from_hermite(V p0, V m0, V p1, V m1, T k0, T k1) noexcept {
    V const h = splat(k1 - k0);
    V const chord = sub(p1, p0);
    V const hm0 = mul(h, m0);
    V const hm1 = mul(h, m1);
    return Vec3Kernel(Power{{p0, power_row<1>(chord, hm0, hm1), power_row<2>(chord, hm0, hm1),
                             power_row<3>(chord, hm0, hm1)}},
                      k0, k1);
  }

  // Row P of hermite_to_power (power_row) on vectors: the matrix's zero
  // entries left out, from -0, with the multiply-adds the compilers contract
  // power_row's sums into.
  template <std::size_t P>
  [[nodiscard]] static V power_row(V chord, V m0, V m1) noexcept {
    constexpr basis_matrix<T> const& m = hermite_matrix<T>;
    V sum = splat(T(-0.0));
    if constexpr (m[P][2] != T(0)) {
      sum = fmadd(splat(m[P][2]), chord, sum);
    }
    if constexpr (m[P][1] != T(0)) {
      sum = fmadd(splat(m[P][1]), m0, sum);
    }
    if constexpr (m[P][3] != T(0)) {
      sum = fmadd(splat(m[P][3]), m1, sum);
    }
    return sum;
  }

  static V splat(T x) noexcept {
    if constexpr (single) {
      return _mm256_set1_ps(x);
    } else {
      return _mm256_set1_pd(x);
    }
  }
  static V mul(V a, V b) noexcept {
    if constexpr (single) {
      return _mm256_mul_ps(a, b);
    } else {
      return _mm256_mul_pd(a, b);
    }
  }
  static V add(V a, V b) noexcept {
    if constexpr (single) {
      return _mm256_add_ps(a, b);
    } else {
      return _mm256_add_pd(a, b);
    }
  }
  static V sub(V a, V b) noexcept {
    if constexpr (single) {
      return _mm256_sub_ps(a, b);
    } else {
      return _mm256_sub_pd(a, b);
    }
  }
  static V fmadd(V a, V b, V c) noexcept {
    if constexpr (single) {
      return _mm256_fmadd_ps(a, b, c);
    } else {
      return _mm256_fmadd_pd(a, b, c);
    }
  }
  static V load(T const* p) noexcept {
    if constexpr (single) {
      return _mm256_loadu_ps(p);
    } else {
      return _mm256_loadu_pd(p);
    }
  }
  static void store(T* p, V v) noexcept {
    if constexpr (single) {
      _mm256_storeu_ps(p, v);
    } else {
      _mm256_storeu_pd(p, v);
    }
  }

  // Lanes l with first + l < limit (32 or 64 bits each, as T).
  static __m256i below(std::int32_t limit, std::int32_t first) noexcept {
    if constexpr (single) {
      __m256i const at =
          _mm256_add_epi32(_mm256_set1_epi32(first), _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7));
      return _mm256_cmpgt_epi32(_mm256_set1_epi32(limit), at);
    } else {
      __m256i const at =
          _mm256_add_epi64(_mm256_set1_epi64x(first), _mm256_setr_epi64x(0, 1, 2, 3));
      return _mm256_cmpgt_epi64(_mm256_set1_epi64x(limit), at);
    }
  }
  static V masked_load(T const* p, std::int32_t m) noexcept {
    if constexpr (single) {
      return _mm256_maskload_ps(p, below(m, 0));
    } else {
      return _mm256_maskload_pd(p, below(m, 0));
    }
  }

  // x, y, z of a vec3 and a zero.
  static V xyz(T const* p) noexcept {
    if constexpr (single) {
      return _mm256_castps128_ps256(_mm_setr_ps(p[0], p[1], p[2], 0.0F));
    } else {
      return _mm256_setr_pd(p[0], p[1], p[2], 0.0);
    }
  }

  // Components r * step_samples on of the step's vec3s: the components of
  // xyz's result in their order there.
  static V phase(V v, std::size_t r) noexcept {
    if constexpr (single) {
      __m256i const lanes = r == 0   ? _mm256_setr_epi32(0, 1, 2, 0, 1, 2, 0, 1)
                            : r == 1 ? _mm256_setr_epi32(2, 0, 1, 2, 0, 1, 2, 0)
                                     : _mm256_setr_epi32(1, 2, 0, 1, 2, 0, 1, 2);
      return _mm256_permutevar8x32_ps(v, lanes);
    } else {
      return r == 0 ? _mm256_permute4x64_pd(v, 0x24)              // 0 1 2 0
                    : (r == 1 ? _mm256_permute4x64_pd(v, 0x49)    // 1 2 0 1
                              : _mm256_permute4x64_pd(v, 0x92));  // 2 0 1 2
    }
  }

  // Which of the eight float samples of a step components 8r .. 8r+7 are.
  static __m256i float_samples(std::size_t r) noexcept {
    return r == 0   ? _mm256_setr_epi32(0, 0, 0, 1, 1, 1, 2, 2)
           : r == 1 ? _mm256_setr_epi32(2, 3, 3, 3, 4, 4, 4, 5)
                    : _mm256_setr_epi32(5, 5, 6, 6, 6, 7, 7, 7);
  }

  // The same components' samples: i plus which of the step's samples each
  // is, as T; and each lane's parameter, from the step's parameters x.
  static V index_values(std::int32_t i, std::size_t r) noexcept {
    if constexpr (single) {
      return _mm256_cvtepi32_ps(_mm256_add_epi32(_mm256_set1_epi32(i), float_samples(r)));
    } else {
      __m128i const of = r == 0   ? _mm_setr_epi32(0, 0, 0, 1)
                         : r == 1 ? _mm_setr_epi32(1, 1, 2, 2)
                                  : _mm_setr_epi32(2, 3, 3, 3);
      return _mm256_cvtepi32_pd(_mm_add_epi32(_mm_set1_epi32(i), of));
    }
  }
  static V spread(V x, std::size_t r) noexcept {
    if constexpr (single) {
      return _mm256_permutevar8x32_ps(x, float_samples(r));
    } else {
      return r == 0 ? _mm256_permute4x64_pd(x, 0x40)              // 0 0 0 1
                    : (r == 1 ? _mm256_permute4x64_pd(x, 0xA5)    // 1 1 2 2
                              : _mm256_permute4x64_pd(x, 0xFE));  // 2 3 3 3
    }
  }

  [[nodiscard]] V value(V x, std::size_t r) const noexcept {
    return horner(mul(sub(x, splat(k0_)), splat(inv_h_)), r);
  }
  [[nodiscard]] V horner(V t, std::size_t r) const noexcept {
    V v = c_[top][r];
    for (std::size_t p = top; p-- > 0;) {
      v = fmadd(v, t, c_[p][r]);
    }
    return v;
  }

  // The last m < step_samples samples, with masked stores: nothing past them
  // is written.
  template <typename X>
  void tail(std::int32_t m, T* out, X&& x_of) const noexcept {
    for (std::size_t r = 0; r < 3; ++r) {
      masked_store(out + step_samples * r, m, r, value(x_of(r), r));
    }
  }
  // Phase r of a step of which only the first m samples are written.
  static void masked_store(T* p, std::int32_t m, std::size_t r, V v) noexcept {
    __m256i const mask = below(3 * m, step_samples * static_cast<std::int32_t>(r));
    if constexpr (single) {
      _mm256_maskstore_ps(p, mask, v);
    } else {
      _mm256_maskstore_pd(p, mask, v);
    }
  }

  V c_[4][3]{};
  T k0_;
  T inv_h_;
};
#endif

// True where Vec3Kernel serves: vec3 laid out as three values, and a build
// with AVX2 and FMA.
template <glm::length_t L, scalar T, glm::qualifier Q>
inline constexpr bool vec3_kernel = CRSPLINE_DETAIL_AVX2_FMA != 0 && L == 3 &&
                                    sizeof(glm::vec<L, T, Q>) == 3 * sizeof(T) &&
                                    (std::is_same_v<T, float> || std::is_same_v<T, double>);

#if CRSPLINE_DETAIL_AVX2_FMA
// w0 q[0] + w1 q[1] + w2 q[2] + w3 q[3] for four vec3 float points in a
// row, each a 128-bit vector, each weight in every lane of its own: one
// multiply and three multiply-adds where the scalar form takes twelve. The
// last point is read from four bytes before it (in q[2]) and turned into
// place, so nothing past q[3] is read. Writes 16 bytes at out: the fourth
// lands on the next value, which the caller writes afterwards.
CRSPLINE_DETAIL_INLINE void weighted_vec3(__m128 w0, __m128 w1, __m128 w2, __m128 w3,
                                          float const* q, float* out) noexcept {
  __m128 const last = _mm_permute_ps(_mm_loadu_ps(q + 8), _MM_SHUFFLE(0, 3, 2, 1));
  __m128 r = _mm_mul_ps(w0, _mm_loadu_ps(q));
  r = _mm_fmadd_ps(w1, _mm_loadu_ps(q + 3), r);
  r = _mm_fmadd_ps(w2, _mm_loadu_ps(q + 6), r);
  r = _mm_fmadd_ps(w3, last, r);
  _mm_storeu_ps(out, r);
}
// The same with the weights w[0..3].
CRSPLINE_DETAIL_INLINE void weighted_vec3(std::array<float, 4> const& w, float const* q,
                                          float* out) noexcept {
  weighted_vec3(_mm_set1_ps(w[0]), _mm_set1_ps(w[1]), _mm_set1_ps(w[2]), _mm_set1_ps(w[3]), q, out);
}
#endif

#if CRSPLINE_DETAIL_AVX2_FMA
// f(std::integral_constant<int, k>{}) for the eight lanes k = 0 .. 7 of a
// 256-bit vector, in order: each lane's index a constant.
template <typename F>
CRSPLINE_DETAIL_INLINE void for_each_lane(F const& f) noexcept {
  f(std::integral_constant<int, 0>{});
  f(std::integral_constant<int, 1>{});
  f(std::integral_constant<int, 2>{});
  f(std::integral_constant<int, 3>{});
  f(std::integral_constant<int, 4>{});
  f(std::integral_constant<int, 5>{});
  f(std::integral_constant<int, 6>{});
  f(std::integral_constant<int, 7>{});
}

// The Hermite basis functions at eight parameters t:
// h00 = 2 t3 - 3 t2 + 1, h10 = t3 - 2 t2 + t, h01 = 3 t2 - 2 t3, h11 = t3 - t2.
struct HermiteBasisX8 {
  __m256 h00;
  __m256 h10;
  __m256 h01;
  __m256 h11;
};
CRSPLINE_DETAIL_INLINE HermiteBasisX8 hermite_basis_x8(__m256 t) noexcept {
  __m256 const one = _mm256_set1_ps(1.0F);
  __m256 const two = _mm256_set1_ps(2.0F);
  __m256 const three = _mm256_set1_ps(3.0F);
  __m256 const t2 = _mm256_mul_ps(t, t);
  __m256 const t3 = _mm256_mul_ps(t2, t);
  return {_mm256_fmadd_ps(two, t3, _mm256_fnmadd_ps(three, t2, one)),
          _mm256_add_ps(_mm256_fnmadd_ps(two, t2, t3), t),
          _mm256_fnmadd_ps(two, t3, _mm256_mul_ps(three, t2)), _mm256_sub_ps(t3, t2)};
}

// Lane At of w in every lane of a 128-bit vector, by an in-lane permute of
// w's half that holds it (the weights stay in registers: written out and
// read back, they waited on their stores; a cross-lane permute needs its
// index in a register of its own, eight of them for the eight lanes).
template <int At>
CRSPLINE_DETAIL_INLINE __m128 lane(__m256 w) noexcept {
  constexpr int in_half = At % 4;
  __m128 const half = At < 4 ? _mm256_castps256_ps128(w) : _mm256_extractf128_ps(w, 1);
  return _mm_permute_ps(half, _MM_SHUFFLE(in_half, in_half, in_half, in_half));
}
#endif

#if CRSPLINE_DETAIL_AVX2_FMA
// Eight positions of a compact vec3 float curve of the uniform rule, each at
// the fraction t[k] of the segment whose four points start at q[k]: the
// basis weights (neighbour_weights) for all eight in vector lanes, each
// lane's weight then broadcast by a permute (kept in registers: written out
// and read back, the weights waited on their stores), then weighted_vec3.
// Writes 16 bytes at each of out[0..7]: the last lands on the value after
// them.
CRSPLINE_DETAIL_INLINE void neighbours_vec3x8(__m256 t, float kappa, float const* const* q,
                                              float* out) noexcept {
  __m256 const k = _mm256_set1_ps(kappa);
  HermiteBasisX8 const b = hermite_basis_x8(t);
  __m256 const w0 = _mm256_mul_ps(_mm256_sub_ps(_mm256_setzero_ps(), k), b.h10);
  __m256 const w1 = _mm256_fnmadd_ps(k, b.h11, b.h00);
  __m256 const w2 = _mm256_fmadd_ps(k, b.h10, b.h01);
  __m256 const w3 = _mm256_mul_ps(k, b.h11);
  for_each_lane([&](auto index) {
    constexpr int at = decltype(index)::value;
    weighted_vec3(lane<at>(w0), lane<at>(w1), lane<at>(w2), lane<at>(w3), q[at], out + 3 * at);
  });
}
#endif

#if CRSPLINE_DETAIL_AVX2_FMA
// Eight lookups at once, for float knots (fewer than 2^31), on the compact
// form of KnotIndex (its Compact view) or on the knots 0, 1, 2, ... (no
// buckets): KnotIndex::find's answers for parameters in [k0, kn), each lane
// its own. Lanes outside the domain or NaN get some segment in range, never
// an index outside the arrays.
class KnotLookupX8 {
 public:
  // buckets == 0: the knots 0, 1, 2, ... (starts unused).
  KnotLookupX8(float lo, float scale, std::uint32_t const* starts, std::size_t buckets,
               float const* knots, std::size_t segments) noexcept
      : starts_(reinterpret_cast<int const*>(starts)),
        knots_(knots),
        unit_(buckets == 0),
        lo_(_mm256_set1_ps(lo)),
        scale_(_mm256_set1_ps(scale)),
        last_bucket_(_mm256_set1_epi32(static_cast<int>(buckets == 0 ? 0 : buckets - 1))),
        last_row_(static_cast<std::int32_t>(segments) - 3),
        top_(_mm256_set1_ps(float(segments - 1))) {}

  // The first segment each lane can be in (first_candidate): its bucket's
  // start, or on the knots 0, 1, 2, ... the segment itself.
  CRSPLINE_DETAIL_INLINE void first(__m256 x, std::array<std::int32_t, 8>& out) const noexcept {
    alignas(32) std::array<std::int32_t, 8> at;
    _mm256_store_si256(reinterpret_cast<__m256i*>(at.data()), unit_ ? whole(x) : bucket(x));
    for (std::size_t k = 0; k < 8; ++k) {
      out[k] = unit_ ? at[k] : starts_[at[k]];
    }
  }

  // Each lane's segment j (knots[j] <= x < knots[j + 1]) and its knots k0
  // and k1, for x in [k0, kn); false (nothing made) where x lies past the
  // third knot after its bucket's start, which the caller then finds one by
  // one. The knots after the start are compared all at once, not walked: a
  // knot in a later bucket than x's is above x (KnotIndex), so those past
  // the bucket's own compare false, and no count of them is read.
  struct Found {
    __m256i j;
    __m256 k0;
    __m256 k1;
  };
  [[nodiscard]] CRSPLINE_DETAIL_INLINE bool find(__m256 x, Found& found) const noexcept {
    if (unit_) {
      found.j = whole(x);
      found.k0 = _mm256_cvtepi32_ps(found.j);
      found.k1 = _mm256_add_ps(found.k0, _mm256_set1_ps(1.0F));
      return true;
    }
    // Each lane's start, then its four knots from there read as one row
    // and the eight rows turned into four columns (gathers cost more).
    alignas(32) std::array<std::int32_t, 8> bucket_of;
    _mm256_store_si256(reinterpret_cast<__m256i*>(bucket_of.data()), bucket(x));
    std::array<std::int32_t, 8> start;
    bool near_end = false;
    for (std::size_t k = 0; k < 8; ++k) {
      start[k] = starts_[bucket_of[k]];
      near_end = near_end | (start[k] > last_row_);
    }
    if (near_end) [[unlikely]] {
      return false;
    }
    auto const rows = [&](std::size_t k) {
      return _mm256_insertf128_ps(_mm256_castps128_ps256(_mm_loadu_ps(knots_ + start[k])),
                                  _mm_loadu_ps(knots_ + start[k + 4]), 1);
    };
    __m256 const r0 = rows(0);
    __m256 const r1 = rows(1);
    __m256 const r2 = rows(2);
    __m256 const r3 = rows(3);
    __m256 const lo01 = _mm256_unpacklo_ps(r0, r1);  // a0 a1 b0 b1
    __m256 const hi01 = _mm256_unpackhi_ps(r0, r1);  // c0 c1 d0 d1
    __m256 const lo23 = _mm256_unpacklo_ps(r2, r3);
    __m256 const hi23 = _mm256_unpackhi_ps(r2, r3);
    __m256 const a = _mm256_shuffle_ps(lo01, lo23, _MM_SHUFFLE(1, 0, 1, 0));
    __m256 const b = _mm256_shuffle_ps(lo01, lo23, _MM_SHUFFLE(3, 2, 3, 2));
    __m256 const c = _mm256_shuffle_ps(hi01, hi23, _MM_SHUFFLE(1, 0, 1, 0));
    __m256 const d = _mm256_shuffle_ps(hi01, hi23, _MM_SHUFFLE(3, 2, 3, 2));
    __m256i const first = _mm256_setr_epi32(start[0], start[1], start[2], start[3], start[4],
                                            start[5], start[6], start[7]);
    __m256 const past_b = _mm256_cmp_ps(x, b, _CMP_GE_OQ);
    __m256 const past_c = _mm256_cmp_ps(x, c, _CMP_GE_OQ);
    if (_mm256_movemask_ps(_mm256_cmp_ps(x, d, _CMP_GE_OQ)) != 0) [[unlikely]] {
      return false;
    }
    found.j = _mm256_sub_epi32(_mm256_sub_epi32(first, _mm256_castps_si256(past_b)),
                               _mm256_castps_si256(past_c));
    found.k0 = _mm256_blendv_ps(_mm256_blendv_ps(a, b, past_b), c, past_c);
    found.k1 = _mm256_blendv_ps(_mm256_blendv_ps(b, c, past_b), d, past_c);
    return true;
  }

  // bucket_at's bucket, lane by lane: NaN and below the domain to 0.
  [[nodiscard]] CRSPLINE_DETAIL_INLINE __m256i bucket(__m256 x) const noexcept {
    __m256 u = _mm256_mul_ps(_mm256_sub_ps(x, lo_), scale_);
    u = _mm256_min_ps(_mm256_max_ps(u, _mm256_setzero_ps()), _mm256_set1_ps(1073741824.0F));
    return _mm256_min_epi32(_mm256_cvttps_epi32(u), last_bucket_);
  }

 private:
  // On the knots 0, 1, 2, ...: floor(x) clamped to the segments (NaN to 0).
  [[nodiscard]] CRSPLINE_DETAIL_INLINE __m256i whole(__m256 x) const noexcept {
    __m256 const u = _mm256_min_ps(_mm256_max_ps(x, _mm256_setzero_ps()), top_);
    return _mm256_cvttps_epi32(u);
  }

  int const* starts_;
  float const* knots_;
  bool unit_;
  __m256 lo_;
  __m256 scale_;
  __m256i last_bucket_;
  std::int32_t last_row_;  // the last start whose four knots lie in the array
  __m256 top_;
};
#endif

#if CRSPLINE_DETAIL_AVX2_FMA
// Eight positions of a compact vec3 float curve from its Hermite data, each
// at the fraction t[k] of its segment j[k], h[k] long: the points at p and
// the tangents out of them at m0 (j[k] and j[k] + 1 of the first, j[k] of
// the second), the tangents into them at m1 (j[k] + 1). The Hermite basis
// weights (h00, h h10, h01, h h11, the chain rule folded in) for all eight
// in vector lanes, each lane's weight then broadcast by a permute (lane), as
// neighbours_vec3x8 does. The second point and the second tangent are read
// from four bytes before them and turned into place, so nothing past either
// is read. Writes 16 bytes at each of out[0..7]: the last lands on the value
// after them.
CRSPLINE_DETAIL_INLINE void hermite_vec3x8(__m256 t, __m256 h, std::int32_t const* j,
                                           float const* p, float const* m0, float const* m1,
                                           float* out) noexcept {
  HermiteBasisX8 const b = hermite_basis_x8(t);
  __m256 const h00 = b.h00;
  __m256 const h10 = _mm256_mul_ps(h, b.h10);
  __m256 const h01 = b.h01;
  __m256 const h11 = _mm256_mul_ps(h, b.h11);
  for_each_lane([&](auto index) {
    constexpr int at = decltype(index)::value;
    auto const s = 3 * static_cast<std::size_t>(j[at]);
    // The second point and tangent from four bytes before them, turned into place.
    __m128 const p1 = _mm_permute_ps(_mm_loadu_ps(p + s + 2), _MM_SHUFFLE(0, 3, 2, 1));
    __m128 const t1 = _mm_permute_ps(_mm_loadu_ps(m1 + s + 2), _MM_SHUFFLE(0, 3, 2, 1));
    __m128 r = _mm_mul_ps(lane<at>(h00), _mm_loadu_ps(p + s));
    r = _mm_fmadd_ps(lane<at>(h10), _mm_loadu_ps(m0 + s), r);
    r = _mm_fmadd_ps(lane<at>(h01), p1, r);
    r = _mm_fmadd_ps(lane<at>(h11), t1, r);
    _mm_storeu_ps(out + 3 * at, r);
  });
}
#endif

// The most samples a call may hold for Vec3Kernel's 32-bit indexes:
// whole_chunks' end is at most the call's end, and a step past it still fits.
inline constexpr auto vec3_kernel_samples =
    static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max() - 64);

// Samples begin..stop-1 at parameters lo + i * step, all inside the segment
// on [k0, k1), and those up to whole_chunks' end (below `limit`), which
// later segments overwrite. No branches and no lookups: the compiler
// vectorizes it.
template <int Order, glm::length_t L, scalar T, glm::qualifier Q>
void evaluate_segment(glm::vec<L, T, Q> const& a0, std::array<glm::vec<L, T, Q>, 3> const& upper,
                      T k0, T k1, T lo, T step, std::size_t begin, std::size_t stop,
                      std::size_t limit, glm::vec<L, T, Q>* out) noexcept {
#if CRSPLINE_DETAIL_AVX2_FMA
  if constexpr (vec3_kernel<L, T, Q>) {
    if (limit <= vec3_kernel_samples) {
      Vec3Kernel<Order, T>(a0, upper, k0, k1)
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
  probe = detail::smaller(probe, n);
  T const* const end = detail::lower_bound(xs + inside + 1, xs + probe, hi);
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
// [k0, k1): the run of a sorted batch that falls in one segment. Exactly
// count values: the parameters past the run are the caller's and may lie
// anywhere (evaluate_sorted_block rounds its runs up to whole chunks itself,
// where the parameters past a run are its own block's).
template <int Order, glm::length_t L, scalar T, glm::qualifier Q>
void evaluate_run(glm::vec<L, T, Q> const& a0, std::array<glm::vec<L, T, Q>, 3> const& upper, T k0,
                  T k1, T const* xs, std::size_t count, glm::vec<L, T, Q>* out) noexcept {
#if CRSPLINE_DETAIL_AVX2_FMA
  if constexpr (vec3_kernel<L, T, Q>) {
    Vec3Kernel<Order, T>(a0, upper, k0, k1).run(xs, count, &out[0][0]);
    return;
  }
#endif
  SegmentKernel<Order, L, T, Q> const kernel({a0, upper[0], upper[1], upper[2]}, k0, k1);
  for (std::size_t i = 0; i < count; ++i) {
    kernel.store(xs[i], out[i]);
  }
}

}  // namespace detail
CRSPLINE_NAMESPACE_END
