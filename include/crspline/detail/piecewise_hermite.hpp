/// @file
/// @brief The evaluation core every curve kind shares: a piecewise cubic Hermite curve's
/// storage, its segment lookup, and the small API its builders and edits write through.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <utility>

#include "../concepts.hpp"
#include "../config.hpp"
#include "../error.hpp"
#include "../options.hpp"
#include "glm_vectors.hpp"
#include "hermite_evaluate.hpp"
#include "hermite_storage.hpp"
#include "power_form.hpp"
#include "segment_lookup.hpp"
#include "vec_math.hpp"

CRSPLINE_NAMESPACE_BEGIN
namespace detail {

// What a tangent rule reads and writes: the curve's points (a local rule
// reads its own `from` instead, which the points are copied from block by
// block) and knots, the tangents leaving and arriving at each point
// (in_tangents is tangents itself unless the curve has broken tangents), and
// each segment's interpolation (empty unless the curve has per-key modes).
template <glm::length_t L, scalar T, glm::qualifier Q>
struct TangentSlots {
  std::span<glm::vec<L, T, Q> const> points;
  std::span<T const> knots;
  std::span<glm::vec<L, T, Q>> tangents;
  std::span<glm::vec<L, T, Q>> in_tangents;
  std::span<Interpolation> modes;
};

// A piecewise cubic Hermite curve: its storage (hermite_storage.hpp), the
// view evaluation reads (hermite_evaluate.hpp, batch_evaluate.hpp), and
// the writes construction and edits make. The data is private: points,
// tangents and knots are written through the writable_ spans, segments
// through rewrite_segment, slots through insert_slot and erase_slot, and
// the lookup through reindex.
template <glm::length_t L, scalar T, glm::qualifier Q>
class PiecewiseHermite {
 public:
  using vec_type = glm::vec<L, T, Q>;
  using View = HermiteView<L, T, Q>;
  using Storage = HermiteStorage<L, T, Q>;
  using Power = typename Storage::Power;

  // An empty core, which evaluates to NaN.
  PiecewiseHermite() = default;

  // Room for a curve of `shape` (and `room` points), values unwritten.
  PiecewiseHermite(Shape const& shape, bool closed, std::size_t room = 0) : storage_(shape, room) {
    view_.closed = closed;
    bind();
  }

  // A copy holds no room to spare, so an index grown by in-place edits
  // (more buckets than its segments' count) is built afresh.
  PiecewiseHermite(PiecewiseHermite const& other) : storage_(other.storage_), view_(other.view_) {
    bind();
    if (!view_.index.unit() && !view_.knots.empty() &&
        view_.index.bucket_total() != storage_.template get<Section::grid>().size() +
                                          storage_.template get<Section::starts>().size()) {
      reindex();
    }
  }
  // The views move with the storage's block; the source is left empty.
  PiecewiseHermite(PiecewiseHermite&& other) noexcept
      : storage_(std::move(other.storage_)), view_(std::exchange(other.view_, {})) {}
  PiecewiseHermite& operator=(PiecewiseHermite const& other) {
    if (this != &other) {
      *this = PiecewiseHermite(other);
    }
    return *this;
  }
  PiecewiseHermite& operator=(PiecewiseHermite&& other) noexcept {
    if (this != &other) {
      storage_ = std::move(other.storage_);
      view_ = std::exchange(other.view_, {});
    }
    return *this;
  }
  ~PiecewiseHermite() = default;

  [[nodiscard]] View const& view() const noexcept { return view_; }

  [[nodiscard]] std::span<vec_type const> points() const noexcept { return view_.points; }
  [[nodiscard]] std::span<vec_type const> tangents() const noexcept { return view_.tangents; }
  [[nodiscard]] std::span<vec_type const> in_tangents() const noexcept { return view_.in_tangents; }
  [[nodiscard]] std::span<T const> knots() const noexcept { return view_.knots; }
  [[nodiscard]] bool closed() const noexcept { return view_.closed; }
  [[nodiscard]] bool broken() const noexcept { return storage_.shape().broken; }
  [[nodiscard]] Layout layout() const noexcept { return storage_.shape().layout; }
  [[nodiscard]] Extrapolation before() const noexcept { return view_.before; }
  [[nodiscard]] Extrapolation after() const noexcept { return view_.after; }
  [[nodiscard]] std::size_t segment_count() const noexcept { return view_.segment_count(); }
  [[nodiscard]] T t_min() const noexcept {
    return view_.knots.empty() ? quiet_nan<T>() : view_.knots.front();
  }
  [[nodiscard]] T t_max() const noexcept {
    return view_.knots.empty() ? quiet_nan<T>() : view_.knots.back();
  }

  // The segment holding x after clamping or wrapping it into the domain.
  [[nodiscard]] std::size_t find_segment(T x) const noexcept {
    if (view_.knots.empty()) {
      return 0;
    }
    return view_.index.find(view_.knots,
                            into_domain(x, view_.knots.front(), view_.knots.back(), view_.closed));
  }

  // ---- Writes: construction and edits ---------------------------------------

