// The one place the tests meet Catch2: version 3 when the build found it,
// else version 2. Also the small helpers every test file shares.
#pragma once

#if CRSPLINE_CATCH2_MAJOR == 3
#  include <catch2/catch_template_test_macros.hpp>
#  include <catch2/catch_test_macros.hpp>
#else
#  include <catch2/catch.hpp>
#endif

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <random>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include <crspline/detail/glm_vectors.hpp>

namespace crspline::test {

// A (dimension, scalar) pair for TEMPLATE_TEST_CASE.
template <glm::length_t Dim, typename Scalar>
struct Config {
  static constexpr glm::length_t L = Dim;
  using T = Scalar;
  using vec = glm::vec<Dim, Scalar, glm::defaultp>;
};

template <glm::length_t L, typename T, glm::qualifier Q>
std::string str(glm::vec<L, T, Q> const& v) {
  std::ostringstream out;
  out.precision(17);
  out << '(';
  for (glm::length_t i = 0; i < L; ++i) {
    out << (i == 0 ? "" : ", ") << v[i];
  }
  out << ')';
  return out.str();
}

// Largest component difference.
template <glm::length_t L, typename T, glm::qualifier Q>
T max_abs_diff(glm::vec<L, T, Q> const& a, glm::vec<L, T, Q> const& b) {
  T worst(0);
  for (glm::length_t i = 0; i < L; ++i) {
    T const d = std::fabs(a[i] - b[i]);
    worst = std::isnan(d) ? d : std::max(worst, d);
  }
  return worst;
}

template <glm::length_t L, typename T, glm::qualifier Q>
T max_abs(glm::vec<L, T, Q> const& a) {
  T worst(0);
  for (glm::length_t i = 0; i < L; ++i) {
    worst = std::max(worst, std::fabs(a[i]));
  }
  return worst;
}

// |a - b| <= tol in every component (false for NaN).
template <glm::length_t L, typename T, glm::qualifier Q>
bool near(glm::vec<L, T, Q> const& a, glm::vec<L, T, Q> const& b, T tol) {
  return max_abs_diff(a, b) <= tol;
}

// The same value in every component: equal, or NaN in both.
template <glm::length_t L, typename T, glm::qualifier Q>
bool same_bits(glm::vec<L, T, Q> const& a, glm::vec<L, T, Q> const& b) {
  for (glm::length_t i = 0; i < L; ++i) {
    if (!(a[i] == b[i] || (std::isnan(a[i]) && std::isnan(b[i])))) {
      return false;
    }
  }
  return true;
}

template <glm::length_t L, typename T, glm::qualifier Q>
bool is_nan(glm::vec<L, T, Q> const& a) {
  for (glm::length_t i = 0; i < L; ++i) {
    if (!std::isnan(a[i])) {
      return false;
    }
  }
  return true;
}

// n points with coordinates uniform in [-scale, scale].
template <glm::length_t L, typename T>
std::vector<glm::vec<L, T, glm::defaultp>> random_points(std::mt19937& rng, std::size_t n,
                                                         T scale = T(10)) {
  std::uniform_real_distribution<T> coord(-scale, scale);
  std::vector<glm::vec<L, T, glm::defaultp>> out(n);
  for (auto& p : out) {
    for (glm::length_t i = 0; i < L; ++i) {
      p[i] = coord(rng);
    }
  }
  return out;
}

// n strictly increasing knots starting at start, with gaps in [min_gap, max_gap].
template <typename T>
std::vector<T> random_knots(std::mt19937& rng, std::size_t n, T start = T(0), T min_gap = T(0.2),
                            T max_gap = T(3)) {
  std::uniform_real_distribution<T> gap(min_gap, max_gap);
  std::vector<T> out(n);
  T x = start;
  for (auto& k : out) {
    k = x;
    x += gap(rng);
  }
  return out;
}

// count whitespace-separated numbers from a line of a reference file.
inline std::vector<double> read_numbers(std::istringstream& in, std::size_t count) {
  std::vector<double> out(count);
  for (double& v : out) {
    in >> v;
  }
  return out;
}

// Flat numbers, L to a vector.
template <glm::length_t L>
std::vector<glm::vec<L, double>> vectors(std::vector<double> const& flat) {
  std::vector<glm::vec<L, double>> out(flat.size() / L);
  for (std::size_t i = 0; i < out.size(); ++i) {
    for (glm::length_t c = 0; c < L; ++c) {
      out[i][c] = flat[i * L + static_cast<std::size_t>(c)];
    }
  }
  return out;
}

// The message of the InvalidCurveError f throws, or a marker when it throws none.
template <typename F>
std::string thrown_message(F&& f) {
  try {
    f();
  } catch (std::exception const& e) {
    return e.what();
  }
  return "<no exception>";
}

inline bool contains(std::string_view haystack, std::string_view needle) {
  return haystack.find(needle) != std::string_view::npos;
}

}  // namespace crspline::test
