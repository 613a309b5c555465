#include "spline/gauss_legendre.hpp"

#include <cmath>
#include <numbers>
#include <string>
#include <utility>

#include "meshspline/error.hpp"

namespace meshspline::spline {
namespace {

// (P_n(x), P'_n(x)) by the three-term recurrence (k+1) P_{k+1} = (2k+1) x P_k - k P_{k-1}.
std::pair<double, double> legendre(int n, double x) {
  double previous = 1.0;
  double current = x;
  for (int k = 1; k < n; ++k) {
    const double next = ((2 * k + 1) * x * current - k * previous) / (k + 1);
    previous = current;
    current = next;
  }
  return {current, n * (x * current - previous) / (x * x - 1.0)};
}

}  // namespace

QuadratureRule gauss_legendre(int order) {
  if (order < 1 || order > 64) {
    throw InputError("Gauss-Legendre order " + std::to_string(order) + " is outside 1..64");
  }
  QuadratureRule rule;
  rule.nodes.resize(static_cast<std::size_t>(order));
  rule.weights.resize(static_cast<std::size_t>(order));
  if (order == 1) {
    rule.nodes[0] = 0.0;
    rule.weights[0] = 2.0;
    return rule;
  }
  for (int i = 0; i < order; ++i) {
    double x = std::cos(std::numbers::pi * (i + 0.75) / (order + 0.5));
    for (int iteration = 0; iteration < 100; ++iteration) {
      const auto [p, dp] = legendre(order, x);
      const double step = p / dp;
      x -= step;
      if (std::abs(step) < 1e-16) break;
    }
    const double dp = legendre(order, x).second;
    // Roots come out descending; store ascending.
    const auto slot = static_cast<std::size_t>(order - 1 - i);
    rule.nodes[slot] = x;
    rule.weights[slot] = 2.0 / ((1.0 - x * x) * dp * dp);
  }
  return rule;
}

}  // namespace meshspline::spline
