#pragma once
// The fairness of one patch (fairness.hpp), for the measures that read patches one at a time.
#include "meshspline/differential_geometry.hpp"
#include "meshspline/fairness.hpp"
#include "spline/gauss_legendre.hpp"

namespace meshspline::analysis {

// max(|k1|, |k2|) = |H| + sqrt(H^2 - K).
double max_abs_curvature(const FundamentalForms& forms);

// Gauss-Legendre quadrature with the rule on every knot span of the surface.
PatchFairness patch_fairness(const BSplineSurface& surface, const spline::QuadratureRule& rule);

}  // namespace meshspline::analysis
