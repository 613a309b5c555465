#pragma once
// Knot insertion (Boehm) and knot refinement (Piegl & Tiller A5.4): the same curve on a
// finer knot vector, exact up to rounding.
#include <span>

#include "meshspline/bspline_curve.hpp"
#include "spline/coefficient_spline.hpp"

namespace meshspline::spline {

// Inserts the sorted knots `new_knots` (repeats allowed). Throws InputError unless they are
// finite, non-decreasing, inside the domain, and no knot ends up repeated more than
// degree + 1 times.
CoefficientSpline refine_knots(const CoefficientSpline& spline, std::span<const double> new_knots);

template <int Dim>
BSplineCurve<Dim> refine_knots(const BSplineCurve<Dim>& curve, std::span<const double> new_knots);

// Inserts t `times` times.
template <int Dim>
BSplineCurve<Dim> insert_knot(const BSplineCurve<Dim>& curve, double t, int times = 1);

// The same function on its domain with both end knots of multiplicity degree + 1 (knot
// vector restricted to the domain). Clamped input is returned unchanged.
CoefficientSpline clamped(const CoefficientSpline& spline);

template <int Dim>
BSplineCurve<Dim> clamped(const BSplineCurve<Dim>& curve);

// Number of knots equal to `value`.
int multiplicity(std::span<const double> knots, double value);

}  // namespace meshspline::spline
