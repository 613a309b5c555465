#pragma once
// Tensor-product Gauss-Legendre nodes on every knot span of a surface, where the surface is
// one polynomial and the rule's exactness holds.
#include <vector>

#include "meshspline/bspline_surface.hpp"
#include "spline/gauss_legendre.hpp"

namespace meshspline::spline {

// The distinct knots in [start, end], ascending: the ends of the non-empty spans.
std::vector<double> breakpoints(const std::vector<double>& knots, double start, double end);

// The rule's nodes on every span of [start, end] in turn, with weights times the half span.
struct LineQuadrature {
  std::vector<double> nodes;
  std::vector<double> weights;
};
LineQuadrature span_nodes(const std::vector<double>& knots, double start, double end,
                          const QuadratureRule& rule);

struct QuadratureNode {
  double u = 0;
  double v = 0;
  double weight = 0;  // du dv weight (times the span sizes)
};

// The tensor product of span_nodes in u and v: u spans outermost, then v spans, then the u
// node within its span, then the v node.
std::vector<QuadratureNode> span_quadrature(const BSplineSurface& surface,
                                            const QuadratureRule& rule);

}  // namespace meshspline::spline
