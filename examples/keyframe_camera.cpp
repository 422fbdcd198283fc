// A camera flying through key frames placed at irregular times (seconds).
// Samples the path at 60 frames per second and prints, as CSV, the time,
// position, velocity (units per second: the knot-interval scaling at work)
// and speed. With --svg, plots speed over time as an SVG instead.
//
//   keyframe_camera            CSV on stdout
//   keyframe_camera --svg      speed plot on stdout
#include <crspline/crspline.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstring>
#include <span>
#include <vector>

#include <glm/geometric.hpp>

namespace {

struct Sample {
  double time;
  glm::dvec3 position;
  glm::dvec3 velocity;
};

void print_csv(std::vector<Sample> const& samples) {
  std::printf("time,x,y,z,vx,vy,vz,speed\n");
  for (Sample const& s : samples) {
    std::printf("%.4f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f\n", s.time, s.position.x, s.position.y,
                s.position.z, s.velocity.x, s.velocity.y, s.velocity.z, glm::length(s.velocity));
  }
}

// A step of 1, 2 or 5 times a power of ten giving about `ticks` ticks over span.
double nice_step(double span, int ticks) {
  double const raw = span / ticks;
  double const power = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0}) {
    if (m * power >= raw) {
      return m * power;
    }
  }
  return 10 * power;
}

// Speed over time, with axes, tick labels and the key frames marked.
void print_svg(std::vector<Sample> const& samples, std::vector<double> const& times) {
  double const width = 680;
  double const height = 340;
  double const left = 60;
  double const right = 20;
  double const top = 50;
  double const bottom = 50;
  double top_speed = 0;
  for (Sample const& s : samples) {
    top_speed = std::max(top_speed, glm::length(s.velocity));
  }
  double const v_step = nice_step(top_speed, 5);
  double const v_max = std::ceil(top_speed / v_step) * v_step;
  double const t0 = samples.front().time;
  double const t1 = samples.back().time;
  auto const px = [&](double t) { return left + (t - t0) / (t1 - t0) * (width - left - right); };
  auto const py = [&](double v) { return height - bottom - v / v_max * (height - top - bottom); };
  std::printf(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" "
      "font-family=\"sans-serif\" font-size=\"12\">\n",
      width, height);
  std::printf("<rect width=\"100%%\" height=\"100%%\" fill=\"white\"/>\n");
  // Speed ticks and grid.
  for (double v = 0; v <= v_max + 1e-9; v += v_step) {
    std::printf("<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\" stroke=\"#eee\"/>\n", left,
                py(v), width - right, py(v));
    std::printf("<text x=\"%.2f\" y=\"%.2f\" text-anchor=\"end\">%g</text>\n", left - 6, py(v) + 4,
                v);
  }
  // Key frames: dashed lines, labelled with their times above the plot.
  for (std::size_t k = 0; k < times.size(); ++k) {
    double const x = px(times[k]);
    std::printf(
        "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\" stroke=\"#999\" "
        "stroke-dasharray=\"4 3\"/>\n",
        x, top, x, height - bottom);
    std::printf("<text x=\"%.2f\" y=\"%.2f\" text-anchor=\"middle\" fill=\"#555\">key %zu</text>\n",
                x, top - 6, k);
  }
  // Time ticks.
  for (double t = std::ceil(t0); t <= t1 + 1e-9; t += 1) {
    std::printf("<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\" stroke=\"black\"/>\n", px(t),
                height - bottom, px(t), height - bottom + 5);
    std::printf("<text x=\"%.2f\" y=\"%.2f\" text-anchor=\"middle\">%g</text>\n", px(t),
                height - bottom + 18, t);
  }
  // Axes and their names.
  std::printf(
      "<polyline fill=\"none\" stroke=\"black\" points=\"%.2f,%.2f %.2f,%.2f %.2f,%.2f\"/>\n", left,
      top, left, height - bottom, width - right, height - bottom);
  std::printf("<text x=\"%.2f\" y=\"%.2f\" text-anchor=\"middle\">time (s)</text>\n",
              0.5 * (left + width - right), height - 12);
  std::printf(
      "<text x=\"16\" y=\"%.2f\" text-anchor=\"middle\" "
      "transform=\"rotate(-90 16 %.2f)\">speed (units/s)</text>\n",
      0.5 * (top + height - bottom), 0.5 * (top + height - bottom));
  std::printf("<polyline fill=\"none\" stroke=\"#1f77b4\" stroke-width=\"2\" points=\"");
  for (Sample const& s : samples) {
    std::printf("%.2f,%.2f ", px(s.time), py(glm::length(s.velocity)));
  }
  std::printf("\"/>\n");
  std::printf(
      "<text x=\"%.2f\" y=\"18\">Camera speed through key frames at uneven times "
      "(peak %.2f units/s)</text>\n",
      left, top_speed);
  std::printf("</svg>\n");
}

}  // namespace

int main(int argc, char** argv) {
  bool svg = false;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--help") == 0 || std::strcmp(argv[i], "-h") == 0) {
      std::printf(
          "usage: keyframe_camera [--svg]\n"
          "A camera through six key frames at uneven times, sampled at 60 frames a second:\n"
          "time, position, velocity (units per second) and speed as CSV on standard\n"
          "output, or with --svg a plot of speed over time.\n");
      return 0;
    }
    if (std::strcmp(argv[i], "--svg") == 0) {
      svg = true;
    } else {
      std::fprintf(stderr,
                   "keyframe_camera: unknown argument '%s' (usage: keyframe_camera [--svg])\n",
                   argv[i]);
      return 2;
    }
  }

  // Key frames: where the camera is, and when. The gaps are uneven on purpose.
  std::vector<double> const times{0.0, 0.8, 2.5, 3.0, 4.6, 6.0};
  std::vector<glm::dvec3> const keys{{0, 2, 0},   {4, 2.5, 1}, {9, 3, -2},
                                     {10, 2, -3}, {14, 1, 0},  {15, 1.5, 4}};
  crspline::CatmullRomCurve<3, double> const path(times, keys);

  // 60 frames a second from the first key: fixed steps from a start time.
  double const fps = 60;
  auto const frames = static_cast<std::size_t>((path.t_max() - path.t_min()) * fps);
  double const t0 = path.t_min();
  double const t1 = t0 + static_cast<double>(frames) / fps;
  std::vector<glm::dvec3> positions(frames + 1);
  std::vector<glm::dvec3> velocities(frames + 1);
  path.sample(std::span<glm::dvec3>(positions), t0, t1);
  path.sample<1>(std::span<glm::dvec3>(velocities), t0, t1);
  std::vector<Sample> samples;
  for (std::size_t f = 0; f <= frames; ++f) {
    samples.push_back({t0 + static_cast<double>(f) / fps, positions[f], velocities[f]});
  }
  if (svg) {
    print_svg(samples, times);
  } else {
    print_csv(samples);
  }
  return 0;
}
