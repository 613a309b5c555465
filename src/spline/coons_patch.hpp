#pragma once
// The second-order Coons patch on [0, 1]^2 (seed 000 Sec. 6.7; Coons [31]): the Boolean sum
// P = P1 + P2 - P12 of the quintic Hermite blends of the boundary data in v (P1), in u (P2) and
// of the corner jets in both (P12), built as one exact BSplineSurface.
#include <Eigen/Core>
#include <array>
#include <vector>

#include "meshspline/bspline_curve.hpp"
#include "meshspline/bspline_surface.hpp"

namespace meshspline::spline {

// One side of the patch: the boundary curve and its first and second cross-boundary derivative
// curves (seed 000's I, R, G). Cross derivatives are partials in the increasing direction of
// the other parameter (d/dv on the sides v = 0 and v = 1, d/du on u = 0 and u = 1), not inward
// normal derivatives. The curves are B-splines of any degrees and knots (clamped or not),
// each with the domain [0, 1] in the side's own parameter.
struct CoonsSide {
  Curve3 boundary;                 // I
  Curve3 cross_derivative;         // R
  Curve3 second_cross_derivative;  // G
};

struct CoonsBoundaryData {
  CoonsSide v0;  // S(u, 0), S_v(u, 0), S_vv(u, 0): curves in u
  CoonsSide v1;  // S(u, 1), S_v(u, 1), S_vv(u, 1)
  CoonsSide u0;  // S(0, v), S_u(0, v), S_uu(0, v): curves in v
  CoonsSide u1;  // S(1, v), S_u(1, v), S_uu(1, v)
};

// One side as edge data usually come (seed 000 Sec. 6.7): traversed counter-clockwise in the
// PatchSide order and direction (include/meshspline/patch_set.hpp) with t in [0, 1] along it, and
// cross derivatives taken inward, per unit of the patch's other parameter.
struct CoonsCcwSide {
  Curve3 boundary;                  // I(t)
  Curve3 inward_derivative;         // R(t)
  Curve3 second_inward_derivative;  // G(t)
};

// sides[k] is PatchSide k (south v = 0, east u = 1, north v = 1, west u = 0). North and west
// are reversed; east and north cross derivatives change sign (inward is -u, -v there).
// Throws InputError naming the side when a curve is empty or not on [0, 1].
CoonsBoundaryData coons_data_from_ccw_sides(const std::array<CoonsCcwSide, 4>& sides);

// partials[k][l] = d^(k+l) S / du^k dv^l at one corner, k, l = 0..2.
using CornerJet = std::array<std::array<Eigen::Vector3d, 3>, 3>;

// Corner index i + 2 j for the corner (u, v) = (i, j), i, j in {0, 1}.
inline constexpr int kCoonsCornerCount = 4;

// The corner jets implied by the sides v = 0 and v = 1: partials[k][l] is the k-th
// u-derivative of that side's l-th curve (boundary, cross, second cross) at u = i.
std::array<CornerJet, kCoonsCornerCount> corner_jets_from_v_sides(const CoonsBoundaryData& data);
// The same from the sides u = 0 and u = 1: the l-th v-derivative of the k-th curve at v = j.
std::array<CornerJet, kCoonsCornerCount> corner_jets_from_u_sides(const CoonsBoundaryData& data);

// One corner partial as the two sides meeting there define it.
struct CoonsCornerMismatch {
  int corner_u = 0;  // 0 or 1
  int corner_v = 0;
  int order_u = 0;  // k in d^(k+l) S / du^k dv^l, 0..2
  int order_v = 0;  // l
  Eigen::Vector3d from_v_side;
  Eigen::Vector3d from_u_side;
  double distance() const { return (from_v_side - from_u_side).norm(); }
};

// Compatibility diagnostic: all 36 corner partials (corners in index order, then k, then l),
// each from both sides. The data are compatible when every distance is zero; then coons_patch
// reproduces all twelve curves.
std::vector<CoonsCornerMismatch> coons_corner_mismatches(const CoonsBoundaryData& data);

// P1 + P2 - P12 with P12 from corner_jets_from_v_sides, as an exact B-spline surface of degree
// max(5, highest curve degree) in each direction on the merged knots of that direction's
// curves. It always reproduces the data of the sides u = 0 and u = 1 (up to rounding). On the
// side v = j the l-th cross derivative (l = 0: the boundary) is off by
//   sum_{i, k} H_{3i+k}(u) (from_u_side - from_v_side)(corner (i, j), partial (k, l)),
// so compatible data are reproduced on all four sides.
// Throws InputError naming the curve when a curve is empty or its domain is not [0, 1].
BSplineSurface coons_patch(const CoonsBoundaryData& data);

}  // namespace meshspline::spline
