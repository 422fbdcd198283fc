// A glTF 2.0 animation clip played at 60 frames per second: node
// translations, rotations and scales and a mesh's morph-target weights, with
// samplers in all three of glTF's interpolations (STEP, LINEAR, CUBICSPLINE).
// The accessors are written out below as a glTF file stores them (times, and
// x, y, z, w for rotations), read in place by from_gltf; they are
// examples/testdata/clip.glb's (tests/data/make_three_clip.mjs). Each frame is
// sampled with one cursor per channel into a pose's arrays and printed as one
// CSV row. Built with tinygltf (when CMake finds it), it plays a .glb or
// .gltf file's first animation instead (examples/testdata/clip.glb holds the
// same clip, tests/three_clip_test.cpp compares it with three.js).
//
//   clip_player [FILE.glb]       frame,time,... for the whole clip on stdout
//   clip_player --fps N          N frames a second instead of 60
//   clip_player --help           this text
#include <crspline/crspline.hpp>

#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <span>
#include <string>
#include <vector>

#include "clip.hpp"
#if CRSPLINE_EXAMPLE_TINYGLTF
#  include "gltf_clip.hpp"
#endif

namespace {

using crspline::Interpolation;

// ---- The clip's accessors ------------------------------------------------

// Node 0 (a crate): slides LINEAR, turns LINEAR (slerp), scale held (STEP).
std::vector<float> const kSlideTimes = {0.0f, 1.0f, 2.0f};
std::vector<glm::vec3> const kSlide = {{0, 0, 0}, {2, 0, 0}, {2, 0, 3}};
std::vector<float> const kTurnTimes = {0.0f, 1.0f, 2.0f};
std::vector<float> const kTurn = {0, 0, 0, 1, 0, 0.7071068f, 0, 0.7071068f, 0, 1, 0, 0};
std::vector<float> const kPopTimes = {0.0f, 0.5f, 1.5f};
std::vector<glm::vec3> const kPop = {{1, 1, 1}, {1.5f, 1.5f, 1.5f}, {1, 1, 1}};

// Node 1 (a drone): flies CUBICSPLINE (in-tangent, value, out-tangent per
// key), banks CUBICSPLINE on quaternion components, breathes LINEAR in scale.
std::vector<float> const kFlyTimes = {0.0f, 1.0f, 2.0f};
std::vector<glm::vec3> const kFly = {{0, 0, 0}, {0, 1, 0},  {2, 0, 0},   // key 0
                                     {2, 0, 0}, {1, 2, 1},  {0, 0, 2},   // key 1
                                     {0, 0, 2}, {0, 1, -1}, {0, 0, 0}};  // key 2
std::vector<float> const kBankTimes = {0.0f, 2.0f};
std::vector<float> const kBank = {
    0, 0, 0,     0, 0, 0, 0,          1,          0, 0, 0.3f, 0,   // key 0
    0, 0, -0.1f, 0, 0, 0, 0.3826834f, 0.9238795f, 0, 0, 0,    0};  // key 1
std::vector<float> const kBreatheTimes = {0.0f, 1.0f, 2.0f};
std::vector<glm::vec3> const kBreathe = {{1, 1, 1}, {1.2f, 0.8f, 1.2f}, {1, 1, 1}};

// Node 2 (a signal light): jumps between two places (STEP), swings LINEAR
// through keys on both hemispheres (slerp takes the shorter way), doubles in
// size at 1 s (STEP).
std::vector<float> const kJumpTimes = {0.0f, 0.75f, 1.5f};
std::vector<glm::vec3> const kJump = {{0, 2, 0}, {1, 2, 0}, {0, 2, 0}};
std::vector<float> const kSwingTimes = {0.0f, 0.75f, 1.5f};
std::vector<float> const kSwing = {0, 0, 0, 1, 0, 0, -0.6f, -0.8f, 0.6f, 0, 0, 0.8f};
std::vector<float> const kGrowTimes = {0.0f, 1.0f};
std::vector<glm::vec3> const kGrow = {{1, 1, 1}, {2, 2, 2}};

// The light's mesh: two morph targets, weights CUBICSPLINE (per key: 2
// in-tangents, 2 weights, 2 out-tangents).
std::vector<float> const kMorphTimes = {0.0f, 1.0f, 2.0f};
std::vector<float> const kMorph = {0, 0, 0, 1, 1, 0, 1, -1, 0.5f, 0.5f, 0, 0, 0, 0, 1, 0, 0, 0};

// The built-in clip: nodes 0 and 1, and node 2 with the morph weights.
gltf_clip::Clip built_in_clip() {
  using Curve = crspline::HermiteCurve<3>;
  using Rotation = crspline::RotationCurve<float>;
  gltf_clip::Clip clip;
  clip.nodes.push_back({"crate", Curve::from_gltf(kSlideTimes, kSlide, Interpolation::linear),
                        Rotation::from_gltf(kTurnTimes, kTurn, Interpolation::linear),
                        Curve::from_gltf(kPopTimes, kPop, Interpolation::constant), std::nullopt});
  clip.nodes.push_back({"drone", Curve::from_gltf(kFlyTimes, kFly, Interpolation::cubic),
                        Rotation::from_gltf(kBankTimes, kBank, Interpolation::cubic),
                        Curve::from_gltf(kBreatheTimes, kBreathe, Interpolation::linear),
                        std::nullopt});
  clip.nodes.push_back(
      {"light", Curve::from_gltf(kJumpTimes, kJump, Interpolation::constant),
       Rotation::from_gltf(kSwingTimes, kSwing, Interpolation::linear),
       Curve::from_gltf(kGrowTimes, kGrow, Interpolation::constant),
       crspline::Channels<float>::from_gltf(kMorphTimes, kMorph, 2, Interpolation::cubic)});
  clip.duration = 2.0f;
  return clip;
}

// One frame of the clip, in arrays as a runtime keeps them.
struct Pose {
  std::vector<glm::vec3> translation;
  std::vector<glm::quat> rotation;
  std::vector<glm::vec3> scale;
  std::vector<float> weights;
};

int usage(FILE* to, int code) {
  std::fprintf(to,
               "usage: clip_player [--fps N] [FILE.glb|FILE.gltf]\n"
               "Plays a glTF 2.0 clip (built in: 3 nodes' translation, rotation and scale and\n"
               "2 morph weights, in STEP, LINEAR and CUBICSPLINE samplers; or a file's first\n"
               "animation, when built with tinygltf) and prints one CSV row per frame:\n"
               "frame,time, then per node tx,ty,tz,qx,qy,qz,qw,sx,sy,sz, then the weights.\n");
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  int fps = 60;
  std::string file;
  for (int i = 1; i < argc; ++i) {
    std::string const arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      return usage(stdout, 0);
    }
    if (arg == "--fps" && i + 1 < argc) {
      fps = std::atoi(argv[++i]);
      if (fps <= 0 || fps > 100000) {
        std::fprintf(stderr, "clip_player: --fps takes a positive frame rate, not '%s'\n", argv[i]);
        return 2;
      }
      continue;
    }
#if CRSPLINE_EXAMPLE_TINYGLTF
    if (file.empty() && !arg.empty() && arg[0] != '-') {
      file = arg;
      continue;
    }
#endif
    std::fprintf(stderr, "clip_player: unknown argument '%s'\n", arg.c_str());
    return usage(stderr, 2);
  }

