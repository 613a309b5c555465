#pragma once
// Knot refinement and degree elevation of a tensor-product surface along one direction: the
// curve operation applied to every row (u) or column (v) of the control net at once.
#include <span>

#include "meshspline/bspline_surface.hpp"

namespace meshspline::spline {

// Same errors as the curve versions (knot_insertion.hpp, degree_elevation.hpp).
BSplineSurface refine_knots_u(const BSplineSurface& surface, std::span<const double> new_knots);
BSplineSurface refine_knots_v(const BSplineSurface& surface, std::span<const double> new_knots);
BSplineSurface elevate_degree_u(const BSplineSurface& surface, int times);
BSplineSurface elevate_degree_v(const BSplineSurface& surface, int times);
// Both knot vectors clamped to the domain (end multiplicity degree + 1).
BSplineSurface clamped(const BSplineSurface& surface);

}  // namespace meshspline::spline
