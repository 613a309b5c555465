#pragma once
// Point location in a set of triangles of the plane: a uniform grid of buckets over the
// triangles' bounding box, each listing the triangles whose bounding boxes overlap it.
#include <Eigen/Core>
#include <array>
#include <optional>
#include <vector>

namespace meshspline::clough_tocher {

struct Location {
  int triangle;
  Eigen::Vector3d barycentric;
};

class TriangleLocator {
 public:
  explicit TriangleLocator(std::vector<std::array<Eigen::Vector2d, 3>> triangles);
  // A triangle containing x (barycentric coordinates >= -1e-12; of several, the one whose
  // smallest coordinate is largest; ties go to the lowest index), or none outside them all.
  std::optional<Location> locate(const Eigen::Vector2d& x) const;

 private:
  std::vector<std::array<Eigen::Vector2d, 3>> triangles_;
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d cell_ = Eigen::Vector2d::Ones();
  int columns_ = 1, rows_ = 1;
  std::vector<std::vector<int>> buckets_;
};

}  // namespace meshspline::clough_tocher
