#pragma once
// End conditions of the edge curves at one vertex (seed 000, Sec. 6.1-6.6).
//
// Along edge i the vertex is at u = 1 and every derivative is in u (the paper's "in-direction"
// convention: I_i'(1) = -V_i). The two patches along the edge have the cross-boundary derivatives
// (Eq. 13-14)
//   L = p I' + q T,                          (lower patch: sector i-1)
//   R = r I' + s T,                          (upper patch: sector i)
//   F = p^2 I'' + 2pq T' + q^2 E + a I' + b T,
//   G = r^2 I'' + 2rs T' + s^2 E + c I' + d T,
// with the spanning curve I, the normal cross-boundary curves T and E and the scalar functions
// p..d. At the corner of sector i (edges i and j = i+1; s along edge i, t along edge j) both
// edges must imply the same mixed partials of the patch S_i:
//   S_s = -I_i' = L_j,    S_t = R_i = -I_j',   S_ss = I_i'' = F_j,   S_tt = G_i = I_j'',
//   S_st = -R_i' = -L_j',   S_sst = R_i'' = -F_j',   S_stt = -G_i' = L_j'',   S_sstt = G_i'' =
//   F_j''.
// These are 6.1 (position), 6.2 (tangent), 6.4 (second-order tangent), 6.3 (twist), 6.5 (partial
// twists) and 6.6 (total twist).
//
// The data are found in stages, because 6.5 and 6.6 need derivatives that only the curves built
// across the edge know in the paper's scheme (they depend on the far end too):
//   1. first_order_end_conditions (6.1-6.4, local): I, I', I''; T, T'; E; p..s and p'..s';
//      a..d. T'(1) and E(1) are normal to the tangent plane (the paper's choice).
//   2. partial_twist_compatibility (6.5), given I''' and p''..s'': T''(1), E'(1) (normal) and
//      a'..d'.
//   3. total_twist_compatibility (6.6), given the output of 2 with I'''', T''' and a''..d'':
//      E''(1) (normal), with a''..d'' moved by the least amount that makes the tangential parts
//      solvable.
//   twist_compatibility runs 2 and 3 after moving the normal parts of the proposed I''', I''''
//   and T''' by the least amount that makes both systems solvable.
// Contrary to the paper, the systems are not always regular (tests and
// scripts/derivations/sec6_compatibility.py). The 6.5 normal system is singular at valence 3, at
// valence-4 stars with a collinear pair of opposite tangents (rank 2n-2) and at the regular
// valence-6 star; it stays solvable for any data at valence 3 and when both opposite pairs are
// collinear, but not when only one is (the middle vertex of a split edge). The 6.6 system has
// rank n-1 at every vertex and is solvable only under one normal and two tangential conditions,
// which far-end-determined data violate. Meeting them needs free end values of the normal parts of
// I''', I'''', T''' and of a''..d'' at each vertex, a deviation from the paper: the spanning curve
// must interpolate I''' and I'''', T must interpolate T''', and the scalar functions a..d their
// second derivatives at both ends (not the cubic curves of Sec. 6.7 and Appendix E). The residual
// returned is the corner-compatibility mismatch left; nonzero means the Coons patch will not
// reproduce the boundary data there.
#include <Eigen/Core>
#include <vector>

#include "coons/end_jet.hpp"
#include "coons/vertex_jets.hpp"

