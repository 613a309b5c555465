#pragma once
// The curves along one edge (seed 000 Sec. 6.7): spanning curve I, normal cross-boundary curves
// T and E and the scalar functions of Eq. 13-14, built from the end conditions at the edge's two
// vertices (edge_end_conditions.hpp), as the boundary data of the patch on one side of the edge.
//
// A halfedge runs from its tail (t = 0) to its head (t = 1); its face is on the left. At each
// vertex the end conditions are derivatives in the edge parameter with the vertex at 1, so the
// k-th derivative at the tail changes sign with k. T = [[N x V]] turns with V: T = T_tail at the
// tail and -T_head at the head. The face on the left is sector i at the tail (upper patch, R, G:
// r, s, c, d) and sector i-1 at the head (lower patch, L, F: p, q, a, b), so its inward cross
// derivatives are Z = rho I' + sigma T and W = rho^2 I'' + 2 rho sigma T' + sigma^2 E +
// gamma I' + delta T with rho = -r | p, sigma = s | -q, gamma = -c | a, delta = d | -b
// (tail | head).
#include "coons/edge_end_conditions.hpp"
#include "spline/coons_patch.hpp"

namespace meshspline::coons {

enum class CoonsMethod {
  g2,  // I, R, G with C2 interiors: I degree 7, T degree 5, E and p..d cubic (knots 1/3, 2/3)
  g1,  // I and R only (the paper's cubic I, T and cubic Bezier p..s); G from the corners
};

// Proposals for the end conditions the compatibility systems of Sec. 6.5-6.6 take as given,
// from the lower-order data at both ends: I''' and I'''' of the quintic Hermite curve through
// the 2-jets of I, T''' of the cubic through the 1-jets of T (edge_ends_of_edge), and p''..s''
// of the cubics through the 1-jets of the scalar functions of the face on the left, with s'' and
// q'' raised where needed to keep sigma (the coefficient of T, which Appendix A needs nonzero)
// away from zero along the edge.
void propose_edge_derivatives(EdgeEnd& tail, EdgeEnd& head);
void propose_left_scalar_derivatives(EdgeEnd& tail, EdgeEnd& head);

// The G1 data of the side of the face on the left, counter-clockwise with inward derivatives
// (the G2 side is g2_patch.hpp's g2_left_side). The second inward derivative is a placeholder
// (the inward derivative): the patch takes its second cross derivatives from the corners
// (g1_second_cross_derivatives).
spline::CoonsCcwSide g1_left_side(const EdgeEnd& tail, const EdgeEnd& head);

// G1 Coons data: each side's second cross derivative becomes the quintic Hermite curve of the
// second derivatives that the two neighbouring sides imply at its corners (and zero fourth
// mixed partials), so that all corner partials agree and the patch reproduces I and R exactly.
spline::CoonsBoundaryData g1_second_cross_derivatives(spline::CoonsBoundaryData data);

}  // namespace meshspline::coons
