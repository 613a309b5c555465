#pragma once
// The model scale D that relative distances and tolerances are divided by: the diagonal of
// the axis-aligned bounding box of a point set (mesh vertices, control points).
#include <Eigen/Core>
#include <span>

namespace meshspline::mesh {

// 0 for no points.
double bounding_box_diagonal(std::span<const Eigen::Vector3d> points);

}  // namespace meshspline::mesh
