// Draws Catmull-Rom curves as an SVG: uniform, centripetal and chordal
// through the same points, with the points, the tangents at the knots and a
// legend. Paths are the curves' exact cubic Beziers, not polylines.
//
//   svg_curves                 built-in points (uniform forms a loop there)
//   svg_curves points.csv      your points (x,y per line)
//   svg_curves -o out.svg ...  write to a file instead of stdout
#include <crspline/crspline.hpp>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <glm/common.hpp>

#include "csv_points.hpp"

namespace {

struct Style {
  char const* name;
  double alpha;
  char const* colour;
};

constexpr Style kStyles[] = {
    {"uniform (alpha 0)", 0.0, "#d62728"},
    {"centripetal (alpha 0.5)", 0.5, "#1f77b4"},
    {"chordal (alpha 1)", 1.0, "#2ca02c"},
};

// Two points close together between far ones: uniform Catmull-Rom overshoots
// into a loop there, centripetal does not (Yuksel et al., 2011).
std::vector<glm::dvec2> built_in_points() {
  return {{0, 0}, {1, 3}, {1.3, 3.1}, {4, 0}, {5.5, 2.5}, {7, 0.5}};
}

struct Frame {
  double scale;
  double dx;
  double dy;
  double height;
  [[nodiscard]] glm::dvec2 map(glm::dvec2 p) const {
    return {dx + scale * p.x, height - (dy + scale * p.y)};
  }
};

Frame fit(std::vector<glm::dvec2> const& points, double width, double height, double margin) {
  glm::dvec2 lo = points.front();
  glm::dvec2 hi = points.front();
  for (auto const& p : points) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  glm::dvec2 const size = glm::max(hi - lo, glm::dvec2(1e-9));
  double const scale = std::min((width - 2 * margin) / size.x, (height - 2 * margin - 60) / size.y);
  return {scale, margin - scale * lo.x, margin - scale * lo.y, height};
}

std::string draw(std::vector<glm::dvec2> const& points) {
  double const width = 800;
  double const height = 520;
  // Fit the frame to the curves too: uniform loops stray outside the points.
  std::vector<glm::dvec2> extent = points;
  for (Style const& style : kStyles) {
    crspline::CatmullRomCurve<2, double> const curve(points, {.alpha = style.alpha});
    std::vector<glm::dvec2> samples(200);
    curve.sample(samples);
    extent.insert(extent.end(), samples.begin(), samples.end());
  }
  Frame const frame = fit(extent, width, height, 40);
  std::ostringstream svg;
  svg.precision(6);
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
      << "\" viewBox=\"0 0 " << width << ' ' << height << "\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  double legend_y = 24;
  for (Style const& style : kStyles) {
    crspline::CatmullRomCurve<2, double> const curve(points, {.alpha = style.alpha});
    svg << "<path fill=\"none\" stroke=\"" << style.colour << "\" stroke-width=\"2.5\" d=\"";
    auto const beziers = curve.to_beziers();
    glm::dvec2 const start = frame.map(beziers.front()[0]);
    svg << "M " << start.x << ' ' << start.y;
    for (auto const& b : beziers) {
      glm::dvec2 const c1 = frame.map(b[1]);
      glm::dvec2 const c2 = frame.map(b[2]);
      glm::dvec2 const end = frame.map(b[3]);
      svg << " C " << c1.x << ' ' << c1.y << ", " << c2.x << ' ' << c2.y << ", " << end.x << ' '
          << end.y;
    }
    svg << "\"/>\n";
    // Tangents at the knots: the derivative scaled to the neighbouring interval.
    for (std::size_t j = 0; j < points.size(); ++j) {
      double const h = j + 1 < points.size() ? curve.knots()[j + 1] - curve.knots()[j]
                                             : curve.knots()[j] - curve.knots()[j - 1];
      glm::dvec2 const a = frame.map(points[j]);
      glm::dvec2 const b = frame.map(points[j] + 0.3 * h * curve.tangents()[j]);
      svg << "<line x1=\"" << a.x << "\" y1=\"" << a.y << "\" x2=\"" << b.x << "\" y2=\"" << b.y
          << "\" stroke=\"" << style.colour << "\" stroke-width=\"1\" opacity=\"0.7\"/>\n";
    }
    svg << "<line x1=\"" << width - 250 << "\" y1=\"" << legend_y << "\" x2=\"" << width - 220
        << "\" y2=\"" << legend_y << "\" stroke=\"" << style.colour << "\" stroke-width=\"2.5\"/>\n"
        << "<text x=\"" << width - 212 << "\" y=\"" << legend_y + 4
        << "\" font-family=\"sans-serif\" font-size=\"13\">" << style.name << "</text>\n";
    legend_y += 20;
  }
  for (auto const& p : points) {
    glm::dvec2 const q = frame.map(p);
    svg << "<circle cx=\"" << q.x << "\" cy=\"" << q.y
        << "\" r=\"4.5\" fill=\"black\" stroke=\"white\" stroke-width=\"1.5\"/>\n";
  }
  svg << "<text x=\"" << width - 250 << "\" y=\"" << legend_y + 4
      << "\" font-family=\"sans-serif\" font-size=\"13\">thin lines: tangents at the knots</text>\n"
      << "</svg>\n";
  return svg.str();
}

int usage() {
  std::fprintf(stderr, "usage: svg_curves [-o FILE] [POINTS.csv]\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::string output;
  std::string input;
  for (int i = 1; i < argc; ++i) {
    std::string const arg = argv[i];
    if (arg == "-o") {
      if (i + 1 == argc) {
        return usage();
      }
      output = argv[++i];
    } else if (!arg.empty() && arg[0] == '-') {
      std::fprintf(stderr, "svg_curves: unknown option '%s'\n", arg.c_str());
      return usage();
    } else if (input.empty()) {
      input = arg;
    } else {
      return usage();
    }
  }

  std::vector<glm::dvec2> points = built_in_points();
  if (!input.empty()) {
    std::ifstream file(input);
    if (!file) {
      std::fprintf(stderr, "svg_curves: %s: cannot open the file\n", input.c_str());
      return 1;
    }
    std::string error;
    auto const table = examples::read_points(file, input, error);
    if (!table) {
      std::fprintf(stderr, "svg_curves: %s\n", error.c_str());
      return 1;
    }
    if (table->columns != 2) {
      std::fprintf(stderr, "svg_curves: %s: expected x,y per line (2 columns), got %d\n",
                   input.c_str(), table->columns);
      return 1;
    }
    points.clear();
    for (auto const& p : table->points) {
      points.emplace_back(p.x, p.y);
    }
  }
  // Check every curve before writing anything.
  for (Style const& style : kStyles) {
    crspline::CurveError error{};
    if (!crspline::CatmullRomCurve<2, double>::try_create(points, {.alpha = style.alpha}, &error)) {
      std::fprintf(stderr, "svg_curves: %s: %s\n",
                   input.empty() ? "built-in points" : input.c_str(), error.message().c_str());
      return 1;
    }
  }
  std::string const svg = draw(points);
  if (output.empty()) {
    std::fwrite(svg.data(), 1, svg.size(), stdout);
    return 0;
  }
  std::ofstream out(output);
  if (!(out << svg)) {
    std::fprintf(stderr, "svg_curves: %s: cannot write the file\n", output.c_str());
    return 1;
  }
  return 0;
}
