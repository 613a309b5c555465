#pragma once
// The G2 vertex condition and the least-squares G2 adjustment (seed 000, Sec. 3 and 3.6).
//
// The patches around a vertex are G2 there iff one symmetric tangent-plane tensor K (the second
// fundamental form) gives every normal component (x = tangent-plane coordinates):
//   C^_ii = C_ii . N = V_i^T K V_i,   C^_ij = C_ij . N = V_i^T K V_j   (j = i+1).
// The consistent vectors x = [C^_00, C^_01, C^_11, C^_12, ...] are span(B), B the 2n x 3 matrix of
// K = [k11, k12, k22] -> x; this is the null space of the paper's homogeneous matrix M_H (rank
// 2n-3). The paper's minimum-norm correction Delta with M_H (x + Delta) = 0 is therefore the
// orthogonal projection of x onto span(B), which is what is implemented here.
#include <Eigen/Core>

#include "coons/vertex_jets.hpp"

namespace meshspline::coons {

// x = [C^_00, C^_01, C^_11, C^_12, ..., C^_{n-1,n-1}, C^_{n-1,0}].
Eigen::VectorXd normal_components(const VertexJets& jets);

// B (2n x 3): rows 2i and 2i+1 map K = [k11, k12, k22] to C^_ii and C^_{i,i+1}, in the tangent
// plane basis of tangent_plane_basis(N, V_0).
Eigen::MatrixXd g2_consistent_basis(const VertexJets& jets);

// The least-squares tensor K = [k11, k12, k22] (same basis as B) of the normal components.
Eigen::Vector3d second_fundamental_form(const VertexJets& jets);

// Largest |x - projection of x onto span(B)|: zero iff the G2 vertex condition holds.
double g2_vertex_residual(const VertexJets& jets);

// Sec. 3.6: moves only the normal components (C <- C + N Delta) by the least-squares Delta that
// makes the jets satisfy the G2 vertex condition; tangential parts stay.
VertexJets adjust_to_g2(VertexJets jets);

}  // namespace meshspline::coons
