#pragma once
// Quintic Hermite basis on [0, 1], the blending functions of the second-order Coons patch
// (seed 000 Sec. 6.7, Coons [31]). H0, H1, H2 carry value, first and second derivative at
// t = 0 and H3, H4, H5 the same at t = 1:
//   d^j H_k / dt^j (0) = [k == j],   d^j H_k / dt^j (1) = [k == j + 3],   j = 0, 1, 2.
#include "meshspline/bspline_curve.hpp"

namespace meshspline::spline {

inline constexpr int kQuinticHermiteCount = 6;

// d^order H_index / dt^order at t, for index 0..5 and order >= 0 (zero beyond order 5).
// Throws InputError for an index outside 0..5 or a negative order.
double quintic_hermite(int index, int order, double t);

// H_index as a degree-5 Bezier scalar curve on [0, 1] (knots 0 x6, 1 x6). Its control values
// are H_index's jets at the ends: b0 = f(0), b1 = f(0) + f'(0)/5, b2 = f(0) + 2f'(0)/5 + f''(0)/20,
// and mirrored at t = 1 (b4 = f(1) - f'(1)/5, b3 = f(1) - 2f'(1)/5 + f''(1)/20).
ScalarCurve quintic_hermite_bezier(int index);

}  // namespace meshspline::spline
