// A camera on a closed rail: it moves at constant speed along a loop (arc
// length from crspline::Measured), banks with roll keys on top of the rail's
// rotation-minimizing frame (path_orientation with a PCHIP roll channel), and
// looks around by a RotationCurve through look-at keys. Prints CSV at 30
// frames per second: time, position, the rail's and the look quaternions
// (w, x, y, z) and the look's angular speed (radians per second); with --svg,
// a top view with the camera every half second and where it looks.
//
//   camera_rail          CSV on stdout
//   camera_rail --svg    the top view on stdout
#include <crspline/crspline.hpp>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <span>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

namespace {

constexpr double kDuration = 12.0;  // seconds for one lap
constexpr double kFps = 30.0;

struct Rig {
  crspline::Measured<crspline::CatmullRomCurve<3, double>> rail;
  crspline::HermiteCurve<1, double> roll;  // radians, over the rail's parameter
  crspline::RotationCurve<double> look;    // over time
};

// Where the camera is at time t: constant speed along the rail.
double rail_parameter(Rig const& rig, double t) {
  return rig.rail.parameter_at_length(rig.rail.length() * t / kDuration);
}

Rig make_rig() {
  // A loop over rolling ground (z up), centripetal so it does not kink.
  std::vector<glm::dvec3> const points{{0, 0, 1},   {6, -1, 1.5}, {10, 3, 2.5}, {8, 8, 1},
                                       {3, 9, 0.5}, {-2, 6, 1.5}, {-3, 2, 2}};
  crspline::CatmullRomCurve<3, double> const loop(points, {.alpha = 0.5, .closed = true});
  // Bank into the bends: roll keys at the rail's knots (the last closes the loop).
  std::vector<double> const knots(loop.knots().begin(), loop.knots().end());
  std::vector<glm::dvec1> const bank{glm::dvec1(0),    glm::dvec1(0.35), glm::dvec1(0.5),
                                     glm::dvec1(0.1),  glm::dvec1(-0.2), glm::dvec1(-0.4),
                                     glm::dvec1(-0.1), glm::dvec1(0)};
  auto roll = crspline::pchip(knots, bank);
  crspline::Measured rail(loop);
  // Look-at keys every two seconds: towards a tower at the loop's centre,
  // except a glance outwards halfway round.
  glm::dvec3 const tower(3.5, 4, 3);
  std::vector<double> times;
  std::vector<glm::dquat> keys;
  for (double t = 0; t < kDuration; t += 2.0) {
    double const x = rail.parameter_at_length(rail.length() * t / kDuration);
    glm::dvec3 const at = rail.position(x);
    glm::dvec3 const target = t == 6.0 ? at + (at - tower) : tower;
    keys.push_back(glm::quatLookAt(glm::normalize(target - at), glm::dvec3(0, 0, 1)));
    times.push_back(t);
  }
  times.push_back(kDuration);  // the loop's closing knot
  crspline::RotationCurve<double> look(times, keys, {.closed = true});
  return Rig{std::move(rail), std::move(roll), std::move(look)};
}

void print_csv(Rig const& rig) {
  auto const frames = static_cast<std::size_t>(kDuration * kFps) + 1;
  std::vector<double> times(frames);
  std::vector<double> xs(frames);
  for (std::size_t f = 0; f < frames; ++f) {
    times[f] = static_cast<double>(f) / kFps;
    xs[f] = rail_parameter(rig, times[f]);
  }
  std::vector<glm::dquat> rail(frames);
  crspline::path_orientation(rig.rail, std::span<double const>(xs), std::span<glm::dquat>(rail),
                             rig.roll);
  std::printf("time,x,y,z,rail_w,rail_x,rail_y,rail_z,look_w,look_x,look_y,look_z,look_speed\n");
  for (std::size_t f = 0; f < frames; ++f) {
    glm::dvec3 const p = rig.rail.position(xs[f]);
    glm::dquat const look = rig.look.orientation(times[f]);
    double const speed = glm::length(rig.look.angular_velocity(times[f]));
    std::printf("%.4f,%.5f,%.5f,%.5f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.5f\n", times[f], p.x,
                p.y, p.z, rail[f].w, rail[f].x, rail[f].y, rail[f].z, look.w, look.x, look.y,
                look.z, speed);
  }
}

void print_svg(Rig const& rig) {
  double const scale = 40;
  double const dx = 160;
  double const dy = 440;
  auto const map = [&](glm::dvec3 p) { return glm::dvec2(dx + scale * p.x, dy - scale * p.y); };
  std::printf(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"640\" height=\"520\" "
      "viewBox=\"0 0 640 520\" font-family=\"sans-serif\">\n"
      "<rect width=\"100%%\" height=\"100%%\" fill=\"white\"/>\n");
  // The rail, as its exact Beziers projected on the ground.
  auto const beziers = rig.rail.to_beziers();
  glm::dvec2 const start = map(beziers.front()[0]);
  std::printf("<path fill=\"none\" stroke=\"#888\" stroke-width=\"2\" d=\"M %.2f %.2f", start.x,
              start.y);
  for (auto const& b : beziers) {
    glm::dvec2 const c1 = map(b[1]);
    glm::dvec2 const c2 = map(b[2]);
    glm::dvec2 const e = map(b[3]);
    std::printf(" C %.2f %.2f, %.2f %.2f, %.2f %.2f", c1.x, c1.y, c2.x, c2.y, e.x, e.y);
  }
  std::printf("\"/>\n");
  glm::dvec2 const tower = map(glm::dvec3(3.5, 4, 3));
  std::printf("<rect x=\"%.2f\" y=\"%.2f\" width=\"12\" height=\"12\" fill=\"#2ca02c\"/>\n",
              tower.x - 6, tower.y - 6);
  // Every half second: the camera (dot) and where it looks (arrow, the look
  // quaternion's -Z axis, 1.2 units long).
  for (double t = 0; t < kDuration; t += 0.5) {
    glm::dvec3 const p = rig.rail.position(rail_parameter(rig, t));
    glm::dvec3 const forward = rig.look.orientation(t) * glm::dvec3(0, 0, -1);
    glm::dvec2 const a = map(p);
    glm::dvec2 const b = map(p + 1.2 * forward);
    std::printf(
        "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\" stroke=\"#1f77b4\" "
        "stroke-width=\"2\"/>\n<circle cx=\"%.2f\" cy=\"%.2f\" r=\"3.5\" fill=\"%s\"/>\n",
        a.x, a.y, b.x, b.y, a.x, a.y, t == 0 ? "#d62728" : "black");
  }
  std::printf(
      "<text x=\"20\" y=\"24\" font-size=\"14\">top view: the rail (grey), the camera every "
      "0.5 s (start red),</text>\n"
      "<text x=\"20\" y=\"42\" font-size=\"14\">where it looks (blue), the tower it watches "
      "(green); at 6 s it glances away</text>\n</svg>\n");
}

}  // namespace

int main(int argc, char** argv) {
  bool svg = false;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--help") == 0 || std::strcmp(argv[i], "-h") == 0) {
      std::printf(
          "usage: camera_rail [--svg]\n"
          "A camera at constant speed on a closed rail, rolling by PCHIP keys and looking\n"
          "by RotationCurve keys: time, position, rail and look quaternions and angular\n"
          "speed as CSV at 30 frames a second, or with --svg a top view.\n");
      return 0;
    }
    if (std::strcmp(argv[i], "--svg") == 0) {
      svg = true;
    } else {
      std::fprintf(stderr, "camera_rail: unknown argument '%s' (usage: camera_rail [--svg])\n",
                   argv[i]);
      return 2;
    }
  }
  Rig const rig = make_rig();
  if (svg) {
    print_svg(rig);
  } else {
    print_csv(rig);
  }
  return 0;
}
