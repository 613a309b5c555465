#pragma once
#include <cstddef>

#include "meshspline/patch_set.hpp"

namespace meshspline::analysis {

// Throws InputError naming the first patch without control points (a default-constructed
// surface), which no measure can evaluate.
void validate_patches(const PatchSet& patches);

// The same for one patch, named by its index.
void validate_patch(const Patch& patch, std::size_t index);

}  // namespace meshspline::analysis
