#pragma once
// The model scale D that the io layer's tolerances are relative to.
#include "meshspline/patch_set.hpp"

namespace meshspline::io {

// Diagonal of the bounding box of all control points (which contains every patch); 0 for
// an empty set.
double bounding_box_diagonal(const PatchSet& patch_set);

}  // namespace meshspline::io
