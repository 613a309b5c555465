#include "io/extent.hpp"

#include <Eigen/Geometry>

namespace meshspline::io {

double bounding_box_diagonal(const PatchSet& patch_set) {
  Eigen::AlignedBox3d box;
  for (const Patch& patch : patch_set.patches)
    for (const Eigen::Vector3d& p : patch.surface.control_points()) box.extend(p);
  return box.isEmpty() ? 0.0 : box.diagonal().norm();
}

}  // namespace meshspline::io
