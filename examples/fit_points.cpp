// Simplifies a noisy stroke: crspline::fit keeps few keys with every point
// within a tolerance of the curve by true distance, and breaks the tangents
// at corners. Writes an SVG of the points, the fitted curve (its exact
// Beziers) and its keys, and prints the key count and the largest distance
// of a point from the curve (measured by Measured::closest).
//
//   fit_points                       a built-in noisy stroke
//   fit_points points.csv            your points (x,y or x,y,z per line; 3D drawn in x-y)
//   fit_points --tolerance 0.05 ...  the tolerance (default: 1% of the points' box diagonal)
//   fit_points -o out.svg ...        write to a file instead of stdout
#include <crspline/crspline.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "csv_points.hpp"

namespace {

// A hand-drawn stroke: a loop of a spiral, then a sharp turn into a
// straight run, 1,500 points with noise of +-0.02 from a fixed hash (the
// same on every platform, unlike <random>'s distributions).
std::vector<glm::dvec2> built_in_points() {
  std::uint64_t state = 88172645463325252ULL;
  auto const noise = [&] {
    state ^= state << 13;
    state ^= state >> 7;
    state ^= state << 17;
    return 0.04 * (static_cast<double>(state >> 11) / 9007199254740992.0 - 0.5);
  };
  std::vector<glm::dvec2> points;
  for (int i = 0; i < 1200; ++i) {
    double const s = 7.0 * i / 1199.0;
    double const r = 1.0 + 0.35 * s;
    points.emplace_back(r * std::cos(s) + noise(), r * std::sin(s) + noise());
  }
  glm::dvec2 const turn = points.back();
  for (int i = 1; i <= 300; ++i) {
    points.push_back(turn + glm::dvec2(-0.012 * i, -0.006 * i) + glm::dvec2(noise(), noise()));
  }
  return points;
}

struct Frame {
  double scale;
  glm::dvec2 origin;  // the pixel of world (0, 0)
  [[nodiscard]] glm::dvec2 map(glm::dvec2 p) const {
    return {origin.x + scale * p.x, origin.y - scale * p.y};
  }
};

std::string draw(std::vector<glm::dvec2> const& points,
                 crspline::HermiteCurve<2, double> const& curve, double tolerance, double largest) {
  double const width = 900;
  double const height = 620;
  double const band = 70;
  glm::dvec2 lo = points.front();
  glm::dvec2 hi = points.front();
  for (auto const& p : points) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  glm::dvec2 const extent = glm::max(hi - lo, glm::dvec2(1e-9));
  double const margin = 24;
  double const scale =
      std::min((width - 2 * margin) / extent.x, (height - band - 2 * margin) / extent.y);
  glm::dvec2 const centre = 0.5 * (lo + hi);
  Frame const frame{
      scale, {0.5 * width - scale * centre.x, band + 0.5 * (height - band) + scale * centre.y}};
  std::ostringstream svg;
  svg.precision(6);
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
      << "\" viewBox=\"0 0 " << width << ' ' << height << "\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  for (auto const& p : points) {
    glm::dvec2 const q = frame.map(p);
    svg << "<circle cx=\"" << q.x << "\" cy=\"" << q.y << "\" r=\"1.6\" fill=\"#999\"/>\n";
  }
  svg << "<path fill=\"none\" stroke=\"#1f77b4\" stroke-width=\"1.8\" d=\"";
  auto const beziers = curve.to_beziers();
  glm::dvec2 const start = frame.map(beziers.front()[0]);
  svg << "M " << start.x << ' ' << start.y;
  for (auto const& bz : beziers) {
    glm::dvec2 const c1 = frame.map(bz[1]);
    glm::dvec2 const c2 = frame.map(bz[2]);
    glm::dvec2 const end = frame.map(bz[3]);
    svg << " C " << c1.x << ' ' << c1.y << ", " << c2.x << ' ' << c2.y << ", " << end.x << ' '
        << end.y;
  }
  svg << "\"/>\n";
  // Keys: white circles; a corner (in and out tangents apart) a red square.
  std::size_t corners = 0;
  for (std::size_t k = 0; k < curve.points().size(); ++k) {
    glm::dvec2 const q = frame.map(curve.points()[k]);
    glm::dvec2 const in = curve.in_tangents()[k];
    glm::dvec2 const out = curve.out_tangents()[k];
    bool const corner = k > 0 && k + 1 < curve.points().size() &&
                        glm::dot(in, out) < 0.999 * glm::length(in) * glm::length(out);
    if (corner) {
      ++corners;
      svg << "<rect x=\"" << q.x - 6 << "\" y=\"" << q.y - 6
          << "\" width=\"12\" height=\"12\" fill=\"white\" stroke=\"#d62728\" "
             "stroke-width=\"2.5\"/>\n";
    } else {
      svg << "<circle cx=\"" << q.x << "\" cy=\"" << q.y
          << "\" r=\"5.5\" fill=\"white\" stroke=\"#1f77b4\" stroke-width=\"2.5\"/>\n";
    }
  }
  char within[32];
  std::snprintf(within, sizeof within, "%.3g", tolerance);
  char farthest[32];
  std::snprintf(farthest, sizeof farthest, "%.3g", largest);
  svg << "<text x=\"20\" y=\"28\" font-family=\"sans-serif\" font-size=\"15\">" << points.size()
      << " points (grey) fitted within " << within << ": " << curve.points().size()
      << " keys (circles";
  if (corners > 0) {
    svg << "; red squares: corners, with broken tangents";
  }
  svg << ")</text>\n<text x=\"20\" y=\"52\" font-family=\"sans-serif\" font-size=\"13\" "
         "fill=\"#555\">the largest distance of a point from the curve: "
      << farthest << "</text>\n</svg>\n";
  return svg.str();
}

