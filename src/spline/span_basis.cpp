#include "spline/span_basis.hpp"

#include <algorithm>

#include "spline/basis.hpp"
#include "spline/span_quadrature.hpp"

namespace meshspline::spline {

SpanBasis span_basis(const std::vector<double>& knots, int degree, const QuadratureRule& rule) {
  const int count = static_cast<int>(knots.size()) - degree - 1;
  const LineQuadrature line = span_nodes(knots, knots[degree], knots[count], rule);
  const int nodes = static_cast<int>(line.nodes.size());
  SpanBasis basis;
  basis.weights = Eigen::Map<const Eigen::VectorXd>(line.weights.data(), nodes);
  for (Eigen::MatrixXd& m : basis.values) m = Eigen::MatrixXd::Zero(nodes, count);
  for (int a = 0; a < nodes; ++a) {
    const int span = find_span(knots, degree, line.nodes[a]);
    const BasisDerivatives d = basis_function_derivatives(knots, degree, span, line.nodes[a], 2);
    for (int k = 0; k <= std::min(2, degree); ++k) {  // higher derivatives stay zero
      for (int j = 0; j <= degree; ++j) basis.values[k](a, span - degree + j) = d[k][j];
    }
  }
  return basis;
}

}  // namespace meshspline::spline
