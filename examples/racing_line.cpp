// The fastest lap of a closed track under car-like limits (crspline::TimedPath):
// speed 75 m/s, acceleration 6 m/s^2, braking 12 m/s^2, lateral acceleration
// 15 m/s^2 (about 1.5 g), and the same lap with the jerk limited. Writes an
// SVG of speed against distance: the curvature's speed envelope, the lap
// coloured by phase (accelerating, braking, cornering on the envelope, at
// the speed limit) and the jerk-limited lap over it; with --csv, the frames
// of the lap at 60 frames per second instead.
//
//   racing_line [-o FILE]                 the SVG (stdout without -o)
//   racing_line --csv [--jerk J] [-o FILE]  frames: time, distance, speed,
//                                         acceleration, x, y, z (the lap
//                                         with its jerk at most J m/s^3)
#include <crspline/crspline.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

namespace {

using Track = crspline::CatmullRomCurve<3, double>;

constexpr double kFps = 60.0;
constexpr double kDefaultJerk = 12.0;  // m/s^3: a gentle driver

char const usage_text[] =
    "usage: racing_line [--csv] [--jerk J] [-o FILE]\n"
    "  the fastest lap of a closed track: an SVG of speed against distance, or\n"
    "  with --csv its frames at 60 fps (time,distance,speed,acceleration,x,y,z)\n"
    "  --jerk J   the jerk limit in m/s^3 (the SVG's second lap; with --csv, the\n"
    "             lap the frames follow; default for the SVG: 12)\n";

int usage() {
  std::fputs(usage_text, stderr);
  return 2;
}

// A circuit of about 1.9 km, in metres: a long straight, then a run of
// bends. Centripetal, so that it neither kinks nor loops.
crspline::Measured<Track> make_track() {
  std::vector<glm::dvec3> const points{{0, 0, 0},     {300, 0, 0},   {520, 10, 0},  {600, 80, 1},
                                       {560, 160, 2}, {470, 170, 2}, {430, 230, 3}, {480, 300, 3},
                                       {420, 360, 2}, {250, 330, 1}, {120, 380, 0}, {20, 330, 0},
                                       {-60, 220, 0}, {-90, 100, 0}, {-60, 20, 0}};
  return crspline::Measured(Track(points, {.alpha = 0.5, .closed = true}));
}

crspline::MotionLimits<double> car_limits(double jerk) {
  return {
      .speed = 75, .acceleration = 6, .deceleration = 12, .lateral_acceleration = 15, .jerk = jerk};
}

// Writes text to the file, or to stdout for an empty name.
bool write(std::string const& name, std::string const& text) {
  std::FILE* out = name.empty() ? stdout : std::fopen(name.c_str(), "w");
  if (out == nullptr) {
    std::fprintf(stderr, "racing_line: %s: cannot open the file\n", name.c_str());
    return false;
  }
  bool const ok = std::fwrite(text.data(), 1, text.size(), out) == text.size();
  if (out != stdout) {
    std::fclose(out);
  }
  return ok;
}

std::string format(char const* f, double a, double b = 0, double c = 0, double d = 0) {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer, f, a, b, c, d);
  return buffer;
}

std::string csv(crspline::TimedPath<Track> const& lap) {
  std::string text = "time,distance,speed,acceleration,x,y,z\n";
  auto const frames = static_cast<std::size_t>(std::floor(lap.duration() * kFps)) + 1;
  // Frames at exactly 1/60 s: sample_states spreads them over the duration,
  // so ask state for each.
  for (std::size_t i = 0; i < frames; ++i) {
    auto const s = lap.state(static_cast<double>(i) / kFps);
    text += format("%.4f,%.3f,%.3f,%.3f,", s.time, s.distance, s.speed, s.acceleration) +
            format("%.3f,%.3f,%.3f\n", s.position.x, s.position.y, s.position.z);
  }
  return text;
}

