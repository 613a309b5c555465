#pragma once
// Tensor-product Gauss-Legendre nodes on every knot span of a surface, where the surface is
// one polynomial and the rule's exactness holds.
#include <vector>

#include "analysis/gauss_legendre.hpp"
#include "meshspline/bspline_surface.hpp"

namespace meshspline::analysis {

// The distinct knots in [start, end], ascending: the ends of the non-empty spans.
std::vector<double> breakpoints(const std::vector<double>& knots, double start, double end);

struct QuadratureNode {
  double u = 0;
  double v = 0;
  double weight = 0;  // du dv weight (times the span sizes)
};

std::vector<QuadratureNode> span_quadrature(const BSplineSurface& surface,
                                            const QuadratureRule& rule);

}  // namespace meshspline::analysis
