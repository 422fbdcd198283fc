/// @file
/// @brief The evaluation core every curve kind shares: points, tangents and knots of a
/// piecewise cubic Hermite curve, the segment lookup, single-point and batch evaluation.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <new>
#include <optional>
#include <span>
#include <type_traits>
#include <utility>

#include "../concepts.hpp"
#include "../config.hpp"
#include "../error.hpp"
#include "../options.hpp"
#include "algorithm.hpp"
#include "batch_kernels.hpp"
#include "glm_vectors.hpp"
#include "memory.hpp"
#include "power_form.hpp"
#include "segment_lookup.hpp"
#include "validation.hpp"
#include "vec_math.hpp"

CRSPLINE_NAMESPACE_BEGIN
namespace detail {

// A piecewise cubic Hermite curve: segment j runs from points[j] to
// points[j + 1] (to points[0] for the closing segment of a loop) over
// [knots[j], knots[j + 1]], with derivatives tangents[j] at its start and
// in_tangents[j + 1] at its end, with respect to the curve parameter
// (in_tangents is tangents itself unless the curve has broken tangents).
// The curve kinds differ only in how they choose the tangents (and knots);
// this is all evaluation reads. Of a
// segment's power form a0 + a1 t + a2 t^2 + a3 t^3, a0 is the point and a1
// the tangent times the interval; only a2 and a3 are stored, so a segment
// costs 76 bytes in all for vec3 float (with the lookup's two buckets).
template <glm::length_t L, scalar T, glm::qualifier Q>
struct PiecewiseHermite {
  using vec_type = glm::vec<L, T, Q>;
  using Bucket = typename KnotIndex<T>::Bucket;

  // Views of one allocation, `storage`: one allocation a curve, so that an
  // allocator that keeps freed blocks for reuse serves a rebuilt curve
  // without asking the system for fresh pages.
  std::span<vec_type> points;
  std::span<T> knots;                        // points.size() (+1 when closed)
  std::span<vec_type> tangents;              // leaving each point (the only tangents of a C1 curve)
  std::span<vec_type> in_tangents;           // arriving at each point: tangents, unless broken
  std::span<std::array<vec_type, 3>> upper;  // a1, a2, a3 of each segment
  std::span<Bucket> buckets;                 // the lookup's
  KnotIndex<T> index;
  std::size_t capacity = 0;  // points the storage has room for
  bool closed = false;
  Extrapolation before = Extrapolation::clamp;  // open curves only: a loop wraps
  Extrapolation after = Extrapolation::clamp;
  ByteBlock storage;

  static_assert(std::is_trivially_copyable_v<vec_type> &&
                std::is_trivially_destructible_v<vec_type>);
  static_assert(std::is_trivially_copyable_v<Bucket> && std::is_trivially_destructible_v<Bucket>);

  PiecewiseHermite() = default;
  ~PiecewiseHermite() = default;

  PiecewiseHermite(PiecewiseHermite const& other)
      : closed(other.closed), before(other.before), after(other.after) {
    if (!other.storage) {
      return;
    }
    allocate(other.points.size(), other.knots.size() - 1, other.broken());
    detail::copy(other.points.begin(), other.points.end(), points.begin());
    detail::copy(other.knots.begin(), other.knots.end(), knots.begin());
    detail::copy(other.tangents.begin(), other.tangents.end(), tangents.begin());
    if (other.broken()) {
      detail::copy(other.in_tangents.begin(), other.in_tangents.end(), in_tangents.begin());
    }
    detail::copy(other.upper.begin(), other.upper.end(), upper.begin());
    if (other.buckets.size() == buckets.size()) {
      detail::copy(other.buckets.begin(), other.buckets.end(), buckets.begin());
      index = other.index;
      index.rebind(buckets);
    } else {
      index = KnotIndex<T>(knots, buckets);  // an edited curve's grid: built afresh
    }
  }

  // The views move with the allocation; the source is left empty, which
  // evaluates to NaN.
  PiecewiseHermite(PiecewiseHermite&& other) noexcept
      : points(std::exchange(other.points, {})),
        knots(std::exchange(other.knots, {})),
        tangents(std::exchange(other.tangents, {})),
        in_tangents(std::exchange(other.in_tangents, {})),
        upper(std::exchange(other.upper, {})),
        buckets(std::exchange(other.buckets, {})),
        index(std::exchange(other.index, {})),
        capacity(std::exchange(other.capacity, 0)),
        closed(other.closed),
        before(other.before),
        after(other.after),
        storage(std::move(other.storage)) {}

  PiecewiseHermite& operator=(PiecewiseHermite const& other) {
    if (this != &other) {
      *this = PiecewiseHermite(other);
    }
    return *this;
  }

  PiecewiseHermite& operator=(PiecewiseHermite&& other) noexcept {
    if (this != &other) {
      points = std::exchange(other.points, {});
      knots = std::exchange(other.knots, {});
      tangents = std::exchange(other.tangents, {});
      in_tangents = std::exchange(other.in_tangents, {});
      upper = std::exchange(other.upper, {});
      buckets = std::exchange(other.buckets, {});
      index = std::exchange(other.index, {});
      capacity = std::exchange(other.capacity, 0);
      closed = other.closed;
      before = other.before;
      after = other.after;
      storage = std::move(other.storage);
    }
    return *this;
  }

