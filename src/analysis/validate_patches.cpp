#include "analysis/validate_patches.hpp"

#include <string>

#include "base/coordinate_limit.hpp"
#include "meshspline/error.hpp"

namespace meshspline::analysis {

void validate_patches(const PatchSet& patches) {
  for (std::size_t i = 0; i < patches.patches.size(); ++i) validate_patch(patches.patches[i], i);
}

void validate_patch(const Patch& patch, std::size_t index) {
  if (patch.surface.control_points().empty()) {
    throw InputError("patch " + std::to_string(index) + " has no control points");
  }
  const std::vector<Eigen::Vector3d>& points = patch.surface.control_points();
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!points[i].allFinite() || points[i].cwiseAbs().maxCoeff() > base::kLargestCoordinate) {
      throw InputError("patch " + std::to_string(index) + ": control point " + std::to_string(i) +
                       " (counted from 0) is not finite or larger in magnitude than 1e150, "
                       "where squared distances overflow");
    }
  }
}

}  // namespace meshspline::analysis
