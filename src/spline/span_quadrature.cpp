#include "spline/span_quadrature.hpp"

namespace meshspline::spline {

std::vector<double> breakpoints(const std::vector<double>& knots, double start, double end) {
  std::vector<double> points;
  for (double k : knots) {
    if (k >= start && k <= end && (points.empty() || k > points.back())) points.push_back(k);
  }
  return points;
}

LineQuadrature span_nodes(const std::vector<double>& knots, double start, double end,
                          const QuadratureRule& rule) {
  const std::vector<double> points = breakpoints(knots, start, end);
  LineQuadrature line;
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const double mid = 0.5 * (points[i] + points[i + 1]);
    const double half = 0.5 * (points[i + 1] - points[i]);
    for (std::size_t a = 0; a < rule.nodes.size(); ++a) {
      line.nodes.push_back(mid + half * rule.nodes[a]);
      line.weights.push_back(half * rule.weights[a]);
    }
  }
  return line;
}

std::vector<QuadratureNode> span_quadrature(const BSplineSurface& surface,
                                            const QuadratureRule& rule) {
  const LineQuadrature u = span_nodes(surface.knots_u(), surface.u_start(), surface.u_end(), rule);
  const LineQuadrature v = span_nodes(surface.knots_v(), surface.v_start(), surface.v_end(), rule);
  const std::size_t n = rule.nodes.size();
  std::vector<QuadratureNode> nodes;
  for (std::size_t i = 0; i < u.nodes.size(); i += n) {
    for (std::size_t j = 0; j < v.nodes.size(); j += n) {
      for (std::size_t a = i; a < i + n; ++a) {
        for (std::size_t b = j; b < j + n; ++b)
          nodes.push_back({u.nodes[a], v.nodes[b], u.weights[a] * v.weights[b]});
      }
    }
  }
  return nodes;
}

}  // namespace meshspline::spline
