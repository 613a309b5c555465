#pragma once
#include "meshspline/patch_set.hpp"

namespace meshspline::analysis {

// Diagonal of the bounding box of all control points, which contains the surface (convex
// hull property): the scale D that relative distances are divided by.
double control_point_diagonal(const PatchSet& patches);

}  // namespace meshspline::analysis
