#pragma once
// The basis functions of one direction of a spline space and their first and second
// derivatives at the Gauss-Legendre nodes of every knot span: the tables that integrals over a
// patch (energies, Gram matrices) are sums over.
#include <Eigen/Core>
#include <array>
#include <vector>

#include "spline/gauss_legendre.hpp"

namespace meshspline::spline {

struct SpanBasis {
  Eigen::VectorXd weights;                // per node, times the half span
  std::array<Eigen::MatrixXd, 3> values;  // values[k](node, i) = d^k N_i / dt^k at the node
};

// The rule's nodes on every span of [knots[degree], knots[count]] (count = knots.size() -
// degree - 1).
SpanBasis span_basis(const std::vector<double>& knots, int degree, const QuadratureRule& rule);

}  // namespace meshspline::spline
