/// @file
/// @brief Construction every curve kind shares: the points checked and laid out with the
/// knots and tangents a rule makes, the power form (in the in-cache layout), the checks and
/// the lookup. Tangent rules are local (`local_tangent_rule`) or global (`global_tangent_rule`).
#pragma once

#include <array>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <limits>
#include <optional>
#include <span>
#include <type_traits>
#include <utility>

#include "../concepts.hpp"
#include "../config.hpp"
#include "../error.hpp"
#include "algorithm.hpp"
#include "glm_vectors.hpp"
#include "hermite_storage.hpp"
#include "memory.hpp"
#include "piecewise_hermite.hpp"
#include "segment_lookup.hpp"
#include "validation.hpp"
#include "vec_math.hpp"

CRSPLINE_NAMESPACE_BEGIN
namespace detail {

// A local rule writes the tangents of points first..last-1 from the points
// `from` (the caller's, which the core's are copied from) and the knots,
// reading only neighbours, and cannot fail: the core runs it block by block.
template <typename Rule, glm::length_t L, typename T, glm::qualifier Q>
concept local_tangent_rule = std::invocable < Rule&,
        TangentSlots<L, T, Q>
const&, std::span<glm::vec<L, T, Q> const>, std::size_t, std::size_t > ;

// A global rule writes every tangent at once from the core's points and
// knots (a tridiagonal solve, the caller's list), and may refuse.
template <typename Rule, glm::length_t L, typename T, glm::qualifier Q>
concept global_tangent_rule =
    std::is_invocable_r_v<std::optional<CurveError>, Rule&, TangentSlots<L, T, Q> const&>;

// A bound from four branch-free reductions that, when finite, shows every
// segment passes check_segments: the power coefficients are at most 6 (P + M)
// in magnitude (points up to P, Hermite tangents h t up to M) and their
// derivative bounds at most 36 (P + M) / h^3; 64 leaves room for rounding.
// Gathered over ranges of points, in any order.
template <glm::length_t L, scalar T, glm::qualifier Q>
struct Fit {
  T point = T(0);    // the largest point coordinate, NaN or infinity if any is
  T tangent = T(0);  // the same for the tangents
  T h_min = std::numeric_limits<T>::infinity();
  T h_max = T(0);

