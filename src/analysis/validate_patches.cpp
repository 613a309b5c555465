#include "analysis/validate_patches.hpp"

#include <string>

#include "meshspline/error.hpp"

namespace meshspline::analysis {

void validate_patches(const PatchSet& patches) {
  for (std::size_t i = 0; i < patches.patches.size(); ++i) {
    if (patches.patches[i].surface.control_points().empty()) {
      throw InputError("patch " + std::to_string(i) + " has no control points");
    }
  }
}

}  // namespace meshspline::analysis