  // True when the tangents arriving at the points are stored apart from the
  // ones leaving them.
  [[nodiscard]] bool broken() const noexcept { return in_tangents.data() != tangents.data(); }

  // Lays out n points and tangents (twice n tangents when broken), count
  // segments' coefficients, count + 1 knots and the lookup's buckets in one
  // block, each section with room for `room` points (at least n: edits
  // insert into the room without reallocating); the values are left for the
  // builder to write.
  void allocate(std::size_t n, std::size_t count, bool broken = false, std::size_t room = 0) {
    room = detail::larger(room, n);
    std::size_t const segment_room = count + (room - n);  // no slack unless asked for
    // Where the segments will be streamed (stream_segments), the sections
    // start on cache lines (64 bytes), so that the streaming stores write
    // whole lines; elsewhere on max_align_t, which new std::byte[] gives.
    constexpr std::size_t line = 64;
    constexpr std::size_t least = alignof(std::max_align_t);
    static_assert(alignof(vec_type) <= least && alignof(Bucket) <= least && line % least == 0);
    std::size_t const align =
        segment_room * sizeof(std::array<vec_type, 3>) >= stream_bytes ? line : least;
    auto const rounded = [align](std::size_t bytes) { return (bytes + align - 1) / align * align; };
    std::size_t const at_tangents = rounded(room * sizeof(vec_type));
    std::size_t const at_in = at_tangents + rounded(room * sizeof(vec_type));
    std::size_t const at_upper = at_in + (broken ? rounded(room * sizeof(vec_type)) : 0);
    std::size_t const at_knots = at_upper + rounded(segment_room * sizeof(std::array<vec_type, 3>));
    std::size_t const at_buckets = at_knots + rounded((segment_room + 1) * sizeof(T));
    std::size_t const bucket_room = KnotIndex<T>::bucket_count(segment_room);
    std::size_t const total = at_buckets + bucket_room * sizeof(Bucket);
    // The block starts on the first boundary of `align` in the allocation.
    std::size_t const slack = align - least;
    storage = ByteBlock(total + slack);
    std::byte* const base =
        storage.get() + (align - reinterpret_cast<std::uintptr_t>(storage.get()) % align) % align;
    advise_huge_pages(base, total);
    capacity = room;
    points = place<vec_type>(base, room).first(n);
    tangents = place<vec_type>(base + at_tangents, room).first(n);
    in_tangents = broken ? place<vec_type>(base + at_in, room).first(n) : tangents;
    upper = place<std::array<vec_type, 3>>(base + at_upper, segment_room).first(count);
    knots = place<T>(base + at_knots, segment_room + 1).first(count + 1);
    buckets =
        place<Bucket>(base + at_buckets, bucket_room).first(KnotIndex<T>::bucket_count(count));
  }

  // Inserts (open) or removes (!open) point i, knot i and segment s,
  // moving what follows; the new slots hold stale values for the caller to
  // write. The inverse of each other, exactly. Reallocates (with half as much
  // room again) only when the room is used up, and then says so: the lookup
  // has to be rebuilt (reindex). The lookup is left as it was.
  bool move_tail(bool open, std::size_t i, std::size_t s) {
    bool reallocated = false;
    std::size_t const n = points.size();
    std::size_t const count = upper.size();
    if (open && n + 1 > capacity) {
      PiecewiseHermite bigger;
      bigger.allocate(n, count, broken(), n + n / 2 + 1);
      detail::copy(points.begin(), points.end(), bigger.points.begin());
      detail::copy(tangents.begin(), tangents.end(), bigger.tangents.begin());
      if (broken()) {
        detail::copy(in_tangents.begin(), in_tangents.end(), bigger.in_tangents.begin());
      }
      detail::copy(upper.begin(), upper.end(), bigger.upper.begin());
      detail::copy(knots.begin(), knots.end(), bigger.knots.begin());
      bigger.closed = closed;
      bigger.before = before;
      bigger.after = after;
      *this = std::move(bigger);
      reallocated = true;
    }
    auto const shift = [open](auto& span, std::size_t at) {
      using U = typename std::remove_reference_t<decltype(span)>::value_type;
      std::size_t const size = span.size();
      if (open) {
        span = std::span<U>(span.data(), size + 1);
        detail::copy_backward(span.begin() + static_cast<std::ptrdiff_t>(at), span.end() - 1,
                              span.end());
      } else {
        detail::copy(span.begin() + static_cast<std::ptrdiff_t>(at) + 1, span.end(),
                     span.begin() + static_cast<std::ptrdiff_t>(at));
        span = span.first(size - 1);
      }
    };
    bool const was_broken = broken();
    shift(points, i);
    shift(tangents, i);
    if (was_broken) {
      shift(in_tangents, i);
    } else {
      in_tangents = tangents;
    }
    shift(upper, s);
    shift(knots, i);
    return reallocated;
  }

  // The lookup built afresh over the knots, with a grid for their number
  // (none when the caller knows the knots are 0, 1, 2, ...).
  void reindex(bool known_integers = false) noexcept {
    buckets = std::span<Bucket>(buckets.data(), KnotIndex<T>::bucket_count(upper.size()));
    index = KnotIndex<T>(knots, buckets, known_integers);
  }

