#pragma once
// The bending (thin-plate) energy of a patch, integral of k1^2 + k2^2 dA, by Gauss-Legendre
// quadrature on every knot span: the fairness measure of docs/measuring-smoothness.md, for the
// construction steps that compare candidate patches.
#include "meshspline/bspline_surface.hpp"

namespace meshspline::spline {

// With `nodes_per_span` nodes per span in each direction; nodes where S_u x S_v vanishes are
// left out.
double bending_energy(const BSplineSurface& patch, int nodes_per_span);

}  // namespace meshspline::spline
