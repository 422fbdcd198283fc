/// @file
/// @brief The storage of a piecewise cubic Hermite curve: one table of sections (points,
/// tangents, power form, knots, lookup) in one allocation, from which allocation, copy,
/// move, growth and the slot edits all follow.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <new>
#include <span>
#include <type_traits>
#include <utility>

#include "../concepts.hpp"
#include "../config.hpp"
#include "../options.hpp"
#include "algorithm.hpp"
#include "memory.hpp"
#include "segment_lookup.hpp"

CRSPLINE_NAMESPACE_BEGIN
namespace detail {

// How a curve holds what evaluation reads. `in_cache`: besides the Hermite
// data, each segment's power coefficients a1..a3 and a lookup grid of two
// buckets a segment, each with a copy of its knot (80 bytes a segment for
// vec3 float): the fewest operations a query. `compact`: the Hermite data
// only (points, tangents, knots) and a lookup of 4 bytes a segment (32 bytes
// a segment for vec3 float): the fewest bytes a query reads, which decide
// the speed once a curve outgrows the caches. Both evaluate the same
// coefficients (hermite_to_power), made at build or at evaluation.
enum class Layout : std::uint8_t { in_cache, compact };

// Curves of this many points and more take the compact layout. Chosen by
// measurement (bench/README.md, "The core"): where the tangents must be
// read, the in-cache layout is as fast or faster at every size for single
// calls, and the compact one as fast for batches past the caches, so the
// threshold is the size from which a curve holds at most 32 bytes a point.
// (A uniform curve that evaluates from its points alone is faster compact
// from 65,536 points on.)
inline constexpr std::size_t compact_from_points = 65536;

[[nodiscard]] constexpr Layout layout_for(std::size_t points) noexcept {
  return points >= compact_from_points ? Layout::compact : Layout::in_cache;
}

// The sections, in the order they are laid out. A section is present or not
// (in_tangents only on a curve with broken tangents, power and grid only in
// the in-cache layout, starts only in the compact one, modes only on a curve
// with per-key interpolation) and has one element per point, segment, knot
// or lookup bucket.
enum class Section : std::uint8_t {
  points,
  tangents,
  in_tangents,
  power,
  knots,
  grid,
  starts,
  modes
};
inline constexpr std::size_t section_count = 8;

enum class Per : std::uint8_t { point, segment, knot, grid_bucket, start_bucket };

// What a storage holds: its point and segment counts (segments = points for
// a loop, points - 1 open), whether the tangents are broken, the layout, and
// whether each segment has its own interpolation.
struct Shape {
  std::size_t points = 0;
  std::size_t segments = 0;
  bool broken = false;
  Layout layout = Layout::in_cache;
  bool moded = false;
};

template <glm::length_t L, scalar T, glm::qualifier Q>
class HermiteStorage {
 public:
  using vec_type = glm::vec<L, T, Q>;
  using Power = std::array<vec_type, 3>;  // a1, a2, a3 of a segment (a0 is its point)
  using Bucket = typename KnotIndex<T>::Bucket;

 private:
  // The table: what each section has one element per, and (element) its
  // element type.
  static constexpr std::array<Per, section_count> per{
      Per::point, Per::point,       Per::point,        Per::segment,
      Per::knot,  Per::grid_bucket, Per::start_bucket, Per::segment};

 public:
  template <Section S>
  using element = std::conditional_t<
      S == Section::power, Power,
      std::conditional_t<
          S == Section::knots, T,
          std::conditional_t<S == Section::grid, Bucket,
                             std::conditional_t<S == Section::starts, std::uint32_t,
                                                std::conditional_t<S == Section::modes,
                                                                   Interpolation, vec_type>>>>>;

  HermiteStorage() = default;
  ~HermiteStorage() = default;

