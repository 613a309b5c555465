#pragma once
// Quadrangulation of multi-sided facets (seed 000 Sec. 5.1) and T-corner splitting (Sec. 5.2).
//
// 5.1: a k-gon (k != 4) gets a vertex m_i at the parametric middle of the spanning curve of
// each side (Appendix E from the end jets: tangent V along the edge, Eq. 11 second derivative
// 2((v_j - v_i) . N) N) and a central vertex, the mean of w_i = m_i + (|v_{j+1} - v_j| +
// |v_{i-1} - v_i|) / 8 [[t_ij]] with the cross-edge tangent t_ij = (v_i - v_j) x (n_i + n_j) / 2;
// it becomes k quads (v_i, m_i, centre, m_{i-1}). By default the centre is instead the point above
// the centroid of the quadric height function fitted to the positions and normals of the v_i and
// m_i (and its normal that of the quadric): the paper's w_i leave the surface along tangents,
// which put a bump or dimple at every centre (docs/coons.md, "Shape"). Where that fit is not
// defined (a corner normal 90 degrees or more from the facet's), the paper's centre is used.
// 5.2: a facet with a T-corner (a corner between the two halves of a split edge, or whose
// tangents are nearly opposite, [[V_i]] . [[V_j]] < -cos eps) with an even number of corners is
// split from the T-corner to the opposite corner; with an odd number, the opposite side first
// gets its middle vertex, which makes a T-corner in the neighbour; repeated until none is left.
// A split part of an original edge keeps that edge's spanning curve, so its middle is the
// curve's point at the middle of the part's parameter interval.
#include <Eigen/Core>
#include <span>

#include "coons/quad_mesh.hpp"
#include "coons/vertex_frame.hpp"
#include "meshspline/mesh.hpp"

namespace meshspline::coons {

// The central vertex of a k-gon (Sec. 5.1).
enum class CentrePoint {
  fitted,  // the quadric fitted to the positions and normals of the corners and middles
  paper,   // Sec. 5.1: the mean of w_i, with the mean of the corners' normals
};

struct QuadrangulationOptions {
  TangentOptions tangents;      // for the spanning curves of the input edges
  double t_corner_angle = 0.1;  // eps of Sec. 5.2, radians
  CentrePoint centre = CentrePoint::fitted;
};

// The quad mesh of a manifold, oriented mesh (closed for the Coons method, validate_coons_input;
// open ones too for the biquartic method), with provenance and a normal at every vertex: the
// input's (from the file or Sec. 4) at input vertices, the interpolated ones at added vertices.
// A mesh of quads without T-corners comes back as it is. Throws InputError naming the facet if
// the splitting does not terminate.
QuadMesh quadrangulate(const PolyMesh& mesh, const QuadrangulationOptions& options = {});
// The same with the given unit normal at every input vertex in place of the mesh's own.
QuadMesh quadrangulate(const PolyMesh& mesh, std::span<const Eigen::Vector3d> normals,
                       const QuadrangulationOptions& options = {});

// Whether quadrangulate would change the mesh (given a unit normal at every vertex): it has a
// face that is not a quad, or a quad with a T-corner.
bool needs_quadrangulation(const PolyMesh& mesh, std::span<const Eigen::Vector3d> normals,
                           const QuadrangulationOptions& options = {});

}  // namespace meshspline::coons