  // Segment j's power form from its points, tangents and knots (next: the
  // point it ends at).
  // Axis by axis, each value stored as it is made: from whole vectors GCC
  // packed the nine results into one register, stored it on the stack and
  // reloaded it in pieces (a store-forwarding stall per segment, which
  // doubled the time of writing the segments in a timing loop).
  void write_segment(std::size_t j, std::size_t next) noexcept {
    write_segment(points, j, next, upper[j]);
  }

  // The same from the points `from` (equal to the curve's), into u.
  void write_segment(std::span<vec_type const> from, std::size_t j, std::size_t next,
                     std::array<vec_type, 3>& u) const noexcept {
    using axis = glm::vec<1, T, Q>;
    T const h = knots[j + 1] - knots[j];
    for (glm::length_t c = 0; c < L; ++c) {
      PowerSegment<1, T, Q> const a =
          hermite_to_power(axis(from[j][c]), axis(h * tangents[j][c]), axis(from[next][c]),
                           axis(h * in_tangents[next][c]));
      for (std::size_t k = 0; k < 3; ++k) {
        u[k][c] = a[k + 1].x;
      }
    }
  }

  void update_segment(std::size_t j) noexcept {
    write_segment(j, j + 1 == points.size() ? 0 : j + 1);
  }

  // Starts the lifetime of count objects of type U at `bytes`, a cache line
  // in the storage (default initialization: nothing is written for these
  // trivial types).
  template <typename U>
  [[nodiscard]] static std::span<U> place(std::byte* bytes, std::size_t count) noexcept {
    for (std::size_t i = 0; i < count; ++i) {
      ::new (static_cast<void*>(bytes + i * sizeof(U))) U;
    }
    return {std::launder(reinterpret_cast<U*>(bytes)), count};
  }

  struct Location {
    std::size_t index;  // segment
    T x;                // the parameter, clamped or wrapped into the domain
  };

  static constexpr T quiet_nan() noexcept { return std::numeric_limits<T>::quiet_NaN(); }

  // Checks what the tangents derive (finite, every derivative order
  // representable on every segment) and builds the segment lookup. Points,
  // knots and tangents are set; the caller has validated points and knots.
  // finish_in_blocks with nothing left to make but the segments.
  [[nodiscard]] std::optional<CurveError> finish() {
    return finish_in_blocks(points, [](std::span<vec_type const>, std::size_t, std::size_t) {});
  }

  // finish(), and for a local tangent rule its tangents too, which
  // tangents_of(points, first, last) makes for points first..last-1: the
  // tangents, the bound and the segments block by block, each block's work done while its points,
  // knots and tangents are in the L1 cache (on a million points, a fifth less time in a timing loop
  // than the three passes one after the other). The same values, and the same errors. The rule, the
  // bound and the segments read the points from `source`, and each block of points is copied after
  // them (streamed, as the segments are, on a curve larger than the caches), or not at all when
  // `source` is the curve's own. The points' finiteness is the bound's (Fit::point): where that
  // fails, the caller's check of the points names the point.
  template <typename Tangents>
  [[nodiscard]] std::optional<CurveError> finish_in_blocks(std::span<vec_type const> source,
                                                           Tangents&& tangents_of) {
    constexpr std::size_t block = 512;
    std::size_t const n = points.size();
    bool const stream = upper.size_bytes() >= stream_bytes;
    bool const copy = source.data() != points.data();
    Fit fit;
    for (std::size_t first = 0; first < n; first += block) {
      std::size_t const last = detail::smaller(first + block, n);
      tangents_of(source, first, last);
      fit.add(*this, source, first, last);
      // The segments whose both tangents are now known.
      std::size_t const first_segment = first == 0 ? 0 : first - 1;
      if (stream) {
        stream_segments(source, first_segment, last, /*copy_first=*/copy ? first : last);
      } else {
        write_segments(source, first_segment, last);
        if (copy) {
          detail::copy(source.begin() + static_cast<std::ptrdiff_t>(first),
                       source.begin() + static_cast<std::ptrdiff_t>(last),
                       points.begin() + static_cast<std::ptrdiff_t>(first));
        }
      }
    }
    stream_fence();
    if (!std::isfinite(fit.point)) {
      return CurveError{ErrorCode::point_not_finite, 0, 0, 0};  // which one: the caller's check
    }
    if (!KnotIndex<T>::spans(knots)) {
      return CurveError{ErrorCode::not_representable, knots.size() - 2, 0, 0};
    }
    if (!fit.holds()) {
      if (auto e = check_each_segment()) {
        return e;
      }
    }
    index = KnotIndex<T>(knots, buckets);
    return std::nullopt;
  }

  // Segments first..last-2 (those between points first and last - 1), and
  // a loop's closing segment when last is the end.
  // controls(j) without its clamp and its returned copy: through them GCC
  // spilled the controls to the stack and reloaded them piecewise (a store-
  // forwarding stall on every segment); spelled out, construction ran 2x faster.
  // The closing segment of a loop apart, so that the loop has no wrap.
  void write_segments(std::span<vec_type const> from, std::size_t first,
                      std::size_t last) noexcept {
    for (std::size_t j = first; j + 1 < last; ++j) {
      write_segment(from, j, j + 1, upper[j]);
    }
    std::size_t const n = points.size();
    if (last == n && knots.size() - 1 == n) {
      write_segment(from, n - 1, 0, upper[n - 1]);
    }
  }

