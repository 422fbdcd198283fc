// A glTF clip played by crspline against three.js playing the same file:
// examples/testdata/clip.glb (three nodes' translations, rotations and
// scales and a mesh's two morph weights, in STEP, LINEAR and CUBICSPLINE),
// and tests/data/three_clip.csv, what three.js r187's GLTFLoader and
// AnimationMixer give at 60 fps (both made by tests/data/make_three_clip.mjs).
// Built when CMake finds tinygltf, which reads the file.
#include <cmath>
#include <cstddef>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "gltf_clip.hpp"
#include "test_framework.hpp"

namespace {

std::vector<std::vector<double>> read_rows(std::string const& file) {
  std::ifstream in(file);
  REQUIRE(in.good());
  std::string line;
  std::getline(in, line);  // the header
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream fields(line);
    std::string field;
    while (std::getline(fields, field, ',')) {
      row.push_back(std::stod(field));
    }
    rows.push_back(row);
  }
  return rows;
}

}  // namespace

TEST_CASE("a glTF clip plays as three.js plays it, in every interpolation", "[gltf][three]") {
  gltf_clip::Clip const clip = gltf_clip::load_file(CRSPLINE_EXAMPLE_DATA_DIR "/clip.glb");
  std::vector<std::vector<double>> const rows = read_rows(CRSPLINE_TEST_DATA_DIR "/three_clip.csv");
  REQUIRE(clip.nodes.size() == 3);
  REQUIRE(rows.size() == 121);  // 2 s at 60 fps, both ends
  CHECK(clip.duration == 2.0f);
  std::vector<crspline::Cursor> cursors(4 * clip.nodes.size());
  std::vector<float> weights(2);
  for (std::size_t f = 0; f < rows.size(); ++f) {
    float const t = float(f) / 60.0f;
    std::vector<double> got;
    for (std::size_t n = 0; n < clip.nodes.size(); ++n) {
      gltf_clip::Node const& node = clip.nodes[n];
      glm::vec3 const p =
          node.translation ? node.translation->position(t, cursors[4 * n]) : glm::vec3(0);
      glm::quat const q =
          node.rotation ? node.rotation->orientation(t, cursors[4 * n + 1]) : glm::quat(1, 0, 0, 0);
      glm::vec3 const s = node.scale ? node.scale->position(t, cursors[4 * n + 2]) : glm::vec3(1);
      for (float v : {p.x, p.y, p.z, q.x, q.y, q.z, q.w, s.x, s.y, s.z}) {
        got.push_back(static_cast<double>(v));
      }
      if (node.weights) {
        node.weights->evaluate(t, weights, cursors[4 * n + 3]);
      }
    }
    for (float v : weights) {
      got.push_back(static_cast<double>(v));
    }
    std::vector<double> const& want = rows[f];
    REQUIRE(want.size() == got.size() + 1);  // and the time
    for (std::size_t c = 0; c < got.size(); ++c) {
      INFO("frame " << f << " column " << c + 1 << ": crspline " << got[c] << ", three.js "
                    << want[c + 1]);
      CHECK(std::fabs(got[c] - want[c + 1]) <= 2e-6 * (1 + std::fabs(want[c + 1])));
    }
  }
}
