#pragma once
// Exact product of B-spline functions: f (scalar, degree p) times g (degree q) is a B-spline
// of degree p + q. At a knot where f is C^a and g is C^b the product is C^min(a, b), so that
// knot gets multiplicity p + q - min(a, b) (a knot absent from a factor does not limit it);
// the domain ends are clamped (multiplicity p + q + 1). The coefficients are the blossoms of the
// products of the Bezier pieces (spline/piecewise_bezier.hpp), exact up to rounding. Seed 000
// builds R = r I' + s T and G = r^2 I'' + ... this way.
#include "meshspline/bspline_curve.hpp"

namespace meshspline::spline {

// Throws InputError if the domains differ or p + q exceeds kMaxDegree.
// With Dim = 1 this is the product of two scalar functions.
template <int Dim>
BSplineCurve<Dim> multiply(const ScalarCurve& f, const BSplineCurve<Dim>& g);

}  // namespace meshspline::spline
