// Compile-time tests of CatmullRomCurve and CurveOptions: if this compiles, they pass.
#include <crspline/catmull_rom_curve.hpp>

#include <span>
#include <type_traits>
#include <utility>
#include <vector>

namespace {

using crspline::CatmullRomCurve;
using crspline::CurveOptions;
using Curve = CatmullRomCurve<3, float>;

// CurveOptions: an aggregate with kappa, alpha, closed in that order.
static_assert(std::is_aggregate_v<CurveOptions<float>>);
constexpr CurveOptions<double> positional{0.25, 0.5, true};
static_assert(positional.kappa == 0.25 && positional.alpha == 0.5 && positional.closed);
constexpr CurveOptions<float> defaults{};
static_assert(defaults.kappa == 0.5f && defaults.alpha == 0.0f && !defaults.closed);

// Evaluation never throws.
static_assert(noexcept(std::declval<Curve const&>().position(0.5f)));
static_assert(noexcept(std::declval<Curve const&>().derivative<3>(0.5f)));
static_assert(noexcept(std::declval<Curve const&>().find_segment(0.5f)));
static_assert(noexcept(std::declval<Curve const&>().segment(0)));
static_assert(noexcept(std::declval<Curve const&>().knots()));
static_assert(
    std::is_same_v<decltype(std::declval<Curve const&>().knots()), std::span<float const>>);
static_assert(std::is_same_v<decltype(std::declval<Curve const&>().segment(0)),
                             crspline::HermiteSegment<3, float>>);

template <typename C, int Order>
concept has_derivative = requires(C const& c) {
  c.template derivative<Order>(0.5f);
};
static_assert(has_derivative<Curve, 2> && !has_derivative<Curve, 4>);

// Copyable and nothrow-movable, so it sits well in containers.
static_assert(std::is_nothrow_move_constructible_v<Curve>);
static_assert(std::is_copy_constructible_v<Curve>);
static_assert(!std::is_default_constructible_v<Curve>);

// A single span does not convert implicitly into a curve.
static_assert(!std::is_convertible_v<std::span<glm::vec3 const>, Curve>);

// Deduction guides.
static_assert(std::is_same_v<decltype(CatmullRomCurve(std::vector<glm::dvec2>{})),
                             CatmullRomCurve<2, double>>);
static_assert(
    std::is_same_v<decltype(CatmullRomCurve(std::vector<float>{}, std::vector<glm::vec4>{})),
                   CatmullRomCurve<4, float>>);

// Braced options deduce too: their type follows from the points.
static_assert(std::is_same_v<decltype(CatmullRomCurve(std::vector<glm::vec3>{}, {.alpha = 0.5f})),
                             CatmullRomCurve<3, float>>);
static_assert(std::is_same_v<decltype(CatmullRomCurve(std::vector<double>{},
                                                      std::vector<glm::dvec2>{}, {.kappa = 0.5})),
                             CatmullRomCurve<2, double>>);
static_assert(std::is_same_v<decltype(CatmullRomCurve(std::vector<glm::vec3>{},
                                                      CurveOptions<float>{.closed = true})),
                             CatmullRomCurve<3, float>>);

}  // namespace