namespace meshspline::coons {

struct EdgeEnd {
  VectorEndJet spanning = undetermined_vector_jet();             // I
  VectorEndJet normal_cross = undetermined_vector_jet();         // T
  VectorEndJet second_normal_cross = undetermined_vector_jet();  // E
  ScalarEndJet p = undetermined_scalar_jet();
  ScalarEndJet q = undetermined_scalar_jet();
  ScalarEndJet r = undetermined_scalar_jet();
  ScalarEndJet s = undetermined_scalar_jet();
  ScalarEndJet a = undetermined_scalar_jet();
  ScalarEndJet b = undetermined_scalar_jet();
  ScalarEndJet c = undetermined_scalar_jet();
  ScalarEndJet d = undetermined_scalar_jet();
};

// Cross-boundary derivatives of Eq. 13-14 as jets at the vertex end.
VectorEndJet lower_cross_derivative(const EdgeEnd& end);         // L
VectorEndJet upper_cross_derivative(const EdgeEnd& end);         // R
VectorEndJet lower_second_cross_derivative(const EdgeEnd& end);  // F
VectorEndJet upper_second_cross_derivative(const EdgeEnd& end);  // G
// Their k-th derivatives alone (NaN beyond what the jets determine).
Eigen::Vector3d lower_cross_derivative(const EdgeEnd& end, int k);
Eigen::Vector3d upper_cross_derivative(const EdgeEnd& end, int k);
Eigen::Vector3d lower_second_cross_derivative(const EdgeEnd& end, int k);
Eigen::Vector3d upper_second_cross_derivative(const EdgeEnd& end, int k);

// Stage 1, Sec. 6.1-6.4, from G2-consistent jets. One EdgeEnd per incident edge.
std::vector<EdgeEnd> first_order_end_conditions(const VertexJets& jets);

// Sets the normal part of each proposed I'''(1) (spanning[3]) to that of a spanning curve whose
// normal curvature kappa = I''.N / |I'|^2 stays constant through the vertex: with N' = -W I'
// (Weingarten), d/du (I''.N) = 2 kappa (I' . I'') gives
//   I'''.N = II(I''_tan, I') + 2 kappa (I' . I''),
// zero for the normal second derivatives of Eq. 11, as a circle's I''' is tangential. The normal
// part that propose_edge_derivatives' Hermite proposal gives mixes both ends' curvatures through
// the turn of the frame between them; the least change that meets 6.5-6.6 carried it into the
// patches as petals and spikes (docs/coons.md, "Shape"). Needs spanning[1..2] of every end.
void propose_spanning_third_derivatives(const VertexJets& jets, std::vector<EdgeEnd>& ends);

struct CompatibilitySolution {
  std::vector<EdgeEnd> ends;
  int rank = 0;             // rank of the normal-component system
  int unknowns = 0;         // its number of unknowns
  double residual = 0.0;    // largest equation residual left by the solution
  double correction = 0.0;  // largest change made to proposed inputs (I''', I'''', T''', a''..d'')
};

// Stage 2, Sec. 6.5. Needs spanning[3] and p[2], q[2], r[2], s[2] of every end.
CompatibilitySolution partial_twist_compatibility(const VertexJets& jets,
                                                  std::vector<EdgeEnd> ends);

// Stage 3, Sec. 6.6. Needs the output of stage 2 with spanning[4], normal_cross[3] and proposed
// a[2]..d[2] of every end; returns E'' and a''..d'' adjusted.
CompatibilitySolution total_twist_compatibility(const VertexJets& jets, std::vector<EdgeEnd> ends);

// The solvability conditions of 6.5 and 6.6 that twist_compatibility meets (zero when met) at
// the proposals of `ends`, and their Jacobian with respect to the normal parts (the components
// along the vertex normal) of the proposed I_i''' (columns 0..n-1), I_i'''' (n..2n-1) and
// T_i''' (2n..3n-1), in closed form. Needs what twist_compatibility needs.
struct TwistSolvability {
  Eigen::VectorXd conditions;
  Eigen::MatrixXd jacobian;
};
TwistSolvability twist_solvability(const VertexJets& jets, const std::vector<EdgeEnd>& ends);

// Stages 2 and 3 with the normal parts of the proposed I''', I'''' and T''' (spanning[3],
// spanning[4], normal_cross[3]) moved first, by the least amount (2-norm over the incident edges)
// that makes 6.5 and 6.6 solvable.
// Needs spanning[3], spanning[4], normal_cross[3], p[2]..s[2] and a[2]..d[2] of every end.
CompatibilitySolution twist_compatibility(const VertexJets& jets, std::vector<EdgeEnd> ends);

// Corner-compatibility mismatch of sector i: the largest difference between the mixed partials of
// S_i implied by edge i and by edge i+1, up to derivative order `order` (0..4; order 3 covers
// the partial twists, 4 the total twist). Entries not determined yet make it NaN.
double corner_mismatch(const std::vector<EdgeEnd>& ends, int sector, int order);

}  // namespace meshspline::coons
