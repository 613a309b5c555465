#include "spline/product.hpp"

#include <gtest/gtest.h>

#include <iostream>
#include <random>
#include <vector>

#include "meshspline/error.hpp"
#include "spline/curve_comparison.hpp"
#include "spline/knot_insertion.hpp"

namespace meshspline::spline {
namespace {

using testing::binomial;
using testing::derivative_rounding_scale;
using testing::random_curve;
using testing::random_knot_vector;

// (f g)^(k) = sum_i C(k, i) f^(i) g^(k-i) (Leibniz), at random parameters and on both sides of
// every knot of either factor.
template <int Dim>
double max_leibniz_error(const ScalarCurve& f, const BSplineCurve<Dim>& g,
                         const BSplineCurve<Dim>& product, std::mt19937& rng) {
  std::vector<double> parameters = {f.domain_start(), f.domain_end()};
  std::uniform_real_distribution<double> inside(f.domain_start(), f.domain_end());
  for (int s = 0; s < 200; ++s) parameters.push_back(inside(rng));
  for (double knot : f.knots()) parameters.push_back(knot);
  for (double knot : g.knots()) parameters.push_back(knot);
  double largest = 0.0;
  for (double t : parameters) {
    if (t < f.domain_start() || t > f.domain_end()) continue;
    for (KnotSide side : {KnotSide::kRight, KnotSide::kLeft}) {
      const auto df = f.derivatives(t, 4, side);
      const auto dg = g.derivatives(t, 4, side);
      const auto dp = product.derivatives(t, 4, side);
      for (int k = 0; k <= 4; ++k) {
        typename BSplineCurve<Dim>::Point expected = BSplineCurve<Dim>::Point::Zero();
        double scale = 1.0 + derivative_rounding_scale(product, k);
        for (int i = 0; i <= k; ++i) {
          expected += binomial(k, i) * df[i][0] * dg[k - i];
          scale += binomial(k, i) * std::abs(df[i][0]) * dg[k - i].norm();
        }
        largest = std::max(largest, (dp[k] - expected).norm() / scale);
      }
    }
  }
  return largest;
}

// Tolerances: the blossoms of the Bezier products extrapolate each piece over at most the
// support of a B-spline; measured max relative error 1.2e-15 (orders 0..4).
TEST(Product, ScalarTimesVectorCurveIsExact) {
  std::mt19937 rng(101);
  double max_error = 0.0;
  double max_value_error = 0.0;
  for (const auto& [p, q] :
       std::vector<std::pair<int, int>>{{0, 2}, {1, 1}, {2, 3}, {3, 5}, {4, 6}, {5, 6}, {2, 9}}) {
    for (bool clamped_ends : {true, false}) {
      const ScalarCurve f = random_curve<1>(
          p, random_knot_vector(p, 0.0, 1.0, 3, std::max(1, p), clamped_ends, rng), rng);
      const Curve3 g = random_curve<3>(q, random_knot_vector(q, 0.0, 1.0, 2, q, true, rng), rng);
      const Curve3 product = multiply(f, g);
      EXPECT_EQ(product.degree(), p + q);
      const double error = max_leibniz_error(f, g, product, rng);
      max_error = std::max(max_error, error);
      EXPECT_LT(error, 1e-13) << "degrees " << p << ", " << q;
      std::uniform_real_distribution<double> inside(0.0, 1.0);
      for (int s = 0; s < 200; ++s) {
        const double t = inside(rng);
        const Eigen::Vector3d expected = f.evaluate(t)[0] * g.evaluate(t);
        max_value_error = std::max(max_value_error, (product.evaluate(t) - expected).norm());
      }
    }
  }
  EXPECT_LT(max_value_error, 1e-13);
  std::cout << "product: max relative error (orders 0..4, Leibniz) " << max_error
            << ", max |fg - product| " << max_value_error << "\n";
}

TEST(Product, ScalarTimesScalarAndKnotMultiplicities) {
  std::mt19937 rng(102);
  // f: degree 3, knot 0.5 simple (C^2). g: degree 2, knot 0.5 double (C^0), knot 0.25 simple.
  const ScalarCurve f = random_curve<1>(3, {0, 0, 0, 0, 0.5, 1, 1, 1, 1}, rng);
  const ScalarCurve g = random_curve<1>(2, {0, 0, 0, 0.25, 0.5, 0.5, 1, 1, 1}, rng);
  const ScalarCurve product = multiply(f, g);
  EXPECT_EQ(product.degree(), 5);
  EXPECT_EQ(multiplicity(product.knots(), 0.0), 6);
  EXPECT_EQ(multiplicity(product.knots(), 1.0), 6);
  EXPECT_EQ(multiplicity(product.knots(), 0.5), 5);   // C^min(2, 0) = C^0
  EXPECT_EQ(multiplicity(product.knots(), 0.25), 4);  // C^min(inf, 1) = C^1
  EXPECT_LT(max_leibniz_error(f, g, product, rng), 1e-12);
}

// Discontinuous factor: the product jumps where it does, and both sides stay exact.
TEST(Product, DiscontinuousFactor) {
  std::mt19937 rng(103);
  const ScalarCurve f = random_curve<1>(1, {0, 0, 0.4, 0.4, 1, 1}, rng);
  const Curve2 g = random_curve<2>(3, {0, 0, 0, 0, 0.7, 1, 1, 1, 1}, rng);
  const Curve2 product = multiply(f, g);
  EXPECT_EQ(multiplicity(product.knots(), 0.4), 5);  // degree 4 + 1
  EXPECT_GT(std::abs(product.evaluate(0.4, KnotSide::kLeft)[0] - product.evaluate(0.4)[0]), 1e-6);
  EXPECT_LT(max_leibniz_error(f, g, product, rng), 1e-12);
}

TEST(Product, RejectsMismatchedDomainsAndDegreeOverflow) {
  std::mt19937 rng(104);
  const ScalarCurve f = random_curve<1>(1, {0, 0, 1, 1}, rng);
  const ScalarCurve g = random_curve<1>(1, {0, 0, 2, 2}, rng);
  EXPECT_THROW(multiply(f, g), InputError);
  std::vector<double> bezier_9(10, 0.0);
  bezier_9.insert(bezier_9.end(), 10, 1.0);
  const ScalarCurve high = random_curve<1>(9, bezier_9, rng);
  EXPECT_THROW(multiply(high, high), InputError);
  EXPECT_EQ(
      multiply(high, random_curve<1>(6, {0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 1, 1}, rng)).degree(),
      15);
}

}  // namespace
}  // namespace meshspline::spline
