#include "spline/bezier_surface.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <random>
#include <vector>

#include "meshspline/error.hpp"
#include "spline/polynomial_blossom.hpp"

namespace meshspline::spline {
namespace {

using testing::blossom_matrix;
using testing::polynomial_derivative;

std::vector<double> bezier_knots(int degree, double a, double b) {
  std::vector<double> knots(static_cast<std::size_t>(degree) + 1, a);
  knots.insert(knots.end(), static_cast<std::size_t>(degree) + 1, b);
  return knots;
}

double monomial_derivative(int power, double t, int order) {
  std::vector<double> a(static_cast<std::size_t>(power) + 1, 0.0);
  a.back() = 1.0;
  return polynomial_derivative(a, t, order);
}

// Bernstein coefficients from the blossom in each direction; all partials up to (4, 4) must
// equal the tensor polynomial's.
TEST(BezierSurface, ReproducesTensorPolynomials) {
  std::mt19937 rng(71);
  std::uniform_real_distribution<double> coefficient(-1.0, 1.0);
  double max_error = 0.0;
  for (const auto& [p, q] :
       std::vector<std::pair<int, int>>{{0, 3}, {3, 3}, {5, 2}, {6, 6}, {9, 9}}) {
    const double u0 = -0.5, u1 = 1.0, v0 = 0.25, v1 = 2.0;
    const auto bu = blossom_matrix(bezier_knots(p, u0, u1), p);
    const auto bv = blossom_matrix(bezier_knots(q, v0, v1), q);
    std::vector<Eigen::Vector3d> monomial((p + 1) * (q + 1));  // coefficient of u^a v^b
    for (auto& c : monomial)
      c = Eigen::Vector3d(coefficient(rng), coefficient(rng), coefficient(rng));
    std::vector<Eigen::Vector3d> points;
    for (int i = 0; i <= p; ++i) {
      for (int j = 0; j <= q; ++j) {
        Eigen::Vector3d point = Eigen::Vector3d::Zero();
        for (int a = 0; a <= p; ++a) {
          for (int b = 0; b <= q; ++b) point += monomial[a * (q + 1) + b] * bu[i][a] * bv[j][b];
        }
        points.push_back(point);
      }
    }
    const BezierSurface surface(p, q, points, u0, u1, v0, v1);
    const BSplineSurface bspline = to_bspline(surface);
    std::uniform_real_distribution<double> in_u(u0, u1), in_v(v0, v1);
    for (int s = 0; s < 10; ++s) {
      const double u = s == 0 ? u0 : in_u(rng);
      const double v = s == 0 ? v1 : in_v(rng);
      const SurfacePartials partials = surface.derivatives(u, v, 4, 4);
      const SurfacePartials from_bspline = bspline.derivatives(u, v, 4, 4);
      for (int k = 0; k <= 4; ++k) {
        for (int l = 0; l <= 4; ++l) {
          Eigen::Vector3d expected = Eigen::Vector3d::Zero();
          double scale = 1.0;
          for (int a = 0; a <= p; ++a) {
            for (int b = 0; b <= q; ++b) {
              const double basis = monomial_derivative(a, u, k) * monomial_derivative(b, v, l);
              expected += monomial[a * (q + 1) + b] * basis;
              scale += monomial[a * (q + 1) + b].norm() *
                       std::abs(monomial_derivative(a, std::abs(u), k) *
                                monomial_derivative(b, std::abs(v), l));
            }
          }
          const double error = (partials(k, l) - expected).norm() / scale;
          max_error = std::max(max_error, error);
          EXPECT_LT(error, 1e-12) << p << "," << q << " partial " << k << "," << l;
          EXPECT_LT((from_bspline(k, l) - partials(k, l)).norm() / scale, 1e-12);
        }
      }
      EXPECT_EQ(surface.evaluate(u, v), partials(0, 0));
    }
  }
  std::cout << "Bezier surface polynomial reproduction: max relative error " << max_error << "\n";
}

TEST(BezierSurface, RejectsInvalidInput) {
  const std::vector<Eigen::Vector3d> four(4, Eigen::Vector3d::Zero());
  EXPECT_THROW(BezierSurface(1, 2, four), InputError);
  EXPECT_THROW(BezierSurface(1, 1, four, 0.0, 0.0), InputError);
  EXPECT_THROW(BezierSurface(-1, 1, four), InputError);
  EXPECT_THROW(BezierSurface(1, 1, four).derivatives(0.5, 0.5, 5, 0), InputError);
}

}  // namespace
}  // namespace meshspline::spline
