#include "spline/derivative_curve.hpp"

#include <gtest/gtest.h>

#include <iostream>
#include <random>
#include <vector>

#include "meshspline/error.hpp"
#include "spline/curve_comparison.hpp"

namespace meshspline::spline {
namespace {

using testing::derivative_rounding_scale;
using testing::random_curve;
using testing::random_knot_vector;

// The derivative curve's k-th derivative must equal the curve's (k+1)-th, on both sides of
// every knot.
TEST(DerivativeCurve, EqualsTheCurvesDerivative) {
  std::mt19937 rng(81);
  double max_error = 0.0;
  for (int degree : {1, 2, 3, 5, 9, 11}) {
    for (bool clamped_ends : {true, false}) {
      const Curve3 curve = random_curve<3>(
          degree, random_knot_vector(degree, 0.0, 2.0, 4, degree, clamped_ends, rng), rng);
      const Curve3 derivative = derivative_curve(curve);
      EXPECT_EQ(derivative.degree(), degree - 1);
      std::vector<double> parameters = {0.0, 2.0};
      std::uniform_real_distribution<double> inside(0.0, 2.0);
      for (int s = 0; s < 40; ++s) parameters.push_back(inside(rng));
      for (double knot : curve.knots()) parameters.push_back(std::clamp(knot, 0.0, 2.0));
      for (double t : parameters) {
        for (KnotSide side : {KnotSide::kRight, KnotSide::kLeft}) {
          const auto dc = curve.derivatives(t, 4, side);
          const auto dd = derivative.derivatives(t, 3, side);
          for (int k = 0; k <= 3; ++k) {
            const double error = (dd[k] - dc[k + 1]).norm() /
                                 (1.0 + dc[k + 1].norm() + derivative_rounding_scale(curve, k + 1));
            max_error = std::max(max_error, error);
            EXPECT_LT(error, 1e-13) << "degree " << degree << " order " << k + 1 << " t " << t;
          }
        }
      }
    }
  }
  std::cout << "derivative curve: max relative error " << max_error << "\n";
}

TEST(DerivativeCurve, DegreeZeroAndDiscontinuousCurves) {
  const ScalarCurve constant(0, {0, 1}, {ScalarCurve::Point(4.0)});
  const ScalarCurve zero = derivative_curve(constant);
  EXPECT_EQ(zero.evaluate(0.5)[0], 0.0);
  const ScalarCurve jump(1, {0, 0, 0.5, 0.5, 1, 1},
                         std::vector<ScalarCurve::Point>(4, ScalarCurve::Point(1.0)));
  EXPECT_THROW(derivative_curve(jump), InputError);
}

}  // namespace
}  // namespace meshspline::spline
