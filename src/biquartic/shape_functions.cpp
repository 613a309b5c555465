#include "biquartic/shape_functions.hpp"

#include "spline/binomial.hpp"

namespace meshspline::biquartic {
namespace {

double falling_factorial(int k, int order) {
  double f = 1;
  for (int i = 0; i < order; ++i) f *= k - i;
  return f;
}

// Monomial coefficients of the order-th derivative (still indexed by the original power).
Eigen::Matrix<double, 5, 5> derivative_monomials(int order) {
  Eigen::Matrix<double, 5, 5> m = shape_monomials();
  for (int k = 0; k < 5; ++k) m.col(k) *= falling_factorial(k, order);
  return m;
}

}  // namespace

Eigen::Matrix<double, 5, 1> shape_values(double x, int order) {
  const Eigen::Matrix<double, 5, 5> m = derivative_monomials(order);
  Eigen::Matrix<double, 5, 1> powers = Eigen::Matrix<double, 5, 1>::Zero();
  for (int k = order; k < 5; ++k) powers(k) = k == order ? 1.0 : powers(k - 1) * x;
  return m * powers;
}

Eigen::Matrix<double, 5, 5> shape_bernstein() {
  Eigen::Matrix<double, 5, 5> to_bernstein;  // (k, j): x^k in Bernstein coefficient j
  for (int k = 0; k < 5; ++k)
    for (int j = 0; j < 5; ++j)
      to_bernstein(k, j) = k > j ? 0.0 : spline::binomial(j, k) / spline::binomial(4, k);
  return shape_monomials() * to_bernstein;
}

Eigen::Matrix<double, 5, 5> shape_gram(int order) {
  const Eigen::Matrix<double, 5, 5> m = derivative_monomials(order);
  Eigen::Matrix<double, 5, 5> moments = Eigen::Matrix<double, 5, 5>::Zero();
  for (int a = order; a < 5; ++a)
    for (int b = order; b < 5; ++b) moments(a, b) = 1.0 / ((a - order) + (b - order) + 1);
  return m * moments * m.transpose();
}

}  // namespace meshspline::biquartic
