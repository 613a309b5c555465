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
// 5.2: a T-corner (a corner whose tangents are nearly opposite, [[V_i]] . [[V_j]] < -cos eps; here
// also a reflex one, and one at a vertex of valence 2) is removed by splitting its facet from it
// to an opposite corner; a triangle first gets the middle of the opposite side. The paper then
// repeats 5.1 and 5.2 on the new facets until no T-corner is left, which need not terminate on
// real meshes (corners near pi make splits chase each other around the mesh). Here T-corners are
// removed at the input's corners only, and the middles are then chosen at once: a facet that is not
// a quad has all its sides split, a quad with one split side its opposite side too (a strip across
// the mesh), a quad with adjacent split sides all four; each side is split at most once, so both
// stages end after a number of steps bounded by the numbers of facets and sides. A split part of an
// original edge keeps that edge's spanning curve, so its middle is the curve's point at the middle
// of the part's parameter interval. Where a quad so made faces away from the normal at one of its
// corners (its vector area 90 degrees or more from it: the middles of a sliver's sides cross), its
// input face is quadrangulated again with its middles on the chords and its centre at the mean of
// its corners, which unfolds the quads of a planar convex face; a face whose quads fold that way
// too keeps its curves.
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
  bool pair_triangles = false;  // flip caps' edges (cap_flips.hpp), then merge pairs of triangles
                                // into quads where well shaped (triangle_pairing.hpp)
  // With pair_triangles: a pair that the middles of the triangles beside it cut into four around
  // a centre stays a pair, else it is left apart and the pairs are chosen again without it.
  bool keep_cut_pairs = true;
};

// The quad mesh of a manifold, oriented mesh (closed for the Coons method, validate_coons_input;
// open ones too for the biquartic method), with provenance and a normal at every vertex: the
// input's (from the file or Sec. 4) at input vertices, the interpolated ones at added vertices.
// A mesh of quads without T-corners comes back as it is.
QuadMesh quadrangulate(const PolyMesh& mesh, const QuadrangulationOptions& options = {});
// The same with the given unit normal at every input vertex in place of the mesh's own.
QuadMesh quadrangulate(const PolyMesh& mesh, std::span<const Eigen::Vector3d> normals,
                       const QuadrangulationOptions& options = {});

// Whether quadrangulate would change the mesh (given a unit normal at every vertex): it has a
// face that is not a quad, a quad with a T-corner, or an interior vertex of valence 2.
bool needs_quadrangulation(const PolyMesh& mesh, std::span<const Eigen::Vector3d> normals,
                           const QuadrangulationOptions& options = {});

}  // namespace meshspline::coons
