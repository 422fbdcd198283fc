// A filter for shell pipelines: reads points (x,y or x,y,z per line) from a
// file or standard input, fits a Catmull-Rom curve through them and writes
// COUNT points evenly spaced along it by arc length (with --parameter:
// evenly in the curve parameter), in the same number of columns.
//
//   resample_points [-n COUNT] [--alpha A] [--closed] [--parameter] [FILE] > out.csv
#include <crspline/crspline.hpp>

#include <charconv>
#include <cstdio>
#include <string>
#include <system_error>
#include <vector>

#include "csv_points.hpp"

namespace {

constexpr char usage_text[] =
    "usage: resample_points [-n COUNT] [--alpha A] [--closed] [--parameter] [FILE]\n"
    "Fits a Catmull-Rom curve through the points of FILE (standard input without\n"
    "one) and prints COUNT points along it, evenly spaced by arc length, as CSV\n"
    "with the input's columns.\n"
    "  -n COUNT     how many points, at least 2 (default 100)\n"
    "  --alpha A    knot parametrization in [0, 1]: 0 uniform, 0.5 centripetal\n"
    "               (default), 1 chordal\n"
    "  --closed     a loop through the last point back to the first\n"
    "  --parameter  evenly spaced in the curve parameter instead of by length\n";

int usage() {
  std::fputs(usage_text, stderr);
  return 2;
}

template <typename Number>
bool parse(std::string const& text, Number& value) {
  auto const [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return ec == std::errc() && end == text.data() + text.size();
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t count = 100;
  crspline::CurveOptions<double> options{.alpha = 0.5};
  bool by_parameter = false;
  std::string input;
  for (int i = 1; i < argc; ++i) {
    std::string const arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      std::printf("%s%s", usage_text, examples::csv_format);
      return 0;
    }
    if ((arg == "-n" || arg == "--alpha") && i + 1 == argc) {
      std::fprintf(stderr, "resample_points: %s needs a value\n", arg.c_str());
      return usage();
    }
    if (arg == "-n") {
      std::string const value = argv[++i];
      if (!parse(value, count) || count < 2) {
        std::fprintf(stderr, "resample_points: -n wants a whole number of at least 2, got '%s'\n",
                     value.c_str());
        return 2;
      }
    } else if (arg == "--alpha") {
      std::string const value = argv[++i];
      if (!parse(value, options.alpha)) {
        std::fprintf(stderr, "resample_points: --alpha wants a number, got '%s'\n", value.c_str());
        return 2;
      }
    } else if (arg == "--closed") {
      options.closed = true;
    } else if (arg == "--parameter") {
      by_parameter = true;
    } else if (!arg.empty() && arg[0] != '-' && input.empty()) {
      input = arg;
    } else {
      std::fprintf(stderr, "resample_points: unknown argument '%s'\n", arg.c_str());
      return usage();
    }
  }

  std::string const source = input.empty() ? "<stdin>" : input;
  std::string error;
  auto const table = examples::read_point_file(input, error);
  if (!table) {
    std::fprintf(stderr, "resample_points: %s\n", error.c_str());
    return 1;
  }
  crspline::CurveError curve_error{};
  auto const curve =
      crspline::CatmullRomCurve<3, double>::try_create(table->points, options, &curve_error);
  if (!curve) {
    std::fprintf(stderr, "resample_points: %s\n",
                 examples::where(curve_error, *table, source).c_str());
    return 1;
  }
  std::vector<glm::dvec3> out(count);
  if (by_parameter) {
    curve->sample(out);
  } else {
    // Arc-length tables only when spacing by length: the plain curve samples by parameter.
    auto const measured =
        crspline::Measured<crspline::CatmullRomCurve<3, double>>::try_create(*curve, &curve_error);
    if (!measured) {
      std::fprintf(stderr, "resample_points: %s: %s\n", source.c_str(),
                   curve_error.message().c_str());
      return 1;
    }
    measured->sample_by_length(out);
  }
  for (auto const& p : out) {
    if (table->columns == 3) {
      std::printf("%.17g,%.17g,%.17g\n", p.x, p.y, p.z);
    } else {
      std::printf("%.17g,%.17g\n", p.x, p.y);
    }
  }
  return 0;
}
