// Draws Catmull-Rom curves as an SVG: uniform, centripetal and chordal
// through the same points, with the points, the tangents at the knots and a
// legend. Paths are the curves' exact cubic Beziers, not polylines.
//
//   svg_curves                 built-in points (uniform forms a loop there)
//   svg_curves points.csv      your points (x,y or x,y,z per line; 3D drawn in x-y)
//   svg_curves -o out.svg ...  write to a file instead of stdout
#include <crspline/crspline.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <span>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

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

// World coordinates to pixels: y up in the world, down in SVG.
struct Frame {
  double scale;
  glm::dvec2 origin;  // the pixel of world (0, 0)
  [[nodiscard]] glm::dvec2 map(glm::dvec2 p) const {
    return {origin.x + scale * p.x, origin.y - scale * p.y};
  }
};

// Grows the box lo..hi to hold every point.
void extend(glm::dvec2& lo, glm::dvec2& hi, std::vector<glm::dvec2> const& points) {
  for (auto const& p : points) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
}

// The frame that fits the box lo..hi into the pixel rectangle at `at` of
// size `size`, centred, with `margin` pixels inside it.
Frame fit(glm::dvec2 lo, glm::dvec2 hi, glm::dvec2 at, glm::dvec2 size, double margin) {
  glm::dvec2 const extent = glm::max(hi - lo, glm::dvec2(1e-9));
  glm::dvec2 const room = size - 2.0 * margin;
  double const scale = std::min(room.x / extent.x, room.y / extent.y);
  glm::dvec2 const centre = 0.5 * (lo + hi);
  glm::dvec2 const middle = at + 0.5 * size;
  return {scale, {middle.x - scale * centre.x, middle.y + scale * centre.y}};
}

// The points, then for each curve its tangents at the knots and its exact
// Bezier path: the points under the curves, so that loops stay visible.
void draw_curves(std::ostream& svg, std::vector<glm::dvec2> const& points, Frame const& frame,
                 double marker) {
  for (auto const& p : points) {
    glm::dvec2 const q = frame.map(p);
    svg << "<circle cx=\"" << q.x << "\" cy=\"" << q.y << "\" r=\"" << marker
        << "\" fill=\"#bbb\" stroke=\"#555\" stroke-width=\"1\"/>\n";
  }
  for (Style const& style : kStyles) {
    crspline::CatmullRomCurve<2, double> const curve(points, {.alpha = style.alpha});
    // Tangents at the knots: the derivative scaled to the neighbouring interval.
    for (std::size_t j = 0; j < points.size(); ++j) {
      double const h = j + 1 < points.size() ? curve.knots()[j + 1] - curve.knots()[j]
                                             : curve.knots()[j] - curve.knots()[j - 1];
      glm::dvec2 const a = frame.map(points[j]);
      glm::dvec2 const b = frame.map(points[j] + 0.3 * h * curve.tangents()[j]);
      svg << "<line x1=\"" << a.x << "\" y1=\"" << a.y << "\" x2=\"" << b.x << "\" y2=\"" << b.y
          << "\" stroke=\"" << style.colour << "\" stroke-width=\"1\" opacity=\"0.7\"/>\n";
    }
    svg << "<path fill=\"none\" stroke=\"" << style.colour << "\" stroke-width=\"2.5\" d=\"";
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
  }
}

