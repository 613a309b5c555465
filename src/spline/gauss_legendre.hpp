#pragma once
// Gauss-Legendre quadrature on [-1, 1]: exact for polynomials of degree 2 * order - 1.
#include <vector>

namespace meshspline::spline {

struct QuadratureRule {
  std::vector<double> nodes;  // ascending
  std::vector<double> weights;
};

// Nodes are the roots of the Legendre polynomial P_order, found by Newton's method from
// Tricomi's estimate; weights 2 / ((1 - x^2) P'_order(x)^2). Throws InputError unless
// 1 <= order <= 64.
QuadratureRule gauss_legendre(int order);

}  // namespace meshspline::spline
