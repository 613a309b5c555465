#include "mesh/bounding_box.hpp"

#include <Eigen/Geometry>

namespace meshspline::mesh {

double bounding_box_diagonal(std::span<const Eigen::Vector3d> points) {
  Eigen::AlignedBox3d box;
  for (const Eigen::Vector3d& p : points) box.extend(p);
  return box.isEmpty() ? 0.0 : box.diagonal().norm();
}

}  // namespace meshspline::mesh
