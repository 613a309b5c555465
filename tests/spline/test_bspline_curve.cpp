#include "meshspline/bspline_curve.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include "meshspline/error.hpp"
#include "spline/curve_comparison.hpp"
#include "spline/expect_input_error.hpp"
#include "spline/polynomial_blossom.hpp"

namespace meshspline {
namespace {

using spline::testing::derivative_rounding_scale;
using spline::testing::expect_input_error;
using spline::testing::Polynomial;
using spline::testing::polynomial_curve;
using spline::testing::polynomial_derivative;
using spline::testing::polynomial_derivative_scale;
using spline::testing::random_knot_vector;
using spline::testing::random_polynomial;

// B-splines reproduce polynomials: a curve built from blossom coefficients must equal the
// polynomial, with all derivatives, on every span and from both sides of every knot.
TEST(BSplineCurve, ReproducesPolynomialsWithDerivatives) {
  std::mt19937 rng(11);
  double max_error = 0.0;
  for (int degree = 0; degree <= 11; ++degree) {
    for (int trial = 0; trial < 4; ++trial) {
      const auto knots =
          random_knot_vector(degree, -1.0, 1.5, 5, std::max(1, degree), trial % 2 == 0, rng);
      const std::array<Polynomial, 3> xyz = {random_polynomial(degree, rng),
                                             random_polynomial(degree, rng),
                                             random_polynomial(degree, rng)};
      const Curve3 curve = polynomial_curve(xyz, degree, knots);
      std::vector<double> parameters = {curve.domain_start(), curve.domain_end()};
      std::uniform_real_distribution<double> inside(curve.domain_start(), curve.domain_end());
      for (int s = 0; s < 30; ++s) parameters.push_back(inside(rng));
      for (std::size_t i = degree + 1; i + degree + 1 < knots.size(); ++i) {
        parameters.push_back(knots[i]);
      }
      const int order = 6;
      for (double t : parameters) {
        for (KnotSide side : {KnotSide::kRight, KnotSide::kLeft}) {
          const auto ders = curve.derivatives(t, order, side);
          ASSERT_EQ(ders.size(), static_cast<std::size_t>(order + 1));
          for (int k = 0; k <= order; ++k) {
            for (int c = 0; c < 3; ++c) {
              const double expected = polynomial_derivative(xyz[c], t, k);
              const double scale = 1.0 + polynomial_derivative_scale(xyz[c], t, k) +
                                   derivative_rounding_scale(curve, k);
              const double error = std::abs(ders[k][c] - expected) / scale;
              max_error = std::max(max_error, error);
              EXPECT_LT(error, 1e-13) << "degree " << degree << " order " << k << " t " << t;
            }
          }
          EXPECT_LT((curve.evaluate(t, side) - ders[0]).norm(), 1e-13);
        }
      }
    }
  }
  std::cout << "curve polynomial reproduction: max relative error " << max_error << "\n";
}

// Derivative k+1 against a central difference of derivative k, for a random curve with
// multiple interior knots, away from the knots.
TEST(BSplineCurve, DerivativesMatchFiniteDifferences) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> coordinate(-1.0, 1.0);
  double max_error = 0.0;
  for (int degree : {1, 2, 3, 5, 9, 11}) {
    const auto knots = random_knot_vector(degree, 0.0, 1.0, 4, degree, true, rng);
    std::vector<Eigen::Vector2d> points(knots.size() - static_cast<std::size_t>(degree) - 1);
    for (auto& point : points) point = Eigen::Vector2d(coordinate(rng), coordinate(rng));
    const Curve2 curve(degree, knots, points);
    const double h = 1e-5;
    std::uniform_real_distribution<double> inside(0.0, 1.0);
    int checked = 0;
    while (checked < 40) {
      const double t = inside(rng);
      const bool near_knot = std::any_of(knots.begin(), knots.end(),
                                         [&](double knot) { return std::abs(knot - t) < 2 * h; });
      if (near_knot) continue;
      ++checked;
      const auto ders = curve.derivatives(t, 5);
      const auto plus = curve.derivatives(t + h, 4);
      const auto minus = curve.derivatives(t - h, 4);
      for (int k = 0; k < 4; ++k) {
        const Eigen::Vector2d fd = (plus[k] - minus[k]) / (2 * h);
        const double scale = 1.0 + ders[k + 1].norm();
        const double error = (fd - ders[k + 1]).norm() / scale;
        max_error = std::max(max_error, error);
        EXPECT_LT(error, 1e-4) << "degree " << degree << " order " << k + 1 << " t " << t;
      }
    }
  }
  std::cout << "curve finite-difference check: max relative error " << max_error << "\n";
}

// At an interior knot, KnotSide picks the polynomial of the span on that side. Each span's
// polynomial is rebuilt exactly by a Taylor expansion of degree p from a point inside it.
TEST(BSplineCurve, KnotSideSelectsTheSpanPolynomial) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> coordinate(-1.0, 1.0);
  const int degree = 4;
  // Knot 0.4 of multiplicity 3 (C^1) and 0.7 of multiplicity 5 (discontinuous).
  const std::vector<double> knots = {0,   0,   0,   0,   0, 0.4, 0.4, 0.4, 0.7,
                                     0.7, 0.7, 0.7, 0.7, 1, 1,   1,   1,   1};
  std::vector<Eigen::Vector3d> points(knots.size() - degree - 1);
  for (auto& point : points)
    point = Eigen::Vector3d(coordinate(rng), coordinate(rng), coordinate(rng));
  const Curve3 curve(degree, knots, points);
  for (double knot : {0.4, 0.7}) {
    for (KnotSide side : {KnotSide::kLeft, KnotSide::kRight}) {
      const double delta = side == KnotSide::kLeft ? -0.05 : 0.05;
      const auto inner = curve.derivatives(knot + delta, degree);
      const auto at_knot = curve.derivatives(knot, degree, side);
      for (int j = 0; j <= degree; ++j) {
        Eigen::Vector3d taylor = Eigen::Vector3d::Zero();
        double factor = 1.0;
        for (int k = 0; j + k <= degree; ++k) {
          taylor += inner[j + k] * factor;
          factor *= -delta / (k + 1);
        }
        EXPECT_LT((taylor - at_knot[j]).norm(), 1e-11) << "knot " << knot << " order " << j;
      }
    }
  }
  // The curve is discontinuous at 0.7: both sides must differ there.
  EXPECT_GT((curve.evaluate(0.7, KnotSide::kLeft) - curve.evaluate(0.7, KnotSide::kRight)).norm(),
            1e-3);
}

