#pragma once
// Orthographic views of a model: the direction towards the viewer from azimuth (about +Z,
// from +X) and elevation (above the XY plane), and the map from model space to pixels that
// fits the model's bounding box into the picture.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>

namespace meshspline::render {

struct ViewDirection {
  double azimuth_degrees = 45.0;
  double elevation_degrees = 35.26438968275466;  // atan(1 / sqrt(2)): the isometric view
};

// "iso", "x", "y", "z" (looking from +X, +Y, +Z towards the origin) or "az,el" in degrees.
// Throws InputError naming the text.
ViewDirection parse_view(const std::string& text);

struct Camera {
  Eigen::Vector3d right;   // image x
  Eigen::Vector3d up;      // image -y (row 0 is at the top)
  Eigen::Vector3d toward;  // from the model towards the viewer; larger depth is nearer
  Eigen::Vector3d centre;  // model point drawn at the image point `pixel_centre`
  Eigen::Vector2d pixel_centre;
  double pixels_per_unit = 1.0;
  int width = 0;
  int height = 0;

  // Image coordinates (x to the right, y down, pixel (i, j) covers [i, i+1) x [j, j+1)) and depth.
  Eigen::Vector3d project(const Eigen::Vector3d& p) const {
    const Eigen::Vector3d d = p - centre;
    return {pixel_centre.x() + pixels_per_unit * d.dot(right),
            pixel_centre.y() - pixels_per_unit * d.dot(up), d.dot(toward)};
  }
};

// The model box [low, high] fills the area [0, usable_width) x [0, height) of a
// width x height picture with a margin of `margin` of that area on each side.
Camera fit_camera(const ViewDirection& view, const Eigen::Vector3d& low,
                  const Eigen::Vector3d& high, int width, int height, int usable_width,
                  double margin = 0.05);

}  // namespace meshspline::render
