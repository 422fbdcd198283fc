// A glTF 2.0 animation read with tinygltf into crspline samplers: each
// channel's accessors handed to from_gltf in place (times and rotations as
// floats, translations and scales as glm::vec3, morph weights as rows of
// floats). Used by clip_player (when CMake finds tinygltf) and by
// tests/three_clip_test.cpp.
#pragma once

#include <crspline/crspline.hpp>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include <tiny_gltf.h>

#include "clip.hpp"

namespace gltf_clip {

// An accessor's floats, in place in the buffer: tightly packed floats only.
inline std::span<float const> floats(tinygltf::Model const& model, int index) {
  tinygltf::Accessor const& a = model.accessors.at(static_cast<std::size_t>(index));
  if (a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT || a.sparse.isSparse) {
    throw std::runtime_error("accessor " + std::to_string(index) + ": not plain floats");
  }
  tinygltf::BufferView const& view = model.bufferViews.at(static_cast<std::size_t>(a.bufferView));
  int const width = tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(a.type));
  if (view.byteStride != 0 && view.byteStride != sizeof(float) * static_cast<std::size_t>(width)) {
    throw std::runtime_error("accessor " + std::to_string(index) + ": interleaved");
  }
  std::vector<unsigned char> const& data =
      model.buffers.at(static_cast<std::size_t>(view.buffer)).data;
  std::size_t const start = view.byteOffset + a.byteOffset;
  std::size_t const count = a.count * static_cast<std::size_t>(width);
  if (start % alignof(float) != 0 || start + count * sizeof(float) > data.size()) {
    throw std::runtime_error("accessor " + std::to_string(index) + ": outside its buffer");
  }
  // The bytes are glTF's little-endian IEEE floats, which is what a float is
  // on the machines crspline runs on: read in place, as the accessor intends.
  // cppcheck-suppress invalidPointerCast
  return {reinterpret_cast<float const*>(data.data() + start), count};
}

// glm::vec3 is three packed floats, so a VEC3 accessor is read as one.
static_assert(sizeof(glm::vec3) == 3 * sizeof(float));
inline std::span<glm::vec3 const> vec3s(std::span<float const> f) {
  return {reinterpret_cast<glm::vec3 const*>(f.data()), f.size() / 3};
}

inline crspline::Interpolation interpolation(std::string const& name) {
  if (name == "STEP") {
    return crspline::Interpolation::constant;
  }
  if (name == "CUBICSPLINE") {
    return crspline::Interpolation::cubic;
  }
  return crspline::Interpolation::linear;  // LINEAR, glTF's default
}

// The samplers of animation `which`; throws (crspline's errors name the key).
inline Clip load(tinygltf::Model const& model, std::size_t which = 0) {
  Clip clip;
  for (tinygltf::Node const& n : model.nodes) {
    clip.nodes.push_back({n.name, {}, {}, {}, {}});
  }
  tinygltf::Animation const& animation = model.animations.at(which);
  for (tinygltf::AnimationChannel const& channel : animation.channels) {
    tinygltf::AnimationSampler const& sampler =
        animation.samplers.at(static_cast<std::size_t>(channel.sampler));
    std::span<float const> const times = floats(model, sampler.input);
    std::span<float const> const values = floats(model, sampler.output);
    crspline::Interpolation const mode = interpolation(sampler.interpolation);
    Node& node = clip.nodes.at(static_cast<std::size_t>(channel.target_node));
    std::string const& path = channel.target_path;
    if (path == "translation") {
      node.translation = crspline::HermiteCurve<3>::from_gltf(times, vec3s(values), mode);
    } else if (path == "scale") {
      node.scale = crspline::HermiteCurve<3>::from_gltf(times, vec3s(values), mode);
    } else if (path == "rotation") {
      node.rotation = crspline::RotationCurve<float>::from_gltf(times, values, mode);
    } else if (path == "weights") {
      std::size_t const per_key = mode == crspline::Interpolation::cubic ? 3 : 1;
      std::size_t const targets = times.empty() ? 0 : values.size() / (times.size() * per_key);
      node.weights = crspline::Channels<float>::from_gltf(times, values, targets, mode);
    }
    if (!times.empty() && times.back() > clip.duration) {
      clip.duration = times.back();
    }
  }
  return clip;
}

inline Clip load_file(std::string const& file) {
  tinygltf::TinyGLTF loader;
  tinygltf::Model model;
  std::string error;
  std::string warning;
  bool const binary = file.size() > 4 && file.compare(file.size() - 4, 4, ".glb") == 0;
  bool const read = binary ? loader.LoadBinaryFromFile(&model, &error, &warning, file)
                           : loader.LoadASCIIFromFile(&model, &error, &warning, file);
  if (!read) {
    throw std::runtime_error(file + ": " + error);
  }
  if (model.animations.empty()) {
    throw std::runtime_error(file + ": no animation");
  }
  return load(model);
}

}  // namespace gltf_clip
