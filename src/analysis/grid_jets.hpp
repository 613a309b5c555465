#pragma once
// The jets of a surface on a tensor grid of parameters, the basis functions computed once per
// grid line and the control points contracted along u once per u (Piegl & Tiller A3.6 split over
// the grid): the same values as surface_jet at every point, at a fraction of the cost.
#include <array>
#include <span>
#include <vector>

#include "meshspline/bspline_surface.hpp"
#include "meshspline/differential_geometry.hpp"

namespace meshspline::analysis {

// Where grid_partials writes S, S_u, S_v, S_uu, S_uv, S_vv, in that order; each an array of
// us.size() * vs.size() points, or null above the order asked for.
using GridPartials = std::array<Eigen::Vector3d*, 6>;

// The partials of order 0 to `order` (at most 2) at (us[i], vs[j]), at index i vs.size() + j
// of each array, each on the knot span to the right of its parameter (the last span at the
// domain's end).
void grid_partials(const BSplineSurface& surface, std::span<const double> us,
                   std::span<const double> vs, int order, const GridPartials& out);

// The jet at (us[b], vs[a]) at index a us.size() + b, each on the knot span to the right of its
// parameter (the last span at the domain's end), as surface_jet.
std::vector<SurfaceJet> grid_jets(const BSplineSurface& surface, std::span<const double> us,
                                  std::span<const double> vs);

}  // namespace meshspline::analysis
