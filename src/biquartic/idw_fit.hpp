#pragma once
// A cubic B-spline fit of an exact IDW patch (seed 001 Sec. 4.1) for CAD export. The IDW
// surface is not polynomial; its boundary curves are the cubic edge curves, so the fit keeps
// them exactly (its boundary control rows are the curves, refined to the fit's knots): patches
// sharing an edge share its cubic, so the fitted surfaces meet with G0 up to rounding whatever
// their knots. The second control rows next to each side come from the exact cross-boundary
// derivative of that side (4.61-4.62), fitted as a cubic B-spline curve by least squares with
// its end values kept; patches sharing an edge fit the same derivative data, so their normals
// along it agree to the accuracy of that curve fit (G1 at fit-tolerance level, not rounding:
// a cubic cannot follow the non-polynomial derivative exactly). The four corner twist points,
// asked for by both sides at the corner, take the mean of the two. The remaining interior
// control points are fitted by least squares to the exact surface at a tensor grid of four
// Chebyshev points per knot span. The exact surface is only C0 in its parametrization at the
// corners, so the knots are graded towards them (span ends (2i / n)^3 / 2 and mirrored, the
// same in u and v); the span count n doubles from 1 until the largest distance between fit and
// exact surface on a check grid (8 equal intervals per span, at least 64 in all) is within the
// tolerance.
#include "biquartic/idw_patch.hpp"
#include "meshspline/bspline_surface.hpp"

namespace meshspline::biquartic {

struct IdwFitOptions {
  double tolerance = 0;  // largest allowed |fit - exact|, model units
  int max_spans = 64;    // per direction; the fit stops there even if the tolerance is not met
};

struct IdwFit {
  BSplineSurface surface;  // degree (3, 3) on [0, 1]^2
  int spans = 0;           // per direction
  double error = 0;        // largest |fit - exact| on the check grid
};

IdwFit fit_idw_patch(const IdwPatch& patch, const IdwFitOptions& options);

// |fit - exact| at the check grid's points for the given spans.
double idw_fit_error(const IdwPatch& patch, const BSplineSurface& fit, int spans);

}  // namespace meshspline::biquartic
