#include "analysis/patch_bounds.hpp"

#include "mesh/bounding_box.hpp"

namespace meshspline::analysis {

double control_point_diagonal(const PatchSet& patches) {
  Eigen::AlignedBox3d box;
  for (const Patch& patch : patches.patches)
    box.extend(mesh::bounding_box(patch.surface.control_points()));
  return mesh::diagonal(box);
}

}  // namespace meshspline::analysis
