// Reading points from CSV for the example programs.
//
// The format: one point per line, 2 or 3 numbers separated by commas (every
// line as many as the first), spaces and tabs around a number ignored, a
// leading '+' allowed; blank lines and lines starting with '#' skipped. The
// first line may be a header, only if none of its fields is a number
// ("x,y,z"). Anything else stops the program with the file and the line:
// no line is ever dropped without a word.
#pragma once

#include <charconv>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <istream>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include <crspline/error.hpp>
#include <glm/vec3.hpp>

namespace examples {

// What --help prints about the input.
inline constexpr char csv_format[] =
    "Input: one point per line, x,y or x,y,z (every line alike); spaces, tabs and a\n"
    "leading '+' are fine; blank lines and lines starting with '#' are skipped; the\n"
    "first line may be a header such as x,y,z.\n";

struct PointTable {
  std::vector<glm::dvec3> points;  // z = 0 for 2D input
  std::vector<std::size_t> lines;  // the file line of each point
  int columns = 0;                 // 2 or 3
};

enum class Field { number, text, out_of_range };

// One field, trimmed of spaces and tabs, with an optional leading '+'.
inline Field parse_field(std::string_view field, double& value) {
  while (!field.empty() && (field.front() == ' ' || field.front() == '\t')) {
    field.remove_prefix(1);
  }
  while (!field.empty() && (field.back() == ' ' || field.back() == '\t')) {
    field.remove_suffix(1);
  }
  if (field.size() > 1 && field.front() == '+' && field[1] != '-' && field[1] != '+') {
    field.remove_prefix(1);
  }
  auto const [end, ec] = std::from_chars(field.data(), field.data() + field.size(), value);
  if (end != field.data() + field.size() || field.empty()) {
    return Field::text;
  }
  if (ec == std::errc::result_out_of_range) {
    return Field::out_of_range;
  }
  return ec == std::errc() ? Field::number : Field::text;
}

// Why `path` cannot be read as a file of points ("is a directory"), or empty.
inline std::string cannot_read(std::string const& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    return "is a directory, not a file of points";
  }
  return {};
}

// True for a line of 2 or 3 numbers separated by spaces or tabs (no comma).
inline bool spaced_numbers(std::string_view text) {
  if (text.find(',') != std::string_view::npos) {
    return false;
  }
  std::istringstream words{std::string(text)};
  std::string word;
  int count = 0;
  while (words >> word) {
    double v = 0;
    if (parse_field(word, v) != Field::number) {
      return false;
    }
    ++count;
  }
  return count >= 2 && count <= 3;
}

// "source:line: what" on failure, in error.
inline std::optional<PointTable> read_points(std::istream& in, std::string const& source,
                                             std::string& error) {
  PointTable table;
  std::string line;
  std::size_t number = 0;
  bool first = true;  // no data line (or header) yet
  auto const fail = [&](std::string const& what) {
    error = source + ":" + std::to_string(number) + ": " + what;
    return std::nullopt;
  };
  while (std::getline(in, line)) {
    ++number;
    std::string_view text(line);
    while (!text.empty() && (text.back() == '\r' || text.back() == ' ' || text.back() == '\t')) {
      text.remove_suffix(1);
    }
    std::string_view trimmed = text;
    while (!trimmed.empty() && (trimmed.front() == ' ' || trimmed.front() == '\t')) {
      trimmed.remove_prefix(1);
    }
    if (trimmed.empty() || trimmed.front() == '#') {
      continue;
    }
    std::vector<double> values;
    int numbers = 0;
    std::size_t start = 0;
    for (;;) {
      std::size_t const comma = text.find(',', start);
      std::string_view const field = text.substr(
          start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
      double v = 0;
      Field const kind = parse_field(field, v);
      if (kind == Field::out_of_range) {
        return fail("'" + std::string(field) + "' is out of the range of a double");
      }
      numbers += kind == Field::number ? 1 : 0;
      values.push_back(kind == Field::number ? v : 0.0);
      if (comma == std::string_view::npos) {
        break;
      }
      start = comma + 1;
    }
    bool const all_numbers = numbers == static_cast<int>(values.size());
    if (first && numbers == 0 && spaced_numbers(text)) {
      return fail("numbers separated by spaces, not commas: '" + std::string(text) +
                  "' (write x,y or x,y,z)");
    }
    if (first && numbers == 0) {
      first = false;  // a header: only the first line, and only without numbers
      continue;
    }
    first = false;
    if (!all_numbers || values.size() < 2 || values.size() > 3) {
      return fail("expected 2 or 3 numbers separated by commas, got '" + std::string(text) + "'");
    }
    int const count = static_cast<int>(values.size());
    if (table.columns > 0 && count != table.columns) {
      return fail("expected " + std::to_string(table.columns) +
                  " numbers like the lines before, got " + std::to_string(count));
    }
    table.columns = count;
    table.points.emplace_back(values[0], values[1], count == 3 ? values[2] : 0.0);
    table.lines.push_back(number);
  }
  return table;
}

// The points of the file at path, or of standard input when path is empty
// ("<stdin>" in messages); on failure, the one-line error naming the file
// (and line) in error.
inline std::optional<PointTable> read_point_file(std::string const& path, std::string& error) {
  if (path.empty()) {
    return read_points(std::cin, "<stdin>", error);
  }
  if (std::string const why = cannot_read(path); !why.empty()) {
    error = path + ": " + why;
    return std::nullopt;
  }
  std::ifstream file(path);
  if (!file) {
    error = path + ": cannot open the file";
    return std::nullopt;
  }
  return read_points(file, path, error);
}

// A curve's refusal of the points, where they came from: "source:line: ..."
// for errors about a point (the library counts points from 0), "source: ..."
// otherwise.
inline std::string where(crspline::CurveError const& e, PointTable const& table,
                         std::string const& source) {
  auto const line = [&](std::size_t point) {
    return point < table.lines.size() ? std::to_string(table.lines[point]) : std::string("?");
  };
  switch (e.code) {
    case crspline::ErrorCode::point_not_finite:
      return source + ":" + line(e.index) + ": " + e.message() + " (point " +
             std::to_string(e.index) + " is line " + line(e.index) + ")";
    case crspline::ErrorCode::zero_knot_interval:
      return source + ":" + line(e.count) + ": " + e.message() + " (points " +
             std::to_string(e.index) + " and " + std::to_string(e.count) + " are lines " +
             line(e.index) + " and " + line(e.count) + ")";
    default:
      return source + ": " + e.message();
  }
}

}  // namespace examples
