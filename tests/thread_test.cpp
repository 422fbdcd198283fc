// One const curve evaluated from four threads at once, released together,
// each walking the parameters in its own order (forwards, backwards,
// shuffled, interleaved): every result must equal what the same call gave on
// one thread before, bit for bit. Evaluation that kept a shared cursor or
// cache would be caught here on any build (a thread would read another's
// segment); under ThreadSanitizer (the tsan preset) any shared write is.
#include <crspline/catmull_rom_curve.hpp>
#include <crspline/measured.hpp>

#include <algorithm>
#include <latch>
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
  // Each thread's order of the parameters' indices.
  std::vector<std::vector<std::size_t>> orders(kThreads, std::vector<std::size_t>(xs.size()));
  for (std::size_t i = 0; i < xs.size(); ++i) {
    orders[0][i] = i;
    orders[1][i] = xs.size() - 1 - i;
    orders[2][i] = i;
    orders[3][i] = (i % 2 == 0 ? i / 2 : xs.size() - 1 - i / 2);
  }
  std::shuffle(orders[2].begin(), orders[2].end(), rng);
  std::vector<int> mismatches(kThreads, 0);
  std::vector<std::thread> threads;
  threads.reserve(kThreads);
  std::latch start(kThreads);
  for (int id = 0; id < kThreads; ++id) {
    threads.emplace_back([&, id] {
      std::vector<std::size_t> const& order = orders[static_cast<std::size_t>(id)];
      std::vector<double> mine(xs.size());
      for (std::size_t i = 0; i < xs.size(); ++i) {
        mine[i] = xs[order[i]];
      }
      std::vector<glm::dvec3> out(xs.size());
      start.arrive_and_wait();
      for (int round = 0; round < 5; ++round) {
        curve.evaluate(mine, out);
        for (std::size_t i = 0; i < xs.size(); ++i) {
          mismatches[static_cast<std::size_t>(id)] += static_cast<int>(
              out[i] != expected[order[i]] || curve.position(mine[i]) != expected_single[order[i]]);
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
