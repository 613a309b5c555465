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

Eigen::Vector3d local_origin(std::span<const Eigen::Vector3d> points) {
  const Eigen::AlignedBox3d box = bounding_box(points);
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  if (box.isEmpty()) return origin;
  const Eigen::Vector3d centre = box.center();
  for (int k = 0; k < 3; ++k) {
    const double c = centre[k], low = box.min()[k], high = box.max()[k];
    const bool exact = c > 0 ? low >= c / 2 && high <= 2 * c : high <= c / 2 && low >= 2 * c;
    if (c != 0 && exact) origin[k] = c;
  }
  return origin;
}

}  // namespace meshspline::mesh
