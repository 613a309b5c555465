#pragma once
// A curve traversed backwards on the same domain [a, b]: R(t) = C(a + b - t), with mirrored
// knots and reversed control points; R^(k)(t) = (-1)^k C^(k)(a + b - t), and the knot sides
// swap (R at t from the left is C at a + b - t from the right).
#include "meshspline/bspline_curve.hpp"

namespace meshspline::spline {

// The domain ends map onto each other exactly, so the domain is unchanged bit for bit.
template <int Dim>
BSplineCurve<Dim> reversed(const BSplineCurve<Dim>& curve);

}  // namespace meshspline::spline