  // write_segments with streaming stores (stream_copy), and the points
  // copy_first..last-1 copied from `from` the same way: 16 segments at a
  // time (a whole number of cache lines for float and double) made in a
  // buffer, then streamed out with the points beside them, so that the
  // stores and the arithmetic overlap. The caller fences (stream_fence)
  // after the last.
  void stream_segments(std::span<vec_type const> from, std::size_t first_segment, std::size_t last,
                       std::size_t copy_first) noexcept {
    std::size_t const first = first_segment;
    constexpr std::size_t chunk = 16;
    std::array<std::array<vec_type, 3>, chunk> buffer;
    std::size_t const n = points.size();
    std::size_t const end = last == n && knots.size() - 1 == n ? n : last - 1;
    std::size_t copied = copy_first;
    for (std::size_t j = first; j < end;) {
      // Chunks on multiples of 16, whose records start on a line.
      std::size_t const m = detail::smaller(chunk - j % chunk, end - j);
      for (std::size_t k = 0; k < m; ++k) {
        write_segment(from, j + k, j + k + 1 == n ? 0 : j + k + 1, buffer[k]);
      }
      stream_copy(&upper[j], buffer.data(), m * sizeof(buffer[0]));
      j += m;
      std::size_t const to = detail::smaller(j, last);
      if (to > copied) {
        stream_copy(&points[copied], &from[copied], (to - copied) * sizeof(vec_type));
        copied = to;
      }
    }
    if (last > copied) {
      stream_copy(&points[copied], &from[copied], (last - copied) * sizeof(vec_type));
    }
  }

  // A bound from four branch-free reductions that, when finite, shows every
  // segment passes check_each_segment: the power coefficients are at most
  // 6 (P + M) in magnitude (points up to P, Hermite tangents h t up to M)
  // and their derivative bounds at most 36 (P + M) / h^3; 64 leaves room
  // for rounding. Gathered over ranges of points, in any order.
  struct Fit {
    T point = T(0);    // the largest point coordinate, NaN or infinity if any is
    T tangent = T(0);  // the same for the tangents
    T h_min = std::numeric_limits<T>::infinity();
    T h_max = T(0);

    // Points and tangents first..last-1, and the knot steps that start there.
    // The points from `from` (equal to the core's).
    void add(PiecewiseHermite const& core, std::span<vec_type const> from, std::size_t first,
             std::size_t last) noexcept {
      static_assert(sizeof(vec_type) == L * sizeof(T));
      std::size_t const size = (last - first) * L;
      merge(point, largest_magnitude(&from[first][0], size));
      merge(tangent, largest_magnitude(&core.tangents[first][0], size));
      if (core.broken()) {
        merge(tangent, largest_magnitude(&core.in_tangents[first][0], size));
      }
      // Four independent minima and maxima: one chain of each is bound by
      // the latency of a max, four by its throughput.
      std::array<T, 4> lo{};
      std::array<T, 4> hi{};
      lo.fill(std::numeric_limits<T>::infinity());
      std::size_t const end = detail::smaller(last, core.knots.size() - 1);
      std::size_t j = first;
      for (; j + 4 <= end; j += 4) {
        for (std::size_t k = 0; k < 4; ++k) {
          T const h = core.knots[j + k + 1] - core.knots[j + k];
          lo[k] = smaller(h, lo[k]);
          hi[k] = larger(h, hi[k]);
        }
      }
      for (; j < end; ++j) {
        T const h = core.knots[j + 1] - core.knots[j];
        lo[0] = smaller(h, lo[0]);
        hi[0] = larger(h, hi[0]);
      }
      h_min = smaller(h_min, smaller(smaller(lo[0], lo[1]), smaller(lo[2], lo[3])));
      h_max = larger(h_max, larger(larger(hi[0], hi[1]), larger(hi[2], hi[3])));
    }

    [[nodiscard]] bool holds() const noexcept {
      T const m = h_max * tangent;
      T const f = detail::larger(T(1), T(1) / h_min);
      T const bound = T(64) * (point + m) * f * f * f;
      return std::isfinite(bound) && bound < std::numeric_limits<T>::max() / T(2);
    }

   private:
    // The larger, and NaN once either is NaN.
    static void merge(T& into, T value) noexcept {
      into = std::isnan(value) || value > into ? value : into;
    }
  };

  // The exact test, segment by segment, naming the first that fails: all of
  // them, or those from `first` on (wrapping round a loop), `count` of them.
  [[nodiscard]] std::optional<CurveError> check_each_segment() const noexcept {
    return check_segments(0, knots.size() - 1);
  }

  [[nodiscard]] std::optional<CurveError> check_segments(std::size_t first,
                                                         std::size_t count) const noexcept {
    std::size_t const segments = knots.size() - 1;
    for (std::size_t step = 0; step < count; ++step) {
      std::size_t const j = (first + step) % segments;
      std::array<vec_type, 4> const c = controls(j);
      std::size_t const next = j + 1 == points.size() ? 0 : j + 1;
      if (!all_finite(c[1]) || !all_finite(c[3]) || !all_finite(tangents[j]) ||
          !all_finite(in_tangents[next])) {
        return CurveError{ErrorCode::not_representable, j, 0, 0};
      }
      if (!derivatives_representable(hermite_to_power(c[0], c[1], c[2], c[3]),
                                     knots[j + 1] - knots[j])) {
        return CurveError{ErrorCode::not_representable, j, 0, 0};
      }
    }
    return std::nullopt;
  }

