#pragma once
// The five one-dimensional shape functions of seed 001 (Fig. 5, Sec. 2.3) on [0, 1]: the cubic
// Hermite basis (2.17) and the quartic bubble, as monomial coefficients. Index
//   0: H0 = 1 - 3x^2 + 2x^3 (value at 0)    1: H1 = 3x^2 - 2x^3 (value at 1)
//   2: T0 = x - 2x^2 + x^3  (slope at 0)    3: T1 = x^3 - x^2   (slope at 1)
//   4: B  = x^2 (1 - x)^2   (bubble: value and slope vanish at both ends)
// Their tensor products span the biquartics (3.42). Derived and checked in
// scripts/derivations/biquartic_shape_functions.py.
#include <Eigen/Core>

namespace meshspline::biquartic {

inline constexpr int kShapeCount = 5;
enum ShapeIndex { kH0 = 0, kH1 = 1, kT0 = 2, kT1 = 3, kBubble = 4 };

// Row i: monomial coefficients of shape function i (degree 0..4).
inline Eigen::Matrix<double, 5, 5> shape_monomials() {
  Eigen::Matrix<double, 5, 5> m;
  m << 1, 0, -3, 2, 0,  //
      0, 0, 3, -2, 0,   //
      0, 1, -2, 1, 0,   //
      0, 0, -1, 1, 0,   //
      0, 0, 1, -2, 1;
  return m;
}

// d^order f_i / dx^order at x, for all five functions.
Eigen::Matrix<double, 5, 1> shape_values(double x, int order = 0);

// Row i: degree-4 Bernstein coefficients of shape function i (x^k = sum_j C(j,k)/C(4,k) B_j).
Eigen::Matrix<double, 5, 5> shape_bernstein();

// Gram matrix of the order-th derivatives: G(i, j) = int_0^1 f_i^(order) f_j^(order) dx,
// exact from the monomials.
Eigen::Matrix<double, 5, 5> shape_gram(int order);

}  // namespace meshspline::biquartic
