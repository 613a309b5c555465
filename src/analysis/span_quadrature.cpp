#include "analysis/span_quadrature.hpp"

namespace meshspline::analysis {

std::vector<double> breakpoints(const std::vector<double>& knots, double start, double end) {
  std::vector<double> points;
  for (double k : knots) {
    if (k >= start && k <= end && (points.empty() || k > points.back())) points.push_back(k);
  }
  return points;
}

std::vector<QuadratureNode> span_quadrature(const BSplineSurface& surface,
                                            const QuadratureRule& rule) {
  const std::vector<double> us = breakpoints(surface.knots_u(), surface.u_start(), surface.u_end());
  const std::vector<double> vs = breakpoints(surface.knots_v(), surface.v_start(), surface.v_end());
  std::vector<QuadratureNode> nodes;
  for (std::size_t i = 0; i + 1 < us.size(); ++i) {
    const double u_mid = 0.5 * (us[i] + us[i + 1]);
    const double u_half = 0.5 * (us[i + 1] - us[i]);
    for (std::size_t j = 0; j + 1 < vs.size(); ++j) {
      const double v_mid = 0.5 * (vs[j] + vs[j + 1]);
      const double v_half = 0.5 * (vs[j + 1] - vs[j]);
      for (std::size_t a = 0; a < rule.nodes.size(); ++a) {
        for (std::size_t b = 0; b < rule.nodes.size(); ++b) {
          nodes.push_back({u_mid + u_half * rule.nodes[a], v_mid + v_half * rule.nodes[b],
                           u_half * v_half * rule.weights[a] * rule.weights[b]});
        }
      }
    }
  }
  return nodes;
}

}  // namespace meshspline::analysis
