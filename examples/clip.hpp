// An animation clip as a runtime holds it: per node, the samplers of its
// animated properties (absent ones keep the node's own value), and the
// morph weights of its mesh. Filled by gltf_clip.hpp from a file, or by
// clip_player from its built-in data.
#pragma once

#include <crspline/crspline.hpp>

#include <optional>
#include <string>
#include <vector>

namespace gltf_clip {

struct Node {
  std::string name;
  std::optional<crspline::HermiteCurve<3>> translation;
  std::optional<crspline::RotationSampler<float>> rotation;
  std::optional<crspline::HermiteCurve<3>> scale;
  std::optional<crspline::Channels<float>> weights;
};

struct Clip {
  std::vector<Node> nodes;  // one per node of the file, in its order
  float duration = 0;       // the last key time of any channel
};

}  // namespace gltf_clip
