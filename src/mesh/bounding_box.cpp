#include "mesh/bounding_box.hpp"

namespace meshspline::mesh {

Eigen::AlignedBox3d bounding_box(std::span<const Eigen::Vector3d> points) {
  Eigen::AlignedBox3d box;
  for (const Eigen::Vector3d& p : points) box.extend(p);
  return box;
}

double diagonal(const Eigen::AlignedBox3d& box) {
  return box.isEmpty() ? 0.0 : box.diagonal().norm();
}

double bounding_box_diagonal(std::span<const Eigen::Vector3d> points) {
  return diagonal(bounding_box(points));
}

}  // namespace meshspline::mesh
