#pragma once
// The curve net of seed 001 Sec. 3.1 on a mesh: per edge a cubic Hermite curve (Eq. 4.58
// tangents) and a cubic normal field (3.32-3.40).
//
// Vertex consistency (not in the paper, needed for G1): where two edges a, b leave a vertex
// as sides of one patch corner, the G1 conditions N_a . X_v = 0 along a and N_b . X_u = 0
// along b, differentiated at the corner, both fix n . X_uv:  N_a'(0) . t_b = -n . X_uv =
// N_b'(0) . t_a. With N_a' . t_a = -n . X_a''(0) fixed by the curve, this is one linear
// condition per patch corner on the edges' end cross slopes (cubic_normal.hpp). The paper's
// minimal-energy normals do not satisfy it; at each vertex the slopes are moved the least
// (weighted by what each change costs the edge's normal energy, cross_slope_costs) that
// satisfies the conditions of all its corners, then each edge's normal is solved again with
// its two slopes prescribed. At a vertex with k patch corners and k edges
// the conditions form a cycle; for even k they are dependent and solvable only when the
// curves satisfy one scalar condition (the "vertex enclosure" constraint of G1 constructions);
// the curves are made to satisfy it at all such vertices together by Gauss-Newton changes of
// the edge curves' tangent magnitudes (hermite_curve.hpp) of least relative size (a deviation from
// the paper's chord-length magnitude, which G1 needs). For odd k the conditions have exactly one
// solution, the slopes of the one second fundamental form the curves' normal curvatures define;
// where the curves are inconsistent (the triangle centres quadrangulation adds), those slopes turn
// edge normals over. So in the same solve the curves' normal curvatures at odd-valence
// vertices are made to come from a second fundamental form tied to a fit of the one-ring
// (second_fundamental_form.hpp; solve_vertex_conditions in curve_net.cpp). At valence 3 that
// condition is vacuous: its 3 rows (one per edge) are met by the 3 form unknowns (L, M, N)
// alone whenever the edge directions are distinct, so the result there (how far the form moves
// from the fit and the tangent magnitudes from Eq. 4.58) is set by the least-change weights of
// the Gauss-Newton steps. Where the solve with these conditions does not converge in 100 steps (no
// positive magnitudes meet them, as on catmark_lefthanded), the curvature conditions are dropped
// and the solve starts again from the Eq. 4.58 curves; where the enclosure constraints alone do not
// converge either, it starts again with the opposite tangents made collinear at the valence-4
// vertices that violate them (which then hold whatever the curvatures). What is left unmet shows as
// a corner residual, reported per vertex. Derivations:
// scripts/derivations/biquartic_vertex_consistency.py, biquartic_shape_operator.py.
#include <Eigen/Core>
#include <span>
#include <vector>

#include "biquartic/cubic_normal.hpp"
#include "biquartic/hermite_curve.hpp"
#include "meshspline/mesh.hpp"

namespace meshspline::biquartic {

// Curve and normal of one edge, from tail(2e) to head(2e).
struct EdgeNet {
  HermiteCurve curve;
  CubicNormal normal;
};

struct CurveNet {
  std::vector<EdgeNet> edges;
  TangentLength tangent_length = TangentLength::kArc;  // of the curves before the vertex conditions
  // Per vertex: largest |N_a'(0) . t_b - N_b'(0) . t_a| / (|t_a| |t_b|) over its corners after
  // the slope correction (rounding where consistent).
  std::vector<double> vertex_residual;
  double max_orthogonality_residual = 0;  // largest constraint residual of the normal solves
  int vertex_condition_steps = 0;  // Gauss-Newton steps of the enclosure and curvature conditions
  bool curvature_conditions = false;  // whether those at odd-valence vertices were imposed and met
  int collinear_vertices = 0;  // valence-4 vertices whose opposite tangents were made collinear
  // Edges whose normal field turns over (turns_over): the cross slopes the patch corners at
  // its ends ask for are beyond what a cubic normal orthogonal to the curve can give.
  std::vector<EdgeId> overturned;
};

// vertex_normals: unit, one per mesh vertex. Without curvature_conditions, only the enclosure
// constraints are solved for (odd-valence vertices take the corner conditions' one solution
// from the Eq. 4.58 curves). tangent_length: the edge curves' magnitudes the vertex conditions
// start from. Throws InputError naming the edge when an edge is parallel to the normal at one
// of its ends (no tangent orthogonal to the normal).
CurveNet build_curve_net(const PolyMesh& mesh, std::span<const Eigen::Vector3d> vertex_normals,
                         bool curvature_conditions = true,
                         TangentLength tangent_length = TangentLength::kArc);

// The edge of halfedge h run from tail(h) to head(h).
EdgeNet oriented(const CurveNet& net, const PolyMesh& mesh, HalfedgeId h);

}  // namespace meshspline::biquartic