TEST(BSplineCurve, ClampedEndsInterpolateFromInside) {
  const std::vector<Eigen::Vector3d> points = {{0, 0, 0}, {1, 2, 0}, {3, 1, 1}, {4, 0, 2}};
  const Curve3 curve(2, {0, 0, 0, 0.5, 1, 1, 1}, points);
  EXPECT_DOUBLE_EQ(curve.domain_start(), 0.0);
  EXPECT_DOUBLE_EQ(curve.domain_end(), 1.0);
  EXPECT_LT((curve.evaluate(1.0, KnotSide::kRight) - points.back()).norm(), 1e-15);
  EXPECT_LT((curve.evaluate(0.0, KnotSide::kLeft) - points.front()).norm(), 1e-15);
  // End tangent of a clamped curve: p / (t_{n+p} - t_n) (P_n - P_{n-1}).
  const auto ders = curve.derivatives(1.0, 1);
  EXPECT_LT((ders[1] - 2.0 / 0.5 * (points[3] - points[2])).norm(), 1e-13);
}

TEST(BSplineCurve, RejectsInvalidInputWithClearMessages) {
  const std::vector<ScalarCurve::Point> four(4, ScalarCurve::Point(1.0));
  expect_input_error(
      [&] {
        ScalarCurve(2, {0, 0, 0, 0.6, 0.5, 1, 1}, four);
      },
      "knot 4 (0.5) is less than knot 3 (0.59999999999999998)");
  expect_input_error(
      [&] {
        ScalarCurve(2, {0, 0, 0, 1, 1, 1}, four);
      },
      "6 knots given, but 4 control points of degree 2 need 7");
  expect_input_error(
      [&] {
        ScalarCurve(2, {0, 0, 0, NAN, 1, 1, 1}, four);
      },
      "knot 3 is not finite");
  expect_input_error([&] { ScalarCurve(-1, {0, 0, 0}, four); }, "degree -1");
  expect_input_error([&] { ScalarCurve(16, std::vector<double>(21, 0.0), four); }, "degree 16");
  expect_input_error([&] { ScalarCurve(1, {0, 1, 1, 1, 2, 3}, four); }, "repeated 3 times");
  expect_input_error(
      [&] {
        ScalarCurve(4, {0, 0, 0, 0, 0, 1, 1, 1},
                    std::vector<ScalarCurve::Point>(3, ScalarCurve::Point(1.0)));
      },
      "too few for degree 4");
  expect_input_error(
      [&] {
        ScalarCurve(1, {0, 1, 1, 2}, std::vector<ScalarCurve::Point>(2, ScalarCurve::Point(1.0)));
      },
      "empty parameter domain");
  std::vector<ScalarCurve::Point> with_nan = four;
  with_nan[2] = ScalarCurve::Point(NAN);
  expect_input_error(
      [&] {
        ScalarCurve(2, {0, 0, 0, 0.5, 1, 1, 1}, with_nan);
      },
      "control point 2 is not finite");
  const ScalarCurve valid(2, {0, 0, 0, 0.5, 1, 1, 1}, four);
  expect_input_error([&] { valid.derivatives(0.5, -1); }, "negative");
}

}  // namespace
}  // namespace meshspline
