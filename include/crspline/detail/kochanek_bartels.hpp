/// @file
/// @brief The Kochanek-Bartels rule: Catmull-Rom tangents shaped by tension, continuity
/// and bias per key, with the adjustment for unevenly spaced keys.
#pragma once

#include <cmath>
#include <cstddef>
#include <optional>
#include <span>

#include "../concepts.hpp"
#include "../config.hpp"
#include "../error.hpp"
#include "../options.hpp"
#include "glm_vectors.hpp"

CRSPLINE_NAMESPACE_BEGIN
namespace detail {

template <scalar T>
[[nodiscard]] std::optional<CurveError> check_tcb(std::span<Tcb<T> const> params,
                                                  std::size_t points) noexcept {
  if (params.size() != points) {
    return CurveError{ErrorCode::tcb_count_mismatch, points, params.size(), 0};
  }
  for (std::size_t i = 0; i < params.size(); ++i) {
    T const values[] = {params[i].tension, params[i].continuity, params[i].bias};
    for (std::size_t k = 0; k < 3; ++k) {
      if (!(std::fabs(values[k]) <= T(1))) {
        return CurveError{ErrorCode::tcb_out_of_range, i, k, static_cast<double>(values[k])};
      }
    }
  }
  return std::nullopt;
}

// In- and out-tangents at every key. With chords d- = p(i) - p(i-1),
// d+ = p(i+1) - p(i) and intervals h-, h+ (cyclic neighbours on a loop):
//   out = 2 [(1-t)(1+b)(1+c)/2 d- + (1-t)(1-b)(1-c)/2 d+] / (h- + h+)
//   in  = 2 [(1-t)(1+b)(1-c)/2 d- + (1-t)(1-b)(1+c)/2 d+] / (h- + h+),
// Kochanek and Bartels (1984) with their correction for uneven key spacing,
// as derivatives with respect to the parameter. The ends of an open curve
// take (1 - t) times the Catmull-Rom end rule with kappa = 1/2, as both tangents.
template <glm::length_t L, scalar T, glm::qualifier Q>
void kochanek_bartels_tangents(std::span<glm::vec<L, T, Q> const> p, std::span<T const> x,
                               std::span<Tcb<T> const> params, bool closed,
                               std::span<glm::vec<L, T, Q>> in,
                               std::span<glm::vec<L, T, Q>> out) noexcept {
  std::size_t const n = p.size();
  for (std::size_t i = 0; i < n; ++i) {
    T const t = params[i].tension;
    T const c = params[i].continuity;
    T const b = params[i].bias;
    if (!closed && (i == 0 || i == n - 1)) {
      std::size_t const a = i == 0 ? 0 : n - 2;
      glm::vec<L, T, Q> const end = ((T(1) - t) * T(0.5) / (x[a + 1] - x[a])) * (p[a + 1] - p[a]);
      in[i] = end;
      out[i] = end;
      continue;
    }
    std::size_t const prev = i == 0 ? n - 1 : i - 1;
    std::size_t const next = i + 1 == n ? 0 : i + 1;
    T const h_before = i == 0 ? x[n] - x[n - 1] : x[i] - x[i - 1];
    T const h_after = x[i + 1] - x[i];
    glm::vec<L, T, Q> const d_before = p[i] - p[prev];
    glm::vec<L, T, Q> const d_after = p[next] - p[i];
    T const scale = T(2) / (h_before + h_after);
    T const loose = T(1) - t;
    out[i] = scale * ((loose * (T(1) + b) * (T(1) + c) / T(2)) * d_before +
                      (loose * (T(1) - b) * (T(1) - c) / T(2)) * d_after);
    in[i] = scale * ((loose * (T(1) + b) * (T(1) - c) / T(2)) * d_before +
                     (loose * (T(1) - b) * (T(1) + c) / T(2)) * d_after);
  }
}

}  // namespace detail
CRSPLINE_NAMESPACE_END