  [[nodiscard]] std::size_t segment_count() const noexcept {
    return knots.empty() ? 0 : knots.size() - 1;
  }

  [[nodiscard]] T t_min() const noexcept { return knots.empty() ? quiet_nan() : knots.front(); }
  [[nodiscard]] T t_max() const noexcept { return knots.empty() ? quiet_nan() : knots.back(); }

  // Segment j's Hermite controls on its unit parameter, p0, m0, p1, m1: the
  // tangents times the knot interval (the chain rule). j is clamped
  // to the last segment; there must be one.
  [[nodiscard]] std::array<vec_type, 4> controls(std::size_t j) const noexcept {
    j = detail::smaller(j, knots.size() - 2);
    std::size_t const next = j + 1 == points.size() ? 0 : j + 1;
    T const h = knots[j + 1] - knots[j];
    return {points[j], h * tangents[j], points[next], h * in_tangents[next]};
  }

  // The same coefficients as hermite_to_power(controls(j)), read back.
  [[nodiscard]] PowerSegment<L, T, Q> power(std::size_t j) const noexcept {
    return {points[j], upper[j][0], upper[j][1], upper[j][2]};
  }

  [[nodiscard]] T into_domain(T x) const noexcept {
    return detail::into_domain(x, knots.front(), knots.back(), closed);
  }

  [[nodiscard]] Location locate(T x) const noexcept {
    T const inside = into_domain(x);
    return Location{index.find(knots, inside), inside};
  }

  // Segment j's value at parameter x (already in the domain): the unit
  // derivative divided by h^Order, the chain rule. Power form is
  // exact at t = 0; t = 1 only happens at t_max, where the end point is
  // returned as given so that the curve passes exactly through it. The third
  // derivative does not depend on x, so NaN is passed on by hand.
  template <int Order>
  [[nodiscard]] vec_type evaluate_in(std::size_t j, T x) const noexcept {
    // Knots 0, 1, 2, ... are known without reading them: one cache miss
    // fewer for a random parameter on a long uniform curve.
    bool const unit = index.unit();
    T const k0 = unit ? T(j) : knots[j];
    T const k1 = unit ? T(j + 1) : knots[j + 1];
    T const h = k1 - k0;
    if constexpr (Order == 0) {
      if (x == k1) [[unlikely]] {
        return points[j + 1 == points.size() ? 0 : j + 1];
      }
      // An interval of 1 divides nothing: the same value without the division.
      return evaluate_power<0>(points[j], upper[j], unit ? x - k0 : (x - k0) / h);
    } else {
      if constexpr (Order == 3) {
        if (std::isnan(x)) [[unlikely]] {
          return vec_type(quiet_nan());
        }
      }
      if (unit) {
        return evaluate_power<Order>(points[j], upper[j], x - k0);  // the chain rule by 1
      }
      return chain_rule<Order>(evaluate_power<Order>(points[j], upper[j], (x - k0) / h), h);
    }
  }

  template <int Order>
  [[nodiscard]] vec_type derivative(T x) const noexcept {
    if (knots.empty()) {
      return vec_type(quiet_nan());
    }
    if (x >= knots.front() && x <= knots.back()) [[likely]] {
      return evaluate_in<Order>(index.find(knots, x), x);
    }
    return outside<Order>(x);
  }

  // Position and derivatives 1 to 3 at x from one lookup.
  [[nodiscard]] std::array<vec_type, 4> derivatives(T x) const noexcept {
    if (knots.empty() || std::isnan(x)) {
      vec_type const nan(quiet_nan());
      return {nan, nan, nan, nan};
    }
    if (!(x >= knots.front() && x <= knots.back())) [[unlikely]] {
      return {outside<0>(x), outside<1>(x), outside<2>(x), outside<3>(x)};
    }
    std::size_t const j = index.find(knots, x);
    return {evaluate_in<0>(j, x), evaluate_in<1>(j, x), evaluate_in<2>(j, x), evaluate_in<3>(j, x)};
  }

  // The value at x outside [t_min, t_max] (or NaN): a loop wraps, an open
  // curve follows its extrapolation on that side. Out of line: the rare path.
  template <int Order>
  [[nodiscard]] [[gnu::noinline]] vec_type outside(T x) const noexcept {
    T const lo = knots.front();
    T const hi = knots.back();
    if (std::isnan(x)) {
      return vec_type(quiet_nan());
    }
    if (closed) {
      T const w = outside_domain(x, lo, hi, true);
      return evaluate_in<Order>(index.find(knots, w), w);
    }
    bool const low = x < lo;
    T const end = low ? lo : hi;
    std::size_t const end_segment = low ? 0 : segment_count() - 1;
    switch (low ? before : after) {
      case Extrapolation::linear:
        if constexpr (Order == 0) {
          return along_tangent(evaluate_in<0>(end_segment, end), evaluate_in<1>(end_segment, end),
                               x - end);
        } else if constexpr (Order == 1) {
          return evaluate_in<1>(end_segment, end);
        } else {
          return vec_type(T(0));
        }
      case Extrapolation::cycle:
      case Extrapolation::cycle_offset:
      case Extrapolation::oscillate:
        return repeated<Order>(x, low ? before : after);
      case Extrapolation::clamp:
      default:
        if constexpr (Order == 0) {
          return points[low ? 0 : points.size() - 1];
        } else {
          return vec_type(T(0));
        }
    }
  }

