#include "spline/basis.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include "spline/polynomial_blossom.hpp"

namespace meshspline::spline {
namespace {

using testing::random_knot_vector;

// Cox-de Boor recursion from the definition, with [t_i, t_{i+1}) intervals for kRight and
// (t_i, t_{i+1}] for kLeft; 0/0 = 0.
double cox_de_boor(const std::vector<double>& knots, int i, int p, double t, KnotSide side) {
  const auto k = [&](int index) { return knots[static_cast<std::size_t>(index)]; };
  if (p == 0) {
    return side == KnotSide::kRight ? (k(i) <= t && t < k(i + 1) ? 1.0 : 0.0)
                                    : (k(i) < t && t <= k(i + 1) ? 1.0 : 0.0);
  }
  double value = 0.0;
  if (k(i + p) > k(i))
    value += (t - k(i)) / (k(i + p) - k(i)) * cox_de_boor(knots, i, p - 1, t, side);
  if (k(i + p + 1) > k(i + 1)) {
    value +=
        (k(i + p + 1) - t) / (k(i + p + 1) - k(i + 1)) * cox_de_boor(knots, i + 1, p - 1, t, side);
  }
  return value;
}

// d^order N_{i,p}: N' = p/(t_{i+p}-t_i) N_{i,p-1} - p/(t_{i+p+1}-t_{i+1}) N_{i+1,p-1}, applied
// recursively (The NURBS Book eq. 2.9).
double cox_de_boor_derivative(const std::vector<double>& knots, int i, int p, double t, int order,
                              KnotSide side) {
  if (order == 0) return cox_de_boor(knots, i, p, t, side);
  if (p == 0) return 0.0;
  const auto k = [&](int index) { return knots[static_cast<std::size_t>(index)]; };
  double value = 0.0;
  if (k(i + p) > k(i)) {
    value += p / (k(i + p) - k(i)) * cox_de_boor_derivative(knots, i, p - 1, t, order - 1, side);
  }
  if (k(i + p + 1) > k(i + 1)) {
    value -= p / (k(i + p + 1) - k(i + 1)) *
             cox_de_boor_derivative(knots, i + 1, p - 1, t, order - 1, side);
  }
  return value;
}

TEST(FindSpan, SidesAtKnotsAndDomainEnds) {
  // Degree 2, 6 basis functions, spans [0,1), [1,2), (empty), [2,3).
  const std::vector<double> knots = {0, 0, 0, 1, 2, 2, 3, 3, 3};
  EXPECT_EQ(find_span(knots, 2, 0.5, KnotSide::kRight), 2);
  EXPECT_EQ(find_span(knots, 2, 0.5, KnotSide::kLeft), 2);
  EXPECT_EQ(find_span(knots, 2, 1.0, KnotSide::kRight), 3);
  EXPECT_EQ(find_span(knots, 2, 1.0, KnotSide::kLeft), 2);
  EXPECT_EQ(find_span(knots, 2, 2.0, KnotSide::kRight), 5);
  EXPECT_EQ(find_span(knots, 2, 2.0, KnotSide::kLeft), 3);
  EXPECT_EQ(find_span(knots, 2, 0.0, KnotSide::kRight), 2);
  EXPECT_EQ(find_span(knots, 2, 0.0, KnotSide::kLeft), 2);
  EXPECT_EQ(find_span(knots, 2, 3.0, KnotSide::kRight), 5);
  EXPECT_EQ(find_span(knots, 2, 3.0, KnotSide::kLeft), 5);
  EXPECT_EQ(find_span(knots, 2, -1.0, KnotSide::kRight), 2);
  EXPECT_EQ(find_span(knots, 2, 4.0, KnotSide::kLeft), 5);
}

TEST(FindSpan, DegreeZero) {
  const std::vector<double> knots = {0, 1, 2, 3};
  EXPECT_EQ(find_span(knots, 0, 1.0, KnotSide::kRight), 1);
  EXPECT_EQ(find_span(knots, 0, 1.0, KnotSide::kLeft), 0);
  EXPECT_EQ(find_span(knots, 0, 3.0, KnotSide::kRight), 2);
}

// Every basis function and derivative against the recursive definition, at random parameters
// and at the knots themselves from both sides.
TEST(BasisFunctions, MatchCoxDeBoorRecursion) {
  std::mt19937 rng(7);
  double max_value_error = 0.0;
  double max_derivative_error = 0.0;
  for (int degree = 0; degree <= 11; ++degree) {
    for (int trial = 0; trial < 4; ++trial) {
      const auto knots = random_knot_vector(degree, -1.0, 2.0, 4, degree + 1, trial % 2 == 0, rng);
      const int count = static_cast<int>(knots.size()) - degree - 1;
      std::vector<double> parameters;
      std::uniform_real_distribution<double> inside(-1.0, 2.0);
      for (int s = 0; s < 20; ++s) parameters.push_back(inside(rng));
      for (int i = degree + 1; i < count; ++i)
        parameters.push_back(knots[static_cast<std::size_t>(i)]);
      for (double t : parameters) {
        for (KnotSide side : {KnotSide::kRight, KnotSide::kLeft}) {
          const int span = find_span(knots, degree, t, side);
          ASSERT_LT(knots[static_cast<std::size_t>(span)],
                    knots[static_cast<std::size_t>(span) + 1]);
          const BasisValues values = basis_functions(knots, degree, span, t);
          const int order = std::min(degree, 4);
          const BasisDerivatives ders = basis_function_derivatives(knots, degree, span, t, order);
          for (int j = 0; j <= degree; ++j) {
            const double expected = cox_de_boor(knots, span - degree + j, degree, t, side);
            max_value_error = std::max(max_value_error, std::abs(values[j] - expected));
            EXPECT_NEAR(values[j], expected, 1e-13) << "degree " << degree << " t " << t;
            EXPECT_NEAR(ders[0][j], expected, 1e-13);
            for (int k = 1; k <= order; ++k) {
              const double d = cox_de_boor_derivative(knots, span - degree + j, degree, t, k, side);
              const double error = std::abs(ders[k][j] - d) / (1.0 + std::abs(d));
              max_derivative_error = std::max(max_derivative_error, error);
              EXPECT_LT(error, 1e-11) << "degree " << degree << " order " << k << " t " << t;
            }
          }
        }
      }
    }
  }
  RecordProperty("max_value_error", std::to_string(max_value_error));
  RecordProperty("max_derivative_relative_error", std::to_string(max_derivative_error));
  std::cout << "basis vs Cox-de Boor: max value error " << max_value_error
            << ", max relative derivative error " << max_derivative_error << "\n";
}

TEST(BasisFunctions, PartitionOfUnityAtDomainEnds) {
  const std::vector<double> knots = {0, 0, 0, 0, 0.5, 1, 1, 1, 1};
  for (KnotSide side : {KnotSide::kRight, KnotSide::kLeft}) {
    for (double t : {0.0, 1.0}) {
      const int span = find_span(knots, 3, t, side);
      const BasisValues values = basis_functions(knots, 3, span, t);
      double sum = 0.0;
      for (int j = 0; j <= 3; ++j) sum += values[j];
      EXPECT_NEAR(sum, 1.0, 1e-15);
      // Clamped ends interpolate: only the end basis function is non-zero.
      EXPECT_NEAR(values[t == 0.0 ? 0 : 3], 1.0, 1e-15);
    }
  }
}

}  // namespace
}  // namespace meshspline::spline
