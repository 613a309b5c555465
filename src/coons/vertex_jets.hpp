#pragma once
// The structural derivatives at a vertex (seed 000, Sec. 3 Eq. 1 and Sec. 4): position, normal,
// tangents V_i, second derivatives C_ii along each edge and twists C_ij of each sector.
// In the local parametrization of sector i's patch S_i (u along edge i, v along edge j = i+1):
//   dS_i/du = V_i, dS_i/dv = V_j, d2S_i/du2 = C_ii, d2S_i/dudv = C_ij, d2S_i/dv2 = C_jj.
#include <Eigen/Core>
#include <span>
#include <vector>

#include "coons/vertex_frame.hpp"
#include "coons/vertex_star.hpp"

namespace meshspline::coons {

struct VertexJets {
  Eigen::Vector3d position;
  Eigen::Vector3d normal;
  std::vector<Eigen::Vector3d> tangents;            // V_i
  std::vector<Eigen::Vector3d> second_derivatives;  // C_ii, one per edge
  std::vector<Eigen::Vector3d> twists;              // C_{i,i+1}, one per sector

  int valence() const { return static_cast<int>(tangents.size()); }
};

// The tangents of the two neighbouring vertices that Eq. 12 needs for sector i, the quad
// (v, v_i, d_i, v_j) with j = i+1 and d_i the vertex opposite v.
struct SectorNeighbourTangents {
  Eigen::Vector3d hat_v_i;  // structural tangent at v_j along its edge towards d_i
  Eigen::Vector3d hat_v_j;  // structural tangent at v_i along its edge towards d_i
};

// Eq. 11, C_ii = 2((v_i - v) . N) N (the parabola in the normal plane through v and v_i), and
// Eq. 12, C_ij = ((hat_V_j - V_j) + (hat_V_i - V_i)) / 2. These do not satisfy the G2 vertex
// condition yet (see g2_vertex_condition.hpp). Throws InputError if the sizes disagree.
VertexJets estimate_vertex_jets(const VertexStar& star, const VertexFrame& frame,
                                std::span<const SectorNeighbourTangents> sectors);

}  // namespace meshspline::coons