  // p + s d, where a zero component of d stays p's even when s is infinite.
  [[nodiscard]] static vec_type along_tangent(vec_type const& p, vec_type const& d, T s) noexcept {
    vec_type out = p;
    for (glm::length_t c = 0; c < L; ++c) {
      if (d[c] != T(0)) {
        out[c] += s * d[c];
      }
    }
    return out;
  }

  // The cycling modes: x = a + k P + r with r in [0, P), read at a + r
  // (cycle, cycle_offset, and oscillate on even laps) or at b - r
  // (oscillate on odd laps, where odd derivatives change sign).
  // An infinite x has no lap and gives NaN.
  template <int Order>
  [[nodiscard]] vec_type repeated(T x, Extrapolation mode) const noexcept {
    T const lo = knots.front();
    T const hi = knots.back();
    T const period = hi - lo;
    T const offset = x - lo;
    if (!std::isfinite(offset)) {
      return vec_type(quiet_nan());
    }
    auto const [laps, r] = whole_laps(offset, period);
    bool const backwards = mode == Extrapolation::oscillate && std::fmod(laps, T(2)) != T(0);
    T const at = backwards ? hi - r : detail::smaller(lo + r, hi);
    vec_type value = evaluate_in<Order>(index.find(knots, at), at);
    if (backwards && Order % 2 == 1) {
      value = -value;
    }
    if constexpr (Order == 0) {
      if (mode == Extrapolation::cycle_offset) {
        value += laps * (points[points.size() - 1] - points[0]);
      }
    }
    return value;
  }

  template <int Order>
  void sample(std::span<vec_type> out) const noexcept {
    std::size_t const n = out.size();
    if (n == 0) {
      return;
    }
    if (knots.empty() || n == 1) {
      out[0] = derivative<Order>(t_min());
      detail::fill(out.begin() + 1, out.end(), vec_type(quiet_nan()));
      return;
    }
    T const lo = knots.front();
    T const hi = knots.back();
    // The last sample is set exactly at hi.
    sample_inside<Order>(lo, (hi - lo) / T(n - 1), 0, n - 1, 0, out.data());
    out[n - 1] = evaluate_in<Order>(segment_count() - 1, hi);
  }

  // out.size() values at x0 + i (x1 - x0) / (n - 1), the last exactly at x1:
  // the samples inside [t_min, t_max) segment by segment, as `sample` does,
  // the others (and every sample of a descending or non-finite range) one by one.
  template <int Order>
  void sample(std::span<vec_type> out, T x0, T x1) const noexcept {
    std::size_t const n = out.size();
    if (n == 0) {
      return;
    }
    if (knots.empty() || n == 1) {
      out[0] = derivative<Order>(x0);
      detail::fill(out.begin() + 1, out.end(), vec_type(quiet_nan()));
      return;
    }
    T const lo = knots.front();
    T const hi = knots.back();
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
      out[i] = derivative<Order>(at(i));
    }
    if (end > begin) {
      sample_inside<Order>(x0, step, begin, end, index.find(knots, at(begin)), out.data());
    }
    for (std::size_t i = end; i + 1 < n; ++i) {
      out[i] = derivative<Order>(at(i));
    }
    out[n - 1] = derivative<Order>(x1);
  }

