#include "meshspline/scattered_points.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <system_error>

#include "base/coordinate_limit.hpp"
#include "meshspline/error.hpp"

namespace meshspline::clough_tocher {

ScatteredPoints parse_scattered_points(const std::string& text, const std::string& name,
                                       int columns) {
  ScatteredPoints result;
  std::istringstream in(text);
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    const std::string where = name + ":" + std::to_string(number) + ": ";
    const std::size_t hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    std::vector<double> values;
    const char* p = line.data();
    const char* end = line.data() + line.size();
    for (;;) {
      while (p < end && (*p == ' ' || *p == '\t' || *p == '\r' || *p == ',')) ++p;
      if (p == end) break;
      const char* token = p;
      while (p < end && *p != ' ' && *p != '\t' && *p != '\r' && *p != ',') ++p;
      double v = 0.0;
      const char* start = (*token == '+') ? token + 1 : token;
      const auto [stop, error] = std::from_chars(start, p, v);
      if (error != std::errc() || stop != p)
        throw InputError(where + "'" + std::string(token, p) + "' is not a number");
      if (!std::isfinite(v))
        throw InputError(where + "'" + std::string(token, p) + "' is not a finite number");
      if (std::abs(v) > base::kLargestCoordinate)
        throw InputError(where + "'" + std::string(token, p) +
                         "' is larger in magnitude than 1e150, where the squares of the "
                         "distances the fit uses overflow (scale the points down)");
      values.push_back(v);
    }
    if (values.empty()) continue;
    if (static_cast<int>(values.size()) != columns)
      throw InputError(where + "expected " + std::to_string(columns) + " numbers (" +
                       (columns == 3 ? "x y z" : "x y") + "), found " +
                       std::to_string(values.size()));
    result.points.emplace_back(values[0], values[1], columns == 3 ? values[2] : 0.0);
    result.lines.push_back(number);
  }
  if (result.points.empty()) throw InputError(name + ": no points");
  return result;
}

ScatteredPoints read_scattered_points(const std::filesystem::path& path, int columns) {
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::status(path, error);
  if (!std::filesystem::exists(status)) throw InputError(path.string() + ": no such file");
  if (!std::filesystem::is_regular_file(status))
    throw InputError(path.string() + ": not a regular file (a folder or a device)");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string() + ": cannot open the file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_scattered_points(text.str(), path.string(), columns);
}

}  // namespace meshspline::clough_tocher