  [[nodiscard]] std::span<vec_type> writable_points() noexcept {
    return storage_.template get<Section::points>();
  }
  [[nodiscard]] std::span<vec_type> writable_tangents() noexcept {
    return storage_.template get<Section::tangents>();
  }
  [[nodiscard]] std::span<vec_type> writable_in_tangents() noexcept {
    return broken() ? storage_.template get<Section::in_tangents>() : writable_tangents();
  }
  [[nodiscard]] std::span<T> writable_knots() noexcept {
    return storage_.template get<Section::knots>();
  }
  [[nodiscard]] TangentSlots<L, T, Q> slots() noexcept {
    return {view_.points, view_.knots, writable_tangents(), writable_in_tangents(),
            storage_.template get<Section::modes>()};
  }
  [[nodiscard]] std::span<Interpolation const> modes() const noexcept { return view_.modes; }

  void set_extrapolation(Extrapolation before, Extrapolation after) noexcept {
    view_.before = before;
    view_.after = after;
  }

  // Says that the tangents are the uniform Catmull-Rom rule's with this
  // kappa (HermiteView::neighbour_kappa), where the knots are 0, 1, 2, ...
  // and the curve has neither broken tangents nor modes; NaN says nothing.
  void set_neighbour_rule(T kappa) noexcept {
    bool const applies = view_.index.unit() && !broken() && view_.modes.empty();
    view_.neighbour_kappa = applies ? kappa : quiet_nan<T>();
  }

  // Segment j's power coefficients from the points `from` (equal to the
  // curve's, or about to be copied into it), its tangents and knots, into u.
  // Axis by axis, each value stored as it is made: from whole vectors GCC
  // packed the nine results into one register, stored it on the stack and
  // reloaded it in pieces (a store-forwarding stall per segment).
  void make_power(std::span<vec_type const> from, std::size_t j, Power& u) const noexcept {
    if (view_.mode(j) != Interpolation::cubic) [[unlikely]] {
      u = moded_power(view_, from, j);
      return;
    }
    using axis = glm::vec<1, T, Q>;
    std::size_t const next = view_.next(j);
    T const h = view_.knots[j + 1] - view_.knots[j];
    for (glm::length_t c = 0; c < L; ++c) {
      PowerSegment<1, T, Q> const a =
          hermite_to_power(axis(from[j][c]), axis(h * view_.tangents[j][c]), axis(from[next][c]),
                           axis(h * view_.in_tangents[next][c]));
      for (std::size_t k = 0; k < 3; ++k) {
        u[k][c] = a[k + 1].x;
      }
    }
  }

  // Segment j's power coefficients made anew from its Hermite data, where
  // the layout holds them.
  void rewrite_segment(std::size_t j) noexcept {
    if (layout() == Layout::in_cache) {
      make_power(view_.points, j, storage_.template get<Section::power>()[j]);
    }
  }

  // The power section, written by a build (empty in the compact layout).
  [[nodiscard]] std::span<Power> writable_power() noexcept {
    return storage_.template get<Section::power>();
  }

  // Opens (insert) or closes (erase) the slot of point i, knot i and
  // segment s; insert says whether the storage moved to a larger block.
  // The lookup is left for reindex (or the index's own in-place update).
  bool insert_slot(std::size_t i, std::size_t s) {
    bool const moved = storage_.insert_slot(i, s);
    bind();
    return moved;
  }
  void erase_slot(std::size_t i, std::size_t s) noexcept {
    storage_.erase_slot(i, s);
    bind();
  }

  // The lookup built afresh over the knots, in the layout's form (none when
  // the caller knows the knots are 0, 1, 2, ...).
  void reindex(bool known_integers = false) noexcept {
    if (layout() == Layout::in_cache) {
      view_.index =
          KnotIndex<T>(view_.knots, storage_.template get<Section::grid>(), known_integers);
    } else {
      view_.index =
          KnotIndex<T>(view_.knots, storage_.template get<Section::starts>(), known_integers);
    }
  }
  [[nodiscard]] KnotIndex<T>& index() noexcept { return view_.index; }

  // The exact test, segment by segment, naming the first that fails: `count`
  // segments from `first` on (wrapping round a loop): every value finite, and
  // every derivative order representable on the segment.
  [[nodiscard]] std::optional<CurveError> check_segments(std::size_t first,
                                                         std::size_t count) const noexcept {
    std::size_t const segments = segment_count();
    for (std::size_t step = 0; step < count; ++step) {
      std::size_t const j = (first + step) % segments;
      std::array<vec_type, 4> const c = controls(view_, j);
      if (!all_finite(c[1]) || !all_finite(c[3]) || !all_finite(view_.tangents[j]) ||
          !all_finite(view_.in_tangents[view_.next(j)])) {
        return CurveError{ErrorCode::not_representable, j, 0, 0};
      }
      if (!derivatives_representable(hermite_to_power(c[0], c[1], c[2], c[3]),
                                     view_.knots[j + 1] - view_.knots[j])) {
        return CurveError{ErrorCode::not_representable, j, 0, 0};
      }
    }
    return std::nullopt;
  }

 private:
  // The view's spans from the storage (after it was made, copied or moved).
  void bind() noexcept {
    view_.points = storage_.template get<Section::points>();
    view_.tangents = storage_.template get<Section::tangents>();
    view_.in_tangents = broken() ? storage_.template get<Section::in_tangents>() : view_.tangents;
    view_.power = storage_.template get<Section::power>();
    view_.knots = storage_.template get<Section::knots>();
    view_.modes = storage_.template get<Section::modes>();
    view_.index.rebind(storage_.template get<Section::grid>().data(),
                       storage_.template get<Section::starts>().data());
  }

  Storage storage_;
  View view_;
};

}  // namespace detail
CRSPLINE_NAMESPACE_END