// Speed against distance.
std::string svg(crspline::TimedPath<Track> const& lap, crspline::TimedPath<Track> const& smooth,
                double jerk) {
  auto const& track = lap.measured();
  crspline::MotionLimits<double> const limits = car_limits(jerk);
  double const length = track.length();
  double const width = 960;
  double const height = 440;
  double const left = 70;
  double const right = 20;
  double const top = 50;
  double const bottom = 60;
  double const vmax = 80;
  auto const x = [&](double s) { return left + (width - left - right) * s / length; };
  auto const y = [&](double v) { return height - bottom - (height - top - bottom) * v / vmax; };
  std::string out = format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" "
      "viewBox=\"0 0 %.0f %.0f\" font-family=\"sans-serif\" font-size=\"13\">\n",
      width, height, width, height);
  out += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  out += format(
      "<text x=\"%.0f\" y=\"24\" font-size=\"15\">Fastest lap of a %.0f m track: %.2f s; with "
      "jerk at most ",
      left, length, lap.duration());
  out += format("%g m/s&#179;: %.2f s</text>\n", jerk, smooth.duration());
  // Axes, grid and units.
  for (double v = 0; v <= vmax + 1e-9; v += 10) {
    out += format("<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#e4e4e4\"/>\n",
                  left, y(v), width - right, y(v));
    out += format("<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"end\">%.0f</text>\n", left - 6,
                  y(v) + 4, v);
  }
  for (double s = 0; s <= length; s += 250) {
    out += format("<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#e4e4e4\"/>\n",
                  x(s), y(0), x(s), y(vmax));
    out += format("<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"middle\">%.0f</text>\n", x(s),
                  y(0) + 18, s);
  }
  out += format(
      "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"middle\">distance along the track "
      "(m)</text>\n",
      (left + width - right) / 2, height - 14);
  out += format(
      "<text transform=\"translate(18 %.1f) rotate(-90)\" text-anchor=\"middle\">speed "
      "(m/s)</text>\n",
      (top + height - bottom) / 2);
  out += format(
      "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" fill=\"none\" "
      "stroke=\"#444\"/>\n",
      left, y(vmax), width - left - right, y(0) - y(vmax));
  // The envelope: the speed limit and sqrt(lateral / curvature).
  constexpr int steps = 2000;
  std::vector<double> cap(steps + 1);
  std::string path = "M";
  for (int i = 0; i <= steps; ++i) {
    double const s = length * i / steps;
    double const kappa = crspline::curvature(track, track.parameter_at_length(s));
    cap[static_cast<std::size_t>(i)] = std::min(
        limits.speed, kappa > 0 ? std::sqrt(limits.lateral_acceleration / kappa) : limits.speed);
    path += format(" %.1f %.1f", x(s), y(std::min(cap[static_cast<std::size_t>(i)], vmax)));
  }
  out += "<path fill=\"none\" stroke=\"#999\" stroke-width=\"1.5\" stroke-dasharray=\"5 4\" d=\"" +
         path + "\"/>\n";
  // The lap, one stroke per run of a phase.
  char const* const colours[4] = {"#2ca02c", "#d62728", "#1f77b4", "#9467bd"};
  char const* const names[4] = {"accelerating (6 m/s&#178;)", "braking (12 m/s&#178;)",
                                "cornering on the envelope", "at the speed limit"};
  auto const phase = [&](double s, double v, double a) {
    std::size_t const k =
        std::min<std::size_t>(steps, static_cast<std::size_t>(std::lround(s / length * steps)));
    if (v >= limits.speed * (1 - 1e-6)) {
      return 3;
    }
    if (v >= cap[k] * (1 - 2e-3)) {
      return 2;
    }
    return a > 0 ? 0 : 1;
  };
  constexpr int frames = 6000;
  std::array<bool, 4> seen{};  // the phases the lap has, for the legend
  int current = -1;
  std::string run;
  auto const stroke = [&](std::string const& d) {
    out += std::string("<path fill=\"none\" stroke-width=\"3\" stroke=\"") + colours[current] +
           "\" d=\"" + d + "\"/>\n";
  };
  for (int i = 0; i <= frames; ++i) {
    auto const st = lap.state(lap.duration() * i / frames);
    int const p = phase(st.distance, st.speed, st.acceleration);
    seen[static_cast<std::size_t>(p)] = true;
    std::string const point = format(" %.1f %.1f", x(st.distance), y(st.speed));
    if (p != current) {
      if (!run.empty()) {
        stroke(run + point);  // each run ends where the next starts
      }
      current = p;
      run = "M" + point;
    } else {
      run += point;
    }
  }
  stroke(run);
  // The jerk-limited lap.
  path = "M";
  for (int i = 0; i <= frames; ++i) {
    auto const st = smooth.state(smooth.duration() * i / frames);
    path += format(" %.1f %.1f", x(st.distance), y(st.speed));
  }
  out += "<path fill=\"none\" stroke=\"black\" stroke-width=\"1\" d=\"" + path + "\"/>\n";
  // The legend, below the title: the phases the lap has.
  constexpr std::array<double, 4> widths = {190, 190, 215, 190};
  double lx = left;
  for (std::size_t k = 0; k < 4; ++k) {
    if (!seen[k]) {
      continue;
    }
    out += format("<line x1=\"%.1f\" y1=\"38\" x2=\"%.1f\" y2=\"38\" stroke-width=\"3\" ", lx,
                  lx + 22) +
           "stroke=\"" + colours[k] + "\"/>\n";
    out += format("<text x=\"%.1f\" y=\"42\">", lx + 27) + names[k] + "</text>\n";
    lx += widths[k];
  }
  out +=
      format("<line x1=\"%.1f\" y1=\"38\" x2=\"%.1f\" y2=\"38\" stroke=\"black\"/>\n", lx, lx + 22);
  out += format("<text x=\"%.1f\" y=\"42\">jerk-limited</text>\n", lx + 27);
  out += format("<text x=\"%.1f\" y=\"%.1f\" fill=\"#777\">dashed: the envelope</text>\n",
                width - right - 150, y(vmax) + 16);
  out += "</svg>\n";
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  std::string output;
  bool frames = false;
  double jerk = 0;
  for (int i = 1; i < argc; ++i) {
    std::string const arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      std::fputs(usage_text, stdout);
      return 0;
    }
    if (arg == "--csv") {
      frames = true;
    } else if (arg == "-o" || arg == "--jerk") {
      if (i + 1 == argc) {
        std::fprintf(stderr, "racing_line: %s needs a value\n", arg.c_str());
        return usage();
      }
      std::string const value = argv[++i];
      if (arg == "-o") {
        output = value;
        continue;
      }
      char* end = nullptr;
      jerk = std::strtod(value.c_str(), &end);
      if (end == value.c_str() || *end != '\0' || !(jerk > 0)) {
        std::fprintf(stderr, "racing_line: --jerk takes a positive number, got '%s'\n",
                     value.c_str());
        return usage();
      }
    } else {
      std::fprintf(stderr, "racing_line: unknown argument '%s'\n", arg.c_str());
      return usage();
    }
  }
  crspline::Measured<Track> const track = make_track();
  crspline::Boundary<double> const lap{.periodic = true};
  double const inf = std::numeric_limits<double>::infinity();
  if (frames) {
    crspline::TimedPath const timed(track, car_limits(jerk > 0 ? jerk : inf), lap);
    return write(output, csv(timed)) ? 0 : 1;
  }
  double const limit = jerk > 0 ? jerk : kDefaultJerk;
  crspline::TimedPath const fastest(track, car_limits(inf), lap);
  crspline::TimedPath const smooth(track, car_limits(limit), lap);
  return write(output, svg(fastest, smooth, limit)) ? 0 : 1;
}
