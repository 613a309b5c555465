#pragma once
// Groups vertices whose positions lie within a tolerance of each other (a grid of cells of
// the tolerance's size, sorted, so O(n log n)); used to report and to merge duplicates.
#include <vector>

#include <Eigen/Core>

#include "meshspline/ids.hpp"

namespace meshspline::mesh {

// For each vertex, the lowest-numbered vertex connected to it by a chain of pairs closer than
// tolerance; vertices where use[v] is false are left alone (map to themselves).
std::vector<VertexId> coincident_vertices(const std::vector<Eigen::Vector3d>& positions,
                                          const std::vector<bool>& use, double tolerance);

}  // namespace meshspline::mesh
