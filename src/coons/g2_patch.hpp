#pragma once
// The G2 Coons patch of one quad (seed 000 Sec. 6.7) on fixed spline spaces. Every curve of
// the G2 construction is a Hermite spline on the knots 1/3, 2/3 of a fixed order
// (hermite_spline.hpp: I of order 4, T of order 3, E and the scalar functions of order 2), so
// the maps from the end jets to the Bezier pieces, the Bernstein products of Eq. 13-14 and the
// passage of each product into the patch's spline space are the same for every edge: they are
// tables built once, and a side or a patch is built without heap allocation (besides the
// resulting surface). The sides equal Sec. 6.7's products evaluated pointwise, and the patch
// equals spline::coons_patch of the same sides, up to rounding (tests/coons/g2_patch_test.cpp).
#include <Eigen/Core>
#include <array>
#include <vector>

#include "coons/edge_end_conditions.hpp"
#include "meshspline/bspline_curve.hpp"
#include "meshspline/bspline_surface.hpp"

namespace meshspline::coons {

// The spline space of the G2 patches in each direction: degree 11 on [0, 1] with the knots
// 1/3 and 2/3 of multiplicity 9, where the products W of Eq. 14 are C2.
inline constexpr int kG2PatchDegree = 11;
inline constexpr int kG2PatchCount = 30;
static_assert(kG2PatchCount == (kG2PatchDegree + 1) + 2 * (kG2PatchDegree - 2),
              "degree 11 with two interior knots of multiplicity 9 (C2) has 12 + 9 + 9 functions");

// Its knots (the interior knot 1 - 2/3 rather than 1/3, as in hermite_spline_knots).
const std::vector<double>& g2_patch_knots();

// A curve of that space: row i is the coefficient of N_i.
using G2Curve = Eigen::Matrix<double, kG2PatchCount, 3>;

// One side of the face on the left of an edge (as spline::CoonsCcwSide): I, Z = rho I' +
// sigma T and W = rho^2 I'' + 2 rho sigma T' + sigma^2 E + gamma I' + delta T (see
// edge_curves.hpp for rho..delta), counter-clockwise with inward derivatives.
struct G2Side {
  G2Curve boundary;
  G2Curve inward_derivative;
  G2Curve second_inward_derivative;
};

// From the end conditions at the tail and the head of the halfedge (the face on its left).
G2Side g2_left_side(const EdgeEnd& tail, const EdgeEnd& head);

// The curve as a BSplineCurve on g2_patch_knots().
Curve3 to_curve(const G2Curve& curve);

struct G2Patch {
  BSplineSurface surface;
  // Per corner (u, v) = (i, j), index i + 2 j: the largest distance between a corner partial
  // (orders up to 2 in u and in v) as the side v = j and as the side u = i define it
  // (spline::coons_corner_mismatches).
  std::array<double, 4> corner_mismatch{};
};

// sides[k] is PatchSide k (south, east, north, west), as spline::coons_data_from_ccw_sides
// takes them; the patch is spline::coons_patch of those data.
G2Patch g2_coons_patch(const std::array<G2Side, 4>& sides);

}  // namespace meshspline::coons
