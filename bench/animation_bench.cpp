// Animation runtimes: a clip of M scalar channels on shared keys (morph
// weights, a baked clip) sampled at one time, three ways in the same run:
// crspline::Channels (one lookup, all channels in one loop), M separate
// HermiteCurve<1> (a lookup each), and what Unreal's and Boost.Math's
// interpolators do per channel (std::upper_bound over the channel's own
// times, then the Hermite basis by hand). At 60 fps playback (with cursors
// where the API has them) and at random times. One item = one channel value.
// And a clip of 100 vec3 (CUBICSPLINE) and 100 rotation (LINEAR: slerp)
// channels played forward, with a cursor per channel and without.
#include <crspline/channels.hpp>
#include <crspline/hermite_curve.hpp>
#include <crspline/rotation_sampler.hpp>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

#include <benchmark/benchmark.h>

namespace {

constexpr std::size_t kKeys = 240;  // 8 s of keys at 30 per second
constexpr float kKeyStep = 1.0f / 30.0f;
constexpr std::size_t kFrames = 480;  // 8 s at 60 fps

struct Clip {
  std::vector<float> times;
  std::vector<float> values;  // kKeys x m, row-major
  std::size_t m = 0;
};

Clip make_clip(std::size_t m) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<float> u(0, 1);
  Clip c;
  c.m = m;
  for (std::size_t k = 0; k < kKeys; ++k) {
    c.times.push_back(float(k) * kKeyStep);
    for (std::size_t i = 0; i < m; ++i) {
      c.values.push_back(u(rng));
    }
  }
  return c;
}

// The times one pass plays: in order at 60 fps, or the same shuffled.
std::vector<float> frame_times(bool random) {
  std::vector<float> t(kFrames);
  for (std::size_t f = 0; f < kFrames; ++f) {
    t[f] = float(f) / 60.0f;
  }
  if (random) {
    std::mt19937 rng(4);
    std::shuffle(t.begin(), t.end(), rng);
  }
  return t;
}

void finish(benchmark::State& state, std::size_t m) {
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) *
                          static_cast<std::int64_t>(kFrames * m));
}

void channels(benchmark::State& state, bool random, bool cursor) {
  auto const m = static_cast<std::size_t>(state.range(0));
  Clip const clip = make_clip(m);
  crspline::Channels<float> const ch(clip.times, clip.values, m);
  std::vector<float> const t = frame_times(random);
  std::vector<float> out(m);
  for (auto _ : state) {
    crspline::Cursor c;
    for (float x : t) {
      if (cursor) {
        ch.evaluate(x, out, c);
      } else {
        ch.evaluate(x, out);
      }
      benchmark::DoNotOptimize(out.data());
      benchmark::ClobberMemory();
    }
  }
  finish(state, m);
}

void separate_curves(benchmark::State& state, bool random, bool cursor) {
  auto const m = static_cast<std::size_t>(state.range(0));
  Clip const clip = make_clip(m);
  crspline::Channels<float> const ch(clip.times, clip.values, m);
  std::vector<crspline::HermiteCurve<1>> curves;
  for (std::size_t i = 0; i < m; ++i) {
    curves.push_back(ch.channel(i));
  }
  std::vector<crspline::Cursor> cursors(m);
  std::vector<float> const t = frame_times(random);
  std::vector<float> out(m);
  for (auto _ : state) {
    std::fill(cursors.begin(), cursors.end(), crspline::Cursor{});
    for (float x : t) {
      for (std::size_t i = 0; i < m; ++i) {
        out[i] = cursor ? curves[i].position(x, cursors[i]).x : curves[i].position(x).x;
      }
      benchmark::DoNotOptimize(out.data());
      benchmark::ClobberMemory();
    }
  }
  finish(state, m);
}