  // Points and tangents first..last-1, and the knot steps that start there.
  // The points from `from` (equal to the core's).
  void add(HermiteView<L, T, Q> const& v, std::span<glm::vec<L, T, Q> const> from,
           std::size_t first, std::size_t last) noexcept {
    static_assert(sizeof(glm::vec<L, T, Q>) == L * sizeof(T));
    std::size_t const size = (last - first) * L;
    merge(point, largest_magnitude(&from[first][0], size));
    merge(tangent, largest_magnitude(&v.tangents[first][0], size));
    if (v.in_tangents.data() != v.tangents.data()) {
      merge(tangent, largest_magnitude(&v.in_tangents[first][0], size));
    }
    // Four independent minima and maxima: one chain of each is bound by the
    // latency of a max, four by its throughput.
    std::array<T, 4> lo{};
    std::array<T, 4> hi{};
    lo.fill(std::numeric_limits<T>::infinity());
    std::size_t const end = detail::smaller(last, v.knots.size() - 1);
    std::size_t j = first;
    for (; j + 4 <= end; j += 4) {
      for (std::size_t k = 0; k < 4; ++k) {
        T const h = v.knots[j + k + 1] - v.knots[j + k];
        lo[k] = smaller(h, lo[k]);
        hi[k] = larger(h, hi[k]);
      }
    }
    for (; j < end; ++j) {
      T const h = v.knots[j + 1] - v.knots[j];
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

// Writes the segments between points first and last - 1 (and a loop's
// closing segment when last is the end) into the power section, from the
// points `from`, and copies points copy_first..last-1 from `from`. Past
// stream_bytes both go out with streaming stores, 16 segments at a time (a
// whole number of cache lines for float and double) made in a buffer, so
// that the stores and the arithmetic overlap; the caller fences
// (stream_fence) after the last. In the compact layout only the points.
template <glm::length_t L, scalar T, glm::qualifier Q>
void write_block(PiecewiseHermite<L, T, Q>& core, std::span<glm::vec<L, T, Q> const> from,
                 std::size_t first, std::size_t last, std::size_t copy_first,
                 bool stream) noexcept {
  using Power = typename PiecewiseHermite<L, T, Q>::Power;
  std::span<glm::vec<L, T, Q>> const points = core.writable_points();
  std::span<Power> const power = core.writable_power();
  std::size_t const n = points.size();
  std::size_t const end = last == n && core.closed() ? n : last - 1;  // segments first..end-1
  auto const copy_points = [&](std::size_t a, std::size_t b) {
    if (b <= a) {
      return;
    }
    if (stream) {
      stream_copy(&points[a], &from[a], (b - a) * sizeof(from[0]));
    } else {
      detail::copy(from.begin() + static_cast<std::ptrdiff_t>(a),
                   from.begin() + static_cast<std::ptrdiff_t>(b),
                   points.begin() + static_cast<std::ptrdiff_t>(a));
    }
  };
  if (power.empty()) {
    copy_points(copy_first, last);
    return;
  }
  if (!stream) {
    for (std::size_t j = first; j < end; ++j) {
      core.make_power(from, j, power[j]);
    }
    copy_points(copy_first, last);
    return;
  }
  constexpr std::size_t chunk = 16;
  std::array<Power, chunk> buffer;
  std::size_t copied = copy_first;
  for (std::size_t j = first; j < end;) {
    // Chunks on multiples of 16, whose records start on a line.
    std::size_t const m = detail::smaller(chunk - j % chunk, end - j);
    for (std::size_t k = 0; k < m; ++k) {
      core.make_power(from, j + k, buffer[k]);
    }
    stream_copy(&power[j], buffer.data(), m * sizeof(buffer[0]));
    j += m;
    std::size_t const to = detail::smaller(j, last);
    copy_points(copied, to);
    copied = detail::larger(copied, to);
  }
  copy_points(copied, last);
}

// Tangents, the bound and the segments block by block, each block's work done
// while its points, knots and tangents are in the L1 cache: tangents_of(from,
// first, last) makes the tangents of points first..last-1 (nothing, for a
// global rule, which made them all), the bound and the segments read the points
// from `source`, and each block of points is copied after them, or not at all
// when `source` is the core's own. Then the checks and the lookup. The points'
// finiteness is the bound's (Fit::point): where that fails, the caller's check
// of the points names the point.
template <glm::length_t L, scalar T, glm::qualifier Q, typename Tangents>
[[nodiscard]] std::optional<CurveError> finish_in_blocks(PiecewiseHermite<L, T, Q>& core,
                                                         std::span<glm::vec<L, T, Q> const> source,
                                                         Tangents&& tangents_of) {
  constexpr std::size_t block = 512;
  std::size_t const n = core.points().size();
  bool const copy = source.data() != core.points().data();
  std::size_t const written = core.writable_power().empty()
                                  ? (copy ? core.points().size_bytes() : 0)
                                  : core.writable_power().size_bytes();
  bool const stream = written >= stream_bytes;
  Fit<L, T, Q> fit;
  for (std::size_t first = 0; first < n; first += block) {
    std::size_t const last = detail::smaller(first + block, n);
    tangents_of(source, first, last);
    fit.add(core.view(), source, first, last);
    // The segments whose both tangents are now known.
    write_block(core, source, first == 0 ? 0 : first - 1, last, copy ? first : last, stream);
  }
  stream_fence();
  if (!std::isfinite(fit.point)) {
    return CurveError{ErrorCode::point_not_finite, 0, 0, 0};  // which one: the caller's check
  }
  std::span<T const> const knots = core.knots();
  if (!KnotIndex<T>::spans(knots)) {
    return CurveError{ErrorCode::not_representable, knots.size() - 2, 0, 0};
  }
  if (!fit.holds()) {
    if (auto e = core.check_segments(0, core.segment_count())) {
      return e;
    }
  }
  core.reindex();
  return std::nullopt;
}

// The construction every curve kind shares: the points checked, laid out
// with the knots (which make_knots writes, or refuses) and the tangents
// (which the rule writes, or refuses; with `moded`, each segment's
// interpolation too), then the power form and the lookup, in the layout for
// the point count unless the caller names one. Built into a local, so a
// refusal leaves `out` as it was.
template <glm::length_t L, scalar T, glm::qualifier Q, typename MakeKnots, typename Rule>
requires local_tangent_rule<Rule, L, T, Q> || global_tangent_rule<Rule, L, T, Q>
[[nodiscard]] std::optional<CurveError> build_piecewise(std::span<glm::vec<L, T, Q> const> points,
                                                        bool closed, bool broken,
                                                        MakeKnots&& make_knots, Rule&& rule,
                                                        PiecewiseHermite<L, T, Q>& out,
                                                        std::optional<Layout> layout = {},
                                                        bool moded = false) {
  using vec_type = glm::vec<L, T, Q>;
  std::size_t const n = points.size();
  auto const shape = [&] {
    return Shape{n, closed ? n : n - 1, broken, layout.value_or(layout_for(n)), moded};
  };
  if constexpr (local_tangent_rule<Rule, L, T, Q>) {
    // The points copied, the tangents and the segments made block by block,
    // with no pass of its own to check the points: they are checked, and the
    // first bad one named, only when something fails.
    if (auto e = check_point_count(n, closed)) {
      return e;
    }
    PiecewiseHermite<L, T, Q> core(shape(), closed);
    std::optional<CurveError> e = make_knots(core.writable_knots());
    if (!e) {
      TangentSlots<L, T, Q> const slots = core.slots();
      e = finish_in_blocks(core, points,
                           [&](std::span<vec_type const> from, std::size_t a, std::size_t b) {
                             rule(slots, from, a, b);
                           });
    }
    if (e) {
      if (auto bad = check_finite(points, ErrorCode::point_not_finite)) {
        return bad;
      }
      return e;
    }
    out = std::move(core);
  } else {
    if (auto e = check_points(points, closed)) {
      return e;
    }
    PiecewiseHermite<L, T, Q> core(shape(), closed);
    if (auto e = make_knots(core.writable_knots())) {
      return e;
    }
    detail::copy(points.begin(), points.end(), core.writable_points().begin());
    if (auto e = rule(core.slots())) {
      return e;
    }
    if (auto e = finish_in_blocks(core, core.points(),
                                  [](std::span<vec_type const>, std::size_t, std::size_t) {})) {
      return e;
    }
    out = std::move(core);
  }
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
