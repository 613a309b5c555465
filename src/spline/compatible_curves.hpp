#pragma once
// Compatible curves (Piegl & Tiller Sec. 10.3): curves on one domain brought to a common
// degree and knot vector, so that their control points can be combined linearly.
#include <span>
#include <vector>

#include "meshspline/bspline_curve.hpp"
#include "spline/coefficient_spline.hpp"

namespace meshspline::spline {

// Clamps every spline, elevates it to max(min_degree, highest degree), then inserts knots so
// that each knot value has the largest multiplicity it has in any of them. Throws InputError
// if the domains differ.
std::vector<CoefficientSpline> make_compatible(std::span<const CoefficientSpline> splines,
                                               int min_degree = 0);

template <int Dim>
std::vector<BSplineCurve<Dim>> make_compatible(std::span<const BSplineCurve<Dim>> curves,
                                               int min_degree = 0);

// a + b, and s * curve (exact: a linear combination of compatible control points).
template <int Dim>
BSplineCurve<Dim> add(const BSplineCurve<Dim>& a, const BSplineCurve<Dim>& b);
template <int Dim>
BSplineCurve<Dim> scaled(const BSplineCurve<Dim>& curve, double factor);

}  // namespace meshspline::spline
