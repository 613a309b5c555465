#pragma once
// The model scale D that relative distances and tolerances are divided by: the diagonal of
// the axis-aligned bounding box of a point set (mesh vertices, control points).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <span>

namespace meshspline::mesh {

// Empty for no points.
Eigen::AlignedBox3d bounding_box(std::span<const Eigen::Vector3d> points);

// 0 for an empty box.
double diagonal(const Eigen::AlignedBox3d& box);

// diagonal(bounding_box(points)).
double bounding_box_diagonal(std::span<const Eigen::Vector3d> points);

// A point to build relative to, for points far from the origin: per coordinate the centre c of
// their bounding box where every point's coordinate x lies in [c / 2, 2 c] (so that x - c is
// exact, and so is adding c back: Sterbenz), else 0. Near the origin nothing moves.
Eigen::Vector3d local_origin(std::span<const Eigen::Vector3d> points);

}  // namespace meshspline::mesh
