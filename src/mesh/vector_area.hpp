#pragma once
// Newell's vector area of a face: the sum over its sides of (p_i - p_0) x (p_{i+1} - p_0), twice
// its area along its normal, and for a face that is not planar the normal of the plane it is
// closest to.
#include <Eigen/Core>

#include "meshspline/mesh.hpp"

namespace meshspline::mesh {

Eigen::Vector3d vector_area(const PolyMesh& mesh, FaceId f);

}  // namespace meshspline::mesh