  gltf_clip::Clip clip;
  try {
#if CRSPLINE_EXAMPLE_TINYGLTF
    clip = file.empty() ? built_in_clip() : gltf_clip::load_file(file);
#else
    clip = built_in_clip();
#endif
  } catch (std::exception const& e) {
    std::fprintf(stderr, "clip_player: %s\n", e.what());
    return 1;
  }

  // The pose's arrays, and one cursor per channel: each frame's lookup
  // starts from the last one.
  std::size_t const count = clip.nodes.size();
  std::size_t weight_count = 0;
  for (gltf_clip::Node const& n : clip.nodes) {
    weight_count += n.weights ? n.weights->channel_count() : 0;
  }
  Pose pose{std::vector<glm::vec3>(count), std::vector<glm::quat>(count),
            std::vector<glm::vec3>(count), std::vector<float>(weight_count)};
  std::vector<crspline::Cursor> cursors(4 * count);

  std::printf("frame,time");
  for (std::size_t n = 0; n < count; ++n) {
    std::printf(",n%zu_tx,n%zu_ty,n%zu_tz,n%zu_qx,n%zu_qy,n%zu_qz,n%zu_qw,n%zu_sx,n%zu_sy,n%zu_sz",
                n, n, n, n, n, n, n, n, n, n);
  }
  for (std::size_t w = 0; w < weight_count; ++w) {
    std::printf(",w%zu", w);
  }
  std::printf("\n");
  auto const frames = static_cast<long>(clip.duration * float(fps) + 0.5f);
  for (long f = 0; f <= frames; ++f) {
    float const t = float(f) / float(fps);
    std::size_t w = 0;
    for (std::size_t n = 0; n < count; ++n) {
      gltf_clip::Node const& node = clip.nodes[n];
      pose.translation[n] =
          node.translation ? node.translation->position(t, cursors[4 * n]) : glm::vec3(0);
      pose.rotation[n] =
          node.rotation ? node.rotation->orientation(t, cursors[4 * n + 1]) : glm::quat(1, 0, 0, 0);
      pose.scale[n] = node.scale ? node.scale->position(t, cursors[4 * n + 2]) : glm::vec3(1);
      if (node.weights) {
        std::span<float> const out(pose.weights.data() + w, node.weights->channel_count());
        node.weights->evaluate(t, out, cursors[4 * n + 3]);
        w += out.size();
      }
    }

    std::printf("%ld,%.4f", f, double(t));
    for (std::size_t n = 0; n < count; ++n) {
      glm::vec3 const& p = pose.translation[n];
      glm::quat const& q = pose.rotation[n];
      glm::vec3 const& s = pose.scale[n];
      std::printf(",%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f", double(p.x), double(p.y),
                  double(p.z), double(q.x), double(q.y), double(q.z), double(q.w), double(s.x),
                  double(s.y), double(s.z));
    }
    for (float v : pose.weights) {
      std::printf(",%.5f", double(v));
    }
    std::printf("\n");
  }
  return 0;
}
