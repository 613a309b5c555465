#pragma once
// The derivative of a B-spline curve as a B-spline of degree p - 1 (The NURBS Book eq. 3.8):
// Q_i = p (P_{i+1} - P_i) / (t_{i+p+1} - t_{i+1}) on the knots t_1 .. t_{m-1}.
#include "meshspline/bspline_curve.hpp"

namespace meshspline::spline {

// The curve is clamped first. Degree 0 without interior knots gives the zero constant.
// Throws InputError if the curve is discontinuous (an interior knot of multiplicity p + 1),
// where the derivative is not a B-spline.
template <int Dim>
BSplineCurve<Dim> derivative_curve(const BSplineCurve<Dim>& curve);

}  // namespace meshspline::spline
