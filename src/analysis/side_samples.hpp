#pragma once
// The samples the geometric matcher compares, taken one patch at a time so that a caller
// reading patches from a PatchSource can keep them (36 points a patch) instead of the patches.
#include <Eigen/Core>
#include <array>
#include <vector>

#include "meshspline/boundary_matching.hpp"

namespace meshspline::analysis {

// kMatchSamples points along a side, in its counter-clockwise direction, both ends included.
using SideSamples = std::array<Eigen::Vector3d, kMatchSamples>;
SideSamples sample_side(const BSplineSurface& surface, PatchSide side);

// match_boundaries from the samples of every side, side k of patch p at 4 p + k.
BoundaryMatching match_side_samples(const std::vector<SideSamples>& samples, double tolerance);

}  // namespace meshspline::analysis
