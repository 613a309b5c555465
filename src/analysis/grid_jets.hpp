#pragma once
// The jets of a surface on a tensor grid of parameters (spline::grid_partials): the same values
// as surface_jet at every point, at a fraction of the cost.
#include <span>
#include <vector>

#include "meshspline/bspline_surface.hpp"
#include "meshspline/differential_geometry.hpp"

namespace meshspline::analysis {

// The jet at (us[b], vs[a]) at index a us.size() + b, each on the knot span to the right of its
// parameter (the last span at the domain's end), as surface_jet.
std::vector<SurfaceJet> grid_jets(const BSplineSurface& surface, std::span<const double> us,
                                  std::span<const double> vs);

}  // namespace meshspline::analysis
