#include "analysis/validate_patches.hpp"

#include <string>

#include "meshspline/error.hpp"

namespace meshspline::analysis {

void validate_patches(const PatchSet& patches) {
  for (std::size_t i = 0; i < patches.patches.size(); ++i) validate_patch(patches.patches[i], i);
}

void validate_patch(const Patch& patch, std::size_t index) {
  if (patch.surface.control_points().empty()) {
    throw InputError("patch " + std::to_string(index) + " has no control points");
  }
}

}  // namespace meshspline::analysis
