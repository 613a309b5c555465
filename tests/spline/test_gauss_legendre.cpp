#include <gtest/gtest.h>

#include <cmath>

#include "meshspline/error.hpp"
#include "spline/gauss_legendre.hpp"

namespace meshspline::spline {
namespace {

TEST(GaussLegendre, TwoAndThreePointRulesAreTheClassicalOnes) {
  const QuadratureRule two = gauss_legendre(2);
  EXPECT_NEAR(two.nodes[0], -1 / std::sqrt(3.0), 3e-16);
  EXPECT_NEAR(two.nodes[1], 1 / std::sqrt(3.0), 3e-16);
  EXPECT_NEAR(two.weights[0], 1, 1e-15);
  const QuadratureRule three = gauss_legendre(3);
  EXPECT_NEAR(three.nodes[0], -std::sqrt(0.6), 1e-15);
  EXPECT_NEAR(three.nodes[1], 0, 1e-16);
  EXPECT_NEAR(three.weights[0], 5.0 / 9, 1e-15);
  EXPECT_NEAR(three.weights[1], 8.0 / 9, 1e-15);
}

TEST(GaussLegendre, IntegratesPolynomialsUpToDegreeTwiceOrderMinusOne) {
  for (int order = 1; order <= 20; ++order) {
    const QuadratureRule rule = gauss_legendre(order);
    for (int degree = 0; degree <= 2 * order - 1; ++degree) {
      double sum = 0;
      for (std::size_t k = 0; k < rule.nodes.size(); ++k) {
        sum += rule.weights[k] * std::pow(rule.nodes[k], degree);
      }
      const double exact = degree % 2 == 1 ? 0.0 : 2.0 / (degree + 1);
      EXPECT_NEAR(sum, exact, 1e-14) << "order " << order << " degree " << degree;
    }
    // One degree more is not exact: x^(2 order) integrates to less than 2 / (2 order + 1).
    double sum = 0;
    for (std::size_t k = 0; k < rule.nodes.size(); ++k) {
      sum += rule.weights[k] * std::pow(rule.nodes[k], 2 * order);
    }
    EXPECT_LT(sum, 2.0 / (2 * order + 1) - 1e-6 * std::pow(0.25, order));
  }
}

TEST(GaussLegendre, RejectsOrderOutOfRange) {
  EXPECT_THROW(gauss_legendre(0), InputError);
  EXPECT_THROW(gauss_legendre(65), InputError);
}

}  // namespace
}  // namespace meshspline::spline
