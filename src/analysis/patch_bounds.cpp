#include "analysis/patch_bounds.hpp"

#include <limits>

namespace meshspline::analysis {

double control_point_diagonal(const PatchSet& patches) {
  Eigen::Vector3d low = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d high = -low;
  for (const Patch& patch : patches.patches) {
    for (const Eigen::Vector3d& p : patch.surface.control_points()) {
      low = low.cwiseMin(p);
      high = high.cwiseMax(p);
    }
  }
  return patches.patches.empty() ? 0.0 : (high - low).norm();
}

}  // namespace meshspline::analysis