  // Room for `room` points (at least shape.points), so that inserts up to
  // it move nothing to a new block; the elements are left for the caller to
  // write.
  explicit HermiteStorage(Shape const& shape, std::size_t room = 0) : shape_(shape) {
    room_ = detail::larger(room, shape.points);
    // Sections on max_align_t, or, in a block that builds stream to memory,
    // on cache lines, so that streaming stores write whole lines.
    std::array<std::size_t, section_count> offset{};
    auto const lay_out = [&](std::size_t align) {
      std::size_t total = 0;
      for_each_section([&](auto section) {
        constexpr Section S = decltype(section)::value;
        if (present(S)) {
          offset[index(S)] = total;
          total += (room_for(S) * sizeof(element<S>) + align - 1) / align * align;
        }
      });
      return total;
    };
    std::size_t align = least;
    std::size_t total = lay_out(align);
    if (total >= stream_bytes) {
      align = line;
      total = lay_out(align);
    }
    // A block that huge pages back starts on one.
    bool const huge = total >= huge_page_bytes;
    block_ = ByteBlock(total, huge ? huge_page : align);
    std::byte* const base = block_.get();
    if (huge) {
      advise_huge_block(base, total);
    }
    for_each_section([&](auto section) {
      constexpr Section S = decltype(section)::value;
      if (present(S)) {
        at_[index(S)] = start_lifetimes<element<S>>(base + offset[index(S)], room_for(S));
      }
    });
  }

  // A copy holds the same elements with no room to spare.
  HermiteStorage(HermiteStorage const& other) {
    if (!other.empty()) {
      *this = HermiteStorage(other.shape_);
      copy_sections(other, *this);
    }
  }

  HermiteStorage(HermiteStorage&& other) noexcept
      : block_(std::move(other.block_)),
        at_(std::exchange(other.at_, {})),
        shape_(std::exchange(other.shape_, {})),
        room_(std::exchange(other.room_, 0)) {}

  HermiteStorage& operator=(HermiteStorage const& other) {
    if (this != &other) {
      *this = HermiteStorage(other);
    }
    return *this;
  }

  HermiteStorage& operator=(HermiteStorage&& other) noexcept {
    if (this != &other) {
      block_ = std::move(other.block_);
      at_ = std::exchange(other.at_, {});
      shape_ = std::exchange(other.shape_, {});
      room_ = std::exchange(other.room_, 0);
    }
    return *this;
  }

  [[nodiscard]] Shape const& shape() const noexcept { return shape_; }
  [[nodiscard]] bool empty() const noexcept { return !block_; }

  // Section S's elements (empty when it is absent).
  template <Section S>
  [[nodiscard]] std::span<element<S>> get() noexcept {
    return {static_cast<element<S>*>(at_[index(S)]), present(S) ? size(S) : 0};
  }
  template <Section S>
  [[nodiscard]] std::span<element<S> const> get() const noexcept {
    return {static_cast<element<S> const*>(at_[index(S)]), present(S) ? size(S) : 0};
  }

  // Opens a slot for point i, knot i and segment s, moving what follows one
  // on; the slots hold stale values for the caller to write, and the lookup
  // sections their old elements (the caller rebuilds or updates the lookup).
  // Moves to a block with half as much room again when the room is used up,
  // and then says so. Nothing changes if that allocation fails.
  bool insert_slot(std::size_t i, std::size_t s) {
    bool const grow = shape_.points + 1 > room_;
    if (grow) {
      HermiteStorage bigger(shape_, shape_.points + shape_.points / 2 + 1);
      copy_sections(*this, bigger);
      *this = std::move(bigger);
    }
    shift(true, i, s);
    return grow;
  }

  // Closes the slot of point i, knot i and segment s: insert_slot's inverse.
  void erase_slot(std::size_t i, std::size_t s) noexcept { shift(false, i, s); }

 private:
  static constexpr std::size_t line = 64;
  static constexpr std::size_t least = alignof(std::max_align_t);
  static_assert(alignof(vec_type) <= least && alignof(Bucket) <= least && line % least == 0);

