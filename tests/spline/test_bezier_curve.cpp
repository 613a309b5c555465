#include "spline/bezier_curve.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <random>
#include <vector>

#include "meshspline/error.hpp"
#include "spline/polynomial_blossom.hpp"

namespace meshspline::spline {
namespace {

using testing::bspline_coefficients;
using testing::Polynomial;
using testing::polynomial_derivative;
using testing::polynomial_derivative_scale;
using testing::random_polynomial;

// The Bernstein coefficients on [a, b] of the plane polynomial curve xy: its blossom at
// (a, ..., a, b, ..., b), i.e. Marsden's coefficients on the Bezier knot vector.
std::vector<Eigen::Vector2d> bernstein_points(const std::array<Polynomial, 2>& xy, int degree,
                                              double a, double b) {
  std::vector<double> knots(static_cast<std::size_t>(degree) + 1, a);
  knots.insert(knots.end(), static_cast<std::size_t>(degree) + 1, b);
  const auto cx = bspline_coefficients(xy[0], knots, degree);
  const auto cy = bspline_coefficients(xy[1], knots, degree);
  std::vector<Eigen::Vector2d> points;
  for (std::size_t i = 0; i < cx.size(); ++i) points.emplace_back(cx[i], cy[i]);
  return points;
}

// de Casteljau must give the polynomial and its derivatives back.
TEST(BezierCurve, ReproducesPolynomialsWithDerivatives) {
  std::mt19937 rng(61);
  double max_error = 0.0;
  for (int degree = 0; degree <= 12; ++degree) {
    const double a = -0.7;
    const double b = 1.3;
    const std::array<Polynomial, 2> xy = {random_polynomial(degree, rng),
                                          random_polynomial(degree, rng)};
    const BezierCurve<2> curve(bernstein_points(xy, degree, a, b), a, b);
    EXPECT_EQ(curve.degree(), degree);
    std::uniform_real_distribution<double> inside(a, b);
    for (int s = 0; s < 30; ++s) {
      const double t = s == 0 ? a : s == 1 ? b : inside(rng);
      const auto ders = curve.derivatives(t, 5);
      for (int k = 0; k <= 5; ++k) {
        for (int c = 0; c < 2; ++c) {
          const double expected = polynomial_derivative(xy[c], t, k);
          const double error =
              std::abs(ders[k][c] - expected) / (1.0 + polynomial_derivative_scale(xy[c], t, k));
          max_error = std::max(max_error, error);
          EXPECT_LT(error, 1e-12) << "degree " << degree << " order " << k;
        }
      }
      EXPECT_EQ(curve.evaluate(t), ders[0]);
    }
  }
  std::cout << "Bezier curve polynomial reproduction: max relative error " << max_error << "\n";
}

// The buffered first derivative (used by the biquartic fold check) against the polynomial's
// derivative, and bit for bit against bernstein_derivatives; the buffers are reused from one
// degree to the next, larger and smaller.
TEST(BezierCurve, BufferedFirstDerivativeHasTheBitsOfBernsteinDerivatives) {
  std::mt19937 rng(62);
  std::vector<Eigen::Vector2d> differences, work;
  for (const int degree : {6, 0, 12, 1, 4, 3}) {
    const std::array<Polynomial, 2> xy = {random_polynomial(degree, rng),
                                          random_polynomial(degree, rng)};
    const std::vector<Eigen::Vector2d> points = bernstein_points(xy, degree, 0.0, 1.0);
    std::uniform_real_distribution<double> inside(0.0, 1.0);
    for (int k = 0; k < 20; ++k) {
      const double s = k == 0 ? 0.0 : k == 1 ? 1.0 : inside(rng);
      const Eigen::Vector2d d =
          bernstein_first_derivative<Eigen::Vector2d>(points, s, differences, work);
      EXPECT_EQ(d, bernstein_derivatives<Eigen::Vector2d>(points, s, 1)[1]) << "degree " << degree;
      for (int c = 0; c < 2; ++c) {
        EXPECT_LT(std::abs(d[c] - polynomial_derivative(xy[c], s, 1)) /
                      (1.0 + polynomial_derivative_scale(xy[c], s, 1)),
                  1e-12)
            << "degree " << degree;
      }
    }
  }
}

TEST(BezierCurve, ConvertsToOneSpanBSpline) {
  const std::vector<Eigen::Vector3d> points = {{0, 0, 0}, {1, 2, 0}, {2, -1, 1}, {4, 0, 3}};
  const BezierCurve<3> bezier(points, 2.0, 5.0);
  const Curve3 bspline = to_bspline(bezier);
  EXPECT_EQ(bspline.knots(), (std::vector<double>{2, 2, 2, 2, 5, 5, 5, 5}));
  for (double t : {2.0, 2.7, 3.9, 5.0}) {
    const auto db = bspline.derivatives(t, 4);
    const auto dz = bezier.derivatives(t, 4);
    for (int k = 0; k <= 4; ++k) EXPECT_LT((db[k] - dz[k]).norm(), 1e-13 * (1 + dz[k].norm()));
  }
  // End tangent p (P1 - P0) / (b - a).
  EXPECT_LT((bezier.derivatives(2.0, 1)[1] - 3.0 * (points[1] - points[0]) / 3.0).norm(), 1e-15);
}

TEST(BezierCurve, RejectsInvalidInput) {
  EXPECT_THROW(BezierCurve<1>(std::vector<BezierCurve<1>::Point>{}), InputError);
  EXPECT_THROW(BezierCurve<1>({BezierCurve<1>::Point(1.0)}, 1.0, 1.0), InputError);
  EXPECT_THROW(BezierCurve<1>({BezierCurve<1>::Point(NAN)}), InputError);
  EXPECT_THROW(BezierCurve<1>({BezierCurve<1>::Point(1.0)}).derivatives(0.5, -2), InputError);
}

}  // namespace
}  // namespace meshspline::spline
