#pragma once
// Decomposition of a B-spline curve into its polynomial pieces in Bezier form: every interior
// knot raised to multiplicity p by knot insertion, after which the p + 1 control points of each
// span are that span's Bezier points (The NURBS Book Sec. 5.4).
#include <vector>

#include "meshspline/bspline_curve.hpp"
#include "spline/bezier_curve.hpp"

namespace meshspline::spline {

// One Bezier curve per non-empty span of the domain, in order, each on its span's interval.
template <int Dim>
std::vector<BezierCurve<Dim>> to_bezier_pieces(const BSplineCurve<Dim>& curve);

}  // namespace meshspline::spline
