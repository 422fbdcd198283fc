/// @file
/// @brief Edits with local update: set, insert or erase one point of a curve whose tangent
/// rule reads only the neighbours, recomputing only the tangents and segments it changes.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <vector>

#include "../concepts.hpp"
#include "../config.hpp"
#include "../error.hpp"
#include "algorithm.hpp"
#include "catmull_rom.hpp"
#include "memory.hpp"
#include "piecewise_hermite.hpp"
#include "segment_lookup.hpp"
#include "vec_math.hpp"

CRSPLINE_NAMESPACE_BEGIN
namespace detail {

enum class Edit { set, insert, erase };

// One edit of point i. Key-frame curves (`keyed`) gain or lose the knot
// `knot` with the point; points-only curves recompute the knot steps the
// edit changes from the points by `alpha` (the rest of the knots shift with
// them), as make_knots would. tangent(core, j) rewrites tangent j by the
// curve's rule from its neighbours. The edit is made in place and checked
// as a fresh build checks; a refusal undoes it exactly.
template <glm::length_t L, scalar T, glm::qualifier Q, typename Tangent>
[[nodiscard]] std::optional<CurveError> edit_point(PiecewiseHermite<L, T, Q>& core, Edit edit,
                                                   std::size_t i, glm::vec<L, T, Q> const& p,
                                                   bool keyed, T knot, T alpha,
                                                   Tangent const& tangent) {
  using vec_type = glm::vec<L, T, Q>;
  std::size_t const n = core.points().size();
  bool const closed = core.closed();
  std::size_t const needed = closed ? 3 : 2;
  if (edit == Edit::insert ? i > n : i >= n) {
    return CurveError{ErrorCode::point_index_out_of_range, i, n, 0};
  }
  if (edit == Edit::insert && n + 1 > std::numeric_limits<std::uint32_t>::max() - 1) {
    return CurveError{ErrorCode::too_many_points, std::numeric_limits<std::uint32_t>::max() - 1,
                      n + 1, 0};
  }
  if (edit == Edit::erase && n - 1 < needed) {
    return CurveError{ErrorCode::too_few_points, needed, n - 1, 0};
  }
  if (edit != Edit::erase) {
    glm::length_t const c = first_non_finite(p);
    if (c != L) {
      return CurveError{ErrorCode::point_not_finite, i, static_cast<std::size_t>(c),
                        static_cast<double>(p[c])};
    }
  }
  if (keyed && edit == Edit::insert) {
    std::span<T const> const k = core.knots();
    if (!std::isfinite(knot)) {
      return CurveError{ErrorCode::knot_not_finite, i, 0, static_cast<double>(knot)};
    }
    bool const has_lower = i > 0;
    bool const has_upper = i < k.size();
    if ((has_lower && !(knot > k[i - 1])) || (has_upper && !(k[i] > knot))) {
      // The knot as the caller passed it, and the neighbours' it must lie between.
      CurveError e{ErrorCode::insert_knot_out_of_order, i,
                   has_lower && has_upper ? 0u : (has_lower ? 2u : 1u), static_cast<double>(knot)};
      e.lower = has_lower ? static_cast<double>(k[i - 1]) : 0.0;
      e.upper = has_upper ? static_cast<double>(k[i]) : 0.0;
      return e;
    }
  }

  // The segment that comes or goes: an open curve's first (point 0) or last
  // (the end point) one, otherwise the one that starts at point i.
  std::size_t const seg = closed ? i : detail::smaller(i, edit == Edit::insert ? n - 1 : n - 2);
  bool const knots_move = !keyed && (edit != Edit::set || alpha != T(0));
  // Uniform knots are 0, 1, 2, ... again after any edit; others are kept to undo the shift.
  bool const uniform = !keyed && alpha == T(0);
  Buffer<T> old_knots;
  if (knots_move && !uniform) {
    old_knots.assign(core.knots().begin(), core.knots().end());
  }
  struct Removed {
    vec_type point, tangent, in_tangent;
    T knot;
  } removed{};
  vec_type const old_point = edit == Edit::set ? core.points()[i] : vec_type(T(0));
  bool reallocated = false;
  if (edit == Edit::insert) {
    reallocated = core.insert_slot(i, seg);
    core.writable_points()[i] = p;
    if (keyed) {
      core.writable_knots()[i] = knot;
    }
  } else if (edit == Edit::erase) {
    removed = {core.points()[i], core.tangents()[i], core.in_tangents()[i], core.knots()[i]};
    core.erase_slot(i, seg);
  } else {
    core.writable_points()[i] = p;
  }
  std::size_t const m = core.points().size();
  std::size_t const count = core.segment_count();
  std::span<T> const knots = core.writable_knots();

  // Point j's index if it exists (wrapping round a loop); m otherwise.
  auto const wrap = [&](std::ptrdiff_t j) -> std::size_t {
    auto const size = static_cast<std::ptrdiff_t>(m);
    if (closed) {
      return static_cast<std::size_t>((j % size + size) % size);
    }
    return j >= 0 && j < size ? static_cast<std::size_t>(j) : m;
  };
  auto const at = static_cast<std::ptrdiff_t>(i);
  // The tangents the edit changes; an erase's point i is the old point i + 1.
  std::array<std::size_t, 3> changed{wrap(at - 1), wrap(at), wrap(at + 1)};
  std::size_t const changed_count = edit == Edit::erase ? 2 : 3;
  // The segments on either side of each: (j - 1, j), the interval before and after.
  std::array<std::size_t, 6> segments{};
  std::size_t segment_count = 0;
  for (std::size_t c = 0; c < changed_count; ++c) {
    if (changed[c] == m) {
      continue;
    }
    auto const j = static_cast<std::ptrdiff_t>(changed[c]);
    for (std::size_t s : {wrap(j - 1), changed[c]}) {
      if (s < count && detail::find(segments.begin(), segments.begin() + segment_count, s) ==
                           segments.begin() + segment_count) {
        segments[segment_count++] = s;
      }
    }
  }
  std::array<vec_type, 3> saved_tangents{};
  for (std::size_t c = 0; c < changed_count; ++c) {
    if (changed[c] != m) {
      saved_tangents[c] = core.tangents()[changed[c]];
    }
  }

  // The Hermite data restored exactly, then the segments near i made from it
  // again (a segment's power form is a function of its Hermite data).
  auto const undo = [&] {
    std::span<vec_type> const tangents = core.writable_tangents();
    for (std::size_t c = 0; c < changed_count; ++c) {
      if (changed[c] != m) {
        tangents[changed[c]] = saved_tangents[c];
      }
    }
    if (edit == Edit::insert) {
      core.erase_slot(i, seg);
    } else if (edit == Edit::erase) {
      core.insert_slot(i, seg);  // into the room the erase left: no allocation
      core.writable_points()[i] = removed.point;
      core.writable_tangents()[i] = removed.tangent;
      core.writable_in_tangents()[i] = removed.in_tangent;
      core.writable_knots()[i] = removed.knot;
    } else {
      core.writable_points()[i] = old_point;
    }
    std::span<T> const k = core.writable_knots();
    if (knots_move && uniform) {
      for (std::size_t j = 0; j < k.size(); ++j) {
        k[j] = T(j);
      }
    } else if (knots_move) {
      detail::copy(old_knots.begin(), old_knots.end(), k.begin());
    }
    std::size_t const restored = core.segment_count();
    for (std::ptrdiff_t d = -3; d <= 3; ++d) {
      auto const j = static_cast<std::ptrdiff_t>(i) + d;
      if (closed || (j >= 0 && static_cast<std::size_t>(j) < restored)) {
        auto const r = static_cast<std::ptrdiff_t>(restored);
        core.rewrite_segment(static_cast<std::size_t>((j % r + r) % r));
      }
    }
    core.reindex();
  };

  if (knots_move) {
    knots[0] = T(0);  // where points-only knots start, even when point 0 goes
    // Intervals (new numbering) whose step the edit changes; the others keep
    // theirs, read from the old knots.
    std::size_t const before = wrap(at - 1);
    auto const is_changed = [&](std::size_t j) {
      return j == before || (edit != Edit::erase && j == i);
    };
    auto const old_interval = [&](std::size_t j) {
      if (edit == Edit::insert) {
        return j < i ? j : j - 1;
      }
      return edit == Edit::erase && j >= i ? j + 1 : j;
    };
    std::size_t const first = i == 0 ? 0 : i - 1;
    if (uniform) {
      // Exact integers this far, as make_knots writes them; past that it refuses.
      if (count >= (std::size_t(1) << (std::numeric_limits<T>::digits - 1))) {
        undo();
        return CurveError{ErrorCode::knot_precision_lost, count,
                          static_cast<std::size_t>(std::numeric_limits<T>::digits),
                          static_cast<double>(count - 1)};
      }
      for (std::size_t j = first; j <= count; ++j) {
        knots[j] = T(j);
      }
    }
    std::span<vec_type const> const points = core.points();
    for (std::size_t j = first; j < count && !uniform; ++j) {
      std::size_t const next = j + 1 == m ? 0 : j + 1;
      T step(1);
      std::optional<CurveError> e;
      if (is_changed(j)) {
        e = checked_knot_step(points, j, next, alpha, step);
      } else {
        std::size_t const o = old_interval(j);
        step = old_knots[o + 1] - old_knots[o];
      }
      if (!e) {
        e = append_knot(points, knots, j, next, step, false);
      }
      if (e) {
        undo();
        return e;
      }
    }
  }
  if (!KnotIndex<T>::spans(core.knots())) {
    undo();
    return CurveError{ErrorCode::not_representable, count - 1, 0, 0};
  }
  for (std::size_t c = 0; c < changed_count; ++c) {
    if (changed[c] != m) {
      tangent(core, changed[c]);
    }
  }
  for (std::size_t s = 0; s < segment_count; ++s) {
    if (auto e = core.check_segments(segments[s], 1)) {
      undo();
      return e;
    }
  }
  for (std::size_t s = 0; s < segment_count; ++s) {
    core.rewrite_segment(segments[s]);
  }
  // The lookup: in place where only an interior knot came or went (key
  // frames), rebuilt where the knots moved.
  bool const interior = i > 0 && i < core.knots().size() - (edit == Edit::insert ? 1 : 0);
  bool updated = false;
  if (keyed && interior && !reallocated && edit == Edit::insert) {
    updated = core.index().insert_interior(core.knots(), i);
  } else if (keyed && interior && edit == Edit::erase) {
    updated = core.index().erase_interior(core.knots(), removed.knot);
  }
  if (!updated && (edit != Edit::set || knots_move)) {
    core.reindex(uniform &&
                 core.knots().size() < (std::size_t(1) << std::numeric_limits<T>::digits));
  }
  return std::nullopt;
}

}  // namespace detail
CRSPLINE_NAMESPACE_END