  // Samples begin..end-1 at x0 + i step, step > 0, all in [t_min, t_max),
  // the first in segment j: each segment's run through the vectorized kernel,
  // or, where the segments hold fewer than four samples on average, each
  // sample on its own (sample_each).
  template <int Order>
  void sample_inside(T x0, T step, std::size_t begin, std::size_t end, std::size_t j,
                     vec_type* out) const noexcept {
    std::span<T const> const k(knots);
    auto const at = [&](std::size_t i) { return x0 + T(i) * step; };
    std::size_t const last = segment_count() - 1;
    if (end - begin < 4 * (index.find(k, at(end - 1)) - j + 1)) {
      sample_each<Order>(x0, step, begin, end, j, out);
      return;
    }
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
        evaluate_segment<Order>(points[j], upper[j], k[j], k[j + 1], x0, step, begin, stop, end,
                                out);
      }
      begin = stop;
    }
  }

  // sample_inside one sample at a time: where a segment holds a sample or
  // two, its run's set-up (the kernel's coefficients, where the run ends)
  // costs more than its samples.
  template <int Order>
  void sample_each(T x0, T step, std::size_t begin, std::size_t end, std::size_t j,
                   vec_type* out) const noexcept {
    each_in_order<Order>([x0, step, begin](std::size_t i) { return x0 + T(begin + i) * step; },
                         end - begin, out + begin, j);
  }

  // The values at x_at(0 .. count-1), which do not decrease, lie in
  // [t_min, t_max) and start in segment j (left on the last one's segment),
  // each on its own. On the knots 0, 1, 2, ... the segment is the
  // parameter's integer part and the interval 1, so neither the knots nor a
  // division is needed (the same values as evaluate_in); elsewhere a cursor
  // steps along the knots, and jumps through the lookup past segments
  // without a parameter.
  template <int Order, typename At>
  void each_in_order(At&& x_at, std::size_t count, vec_type* out, std::size_t& j) const noexcept {
    std::size_t const last = segment_count() - 1;
    if (index.unit()) {
      for (std::size_t i = 0; i < count; ++i) {
        T const x = x_at(i);
        std::size_t const s = detail::smaller(static_cast<std::size_t>(x), last);
        out[i] = evaluate_power<Order>(points[s], upper[s], x - T(s));
      }
      j = count > 0 ? detail::smaller(static_cast<std::size_t>(x_at(count - 1)), last) : j;
      return;
    }
    std::span<T const> const k(knots);
    for (std::size_t i = 0; i < count; ++i) {
      T const x = x_at(i);
      if (!(x < k[j + 1])) {
        j = j + 1 < last && x < k[j + 2] ? j + 1 : index.find(k, x);
      }
      out[i] = evaluate_in<Order>(j, x);
    }
  }

  template <int Order>
  void evaluate(std::span<T const> xs, std::span<vec_type> out) const noexcept {
    if (knots.empty()) {
      detail::fill(out.begin(), out.end(), vec_type(quiet_nan()));
      return;
    }
    std::span<T const> const k(knots);
    std::size_t const last = segment_count() - 1;
    T const* const x_in = xs.data();
    std::size_t const n = xs.size();
    // Sorted input keeps a cursor on the current segment and evaluates each
    // run of parameters inside one segment with the vectorized kernel. On
    // scattered input a cursor only chains one lookup to the next, so a
    // running score of cursor misses switches to independent lookups.
    constexpr int threshold = 32;
    int misses = 0;
    std::size_t j = 0;
    std::size_t i = 0;
    std::size_t next_block = 0;  // where a sorted block is tried next
    T const lo = k.front();
    T const hi = k.back();
    while (i < n) {
      if (misses == 0 && i >= next_block && i + sorted_block <= n) {
        std::size_t const done = evaluate_sorted_block<Order>(x_in + i, out.data() + i, j);
        i += done;
        next_block = done == 0 ? i + sorted_block : i;
        if (done != 0) {
          continue;
        }
      }
      T const x = x_in[i];
      if (!(x >= lo && x <= hi)) [[unlikely]] {
        out[i] = outside<Order>(x);
        ++i;
        continue;
      }
      if (misses > threshold) {
        // Scattered input: a block of independent lookups, then the block's
        // values. Every lookup of the block is in flight at once, and each
        // prefetches what its value reads, so the misses overlap instead of
        // following one another. The block goes back to the cursor when its
        // parameters run in order after all.
        Scattered const block = evaluate_scattered<Order>(x_in, i, n, out.data(), j);
        i = block.end;
        misses = block.in_order ? 0 : misses;
        continue;
      }
      std::size_t next = j;
      if (!(x >= k[j] && (x < k[j + 1] || j == last))) {
        bool const step = j < last && x >= k[j + 1] && (j + 1 == last || x < k[j + 2]);
        next = step ? j + 1 : index.find(k, x);
      }
      bool const hit = next == j || next == j + 1;
      misses = hit ? detail::larger(misses - 1, 0) : detail::smaller(misses + 1, 2 * threshold);
      j = next;
      // A run: parameters already in the domain, inside [k[j], end), where
      // end excludes t_max so that the end point stays exact.
      T const run_end = k[j + 1];
      std::size_t e = i;
      // A run, unless the next parameter is already past it (a parameter a
      // segment or fewer: then the run's set-up costs more than it saves).
      if (x < run_end && i + 1 < n && x_in[i + 1] < run_end && x_in[i + 1] >= x) {
        e = run_length(x_in, i, n, k[j], run_end);
      }
      if (e > i) {
        evaluate_run<Order>(points[j], upper[j], k[j], run_end, x_in + i, e - i, out.data() + i);
        i = e;
      } else {
        out[i] = evaluate_in<Order>(j, x);
        ++i;
      }
    }
  }

  static constexpr std::size_t sorted_block = 64;

  // sorted_block parameters from xs that run in order inside [t_min, t_max),
  // from segment j on. Over a few segments, the runs' ends are found all at
  // once, each from a count of the block's parameters below a knot
  // (branch-free and vectorized; finding each run's end from the one before,
  // by galloping and binary search, made a chain of dependent loads and
  // branches a run), and each run goes through the vectorized kernel: the
  // block in order, from knot j to the end of its last segment, puts each run
  // inside its segment. Over more than a segment in four parameters, each
  // parameter on its own (each_in_order). Returns how many it evaluated: the
  // whole block, with j on its last segment, or none (the block is not in
  // order or leaves the domain), and then out is left for the caller.
  template <int Order>
  std::size_t evaluate_sorted_block(T const* xs, vec_type* out, std::size_t& j) const noexcept {
    std::span<T const> const k(knots);
    T const first = xs[0];
    T const last_x = xs[sorted_block - 1];
    if (!(first >= k[j] && first <= last_x && last_x < k.back())) {
      return 0;
    }
    if (!in_order(xs)) {
      return 0;
    }
    std::size_t const j_end = index.find(k, last_x);
    if (j_end - j > sorted_block / 4) {
      each_in_order<Order>([xs](std::size_t b) { return xs[b]; }, sorted_block, out, j);
      return sorted_block;
    }
    std::size_t s = 0;
    std::size_t segment = j;
    for (; segment <= j_end; ++segment) {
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
        evaluate_run<Order>(points[segment], upper[segment], k[segment], k[segment + 1], xs + s,
                            whole_chunks<T>(s, e, sorted_block) - s, out + s);
        s = e;
      }
    }
    j = j_end;
    return sorted_block;
  }

  // True when xs[0 .. sorted_block-1] do not decrease (and none is NaN): a
  // count of the steps down, of fixed length, so that it vectorizes and its
  // loop is predicted (a check of each run, of varying length, mispredicted
  // its exit about twice a run).
  [[nodiscard]] static bool in_order(T const* xs) noexcept {
    std::size_t up = 0;
    for (std::size_t b = 0; b + 1 < sorted_block; ++b) {
      up += static_cast<std::size_t>(xs[b] <= xs[b + 1]);
    }
    return up == sorted_block - 1;
  }

  // Where a scattered block stopped, and whether its segments ran in order
  // (each the one before it or the next).
  struct Scattered {
    std::size_t end;
    bool in_order;
  };

  // Up to 64 parameters from i: their segments first (independent lookups,
  // each prefetching its segment's point, coefficients and knot), then their
  // values. j is left on the block's last segment in the domain.
  template <int Order>
  Scattered evaluate_scattered(T const* x_in, std::size_t i, std::size_t n, vec_type* out,
                               std::size_t& j) const noexcept {
    constexpr std::size_t block = 64;
    constexpr auto outside_domain = std::numeric_limits<std::uint32_t>::max();
    std::array<std::uint32_t, block> segment{};
    std::size_t const m = detail::smaller(block, n - i);
    T const lo = knots.front();
    T const hi = knots.back();
    for (std::size_t b = 0; b < m; ++b) {
      T const x = x_in[i + b];
      if (x >= lo && x <= hi) [[likely]] {
        std::size_t const s = index.find(knots, x);
        prefetch(&points[s]);
        prefetch(&upper[s]);
        prefetch(&knots[s]);
        segment[b] = static_cast<std::uint32_t>(s);
      } else {
        segment[b] = outside_domain;
      }
    }
    std::size_t ordered = 0;
    for (std::size_t b = 0; b < m; ++b) {
      T const x = x_in[i + b];
      std::uint32_t const s = segment[b];
      out[i + b] = s != outside_domain ? evaluate_in<Order>(s, x) : outside<Order>(x);
      ordered += static_cast<std::size_t>(b > 0 && s - segment[b - 1] <= 1);
    }
    if (segment[m - 1] != outside_domain) {
      j = segment[m - 1];
    }
    return {i + m, ordered + 1 >= m};
  }
};

