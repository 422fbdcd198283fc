// Compile-time tests of HermiteSegment: if this file compiles, they pass.
#include <crspline/hermite_segment.hpp>

#include <type_traits>

namespace {

using crspline::HermiteSegment;
using S3 = HermiteSegment<3, double>;
using S2 = HermiteSegment<2, float>;

// The derivative bases are derived from the seed's matrix; check them
// against the derivatives of the basis polynomials worked by hand.
constexpr auto& d1 = crspline::detail::hermite_basis<double, 1>;
static_assert(d1[0][0] == 0 && d1[0][1] == 1 && d1[0][2] == 0 && d1[0][3] == 0);
static_assert(d1[1][0] == -6 && d1[1][1] == -4 && d1[1][2] == 6 && d1[1][3] == -2);
static_assert(d1[2][0] == 6 && d1[2][1] == 3 && d1[2][2] == -6 && d1[2][3] == 3);
static_assert(d1[3][0] == 0 && d1[3][1] == 0 && d1[3][2] == 0 && d1[3][3] == 0);
constexpr auto& d3 = crspline::detail::hermite_basis<double, 3>;
static_assert(d3[0][0] == 12 && d3[0][1] == 6 && d3[0][2] == -12 && d3[0][3] == 6);

// A segment evaluated at compile time: the quarter-circle-like arc from (1, 0)
// to (0, 1) with tangents (0, 1) and (-1, 0). By the seed's closed form at
// t = 1/2: (1/2) p0 + (1/8) m0 + (1/2) p1 - (1/8) m1 = (5/8, 5/8).
constexpr S3 arc{{1, 0, 0}, {0, 1, 0}, {0, 1, 0}, {-1, 0, 0}};
static_assert(arc.position(0.5) == glm::dvec3(0.625, 0.625, 0));
static_assert(arc.position(0.0) == arc.p0);
static_assert(arc.position(1.0) == arc.p1);
static_assert(arc.derivative(0.0) == arc.m0);
static_assert(arc.derivative(1.0) == arc.m1);
// c'(1/2) = -1.5 p0 - 0.25 m0 + 1.5 p1 - 0.25 m1 = (-1.25, 1.25).
static_assert(arc.derivative<1>(0.5) == glm::dvec3(-1.25, 1.25, 0));
// c''' = 12 p0 + 6 m0 - 12 p1 + 6 m1 = (6, -6).
static_assert(arc.derivative<3>(0.3) == glm::dvec3(6, -6, 0));

// noexcept and [[nodiscard]]-friendly return types.
static_assert(noexcept(arc.position(0.5)));
static_assert(noexcept(arc.derivative<2>(0.5)));
static_assert(std::is_same_v<decltype(S2{}.position(0.5f)), glm::vec2>);
static_assert(std::is_aggregate_v<S3>);
static_assert(std::is_trivially_copyable_v<S3>);

// Orders outside 0..3, integer scalars and dimensions outside 1..4 do not compile.
template <typename S, int Order>
concept has_derivative = requires(S s) {
  s.template derivative<Order>(0.5);
};
static_assert(has_derivative<S3, 0> && has_derivative<S3, 3>);
static_assert(!has_derivative<S3, 4>);
static_assert(!has_derivative<S3, -1>);

template <glm::length_t L, typename T>
concept valid_segment = requires {
  typename HermiteSegment<L, T>;
};
static_assert(valid_segment<1, float> && valid_segment<4, long double>);
static_assert(!valid_segment<3, int>);
static_assert(!valid_segment<5, float>);
static_assert(!valid_segment<0, double>);

}  // namespace