// Per channel: its own key times, values and tangents (as FRichCurve keeps
// them), the key by std::upper_bound, the Hermite basis.
void upper_bound_per_channel(benchmark::State& state, bool random) {
  auto const m = static_cast<std::size_t>(state.range(0));
  Clip const clip = make_clip(m);
  crspline::Channels<float> const ch(clip.times, clip.values, m);
  struct Channel {
    std::vector<float> times, values, tangents;
  };
  std::vector<Channel> per(m);
  for (std::size_t i = 0; i < m; ++i) {
    auto const curve = ch.channel(i);
    per[i].times = clip.times;
    for (std::size_t k = 0; k < kKeys; ++k) {
      per[i].values.push_back(curve.points()[k].x);
      per[i].tangents.push_back(curve.tangents()[k].x);
    }
  }
  std::vector<float> const t = frame_times(random);
  std::vector<float> out(m);
  for (auto _ : state) {
    for (float x : t) {
      for (std::size_t i = 0; i < m; ++i) {
        Channel const& c = per[i];
        auto const above = std::upper_bound(c.times.begin(), c.times.end(), x);
        std::size_t const j =
            std::min<std::size_t>(static_cast<std::size_t>(above - c.times.begin()), kKeys - 1) - 1;
        float const h = c.times[j + 1] - c.times[j];
        float const u = std::clamp((x - c.times[j]) / h, 0.0f, 1.0f);
        float const u2 = u * u;
        float const u3 = u2 * u;
        out[i] = (2 * u3 - 3 * u2 + 1) * c.values[j] + h * (u3 - 2 * u2 + u) * c.tangents[j] +
                 (-2 * u3 + 3 * u2) * c.values[j + 1] + h * (u3 - u2) * c.tangents[j + 1];
      }
      benchmark::DoNotOptimize(out.data());
      benchmark::ClobberMemory();
    }
  }
  finish(state, m);
}

// 100 translations and 100 rotations with keys at 30 per second, played
// forward at 60 fps; one item = one channel value (a vec3 or a quaternion).
void clip_forward(benchmark::State& state, bool cursor) {
  constexpr std::size_t kTracks = 100;
  auto const keys = static_cast<std::size_t>(state.range(0));
  std::mt19937 rng(2);
  std::normal_distribution<float> g;
  std::vector<float> times(keys);
  for (std::size_t k = 0; k < keys; ++k) {
    times[k] = float(k) * kKeyStep;
  }
  std::vector<crspline::HermiteCurve<3>> moves;
  std::vector<crspline::RotationSampler<float>> turns;
  for (std::size_t c = 0; c < kTracks; ++c) {
    std::vector<glm::vec3> values(3 * keys);
    for (glm::vec3& v : values) {
      v = {g(rng), g(rng), g(rng)};
    }
    moves.push_back(crspline::HermiteCurve<3>::from_gltf(times, values));
    std::vector<float> xyzw(4 * keys);
    for (float& v : xyzw) {
      v = g(rng);
    }
    turns.push_back(
        crspline::RotationSampler<float>::from_gltf(times, xyzw, crspline::Interpolation::linear));
  }
  auto const frames = static_cast<std::size_t>(times.back() * 60.0f);
  std::vector<crspline::Cursor> cursors(2 * kTracks);
  std::vector<glm::vec3> positions(kTracks);
  std::vector<glm::quat> rotations(kTracks);
  for (auto _ : state) {
    std::fill(cursors.begin(), cursors.end(), crspline::Cursor{});
    for (std::size_t f = 0; f < frames; ++f) {
      float const t = float(f) / 60.0f;
      for (std::size_t c = 0; c < kTracks; ++c) {
        positions[c] = cursor ? moves[c].position(t, cursors[c]) : moves[c].position(t);
        rotations[c] =
            cursor ? turns[c].orientation(t, cursors[kTracks + c]) : turns[c].orientation(t);
      }
      benchmark::DoNotOptimize(positions.data());
      benchmark::DoNotOptimize(rotations.data());
      benchmark::ClobberMemory();
    }
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) *
                          static_cast<std::int64_t>(frames * 2 * kTracks));
}

void register_all() {
  for (bool cursor : {true, false}) {
    benchmark::RegisterBenchmark(cursor ? "clip_forward/cursor" : "clip_forward/lookup",
                                 [cursor](benchmark::State& s) { clip_forward(s, cursor); })
        ->Arg(64)
        ->Arg(1024)
        ->Arg(4096)
        ->Unit(benchmark::kMillisecond);
  }
  auto const sizes = [](benchmark::internal::Benchmark* b) {
    b->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond);
  };
  for (bool random : {false, true}) {
    std::string const when = random ? "random" : "playback";
    for (bool cursor : {true, false}) {
      std::string const how = cursor ? "/cursor" : "/lookup";
      if (random && cursor) {
        continue;  // a cursor helps only when times move little
      }
      sizes(benchmark::RegisterBenchmark(
          ("channels_" + when + "/channels" + how).c_str(),
          [random, cursor](benchmark::State& s) { channels(s, random, cursor); }));
      sizes(benchmark::RegisterBenchmark(
          ("channels_" + when + "/separate_curves" + how).c_str(),
          [random, cursor](benchmark::State& s) { separate_curves(s, random, cursor); }));
    }
    sizes(benchmark::RegisterBenchmark(
        ("channels_" + when + "/upper_bound").c_str(),
        [random](benchmark::State& s) { upper_bound_per_channel(s, random); }));
  }
}

}  // namespace

int main(int argc, char** argv) {
  register_all();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
