#pragma once
// The inverse distance weighting (IDW) patch of seed 001 Sec. 4.1 over the reference square.
//
// Edge data (4.58-4.60): the Eq. 4.58 cubic Hermite curve X of a mesh edge and, along it, the
// normal N(x) = P / |P| with P the linear combination (1 - x) n0 + x n1 of the end normals
// projected to the plane perpendicular to X'(x). Not polynomial, not even rational.
//
// Patch (4.61-4.68): side k has normalized distance d_k to its edge (south v, east 1 - u,
// north 1 - v, west u), an edge function E_k = X_k(s) + d_k w_k(s) whose cross-boundary
// derivative w_k = N x (counter-clockwise tangent) points into the patch (4.61-4.62), and the
// inverse distance weight (4.57 with mu = 2)
//   W_k = d_k^-2 / sum_j d_j^-2,    S(u, v) = sum_k W_k E_k.                   (4.63)
// The W_k are a partition of unity; with mu = 2 their first derivatives vanish on the edges, so
// S and its first derivatives equal E_k's on side k (4.66-4.68): S follows the edge curve and
// its tangent plane is the one normal to N there. Two patches sharing an edge therefore meet
// with G1 along it. At a corner the weights are discontinuous (they depend on the direction of
// approach), so S is only C0 there in its parametrization; see idw.md for what that does to
// the normal.
//
// First derivatives, with E_i - S = sum_j W_j (E_i - E_j):
//   grad S = sum_k W_k grad E_k - 2 sum_{i<j} W_i W_j (grad d_i / d_i - grad d_j / d_j)
//            (E_i - E_j).
// For sides meeting at a corner, E_i - E_j is written as d_i A + d_j B (A, B from divided
// differences of the curves), so no term divides a small difference by a small distance:
// evaluation stays finite and accurate down to subnormal distances from a corner.
#include <Eigen/Core>
#include <array>

#include "biquartic/hermite_curve.hpp"

namespace meshspline::biquartic {

// One edge of the IDW curve net.
struct IdwEdge {
  HermiteCurve curve;
  Eigen::Vector3d n0, n1;  // unit normals at curve.p0 and curve.p1
};

// The same edge run backwards.
IdwEdge reversed(const IdwEdge& edge);

struct EdgeNormal {
  Eigen::Vector3d value;       // N(x), unit, orthogonal to X'(x)
  Eigen::Vector3d derivative;  // N'(x)
};

// Eq. 4.59-4.60. Precondition: (1 - x) n0 + x n1 is not parallel to X'(x) (idw_edge_defect).
EdgeNormal edge_normal(const IdwEdge& edge, double x);

// Smallest |P| / |(1 - x) n0 + x n1|... over x: how far the edge is from a point where the
// projected normal does not exist (0 there). Sampled at 129 points.
double idw_edge_defect(const IdwEdge& edge);

// Each side runs in its increasing parameter, as PatchBoundaryCurves: south S(u, 0),
// east S(1, v), north S(u, 1), west S(0, v); corners must agree.
struct IdwSides {
  IdwEdge south, east, north, west;
};

// Position and first partials; at the corners the partials are the one-sided ones along the
// sides (S_u from the south or north curve, S_v from the east or west curve).
struct IdwJet {
  Eigen::Vector3d point, su, sv;
};

class IdwPatch {
 public:
  explicit IdwPatch(const IdwSides& sides);

  // Exact value and first partials at (u, v) in [0, 1]^2; throws std::out_of_range outside.
  IdwJet jet(double u, double v) const;
  Eigen::Vector3d position(double u, double v) const { return jet(u, v).point; }

  const IdwSides& sides() const { return sides_; }

 private:
  IdwSides sides_;
};

}  // namespace meshspline::biquartic
