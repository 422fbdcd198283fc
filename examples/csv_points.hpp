// Reading points from CSV for the example programs: one point per line,
// 2 or 3 comma-separated numbers, '#' comments and blank lines skipped, an
// optional header line first. Errors name the file and the line.
#pragma once

#include <charconv>
#include <cstddef>
#include <istream>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include <glm/vec3.hpp>

namespace examples {

struct PointTable {
  std::vector<glm::dvec3> points;  // z = 0 for 2D input
  int columns = 0;                 // 2 or 3
};

// "source:line: what" on failure, in error.
inline std::optional<PointTable> read_points(std::istream& in, std::string const& source,
                                             std::string& error) {
  PointTable table;
  std::string line;
  std::size_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    std::string_view text(line);
    while (!text.empty() && (text.back() == '\r' || text.back() == ' ')) {
      text.remove_suffix(1);
    }
    if (text.empty() || text.front() == '#') {
      continue;
    }
    double values[3] = {0, 0, 0};
    int count = 0;
    bool ok = true;
    std::size_t start = 0;
    while (ok) {
      std::size_t const comma = text.find(',', start);
      std::string_view field = text.substr(
          start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
      while (!field.empty() && field.front() == ' ') {
        field.remove_prefix(1);
      }
      while (!field.empty() && field.back() == ' ') {
        field.remove_suffix(1);
      }
      double v = 0;
      auto const [end, ec] = std::from_chars(field.data(), field.data() + field.size(), v);
      if (ec != std::errc() || end != field.data() + field.size() || count == 3) {
        ok = false;
        break;
      }
      values[count++] = v;
      if (comma == std::string_view::npos) {
        break;
      }
      start = comma + 1;
    }
    if (ok && count < 2) {
      ok = false;
    }
    if (!ok) {
      if (table.points.empty() && table.columns == 0) {
        table.columns = -1;  // the first line may be a header: allow one
        continue;
      }
      error = source + ":" + std::to_string(number) +
              ": expected 2 or 3 numbers separated by commas, got '" + std::string(text) + "'";
      return std::nullopt;
    }
    if (table.columns > 0 && count != table.columns) {
      error = source + ":" + std::to_string(number) + ": expected " +
              std::to_string(table.columns) + " numbers like the lines before, got " +
              std::to_string(count);
      return std::nullopt;
    }
    table.columns = count;
    table.points.emplace_back(values[0], values[1], values[2]);
  }
  if (table.columns < 0) {
    table.columns = 0;
  }
  return table;
}

}  // namespace examples
