#include "spline/knot_insertion.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include "meshspline/error.hpp"
#include "spline/curve_comparison.hpp"

namespace meshspline::spline {
namespace {

using testing::comparison_parameters;
using testing::max_relative_difference;
using testing::random_curve;
using testing::random_knot_vector;

// Refinement must leave the curve unchanged (value and derivatives up to 4, both sides of all
// knots) and produce the merged knot vector.
TEST(KnotInsertion, RefinementKeepsTheCurve) {
  std::mt19937 rng(31);
  double max_error = 0.0;
  for (int degree : {0, 1, 2, 3, 5, 9, 11}) {
    for (bool clamped_ends : {true, false}) {
      const Curve3 curve = random_curve<3>(
          degree, random_knot_vector(degree, 0.0, 1.0, 3, std::max(1, degree), clamped_ends, rng),
          rng);
      std::uniform_real_distribution<double> inside(0.0, 1.0);
      std::vector<double> new_knots = {0.0, 1.0, inside(rng), inside(rng), inside(rng)};
      new_knots.push_back(new_knots[2]);
      std::sort(new_knots.begin(), new_knots.end());
      // Keep only what fits under the multiplicity limit degree + 1.
      std::vector<double> accepted;
      for (double x : new_knots) {
        if (multiplicity(curve.knots(), x) + multiplicity(accepted, x) < degree + 1) {
          accepted.push_back(x);
        }
      }
      const Curve3 refined = refine_knots(curve, accepted);
      std::vector<double> expected_knots = curve.knots();
      expected_knots.insert(expected_knots.end(), accepted.begin(), accepted.end());
      std::sort(expected_knots.begin(), expected_knots.end());
      EXPECT_EQ(refined.knots(), expected_knots);
      EXPECT_EQ(refined.degree(), degree);
      const double error = max_relative_difference(
          curve, refined, comparison_parameters(curve, refined, 50, rng), 4);
      max_error = std::max(max_error, error);
      EXPECT_LT(error, 1e-14) << "degree " << degree;
    }
  }
  std::cout << "knot refinement: max relative difference " << max_error << "\n";
}

// Boehm's single insertion in closed form, against refine_knots with one knot.
TEST(KnotInsertion, SingleInsertionMatchesBoehmFormula) {
  const std::vector<double> knots = {0, 0, 0, 0, 0.3, 0.6, 1, 1, 1, 1};
  std::vector<Eigen::Vector2d> points = {{0, 0}, {1, 2}, {2, -1}, {3, 3}, {4, 0}, {5, 1}};
  const Curve2 curve(3, knots, points);
  const double x = 0.45;  // in span [0.3, 0.6), index k = 4
  const int k = 4;
  const int p = 3;
  std::vector<Eigen::Vector2d> expected;
  for (int i = 0; i <= k - p; ++i) expected.push_back(points[i]);
  for (int i = k - p + 1; i <= k; ++i) {
    const double alpha = (x - knots[i]) / (knots[i + p] - knots[i]);
    expected.push_back(alpha * points[i] + (1 - alpha) * points[i - 1]);
  }
  for (std::size_t i = k; i < points.size(); ++i) expected.push_back(points[i]);
  const Curve2 inserted = insert_knot(curve, x);
  ASSERT_EQ(inserted.control_points().size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_LT((inserted.control_points()[i] - expected[i]).norm(), 1e-15) << i;
  }
}

TEST(KnotInsertion, FullMultiplicitySplitsAtThePoint) {
  std::mt19937 rng(2);
  const Curve3 curve = random_curve<3>(4, random_knot_vector(4, 0.0, 1.0, 2, 2, true, rng), rng);
  const Curve3 split = insert_knot(curve, 0.37, 4);
  // With multiplicity p, the curve passes through the control point at the knot.
  const auto& knots = split.knots();
  const auto first = std::lower_bound(knots.begin(), knots.end(), 0.37) - knots.begin();
  const Eigen::Vector3d on_curve = split.control_points()[static_cast<std::size_t>(first - 1)];
  EXPECT_LT((on_curve - curve.evaluate(0.37)).norm(), 1e-14);
}

TEST(KnotInsertion, ClampingKeepsTheCurveOnItsDomain) {
  std::mt19937 rng(8);
  for (int degree : {1, 3, 6}) {
    const Curve3 curve =
        random_curve<3>(degree, random_knot_vector(degree, -1.0, 2.0, 3, 2, false, rng), rng);
    const Curve3 clamped_curve = clamped(curve);
    EXPECT_EQ(multiplicity(clamped_curve.knots(), -1.0), degree + 1);
    EXPECT_EQ(multiplicity(clamped_curve.knots(), 2.0), degree + 1);
    EXPECT_EQ(clamped_curve.knots().front(), -1.0);
    EXPECT_EQ(clamped_curve.knots().back(), 2.0);
    EXPECT_LT(max_relative_difference(curve, clamped_curve,
                                      comparison_parameters(curve, clamped_curve, 40, rng), 4),
              1e-12);
  }
}

TEST(KnotInsertion, RejectsInvalidKnots) {
  const ScalarCurve curve(2, {0, 0, 0, 0.5, 1, 1, 1},
                          std::vector<ScalarCurve::Point>(4, ScalarCurve::Point(1.0)));
  const auto message = [&](const std::vector<double>& knots) {
    try {
      refine_knots(curve, knots);
    } catch (const InputError& error) {
      return std::string(error.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message({0.2, 1.5}).find("new knot 1 (1.5) is outside the domain [0, 1]"),
            std::string::npos);
  EXPECT_NE(message({0.7, 0.2}).find("new knot 1 (0.20000000000000001) is less than new knot 0"),
            std::string::npos);
  EXPECT_NE(message({0.5, 0.5, 0.5}).find("would be repeated 4 times"), std::string::npos);
  EXPECT_THROW(insert_knot(curve, 0.3, -1), InputError);
}

}  // namespace
}  // namespace meshspline::spline
