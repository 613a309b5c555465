#pragma once
// Newell's vector area of a face: the sum over its sides of (p_i - p_0) x (p_{i+1} - p_0), twice
// its area along its normal, and for a face that is not planar the normal of the plane it is
// closest to.
#include <Eigen/Core>
#include <span>

#include "meshspline/mesh.hpp"

namespace meshspline::mesh {

Eigen::Vector3d vector_area(const PolyMesh& mesh, FaceId f);

// The same of a face given by its corners' indices into positions (a polygon soup's face).
Eigen::Vector3d vector_area(std::span<const Eigen::Vector3d> positions,
                            std::span<const VertexId> face);

// Whether the corner at `corner` between sides to `previous` and `next` turns against the face
// of vector area `area` (an inside angle above 180 degrees: a concave or twisted face).
bool is_reflex_corner(const Eigen::Vector3d& previous, const Eigen::Vector3d& corner,
                      const Eigen::Vector3d& next, const Eigen::Vector3d& area);

}  // namespace meshspline::mesh
