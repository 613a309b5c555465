#pragma once
// Degree elevation: the same curve as a B-spline of degree p + times. The knot vector keeps
// every distinct knot with its multiplicity raised by `times` (so continuity is unchanged);
// the control points come from interpolation at the Greville sites of the elevated space,
// which contains the curve, so the result is exact up to rounding.
#include "meshspline/bspline_curve.hpp"
#include "spline/coefficient_spline.hpp"

namespace meshspline::spline {

// Throws InputError if times < 0 or p + times exceeds kMaxDegree. times = 0 returns the input;
// otherwise the result is clamped to the domain.
CoefficientSpline elevate_degree(const CoefficientSpline& spline, int times);

template <int Dim>
BSplineCurve<Dim> elevate_degree(const BSplineCurve<Dim>& curve, int times);

}  // namespace meshspline::spline
