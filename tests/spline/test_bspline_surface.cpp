#include "meshspline/bspline_surface.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "meshspline/error.hpp"
#include "spline/expect_input_error.hpp"
#include "spline/polynomial_blossom.hpp"
#include "spline/surface_comparison.hpp"

namespace meshspline {
namespace {

using spline::testing::binomial;
using spline::testing::blossom_matrix;
using spline::testing::expect_input_error;
using spline::testing::partial_rounding_scale;
using spline::testing::polynomial_derivative;
using spline::testing::random_knot_vector;

// sum_{a,b} coefficients[a][b] u^a v^b, one per coordinate.
struct TensorPolynomial {
  std::array<std::vector<std::vector<double>>, 3> coefficients;

  // d^(k+l) / du^k dv^l of coordinate c, and the sum of its terms' magnitudes.
  std::pair<double, double> partial(int c, double u, double v, int k, int l) const {
    double value = 0.0;
    double scale = 0.0;
    const auto& a = coefficients[c];
    for (std::size_t i = 0; i < a.size(); ++i) {
      for (std::size_t j = 0; j < a[i].size(); ++j) {
        std::vector<double> ui(i + 1, 0.0);
        std::vector<double> vj(j + 1, 0.0);
        ui[i] = 1.0;
        vj[j] = 1.0;
        const double term =
            a[i][j] * polynomial_derivative(ui, u, k) * polynomial_derivative(vj, v, l);
        value += term;
        scale += std::abs(a[i][j] * polynomial_derivative(ui, std::abs(u), k) *
                          polynomial_derivative(vj, std::abs(v), l));
      }
    }
    return {value, scale};
  }
};

TensorPolynomial random_tensor_polynomial(int degree_u, int degree_v, std::mt19937& rng) {
  std::uniform_real_distribution<double> coefficient(-1.0, 1.0);
  TensorPolynomial polynomial;
  for (auto& a : polynomial.coefficients) {
    a.assign(static_cast<std::size_t>(degree_u) + 1,
             std::vector<double>(static_cast<std::size_t>(degree_v) + 1));
    for (auto& row : a) {
      for (double& value : row) value = coefficient(rng);
    }
  }
  return polynomial;
}

// Control points c_ij = sum_ab A_ab blossom_u[i][a] blossom_v[j][b] (Marsden in each direction).
BSplineSurface polynomial_surface(const TensorPolynomial& polynomial, int degree_u, int degree_v,
                                  const std::vector<double>& knots_u,
                                  const std::vector<double>& knots_v) {
  const auto bu = blossom_matrix(knots_u, degree_u);
  const auto bv = blossom_matrix(knots_v, degree_v);
  std::vector<Eigen::Vector3d> points;
  for (const auto& row_u : bu) {
    for (const auto& row_v : bv) {
      Eigen::Vector3d point = Eigen::Vector3d::Zero();
      for (int c = 0; c < 3; ++c) {
        for (int a = 0; a <= degree_u; ++a) {
          for (int b = 0; b <= degree_v; ++b) {
            point[c] += polynomial.coefficients[c][a][b] * row_u[a] * row_v[b];
          }
        }
      }
      points.push_back(point);
    }
  }
  return BSplineSurface(degree_u, degree_v, knots_u, knots_v, static_cast<int>(bu.size()),
                        static_cast<int>(bv.size()), points);
}

// Tensor-product B-splines reproduce polynomials of degree (p, q): every mixed partial up to
// (4, 4) must match the polynomial's, on both sides of the knots.
TEST(BSplineSurface, ReproducesTensorPolynomialsWithAllPartials) {
  std::mt19937 rng(17);
  double max_error = 0.0;
  const std::array<std::pair<int, int>, 7> degrees = {
      {{0, 2}, {1, 1}, {3, 3}, {2, 5}, {6, 6}, {9, 9}, {11, 3}}};
  for (const auto& [p, q] : degrees) {
    for (int trial = 0; trial < 2; ++trial) {
      const auto knots_u = random_knot_vector(p, -0.5, 1.0, 3, std::max(1, p), trial == 0, rng);
      const auto knots_v = random_knot_vector(q, 0.0, 2.0, 2, std::max(1, q), trial == 1, rng);
      const TensorPolynomial polynomial = random_tensor_polynomial(p, q, rng);
      const BSplineSurface surface = polynomial_surface(polynomial, p, q, knots_u, knots_v);
      std::uniform_real_distribution<double> in_u(surface.u_start(), surface.u_end());
      std::uniform_real_distribution<double> in_v(surface.v_start(), surface.v_end());
      std::vector<std::pair<double, double>> parameters = {
          {surface.u_start(), surface.v_start()},
          {surface.u_end(), surface.v_end()},
          {knots_u[static_cast<std::size_t>(p) + 1], knots_v[static_cast<std::size_t>(q) + 1]}};
      for (int s = 0; s < 15; ++s) parameters.emplace_back(in_u(rng), in_v(rng));
      for (const auto& [u, v] : parameters) {
        for (KnotSide side : {KnotSide::kRight, KnotSide::kLeft}) {
          const SurfacePartials partials = surface.derivatives(u, v, 4, 4, side, side);
          for (int k = 0; k <= 4; ++k) {
            for (int l = 0; l <= 4; ++l) {
              for (int c = 0; c < 3; ++c) {
                const auto [expected, term_scale] = polynomial.partial(c, u, v, k, l);
                const double scale = 1.0 + term_scale + partial_rounding_scale(surface, k, l);
                const double error = std::abs(partials(k, l)[c] - expected) / scale;
                max_error = std::max(max_error, error);
                EXPECT_LT(error, 1e-13) << "degrees " << p << "," << q << " partial " << k << ","
                                        << l << " at " << u << "," << v;
              }
            }
          }
        }
        const Eigen::Vector3d point = surface.derivatives(u, v, 0, 0)(0, 0);
        EXPECT_LT((surface.evaluate(u, v) - point).norm(),
                  1e-14 * (1.0 + partial_rounding_scale(surface, 0, 0)));
      }
    }
  }
  std::cout << "surface polynomial reproduction: max relative error " << max_error << "\n";
}

// Partial (k+1, l) against a central difference in u of (k, l), and (k, l+1) in v, on a
// random control net.
TEST(BSplineSurface, PartialsMatchFiniteDifferences) {
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> coordinate(-1.0, 1.0);
  double max_error = 0.0;
  for (const auto& [p, q] : std::array<std::pair<int, int>, 3>{{{3, 3}, {6, 6}, {9, 4}}}) {
    const auto knots_u = random_knot_vector(p, 0.0, 1.0, 3, p, true, rng);
    const auto knots_v = random_knot_vector(q, 0.0, 1.0, 2, q, true, rng);
    const int count_u = static_cast<int>(knots_u.size()) - p - 1;
    const int count_v = static_cast<int>(knots_v.size()) - q - 1;
    std::vector<Eigen::Vector3d> points(static_cast<std::size_t>(count_u * count_v));
    for (auto& point : points)
      point = Eigen::Vector3d(coordinate(rng), coordinate(rng), coordinate(rng));
    const BSplineSurface surface(p, q, knots_u, knots_v, count_u, count_v, points);
    const double h = 1e-5;
    const auto far_from_knots = [&](const std::vector<double>& knots, double t) {
      return std::none_of(knots.begin(), knots.end(),
                          [&](double x) { return std::abs(x - t) < 2 * h; });
    };
    std::uniform_real_distribution<double> inside(0.0, 1.0);
    for (int checked = 0; checked < 20;) {
      const double u = inside(rng);
      const double v = inside(rng);
      if (!far_from_knots(knots_u, u) || !far_from_knots(knots_v, v)) continue;
      ++checked;
      const SurfacePartials at = surface.derivatives(u, v, 4, 4);
      const SurfacePartials u_plus = surface.derivatives(u + h, v, 3, 4);
      const SurfacePartials u_minus = surface.derivatives(u - h, v, 3, 4);
      const SurfacePartials v_plus = surface.derivatives(u, v + h, 4, 3);
      const SurfacePartials v_minus = surface.derivatives(u, v - h, 4, 3);
      for (int k = 0; k <= 3; ++k) {
        for (int l = 0; l <= 3; ++l) {
          const Eigen::Vector3d fd_u = (u_plus(k, l) - u_minus(k, l)) / (2 * h);
          const Eigen::Vector3d fd_v = (v_plus(k, l) - v_minus(k, l)) / (2 * h);
          const double error_u = (fd_u - at(k + 1, l)).norm() / (1.0 + at(k + 1, l).norm());
          const double error_v = (fd_v - at(k, l + 1)).norm() / (1.0 + at(k, l + 1).norm());
          max_error = std::max({max_error, error_u, error_v});
          EXPECT_LT(error_u, 1e-4) << "partial " << k + 1 << "," << l;
          EXPECT_LT(error_v, 1e-4) << "partial " << k << "," << l + 1;
        }
      }
    }
  }
  std::cout << "surface finite-difference check: max relative error " << max_error << "\n";
}

TEST(BSplineSurface, PartialsBeyondRequestedOrdersAreZero) {
  const std::vector<double> knots = {0, 0, 0, 0, 1, 1, 1, 1};
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 16; ++i) points.emplace_back(i, i * i, 1.0 / (i + 1));
  const BSplineSurface surface(3, 3, knots, knots, 4, 4, points);
  const SurfacePartials partials = surface.derivatives(0.3, 0.6, 1, 2);
  EXPECT_GT(partials(1, 2).norm(), 0.0);
  for (int k = 0; k <= 4; ++k) {
    for (int l = 0; l <= 4; ++l) {
      if (k > 1 || l > 2) {
        EXPECT_EQ(partials(k, l).norm(), 0.0) << k << "," << l;
      }
    }
  }
}

TEST(BSplineSurface, RejectsInvalidInputWithClearMessages) {
  const std::vector<double> cubic = {0, 0, 0, 0, 1, 1, 1, 1};
  const std::vector<Eigen::Vector3d> sixteen(16, Eigen::Vector3d::Zero());
  expect_input_error([&] { BSplineSurface(3, 3, cubic, cubic, 4, 4, {}); },
                     "0 control points given, but the net 4 x 4 needs 16");
  expect_input_error(
      [&] {
        BSplineSurface(3, 3, {0, 0, 0, 0, 1, 0.5, 1, 1}, cubic, 4, 4, sixteen);
      },
      "u direction: knots must be non-decreasing, but knot 5");
  expect_input_error([&] { BSplineSurface(3, 2, cubic, cubic, 4, 4, sixteen); },
                     "v direction: 8 knots given, but 4 control points of degree 2 need 7");
  expect_input_error([&] { BSplineSurface(3, 3, cubic, cubic, 0, 4, sixteen); }, "is empty");
  std::vector<Eigen::Vector3d> with_nan = sixteen;
  with_nan[6] = Eigen::Vector3d(0, NAN, 0);
  expect_input_error([&] { BSplineSurface(3, 3, cubic, cubic, 4, 4, with_nan); },
                     "control point (1, 2) is not finite");
  const BSplineSurface valid(3, 3, cubic, cubic, 4, 4, sixteen);
  expect_input_error([&] { valid.derivatives(0.5, 0.5, 5, 0); }, "must lie in 0..4");
}

}  // namespace
}  // namespace meshspline