// The construction every curve kind shares: the points checked, laid out
// with the knots (which make_knots writes, or refuses) and the tangents
// (which the tangent rule writes from the core's points and knots, or
// refuses), then the power form and the lookup. A rule taking (core, points,
// first, last) is local: it writes the tangents of points first..last-1
// from `points` (the caller's, equal to the core's) and the core's knots,
// and cannot fail, and the core runs it block by block. Built into a local, so
// a refusal leaves `out` as it was.
template <glm::length_t L, scalar T, glm::qualifier Q, typename MakeKnots, typename Rule>
[[nodiscard]] std::optional<CurveError> build_piecewise(std::span<glm::vec<L, T, Q> const> points,
                                                        bool closed, bool broken,
                                                        MakeKnots&& make_knots, Rule&& rule,
                                                        PiecewiseHermite<L, T, Q>& out) {
  using Core = PiecewiseHermite<L, T, Q>;
  PiecewiseHermite<L, T, Q> core;
  if constexpr (std::is_invocable_v<Rule&, Core&, std::span<glm::vec<L, T, Q> const>, std::size_t,
                                    std::size_t>) {
    // A local rule: the points copied, the tangents and the segments made
    // block by block, with no pass of its own to check the points: they are
    // checked, and the first bad one named, only when something fails.
    if (auto e = check_point_count(points.size(), closed)) {
      return e;
    }
    core.allocate(points.size(), closed ? points.size() : points.size() - 1, broken);
    core.closed = closed;
    std::optional<CurveError> e = make_knots(core.knots);
    if (!e) {
      e = core.finish_in_blocks(points, [&](std::span<glm::vec<L, T, Q> const> from, std::size_t a,
                                            std::size_t b) { rule(core, from, a, b); });
    }
    if (e) {
      if (auto bad = check_finite(points, ErrorCode::point_not_finite)) {
        return bad;
      }
      return e;
    }
  } else {
    if (auto e = check_points(points, closed)) {
      return e;
    }
    core.allocate(points.size(), closed ? points.size() : points.size() - 1, broken);
    core.closed = closed;
    if (auto e = make_knots(core.knots)) {
      return e;
    }
    detail::copy(points.begin(), points.end(), core.points.begin());
    if (auto e = rule(core)) {
      return e;
    }
    if (auto e = core.finish()) {
      return e;
    }
  }
  out = std::move(core);
  return std::nullopt;
}

// make_knots for curves whose caller gives the knots: checked, then copied.
template <scalar T>
[[nodiscard]] auto given_knots(std::span<T const> knots, std::size_t points, bool closed) {
  return [=](std::span<T> out) -> std::optional<CurveError> {
    if (auto e = check_knots(knots, points, closed)) {
      return e;
    }
    detail::copy(knots.begin(), knots.end(), out.begin());
    return std::nullopt;
  };
}

}  // namespace detail
CRSPLINE_NAMESPACE_END
