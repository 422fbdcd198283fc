// Compile-time tests of HermiteCurve, the tangent rules, their option types and
// RotationCurve: if this compiles, they pass.
#include <crspline/akima.hpp>
#include <crspline/catmull_rom_curve.hpp>
#include <crspline/concepts.hpp>
#include <crspline/cubic_spline.hpp>
#include <crspline/hermite_curve.hpp>
#include <crspline/kochanek_bartels.hpp>
#include <crspline/measured.hpp>
#include <crspline/pchip.hpp>
#include <crspline/rotation_curve.hpp>

#include <concepts>
#include <optional>
#include <span>
#include <type_traits>
#include <utility>
#include <vector>

namespace {

using crspline::HermiteCurve;
using Curve = HermiteCurve<3, float>;

// One evaluation core: every curve kind is a HermiteCurve, and a curve to
// the free functions and to Measured.
static_assert(std::derived_from<crspline::CatmullRomCurve<3, float>, Curve>);
static_assert(crspline::curve<Curve> && crspline::piecewise_curve<Curve>);
static_assert(crspline::piecewise_curve<crspline::Measured<Curve>>);
static_assert(
    std::is_same_v<crspline::CatmullRomCurve<2, double>::hermite_type, HermiteCurve<2, double>>);

// Evaluation never throws; the object moves without throwing.
static_assert(noexcept(std::declval<Curve const&>().position(0.5f)));
static_assert(noexcept(std::declval<Curve const&>().derivative<3>(0.5f)));
static_assert(noexcept(std::declval<Curve const&>().in_tangents()));
static_assert(std::is_nothrow_move_constructible_v<Curve>);
static_assert(std::is_copy_constructible_v<Curve>);
static_assert(!std::is_default_constructible_v<Curve>);

// The rules return a HermiteCurve (try_ forms an optional of one), from
// spans or any contiguous ranges.
using K = std::vector<double>;
using P = std::vector<glm::dvec2>;
static_assert(std::is_same_v<decltype(crspline::pchip(K{}, P{})), HermiteCurve<2, double>>);
static_assert(std::is_same_v<decltype(crspline::akima(K{}, P{})), HermiteCurve<2, double>>);
static_assert(std::is_same_v<decltype(crspline::cubic_spline(K{}, P{})), HermiteCurve<2, double>>);
static_assert(
    std::is_same_v<decltype(crspline::cubic_spline(K{}, P{}, glm::dvec2(0), glm::dvec2(0))),
                   HermiteCurve<2, double>>);
static_assert(std::is_same_v<
              decltype(crspline::kochanek_bartels(K{}, P{}, std::vector<crspline::Tcb<double>>{})),
              HermiteCurve<2, double>>);
static_assert(std::is_same_v<decltype(crspline::try_pchip(std::span<float const>{},
                                                          std::span<glm::vec4 const>{})),
                             std::optional<HermiteCurve<4, float>>>);
static_assert(std::is_same_v<decltype(HermiteCurve<1, double>::from_gltf(
                                 std::span<double const>{}, std::span<glm::dvec1 const>{})),
                             HermiteCurve<1, double>>);

// Deduction guides.
static_assert(std::is_same_v<decltype(HermiteCurve(std::vector<float>{}, std::vector<glm::vec3>{},
                                                   std::vector<glm::vec3>{})),
                             Curve>);
static_assert(std::is_same_v<decltype(HermiteCurve(K{}, P{}, P{}, P{})), HermiteCurve<2, double>>);

// Tcb: an aggregate of three zeros, so designated initializers read well.
static_assert(std::is_aggregate_v<crspline::Tcb<float>>);
constexpr crspline::Tcb<double> tcb{.continuity = 0.5};
static_assert(tcb.tension == 0 && tcb.continuity == 0.5 && tcb.bias == 0);

}  // namespace

// RotationCurve: noexcept evaluation, nothrow moves, no default state.
namespace {
using Rotation = crspline::RotationCurve<double>;
static_assert(noexcept(std::declval<Rotation const&>().orientation(0.5)));
static_assert(noexcept(std::declval<Rotation const&>().angular_velocity(0.5)));
static_assert(noexcept(std::declval<Rotation const&>().angular_acceleration(0.5)));
static_assert(
    std::is_same_v<decltype(std::declval<Rotation const&>().orientation(0.5)), glm::dquat>);
static_assert(std::is_nothrow_move_constructible_v<Rotation>);
static_assert(std::is_copy_constructible_v<Rotation>);
static_assert(!std::is_default_constructible_v<Rotation>);
static_assert(!std::is_convertible_v<std::span<glm::dquat const>, Rotation>);
// Deduction from ranges of quaternions, braced options included.
static_assert(
    std::is_same_v<decltype(crspline::RotationCurve(std::vector<glm::dquat>{})), Rotation>);
static_assert(
    std::is_same_v<decltype(crspline::RotationCurve(std::vector<glm::quat>{}, {.closed = true})),
                   crspline::RotationCurve<float>>);
static_assert(std::is_same_v<decltype(crspline::RotationCurve(
                                 std::vector<double>{}, std::vector<glm::dquat>{}, {.kappa = 0.4})),
                             Rotation>);
}  // namespace
