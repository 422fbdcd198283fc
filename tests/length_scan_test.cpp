// Arc-length inversion scanned densely: on random long centripetal curves
// with uneven segments (a random walk of short and long steps), open and
// closed, in double and float, parameter_at_length(s) for a million lengths
// s or more, each checked against length(t_min(), x), the quadrature of the
// speed up to the answer (which shares no code with the inversion's Newton
// and bisection steps); the answers must not decrease as s grows; and
// sample_by_length's points, which come from the same inversion warm-started
// point to point, lie where parameter_at_length's answers do. On loops the
// lengths run on past the first lap and below zero.
//
// Built with optimization in every preset (its own program): a million
// inversions are a second there, and a minute without.
#include <crspline/catmull_rom_curve.hpp>
#include <crspline/measured.hpp>

#include <cmath>
#include <cstddef>
#include <random>
#include <type_traits>
#include <vector>

#include <glm/geometric.hpp>

#include "test_framework.hpp"

using crspline::CatmullRomCurve;
using crspline::Measured;

namespace {

// A random walk in the plane whose steps are short or long (1 to 80 units,
// a tenth of them under 3): centripetal knot intervals of very different sizes.
template <typename T>
std::vector<glm::vec<2, T>> uneven_walk(std::mt19937& rng, std::size_t n) {
  std::uniform_real_distribution<double> angle(0.0, 6.283185307179586);
  std::uniform_real_distribution<double> length(1.0, 80.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<glm::vec<2, T>> p;
  p.reserve(n);
  glm::dvec2 at(100.0, -500.0);
  for (std::size_t i = 0; i < n; ++i) {
    p.emplace_back(T(at.x), T(at.y));
    double const r = unit(rng) < 0.1 ? 1.0 + 2.0 * unit(rng) : length(rng);
    double const a = angle(rng);
    at += r * glm::dvec2(std::cos(a), std::sin(a));
  }
  return p;
}

// The bound on |length(t_min(), parameter_at_length(s)) - s|, relative to
// length() (docs/accuracy.md).
template <typename T>
constexpr T inversion_bound = std::is_same_v<T, float> ? T(4e-6) : T(1e-9);

struct Scan {
  std::size_t queries = 0;
  std::size_t wrong = 0;  // answers outside the bound
  std::size_t backwards = 0;
  double worst = 0;  // relative to length()
};

template <typename T>
void scan(Measured<CatmullRomCurve<2, T>> const& m, std::size_t count, Scan& out) {
  T const total = m.length();
  // Open curves: [0, length()]. Loops: from -1/2 lap to 3/2 laps as well.
  int const laps = m.closed() ? 2 : 1;
  T const from = m.closed() ? -total / T(2) : T(0);
  T previous = -std::numeric_limits<T>::infinity();
  for (std::size_t i = 0; i <= count; ++i) {
    T const s = from + T(laps) * total * (T(i) / T(count));
    T const x = m.parameter_at_length(s);
    // length(t_min(), x) counts the laps on a loop: s itself.
    T const back = m.length(m.t_min(), x);
    double const error = std::fabs(double(back) - double(s)) / double(total);
    out.worst = std::max(out.worst, error);
    out.wrong += error > double(inversion_bound<T>) ? 1 : 0;
    out.backwards += x < previous ? 1 : 0;
    previous = x;
    ++out.queries;
  }
}

template <typename T>
void sample_scan(Measured<CatmullRomCurve<2, T>> const& m, std::size_t count, Scan& out) {
  std::vector<glm::vec<2, T>> points(count + 1);
  m.sample_by_length(points);
  T const total = m.length();
  for (std::size_t i = 0; i <= count; ++i) {
    T const s = total * (T(i) / T(count));
    // A point moves by at most the change in arc length.
    glm::vec<2, T> const at = m.position(m.parameter_at_length(s));
    double const error = double(glm::length(points[i] - at)) / double(total);
    out.worst = std::max(out.worst, error);
    out.wrong += error > 2.0 * double(inversion_bound<T>) ? 1 : 0;
    ++out.queries;
  }
}

template <typename T>
void check_family(bool closed, unsigned seed) {
  std::mt19937 rng(seed);
  constexpr std::size_t curves = 64;
  constexpr std::size_t per_curve = std::size_t(1) << 14;  // a million lengths in all
  Scan inversion;
  Scan sampled;
  for (std::size_t c = 0; c < curves; ++c) {
    auto const p = uneven_walk<T>(rng, 26);
    Measured const m{CatmullRomCurve<2, T>(p, {.alpha = T(0.5), .closed = closed})};
    scan(m, per_curve, inversion);
    sample_scan(m, per_curve / 8, sampled);
  }
  INFO((closed ? "closed" : "open")
       << ", " << (std::is_same_v<T, float> ? "float" : "double") << ": " << inversion.queries
       << " lengths, worst " << inversion.worst << " of length(); sample_by_length worst "
       << sampled.worst);
  CHECK(inversion.queries >= 1000000);
  CHECK(inversion.wrong == 0);
  CHECK(inversion.backwards == 0);
  CHECK(sampled.wrong == 0);
}

}  // namespace

TEST_CASE("parameter_at_length scanned densely: double, open and closed", "[length]") {
  check_family<double>(false, 101);
  check_family<double>(true, 102);
}

TEST_CASE("parameter_at_length scanned densely: float, open and closed", "[length]") {
  check_family<float>(false, 103);
  check_family<float>(true, 104);
}

// Issue 26's curve: 26 points, 1,623 long. Before the inversion kept its
// Newton steps converging, 2 of these 1,048,577 lengths came back up to 22
// units short, and 7 of the 21 lengths 1528.2301 + k 5e-6 were wrong.
TEST_CASE("The issue's curve: every one of a million lengths comes back", "[length]") {
  std::vector<glm::dvec2> const p{
      {137.81863921392235, -797.13170538476481}, {103.71520181243648, -773.11535676862809},
      {136.30315365293944, -716.36864092502981}, {212.95809104905857, -736.14874134927254},
      {184.29865437939645, -684.58570330701912}, {136.21226360953256, -635.84286726945925},
      {171.70924320623934, -608.90159949203951}, {96.894096086320204, -584.42301735108686},
      {98.0781602473227, -533.20731170867668},   {68.382171025412418, -481.52934238044941},
      {65.256360767501207, -447.59980813843288}, {139.55052698014984, -434.66797127834798},
      {128.99999623907931, -509.46528663166839}, {201.96347009944469, -535.59318722552064},
      {245.314081547748, -457.0125604508695},    {293.90423290425804, -398.38352281452245},
      {290.2454502575838, -308.10459632138992},  {322.07541007841951, -269.39497186516519},
      {366.66357280109241, -346.10428911365153}, {347.73525357414815, -371.07189862216171},
      {289.23712095278216, -379.46621449408525}, {211.48991427338157, -360.93158447751836},
      {165.09604114065564, -332.58063735829683}, {125.76198116341544, -320.98358983611178},
      {142.95507781330519, -373.34415413172098}, {84.414185742002104, -362.99428712949396}};
  Measured const m{CatmullRomCurve<2, double>(p, {.alpha = 0.5})};
  for (int k = 0; k <= 20; ++k) {
    double const s = 1528.2301 + k * 5e-6;
    INFO("s = " << s);
    CHECK(std::fabs(m.length(m.t_min(), m.parameter_at_length(s)) - s) <= 1e-9 * m.length());
  }
  Scan inversion;
  scan(m, std::size_t(1) << 20, inversion);
  INFO(inversion.queries << " lengths, worst " << inversion.worst << " of length()");
  CHECK(inversion.wrong == 0);
  CHECK(inversion.backwards == 0);
}