  static constexpr std::size_t index(Section s) noexcept { return static_cast<std::size_t>(s); }

  // Calls f(std::integral_constant<Section, S>{}) for every section S, in order.
  template <typename F>
  static void for_each_section(F&& f) {
    for_each_section(f, std::make_index_sequence<section_count>());
  }
  template <typename F, std::size_t... S>
  static void for_each_section(F& f, std::index_sequence<S...> /*sections*/) {
    (f(std::integral_constant<Section, static_cast<Section>(S)>{}), ...);
  }

  [[nodiscard]] bool present(Section s) const noexcept {
    switch (s) {
      case Section::in_tangents:
        return shape_.broken;
      case Section::power:
      case Section::grid:
        return shape_.layout == Layout::in_cache;
      case Section::starts:
        return shape_.layout == Layout::compact;
      case Section::modes:
        return shape_.moded;
      default:
        return true;
    }
  }

  // Elements of a section for `points` points and `segments` segments.
  static std::size_t count(Per p, std::size_t points, std::size_t segments) noexcept {
    switch (p) {
      case Per::point:
        return points;
      case Per::segment:
        return segments;
      case Per::knot:
        return segments + 1;
      case Per::grid_bucket:
        return KnotIndex<T>::bucket_count(segments);
      case Per::start_bucket:
      default:
        return KnotIndex<T>::start_count(segments);
    }
  }
  [[nodiscard]] std::size_t size(Section s) const noexcept {
    return count(per[index(s)], shape_.points, shape_.segments);
  }
  [[nodiscard]] std::size_t room_for(Section s) const noexcept {
    return count(per[index(s)], room_, shape_.segments + (room_ - shape_.points));
  }

  // Starts the lifetime of count objects of type U at `bytes` (default
  // initialization: nothing is written for these trivial types).
  template <typename U>
  [[nodiscard]] static void* start_lifetimes(std::byte* bytes, std::size_t count) noexcept {
    static_assert(std::is_trivially_copyable_v<U> && std::is_trivially_destructible_v<U>);
    for (std::size_t i = 0; i < count; ++i) {
      ::new (static_cast<void*>(bytes + i * sizeof(U))) U;
    }
    return std::launder(reinterpret_cast<U*>(bytes));
  }

  // Every section `from` and `to` both hold, element by element, as far as
  // `from` has elements (`to` has room for them).
  static void copy_sections(HermiteStorage const& from, HermiteStorage& to) noexcept {
    for_each_section([&](auto section) {
      constexpr Section S = decltype(section)::value;
      std::span<element<S> const> const in = from.get<S>();
      if (to.present(S)) {
        detail::copy(in.begin(), in.end(), static_cast<element<S>*>(to.at_[index(S)]));
      }
    });
  }

  // One more (open) or one fewer point, knot and segment, the per-point
  // sections shifted at i, the knots at i and the segments at s.
  void shift(bool open, std::size_t i, std::size_t s) noexcept {
    Shape const before = shape_;
    shape_.points = open ? before.points + 1 : before.points - 1;
    shape_.segments = open ? before.segments + 1 : before.segments - 1;
    for_each_section([&](auto section) {
      constexpr Section S = decltype(section)::value;
      constexpr Per p = per[index(S)];
      if (!present(S) || p == Per::grid_bucket || p == Per::start_bucket) {
        return;
      }
      auto* const data = static_cast<element<S>*>(at_[index(S)]);
      std::size_t const at = p == Per::segment ? s : i;
      std::size_t const old_size = count(p, before.points, before.segments);
      if (open) {
        detail::copy_backward(data + at, data + old_size, data + old_size + 1);
      } else {
        detail::copy(data + at + 1, data + old_size, data + at);
      }
    });
  }

  ByteBlock block_;
  std::array<void*, section_count> at_{};
  Shape shape_;
  std::size_t room_ = 0;
};

}  // namespace detail
CRSPLINE_NAMESPACE_END
