#pragma once
// Linear combinations of tensor-product surfaces on one domain: both brought to common
// degrees and knot vectors per direction (compatible_curves.hpp, applied to the rows and then
// the columns), after which control points add.
#include <utility>

#include "meshspline/bspline_surface.hpp"

namespace meshspline::spline {

// Throws InputError if the domains differ.
std::pair<BSplineSurface, BSplineSurface> make_compatible(const BSplineSurface& a,
                                                          const BSplineSurface& b);
BSplineSurface add(const BSplineSurface& a, const BSplineSurface& b);
BSplineSurface scaled(const BSplineSurface& surface, double factor);
// Every control point moved by offset.
BSplineSurface moved(const BSplineSurface& surface, const Eigen::Vector3d& offset);

}  // namespace meshspline::spline