// The picture: a legend band at the top; below it the whole plot on the
// left and, on the right, the closest pair of points magnified (where
// uniform curves loop). Neither the legend nor the inset covers a curve.
std::string draw(std::vector<glm::dvec2> const& points, bool flattened_3d) {
  double const width = 900;
  double const height = 440;
  double const band = 64;    // the legend's
  double const split = 560;  // where the inset starts
  // Fit the frame to the curves too: uniform loops stray outside the points.
  glm::dvec2 lo = points.front();
  glm::dvec2 hi = points.front();
  for (Style const& style : kStyles) {
    crspline::CatmullRomCurve<2, double> const curve(points, {.alpha = style.alpha});
    std::vector<glm::dvec2> samples(400);
    curve.sample(samples);
    extend(lo, hi, samples);
  }
  extend(lo, hi, points);
  // The inset: around the closest pair...
  std::size_t pair = 0;
  for (std::size_t j = 1; j + 1 < points.size(); ++j) {
    if (glm::distance(points[j], points[j + 1]) < glm::distance(points[pair], points[pair + 1])) {
      pair = j;
    }
  }
  // ... around the uniform curve's segment between them, loop and all.
  crspline::CatmullRomCurve<2, double> const uniform(points);
  std::vector<glm::dvec2> piece(101);
  uniform.sample(std::span<glm::dvec2>(piece), uniform.knots()[pair], uniform.knots()[pair + 1]);
  glm::dvec2 piece_lo = piece.front();
  glm::dvec2 piece_hi = piece.front();
  extend(piece_lo, piece_hi, piece);
  glm::dvec2 const centre = 0.5 * (piece_lo + piece_hi);
  double const reach = std::max(0.75 * std::max(piece_hi.x - piece_lo.x, piece_hi.y - piece_lo.y),
                                0.02 * glm::length(hi - lo));
  glm::dvec2 const inset_at(split + 20, band + 16);
  glm::dvec2 const inset_size(width - split - 40, height - band - 60);
  Frame const zoom =
      fit(centre - glm::dvec2(reach), centre + glm::dvec2(reach), inset_at, inset_size, 0);
  // Only worth it when it magnifies: otherwise the plot takes the whole width.
  bool const inset = zoom.scale >= 3 * fit(lo, hi, {0, band}, {split, height - band}, 24).scale;
  Frame const whole = fit(lo, hi, {0, band}, {inset ? split : width, height - band}, 24);

  std::ostringstream svg;
  svg.precision(6);
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
      << "\" viewBox=\"0 0 " << width << ' ' << height << "\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << "<line x1=\"0\" y1=\"" << band << "\" x2=\"" << width << "\" y2=\"" << band
      << "\" stroke=\"#ddd\"/>\n"
      << "<clipPath id=\"plot\"><rect x=\"0\" y=\"" << band << "\" width=\""
      << (inset ? split : width) << "\" height=\"" << height - band << "\"/></clipPath>\n"
      << "<g clip-path=\"url(#plot)\">\n";
  draw_curves(svg, points, whole, 6);
  if (inset) {
    // The inset's region on the plot.
    glm::dvec2 const r0 = whole.map(centre + glm::dvec2(-reach, reach));
    double const side = 2 * reach * whole.scale;
    svg << "<rect x=\"" << r0.x << "\" y=\"" << r0.y << "\" width=\"" << side << "\" height=\""
        << side << "\" fill=\"none\" stroke=\"#888\" stroke-dasharray=\"4 3\"/>\n";
  }
  svg << "</g>\n";
  if (inset) {
    // The inset itself, clipped to its frame.
    svg << "<clipPath id=\"inset\"><rect x=\"" << inset_at.x << "\" y=\"" << inset_at.y
        << "\" width=\"" << inset_size.x << "\" height=\"" << inset_size.y << "\"/></clipPath>\n"
        << "<g clip-path=\"url(#inset)\">\n";
    draw_curves(svg, points, zoom, 7);
    svg << "</g>\n<rect x=\"" << inset_at.x << "\" y=\"" << inset_at.y << "\" width=\""
        << inset_size.x << "\" height=\"" << inset_size.y << "\" fill=\"none\" stroke=\"#888\"/>\n"
        << "<text x=\"" << inset_at.x << "\" y=\"" << inset_at.y + inset_size.y + 22
        << "\" font-family=\"sans-serif\" font-size=\"13\">the dashed square, magnified "
        << std::lround(zoom.scale / whole.scale) << "x</text>\n";
  }
  double legend_x = 20;
  for (Style const& style : kStyles) {
    svg << "<line x1=\"" << legend_x << "\" y1=\"22\" x2=\"" << legend_x + 30
        << "\" y2=\"22\" stroke=\"" << style.colour << "\" stroke-width=\"2.5\"/>\n"
        << "<text x=\"" << legend_x + 38
        << "\" y=\"26\" font-family=\"sans-serif\" font-size=\"13\">" << style.name << "</text>\n";
    legend_x += 250;
  }
  svg << "<circle cx=\"35\" cy=\"46\" r=\"5\" fill=\"#bbb\" stroke=\"#555\"/>\n"
      << "<text x=\"58\" y=\"50\" font-family=\"sans-serif\" font-size=\"13\">the points; "
         "thin lines: tangents at the knots"
      << (flattened_3d ? "; 3D points drawn in x-y (z ignored)" : "") << "</text>\n"
      << "</svg>\n";
  return svg.str();
}

constexpr char usage_text[] =
    "usage: svg_curves [-o FILE] [POINTS.csv]\n"
    "Draws uniform, centripetal and chordal Catmull-Rom curves through the points\n"
    "(built-in ones without a file) as an SVG on standard output, or in FILE.\n"
    "3D points (x,y,z) are drawn in x-y.\n";

int usage() {
  std::fputs(usage_text, stderr);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::string output;
  std::string input;
  for (int i = 1; i < argc; ++i) {
    std::string const arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      std::printf("%s%s", usage_text, examples::csv_format);
      return 0;
    }
    if (arg == "-o") {
      if (i + 1 == argc) {
        std::fprintf(stderr, "svg_curves: -o needs a file name\n");
        return usage();
      }
      output = argv[++i];
    } else if (!arg.empty() && arg[0] == '-') {
      std::fprintf(stderr, "svg_curves: unknown option '%s'\n", arg.c_str());
      return usage();
    } else if (input.empty()) {
      input = arg;
    } else {
      std::fprintf(stderr, "svg_curves: one input file only, got '%s' after '%s'\n", arg.c_str(),
                   input.c_str());
      return usage();
    }
  }

  std::vector<glm::dvec2> points = built_in_points();
  examples::PointTable table;
  bool flattened_3d = false;
  if (!input.empty()) {
    std::string error;
    auto read = examples::read_point_file(input, error);
    if (!read) {
      std::fprintf(stderr, "svg_curves: %s\n", error.c_str());
      return 1;
    }
    table = std::move(*read);
    flattened_3d = table.columns == 3;
    points.clear();
    for (auto const& p : table.points) {
      points.emplace_back(p.x, p.y);
    }
  }
  // Check every curve before writing anything.
  for (Style const& style : kStyles) {
    crspline::CurveError error{};
    if (!crspline::CatmullRomCurve<2, double>::try_create(points, {.alpha = style.alpha}, &error)) {
      std::string const where = input.empty() ? "built-in points: " + error.message()
                                              : examples::where(error, table, input);
      std::fprintf(stderr, "svg_curves: %s\n", where.c_str());
      return 1;
    }
  }
  std::string const svg = draw(points, flattened_3d);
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
