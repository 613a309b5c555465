#include "render/camera.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numbers>

#include "meshspline/error.hpp"

namespace meshspline::render {
namespace {

bool parse_number(std::string_view text, double& value) {
  while (!text.empty() && text.front() == ' ') text.remove_prefix(1);
  while (!text.empty() && text.back() == ' ') text.remove_suffix(1);
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  return error == std::errc() && end == text.data() + text.size() && std::isfinite(value);
}

}  // namespace

ViewDirection parse_view(const std::string& text) {
  if (text == "iso") return {};
  if (text == "x") return {0.0, 0.0};
  if (text == "y") return {90.0, 0.0};
  if (text == "z") return {-90.0, 90.0};
  const std::size_t comma = text.find(',');
  ViewDirection view;
  if (comma == std::string::npos ||
      !parse_number(std::string_view(text).substr(0, comma), view.azimuth_degrees) ||
      !parse_number(std::string_view(text).substr(comma + 1), view.elevation_degrees)) {
    throw InputError("--view: expected iso, x, y, z or azimuth,elevation in degrees, got '" + text +
                     "'");
  }
  if (std::abs(view.elevation_degrees) > 90.0) {
    throw InputError("--view: elevation must lie in [-90, 90] degrees, got '" + text + "'");
  }
  return view;
}

Camera fit_camera(const ViewDirection& view, const Eigen::Vector3d& low,
                  const Eigen::Vector3d& high, int width, int height, int usable_width,
                  double margin) {
  const double degree = std::numbers::pi / 180.0;
  const double az = view.azimuth_degrees * degree, el = view.elevation_degrees * degree;
  Camera camera;
  camera.toward = {std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)};
  camera.right = {-std::sin(az), std::cos(az), 0.0};
  camera.up = camera.toward.cross(camera.right);
  camera.centre = 0.5 * (low + high);
  camera.width = width;
  camera.height = height;
  double extent_x = 0.0, extent_y = 0.0;
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector3d p((corner & 1) ? high.x() : low.x(), (corner & 2) ? high.y() : low.y(),
                            (corner & 4) ? high.z() : low.z());
    extent_x = std::max(extent_x, std::abs((p - camera.centre).dot(camera.right)));
    extent_y = std::max(extent_y, std::abs((p - camera.centre).dot(camera.up)));
  }
  const double fill = 1.0 - 2.0 * margin;
  const double scale_x = extent_x > 0 ? fill * usable_width / (2.0 * extent_x) : 1e300;
  const double scale_y = extent_y > 0 ? fill * height / (2.0 * extent_y) : 1e300;
  camera.pixels_per_unit = std::min(scale_x, scale_y);
  if (!(camera.pixels_per_unit < 1e300)) camera.pixels_per_unit = 1.0;
  camera.pixel_centre = {0.5 * usable_width, 0.5 * height};
  return camera;
}

}  // namespace meshspline::render
