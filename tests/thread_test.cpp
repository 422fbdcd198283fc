// One const curve evaluated from several threads at once: every call must
// give what the same call gives on one thread. Under ThreadSanitizer (the
// tsan preset) this also proves evaluation writes no shared state.
#include <crspline/catmull_rom_curve.hpp>
#include <crspline/measured.hpp>

#include <random>
#include <thread>
#include <vector>

#include "test_framework.hpp"

TEST_CASE("A const curve evaluates concurrently with the same results", "[threads]") {
  std::mt19937 rng(51);
  auto const p = crspline::test::random_points<3, double>(rng, 200);
  crspline::Measured const curve{
      crspline::CatmullRomCurve<3, double>(p, {.alpha = 0.5, .closed = true})};
  std::vector<double> xs(2000);
  std::uniform_real_distribution<double> u(-10, curve.t_max() + 10);
  for (double& x : xs) {
    x = u(rng);
  }
  // The single-threaded answers.
  std::vector<glm::dvec3> expected(xs.size());
  curve.evaluate(xs, expected);
  std::vector<glm::dvec3> expected_single(xs.size());
  for (std::size_t i = 0; i < xs.size(); ++i) {
    expected_single[i] = curve.position(xs[i]);
  }
  std::vector<double> expected_closest(200);
  for (std::size_t i = 0; i < expected_closest.size(); ++i) {
    expected_closest[i] = curve.closest(glm::dvec3(xs[i], -xs[i], 1.0)).distance;
  }

  constexpr int kThreads = 4;
  std::vector<int> mismatches(kThreads, 0);
  std::vector<std::thread> threads;
  threads.reserve(kThreads);
  for (int id = 0; id < kThreads; ++id) {
    threads.emplace_back([&, id] {
      std::vector<glm::dvec3> out(xs.size());
      for (int round = 0; round < 5; ++round) {
        curve.evaluate(xs, out);
        for (std::size_t i = 0; i < xs.size(); ++i) {
          mismatches[static_cast<std::size_t>(id)] += static_cast<int>(
              out[i] != expected[i] || curve.position(xs[i]) != expected_single[i]);
        }
        for (std::size_t i = 0; i < expected_closest.size(); ++i) {
          mismatches[static_cast<std::size_t>(id)] += static_cast<int>(
              curve.closest(glm::dvec3(xs[i], -xs[i], 1.0)).distance != expected_closest[i]);
        }
        std::vector<glm::dvec3> sampled(97);
        curve.sample_by_length(sampled);
        mismatches[static_cast<std::size_t>(id)] += static_cast<int>(sampled[0] != p[0]);
      }
    });
  }
  for (auto& t : threads) {
    t.join();
  }
  for (int id = 0; id < kThreads; ++id) {
    INFO("thread " << id);
    CHECK(mismatches[static_cast<std::size_t>(id)] == 0);
  }
}
