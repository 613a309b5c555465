#include "spline/degree_elevation.hpp"

#include <gtest/gtest.h>

#include <iostream>
#include <random>
#include <vector>

#include "meshspline/error.hpp"
#include "spline/curve_comparison.hpp"
#include "spline/knot_insertion.hpp"

namespace meshspline::spline {
namespace {

using testing::comparison_parameters;
using testing::max_relative_difference;
using testing::random_curve;
using testing::random_knot_vector;

TEST(DegreeElevation, KeepsTheCurveAndRaisesEveryMultiplicity) {
  std::mt19937 rng(41);
  double max_error = 0.0;
  double max_value_error = 0.0;
  for (int degree : {0, 1, 2, 3, 5, 6, 9}) {
    for (int times : {1, 2, 3}) {
      for (bool clamped_ends : {true, false}) {
        const Curve3 curve = random_curve<3>(
            degree, random_knot_vector(degree, 0.0, 1.0, 3, degree + 1, clamped_ends, rng), rng);
        const Curve3 elevated = elevate_degree(curve, times);
        EXPECT_EQ(elevated.degree(), degree + times);
        const Curve3 reference = clamped(curve);
        for (double knot : reference.knots()) {
          EXPECT_EQ(multiplicity(elevated.knots(), knot),
                    multiplicity(reference.knots(), knot) + times);
        }
        EXPECT_EQ(elevated.knots().size(),
                  reference.knots().size() + static_cast<std::size_t>(times) * (3 + 2));
        const auto parameters = comparison_parameters(curve, elevated, 50, rng);
        const double error = max_relative_difference(curve, elevated, parameters, 4);
        const double value_error = max_relative_difference(curve, elevated, parameters, 0);
        max_error = std::max(max_error, error);
        max_value_error = std::max(max_value_error, value_error);
        EXPECT_LT(error, 1e-12) << "degree " << degree << " + " << times;
        EXPECT_LT(value_error, 1e-14) << "degree " << degree << " + " << times;
      }
    }
  }
  std::cout << "degree elevation: max relative difference " << max_error << " (orders 0..4), "
            << max_value_error << " (points)\n";
}

// Bezier degree elevation in closed form: Q_i = i/(p+1) P_{i-1} + (1 - i/(p+1)) P_i.
TEST(DegreeElevation, BezierMatchesClosedForm) {
  const std::vector<Eigen::Vector2d> points = {{0, 0}, {1, 3}, {3, -1}};
  const Curve2 quadratic(2, {0, 0, 0, 1, 1, 1}, points);
  const Curve2 cubic = elevate_degree(quadratic, 1);
  ASSERT_EQ(cubic.control_points().size(), 4u);
  for (int i = 0; i <= 3; ++i) {
    Eigen::Vector2d expected = Eigen::Vector2d::Zero();
    if (i > 0) expected += i / 3.0 * points[i - 1];
    if (i < 3) expected += (1 - i / 3.0) * points[i];
    EXPECT_LT((cubic.control_points()[i] - expected).norm(), 1e-14) << i;
  }
}

// Elevation reuses one matrix per spline space: many curves over more spaces than are kept,
// visited in an order that makes each space be dropped and rebuilt, stay exact.
TEST(DegreeElevation, CurvesSharingSpacesStayExact) {
  std::mt19937 rng(43);
  std::vector<std::vector<double>> spaces;
  for (int s = 0; s < 12; ++s) {
    spaces.push_back(random_knot_vector(4, 0.0, 1.0, 2 + s % 3, 3, s % 2 == 0, rng));
  }
  double max_error = 0.0;
  for (int pass = 0; pass < 3; ++pass) {
    for (const std::vector<double>& knots : spaces) {
      const Curve3 curve = random_curve<3>(4, knots, rng);
      const Curve3 elevated = elevate_degree(curve, 2);
      const auto parameters = comparison_parameters(curve, elevated, 20, rng);
      const double error = max_relative_difference(curve, elevated, parameters, 2);
      max_error = std::max(max_error, error);
      EXPECT_LT(error, 1e-12) << "pass " << pass;
    }
  }
  std::cout << "degree elevation over shared spaces: max relative difference " << max_error
            << " (orders 0..2)\n";
}

TEST(DegreeElevation, RejectsBadCounts) {
  const ScalarCurve curve(2, {0, 0, 0, 1, 1, 1},
                          std::vector<ScalarCurve::Point>(3, ScalarCurve::Point(1.0)));
  EXPECT_THROW(elevate_degree(curve, -1), InputError);
  EXPECT_THROW(elevate_degree(curve, 14), InputError);
  EXPECT_EQ(elevate_degree(curve, 13).degree(), 15);
}

}  // namespace
}  // namespace meshspline::spline
