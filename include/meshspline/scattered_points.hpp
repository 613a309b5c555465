#pragma once
// Scattered points as text: one point per line, whitespace-separated numbers, '#' starts a
// comment, blank lines are skipped.
#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

namespace meshspline::clough_tocher {

struct ScatteredPoints {
  std::vector<Eigen::Vector3d> points;
  std::vector<int> lines;  // 1-based file line of each point, for messages
};

// Each line must hold exactly `columns` (2 or 3) finite numbers; with 2 columns z is 0.
// Throws InputError "<name>:<line>: ..." for a wrong column count, a token that is not a
// number, NaN, infinity or a magnitude above 1e150, and for a file without points.
ScatteredPoints parse_scattered_points(const std::string& text, const std::string& name,
                                       int columns = 3);
// The same for a file; also refuses a path that is not a regular file (a folder, a device).
ScatteredPoints read_scattered_points(const std::filesystem::path& path, int columns = 3);

}  // namespace meshspline::clough_tocher
