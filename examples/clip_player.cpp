// A glTF 2.0 animation clip played at 60 frames per second: node
// translations, rotations and scales and a mesh's morph-target weights, with
// samplers in all three of glTF's interpolations (STEP, LINEAR, CUBICSPLINE).
// The accessors are written out below as a glTF file stores them (times, and
// x, y, z, w for rotations), read in place by from_gltf. Each frame is
// sampled with one cursor per channel into a pose's arrays and printed as one
// CSV row.
//
//   clip_player                  frame,time,... for the whole clip on stdout
//   clip_player --fps N          N frames a second instead of 60
//   clip_player --help           this text
#include <crspline/crspline.hpp>

#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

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

// Node 2 (a signal light): jumps between two places, snaps between two headings (STEP).
std::vector<float> const kJumpTimes = {0.0f, 0.75f, 1.5f};
std::vector<glm::vec3> const kJump = {{0, 2, 0}, {1, 2, 0}, {0, 2, 0}};
std::vector<float> const kSnapTimes = {0.0f, 1.0f};
std::vector<float> const kSnap = {0, 0, 0, 1, 0, 0, 1, 0};

// The crate's mesh: two morph targets, weights LINEAR (2 per key), and a
// third CUBICSPLINE sampler would store 6 per key the same way.
std::vector<float> const kMorphTimes = {0.0f, 1.0f, 2.0f};
std::vector<float> const kMorph = {0, 1, 1, 0, 0.5f, 0.5f};

struct Node {
  crspline::HermiteCurve<3> translation;
  crspline::RotationSampler<float> rotation;
  crspline::HermiteCurve<3> scale;
};

std::vector<Node> load_nodes() {
  using Curve = crspline::HermiteCurve<3>;
  using Rotation = crspline::RotationCurve<float>;
  std::vector<Node> nodes;
  nodes.push_back({Curve::from_gltf(kSlideTimes, kSlide, Interpolation::linear),
                   Rotation::from_gltf(kTurnTimes, kTurn, Interpolation::linear),
                   Curve::from_gltf(kPopTimes, kPop, Interpolation::constant)});
  nodes.push_back({Curve::from_gltf(kFlyTimes, kFly, Interpolation::cubic),
                   Rotation::from_gltf(kBankTimes, kBank, Interpolation::cubic),
                   Curve::from_gltf(kBreatheTimes, kBreathe, Interpolation::linear)});
  nodes.push_back({Curve::from_gltf(kJumpTimes, kJump, Interpolation::constant),
                   Rotation::from_gltf(kSnapTimes, kSnap, Interpolation::constant),
                   Curve::from_gltf(kJumpTimes, std::vector<glm::vec3>(3, glm::vec3(1)),
                                    Interpolation::constant)});
  return nodes;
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
               "usage: clip_player [--fps N]\n"
               "Plays a glTF 2.0 clip (3 nodes: translation, rotation, scale; 2 morph weights;\n"
               "STEP, LINEAR and CUBICSPLINE samplers) and prints one CSV row per frame:\n"
               "frame,time, then per node tx,ty,tz,qx,qy,qz,qw,sx,sy,sz, then the weights.\n");
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  int fps = 60;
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
    std::fprintf(stderr, "clip_player: unknown argument '%s'\n", arg.c_str());
    return usage(stderr, 2);
  }

  std::vector<Node> const nodes = load_nodes();
  auto const weights =
      crspline::Channels<float>::from_gltf(kMorphTimes, kMorph, 2, Interpolation::linear);
  // The clip lasts until its last key.
  float duration = weights.t_max();
  for (Node const& n : nodes) {
    for (float end : {n.translation.t_max(), n.rotation.t_max(), n.scale.t_max()}) {
      duration = end > duration ? end : duration;
    }
  }

  std::size_t const count = nodes.size();
  Pose pose{std::vector<glm::vec3>(count), std::vector<glm::quat>(count),
            std::vector<glm::vec3>(count), std::vector<float>(weights.channel_count())};
  // One cursor per channel: each frame's lookup starts from the last one.
  std::vector<crspline::Cursor> cursors(3 * count + 1);

  std::printf("frame,time");
  for (std::size_t n = 0; n < count; ++n) {
    std::printf(",n%zu_tx,n%zu_ty,n%zu_tz,n%zu_qx,n%zu_qy,n%zu_qz,n%zu_qw,n%zu_sx,n%zu_sy,n%zu_sz",
                n, n, n, n, n, n, n, n, n, n);
  }
  for (std::size_t w = 0; w < weights.channel_count(); ++w) {
    std::printf(",w%zu", w);
  }
  std::printf("\n");
  auto const frames = static_cast<long>(duration * float(fps) + 0.5f);
  for (long f = 0; f <= frames; ++f) {
    float const t = float(f) / float(fps);
    for (std::size_t n = 0; n < count; ++n) {
      pose.translation[n] = nodes[n].translation.position(t, cursors[3 * n]);
      pose.rotation[n] = nodes[n].rotation.orientation(t, cursors[3 * n + 1]);
      pose.scale[n] = nodes[n].scale.position(t, cursors[3 * n + 2]);
    }
    weights.evaluate(t, pose.weights, cursors[3 * count]);

    std::printf("%ld,%.4f", f, double(t));
    for (std::size_t n = 0; n < count; ++n) {
      glm::vec3 const& p = pose.translation[n];
      glm::quat const& q = pose.rotation[n];
      glm::vec3 const& s = pose.scale[n];
      std::printf(",%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f", double(p.x), double(p.y),
                  double(p.z), double(q.x), double(q.y), double(q.z), double(q.w), double(s.x),
                  double(s.y), double(s.z));
    }
    for (float w : pose.weights) {
      std::printf(",%.5f", double(w));
    }
    std::printf("\n");
  }
  return 0;
}
