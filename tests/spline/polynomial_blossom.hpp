#pragma once
// Test oracle: B-spline coefficients of a polynomial from its blossom (Marsden's identity),
// c_i = sum_k a_k e_k(t_{i+1}, ..., t_{i+p}) / C(p, k) with e_k the elementary symmetric
// polynomials. The spline with these coefficients equals the polynomial on its whole domain.
#include <cmath>
#include <random>
#include <vector>

namespace meshspline::spline::testing {

// Monomial coefficients a_0..a_n of sum a_k t^k.
using Polynomial = std::vector<double>;

inline double binomial(int n, int k) {
  double value = 1.0;
  for (int i = 1; i <= k; ++i) value = value * (n - k + i) / i;
  return value;
}

// d^order/dt^order of the polynomial at t.
inline double polynomial_derivative(const Polynomial& a, double t, int order) {
  double value = 0.0;
  for (int k = static_cast<int>(a.size()) - 1; k >= order; --k) {
    double falling = 1.0;
    for (int i = 0; i < order; ++i) falling *= k - i;
    value = value * t + a[static_cast<std::size_t>(k)] * falling;
  }
  return value;
}

// Sum of |term| of the derivative, a scale for relative tolerances.
inline double polynomial_derivative_scale(const Polynomial& a, double t, int order) {
  Polynomial magnitudes(a.size());
  for (std::size_t k = 0; k < a.size(); ++k) magnitudes[k] = std::abs(a[k]);
  return polynomial_derivative(magnitudes, std::abs(t), order);
}

// blossom_matrix[i][k] = e_k(t_{i+1}, ..., t_{i+p}) / C(p, k), for i = 0..count-1, k = 0..p.
inline std::vector<std::vector<double>> blossom_matrix(const std::vector<double>& knots,
                                                       int degree) {
  const int count = static_cast<int>(knots.size()) - degree - 1;
  std::vector<std::vector<double>> matrix(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) {
    std::vector<double> e(static_cast<std::size_t>(degree) + 1, 0.0);
    e[0] = 1.0;
    for (int m = 1; m <= degree; ++m) {
      const double x = knots[static_cast<std::size_t>(i + m)];
      for (int k = m; k >= 1; --k) e[k] += x * e[k - 1];
    }
    for (int k = 0; k <= degree; ++k) e[k] /= binomial(degree, k);
    matrix[static_cast<std::size_t>(i)] = e;
  }
  return matrix;
}

// Coefficients of a polynomial of degree <= `degree` in the B-spline basis on `knots`.
inline std::vector<double> bspline_coefficients(const Polynomial& a,
                                                const std::vector<double>& knots, int degree) {
  const auto matrix = blossom_matrix(knots, degree);
  std::vector<double> coefficients;
  for (const auto& row : matrix) {
    double c = 0.0;
    for (std::size_t k = 0; k < a.size(); ++k) c += a[k] * row[k];
    coefficients.push_back(c);
  }
  return coefficients;
}

inline Polynomial random_polynomial(int degree, std::mt19937& rng) {
  std::uniform_real_distribution<double> coefficient(-1.0, 1.0);
  Polynomial a(static_cast<std::size_t>(degree) + 1);
  for (double& value : a) value = coefficient(rng);
  return a;
}

// Knot vector for `degree` on [start, end] with `interior` random interior knots, each
// repeated 1..max_multiplicity times; ends repeated degree + 1 times (clamped) or spread
// outward (unclamped).
inline std::vector<double> random_knot_vector(int degree, double start, double end, int interior,
                                              int max_multiplicity, bool clamped,
                                              std::mt19937& rng) {
  // Knot i is jittered inside cell i of `interior` + 1 equal cells, so spans never get
  // shorter than 0.4 cell.
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  std::uniform_int_distribution<int> multiplicity(1, max_multiplicity);
  const double cell = (end - start) / (interior + 1);
  std::vector<double> distinct;
  for (int i = 1; i <= interior; ++i) distinct.push_back(start + (i + jitter(rng)) * cell);
  std::vector<double> knots;
  for (int i = 0; i <= degree; ++i) {
    knots.push_back(clamped ? start : start - 0.25 * (degree - i));
  }
  for (double knot : distinct) {
    const int m = multiplicity(rng);
    for (int r = 0; r < m; ++r) knots.push_back(knot);
  }
  for (int i = 0; i <= degree; ++i) knots.push_back(clamped ? end : end + 0.25 * i);
  return knots;
}

}  // namespace meshspline::spline::testing
