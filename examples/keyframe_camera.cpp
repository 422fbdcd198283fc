// A camera flying through key frames placed at irregular times (seconds).
// Samples the path at 60 frames per second and prints, as CSV, the time,
// position, velocity (units per second: the knot-interval scaling at work)
// and speed. With --svg, plots speed over time as an SVG instead.
//
//   keyframe_camera            CSV on stdout
//   keyframe_camera --svg      speed plot on stdout
#include <crspline/crspline.hpp>

#include <cstdio>
#include <cstring>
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

void print_svg(std::vector<Sample> const& samples, std::vector<double> const& times) {
  double const width = 640;
  double const height = 320;
  double const margin = 40;
  double top_speed = 0;
  for (Sample const& s : samples) {
    top_speed = std::max(top_speed, glm::length(s.velocity));
  }
  double const t0 = samples.front().time;
  double const t1 = samples.back().time;
  auto const px = [&](double t) { return margin + (t - t0) / (t1 - t0) * (width - 2 * margin); };
  auto const py = [&](double v) { return height - margin - v / top_speed * (height - 2 * margin); };
  std::printf("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\">\n", width,
              height);
  std::printf("<rect width=\"100%%\" height=\"100%%\" fill=\"white\"/>\n");
  for (double t : times) {
    std::printf("<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\" stroke=\"#ccc\"/>\n", px(t),
                margin, px(t), height - margin);
  }
  std::printf("<polyline fill=\"none\" stroke=\"#1f77b4\" stroke-width=\"2\" points=\"");
  for (Sample const& s : samples) {
    std::printf("%.2f,%.2f ", px(s.time), py(glm::length(s.velocity)));
  }
  std::printf("\"/>\n");
  std::printf(
      "<text x=\"%.0f\" y=\"%.0f\" font-family=\"sans-serif\" font-size=\"12\">speed "
      "(units/s) over time (s); grey lines are key frames; peak %.2f</text>\n",
      margin, margin - 12, top_speed);
  std::printf("</svg>\n");
}

}  // namespace

int main(int argc, char** argv) {
  bool svg = false;
  for (int i = 1; i < argc; ++i) {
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

  std::vector<Sample> samples;
  double const fps = 60;
  auto const frames = static_cast<int>((path.t_max() - path.t_min()) * fps);
  for (int f = 0; f <= frames; ++f) {
    double const t = path.t_min() + f / fps;
    samples.push_back({t, path.position(t), path.derivative(t)});
  }
  if (svg) {
    print_svg(samples, times);
  } else {
    print_csv(samples);
  }
  return 0;
}
