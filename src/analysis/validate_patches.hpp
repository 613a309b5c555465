#pragma once
#include "meshspline/patch_set.hpp"

namespace meshspline::analysis {

// Throws InputError naming the first patch without control points (a default-constructed
// surface), which no measure can evaluate.
void validate_patches(const PatchSet& patches);

}  // namespace meshspline::analysis
