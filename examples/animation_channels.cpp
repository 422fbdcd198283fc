// One animation channel (a light's intensity over time) through keys with a
// flat hold and two sharp steps, interpolated four ways: Catmull-Rom, cubic
// spline (natural), Akima and PCHIP. The SVG draws each curve as its exact
// Beziers over the keys, so the overshoot of the first two at the hold and
// the steps, and its absence in PCHIP, show at a glance.
//
// With --gltf, a glTF 2.0 CUBICSPLINE sampler (a node's translation: in-
// tangent, value and out-tangent per key, as the accessor stores them) is
// played at 60 frames per second and printed as CSV.
//
//   animation_channels                 the SVG on stdout
//   animation_channels -o FILE.svg     the SVG into a file
//   animation_channels --gltf [-o F]   frame,time,x,y,z at 60 fps on stdout (or in F)
#include <crspline/crspline.hpp>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdio>
#include <fstream>
#include <span>
#include <sstream>
#include <string>
#include <vector>

namespace {

using Channel = crspline::HermiteCurve<1, double>;

// Uniformly spaced keys, so that the key-frame Catmull-Rom curve is also
// the uniform one: ramp up, hold at 1 (keys 2 to 4), drop sharply, hold
// low, jump to the top and hold.
std::vector<double> const kTimes = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
std::vector<double> const kValues = {0, 0.35, 1, 1, 1, 0.1, 0.1, 0.15, 1.6, 1.6, 1.6};

struct Style {
  char const* name;
  char const* colour;
  double width;
  char const* extra;  // further SVG attributes
};

std::vector<glm::dvec1> channel_values() {
  std::vector<glm::dvec1> out;
  for (double v : kValues) {
    out.emplace_back(v);
  }
  return out;
}

std::string draw() {
  std::vector<glm::dvec1> const keys = channel_values();
  std::span<double const> const t(kTimes);
  std::span<glm::dvec1 const> const v(keys);
  std::array<Channel, 4> const curves = {
      crspline::CatmullRomCurve<1, double>(t, v).to_hermite(),
      crspline::cubic_spline(t, v, crspline::SplineEnd::natural),
      crspline::akima(t, v),
      crspline::pchip(t, v),
  };
  std::array<Style, 4> const styles = {{
      {"Catmull-Rom (uniform)", "#d62728", 2.2, ""},
      {"cubic spline (natural, C2)", "#9467bd", 2.2, ""},
      {"Akima", "#ff7f0e", 2.2, " stroke-dasharray=\"7 4\""},
      {"PCHIP (monotone)", "#1f77b4", 6, " stroke-opacity=\"0.45\""},
  }};
  double const width = 820;
  double const height = 440;
  double const left = 56;
  double const right = 24;
  double const top = 24;
  double const bottom = 44;
  double const v_lo = -0.15;
  double const v_hi = 1.95;
  auto const x_of = [&](double time) {
    return left +
           (time - kTimes.front()) / (kTimes.back() - kTimes.front()) * (width - left - right);
  };
  auto const y_of = [&](double value) {
    return top + (v_hi - value) / (v_hi - v_lo) * (height - top - bottom);
  };
  std::ostringstream svg;
  svg.precision(6);
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
      << "\" viewBox=\"0 0 " << width << ' ' << height << "\" font-family=\"sans-serif\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  // Axes and grid: value lines at 0, 0.5, 1, 1.5; a tick per key time.
  for (double g : {0.0, 0.5, 1.0, 1.5}) {
    svg << "<line x1=\"" << left << "\" y1=\"" << y_of(g) << "\" x2=\"" << width - right
        << "\" y2=\"" << y_of(g) << "\" stroke=\"#ddd\"/>\n"
        << "<text x=\"" << left - 8 << "\" y=\"" << y_of(g) + 4
        << "\" font-size=\"12\" text-anchor=\"end\">" << g << "</text>\n";
  }
  for (double time : kTimes) {
    svg << "<text x=\"" << x_of(time) << "\" y=\"" << height - bottom + 18
        << "\" font-size=\"12\" text-anchor=\"middle\">" << time << "</text>\n";
  }
  svg << "<text x=\"" << (left + width - right) / 2 << "\" y=\"" << height - 8
      << "\" font-size=\"13\" text-anchor=\"middle\">time (s)</text>\n";
  // The legend sits in the empty lower right, below the last hold.
  double const legend_x = x_of(7.55);
  // Each curve as exact Beziers in (time, value): time is linear in the
  // segment parameter, so the control times are a third of the way along.
  // PCHIP first, wide and pale, so that the others show on top of it.
  for (std::size_t c : {std::size_t(3), std::size_t(1), std::size_t(0), std::size_t(2)}) {
    Channel const& curve = curves[c];
    svg << "<path fill=\"none\" stroke=\"" << styles[c].colour << "\" stroke-width=\""
        << styles[c].width << '"' << styles[c].extra << " d=\"M " << x_of(kTimes.front()) << ' '
        << y_of(kValues.front());
    auto const beziers = curve.to_beziers();
    for (std::size_t j = 0; j < beziers.size(); ++j) {
      double const t0 = kTimes[j];
      double const h = kTimes[j + 1] - t0;
      for (std::size_t k = 1; k <= 3; ++k) {
        svg << (k == 1 ? " C " : ", ") << x_of(t0 + h * static_cast<double>(k) / 3.0) << ' '
            << y_of(beziers[j][k].x);
      }
    }
    svg << "\"/>\n";
    double const legend_y = y_of(0.62) + 20 * static_cast<double>(c);
    svg << "<line x1=\"" << legend_x << "\" y1=\"" << legend_y << "\" x2=\"" << legend_x + 30
        << "\" y2=\"" << legend_y << "\" stroke=\"" << styles[c].colour << "\" stroke-width=\""
        << styles[c].width << '"' << styles[c].extra << "/>\n"
        << "<text x=\"" << legend_x + 38 << "\" y=\"" << legend_y + 4 << "\" font-size=\"13\">"
        << styles[c].name << "</text>\n";
  }
  for (std::size_t i = 0; i < kTimes.size(); ++i) {
    svg << "<circle cx=\"" << x_of(kTimes[i]) << "\" cy=\"" << y_of(kValues[i])
        << "\" r=\"4.5\" fill=\"black\" stroke=\"white\" stroke-width=\"1.5\"/>\n";
  }
  svg << "<text x=\"" << legend_x << "\" y=\"" << y_of(0.62) + 20 * 4 + 4
      << "\" font-size=\"13\">black dots: the keys</text>\n</svg>\n";
  return svg.str();
}

// A glTF CUBICSPLINE translation sampler: four keys, three vec3 per key.
int play_gltf(std::FILE* out) {
  std::vector<float> const times = {0.0F, 0.5F, 1.25F, 2.0F};
  std::vector<glm::vec3> const values = {
      // in-tangent, value, out-tangent (units per second)
      {0, 0, 0},  {0, 0, 0},    {2, 0, 0},  //
      {1, 2, 0},  {1, 0.5F, 0}, {1, 2, 0},  //
      {0, -1, 0}, {2, 1, 0.5F}, {0, 1, 0},  // broken: a kink at key 2
      {0, 0, 0},  {3, 1, 1},    {0, 0, 0},  //
  };
  crspline::CurveError error;
  auto const sampler = crspline::HermiteCurve<3>::try_from_gltf(times, values, &error);
  if (!sampler) {
    std::fprintf(stderr, "animation_channels: %s\n", error.message().c_str());
    return 1;
  }
  // Frame times, then one batch call: sorted input keeps the segment cursor.
  auto const frames = static_cast<std::size_t>(sampler->t_max() * 60.0F) + 1;
  std::vector<float> at(frames);
  for (std::size_t f = 0; f < frames; ++f) {
    at[f] = static_cast<float>(f) / 60.0F;
  }
  std::vector<glm::vec3> positions(frames);
  sampler->evaluate(at, positions);
  std::fprintf(out, "frame,time,x,y,z\n");
  for (std::size_t f = 0; f < frames; ++f) {
    std::fprintf(out, "%zu,%.4f,%.5f,%.5f,%.5f\n", f, static_cast<double>(at[f]),
                 static_cast<double>(positions[f].x), static_cast<double>(positions[f].y),
                 static_cast<double>(positions[f].z));
  }
  return 0;
}

int usage() {
  std::fprintf(stderr, "usage: animation_channels [-o FILE] [--gltf]\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::string output;
  bool gltf = false;
  for (int i = 1; i < argc; ++i) {
    std::string const arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      std::printf(
          "usage: animation_channels [-o FILE] [--gltf]\n"
          "Draws one animation channel with holds and steps through four tangent rules\n"
          "(Catmull-Rom, natural cubic spline, Akima, PCHIP) as an SVG on standard output\n"
          "or in FILE; with --gltf, plays a glTF CUBICSPLINE sampler at 60 frames a\n"
          "second as CSV (frame, time, x, y, z) instead.\n");
      return 0;
    }
    if (arg == "--gltf") {
      gltf = true;
    } else if (arg == "-o") {
      if (i + 1 == argc) {
        std::fprintf(stderr, "animation_channels: -o needs a file name\n");
        return usage();
      }
      output = argv[++i];
    } else {
      std::fprintf(stderr, "animation_channels: unknown argument '%s'\n", arg.c_str());
      return usage();
    }
  }
  std::FILE* out = stdout;
  if (!output.empty()) {
    out = std::fopen(output.c_str(), "w");
    if (out == nullptr) {
      std::fprintf(stderr, "animation_channels: %s: cannot write the file\n", output.c_str());
      return 1;
    }
  }
  int code = 0;
  if (gltf) {
    code = play_gltf(out);
  } else {
    std::string const svg = draw();
    std::fwrite(svg.data(), 1, svg.size(), out);
  }
  if (out != stdout && std::fclose(out) != 0) {
    std::fprintf(stderr, "animation_channels: %s: cannot write the file\n", output.c_str());
    return 1;
  }
  return code;
}
