#pragma once
// Evaluation of one cubic Bernstein-Bezier triangle (CubicNet) and the geometry of its
// domain triangle in R^3.
#include <Eigen/Core>
#include <Eigen/LU>
#include <array>

#include "meshspline/clough_tocher.hpp"

namespace meshspline::clough_tocher {

// Exponents (i, j, k) of A^i B^j C^k, in CubicNet order.
inline constexpr int kCubicExponents[10][3] = {{3, 0, 0}, {2, 1, 0}, {2, 0, 1}, {1, 2, 0},
                                               {1, 1, 1}, {1, 0, 2}, {0, 3, 0}, {0, 2, 1},
                                               {0, 1, 2}, {0, 0, 3}};
// Index in CubicNet of the coefficient with exponents (i, j, k).
constexpr int cubic_index(int i, int j, int k) {
  for (int m = 0; m < 10; ++m)
    if (kCubicExponents[m][0] == i && kCubicExponents[m][1] == j && kCubicExponents[m][2] == k)
      return m;
  return -1;
}

// Value and the partial derivatives with respect to the three barycentric coordinates
// (the polynomial read as a homogeneous cubic in lambda).
template <class T>
struct CubicJet {
  T value;
  std::array<T, 3> d;
};

template <class T>
CubicJet<T> evaluate_cubic(const CubicNet<T>& b, const Eigen::Vector3d& lambda) {
  auto power = [](double x, int n) {
    return n == 0 ? 1.0 : n == 1 ? x : n == 2 ? x * x : x * x * x;
  };
  static constexpr double kMultinomial[10] = {1, 3, 3, 3, 6, 3, 1, 3, 3, 1};
  CubicJet<T> jet{b[0] * 0.0, {b[0] * 0.0, b[0] * 0.0, b[0] * 0.0}};
  for (int m = 0; m < 10; ++m) {
    const int* e = kCubicExponents[m];
    const double pi = power(lambda[0], e[0]), pj = power(lambda[1], e[1]),
                 pk = power(lambda[2], e[2]);
    jet.value += (kMultinomial[m] * pi * pj * pk) * b[m];
    if (e[0] > 0)
      jet.d[0] += (kMultinomial[m] * e[0] * power(lambda[0], e[0] - 1) * pj * pk) * b[m];
    if (e[1] > 0)
      jet.d[1] += (kMultinomial[m] * e[1] * pi * power(lambda[1], e[1] - 1) * pk) * b[m];
    if (e[2] > 0)
      jet.d[2] += (kMultinomial[m] * e[2] * pi * pj * power(lambda[2], e[2] - 1)) * b[m];
  }
  return jet;
}

// Gradients (in the triangle's plane) of the barycentric coordinates of triangle t.
inline std::array<Eigen::Vector3d, 3> barycentric_gradients(
    const std::array<Eigen::Vector3d, 3>& t) {
  Eigen::Matrix<double, 3, 2> e;
  e << t[1] - t[0], t[2] - t[0];
  const Eigen::Matrix<double, 3, 2> dual = e * (e.transpose() * e).inverse();
  const Eigen::Vector3d g1 = dual.col(0), g2 = dual.col(1);
  return {-(g1 + g2), g1, g2};
}

// Barycentric coordinates of the point of t's plane closest to x.
inline Eigen::Vector3d barycentric_coordinates(const std::array<Eigen::Vector3d, 3>& t,
                                               const Eigen::Vector3d& x) {
  const std::array<Eigen::Vector3d, 3> g = barycentric_gradients(t);
  const double l1 = g[1].dot(x - t[0]), l2 = g[2].dot(x - t[0]);
  return {1.0 - l1 - l2, l1, l2};
}

}  // namespace meshspline::clough_tocher