constexpr char usage_text[] =
    "usage: fit_points [--tolerance T] [-o FILE] [POINTS.csv]\n"
    "Fits a curve through few keys with every point within T of it (default: 1% of\n"
    "the points' box diagonal) and draws the points, the curve and its keys as an SVG\n"
    "on standard output, or in FILE; prints the key count and the largest distance\n"
    "(to standard error when the SVG goes to standard output). 3D points are drawn in x-y.\n";

int usage() {
  std::fputs(usage_text, stderr);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::string output;
  std::string input;
  double tolerance = 0;
  for (int i = 1; i < argc; ++i) {
    std::string const arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      std::printf("%s%s", usage_text, examples::csv_format);
      return 0;
    }
    if (arg == "-o" || arg == "--tolerance") {
      if (i + 1 == argc) {
        std::fprintf(stderr, "fit_points: %s needs a value\n", arg.c_str());
        return usage();
      }
      std::string const value = argv[++i];
      if (arg == "-o") {
        output = value;
        continue;
      }
      char* end = nullptr;
      tolerance = std::strtod(value.c_str(), &end);
      if (end == value.c_str() || *end != '\0' || !(tolerance > 0) || !std::isfinite(tolerance)) {
        std::fprintf(stderr, "fit_points: --tolerance takes a positive number, got '%s'\n",
                     value.c_str());
        return usage();
      }
    } else if (!arg.empty() && arg[0] == '-') {
      std::fprintf(stderr, "fit_points: unknown option '%s'\n", arg.c_str());
      return usage();
    } else if (input.empty()) {
      input = arg;
    } else {
      std::fprintf(stderr, "fit_points: one input file only, got '%s' after '%s'\n", arg.c_str(),
                   input.c_str());
      return usage();
    }
  }

  std::vector<glm::dvec2> points = built_in_points();
  if (!input.empty()) {
    std::string error;
    auto const read = examples::read_point_file(input, error);
    if (!read) {
      std::fprintf(stderr, "fit_points: %s\n", error.c_str());
      return 1;
    }
    points.clear();
    for (auto const& p : read->points) {
      points.emplace_back(p.x, p.y);
    }
  }
  if (tolerance == 0) {
    glm::dvec2 lo = points.front();
    glm::dvec2 hi = points.front();
    for (auto const& p : points) {
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
    tolerance = 0.01 * glm::length(hi - lo);
    if (!(tolerance > 0)) {
      tolerance = 1;  // every point the same: refused below, with the reason
    }
  }
  crspline::CurveError error{};
  auto const curve = crspline::try_fit(std::span<glm::dvec2 const>(points), tolerance, {}, &error);
  if (!curve) {
    std::fprintf(stderr, "fit_points: %s%s\n", input.empty() ? "" : (input + ": ").c_str(),
                 error.message().c_str());
    return 1;
  }
  crspline::Measured<crspline::HermiteCurve<2, double>> const measured(*curve);
  double largest = 0;
  for (auto const& p : points) {
    largest = std::max(largest, measured.closest(p).distance);
  }
  std::string const svg = draw(points, *curve, tolerance, largest);
  FILE* const report = output.empty() ? stderr : stdout;
  std::fprintf(report, "%zu points, %zu keys, largest distance %.6g (tolerance %.6g)\n",
               points.size(), curve->points().size(), largest, tolerance);
  if (output.empty()) {
    std::fwrite(svg.data(), 1, svg.size(), stdout);
    return 0;
  }
  std::ofstream out(output);
  if (!(out << svg)) {
    std::fprintf(stderr, "fit_points: %s: cannot write the file\n", output.c_str());
    return 1;
  }
  return 0;
}
