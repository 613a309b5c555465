// The exact energy quadratic form against Gauss quadrature of the Hessian of known cubics,
// on triangles in the plane and in R^3.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "clough_tocher/cubic_triangle.hpp"
#include "clough_tocher/thin_plate_energy.hpp"

namespace meshspline::clough_tocher {
namespace {

// A cubic polynomial on R^3 with 20 monomial coefficients.
struct Cubic3 {
  std::array<double, 20> a;
  static std::array<int, 3> exponent(int m) {
    int index = 0;
    for (int i = 0; i <= 3; ++i)
      for (int j = 0; i + j <= 3; ++j)
        for (int k = 0; i + j + k <= 3; ++k)
          if (index++ == m) return {i, j, k};
    return {0, 0, 0};
  }
  double operator()(const Eigen::Vector3d& x) const {
    double sum = 0.0;
    for (int m = 0; m < 20; ++m) {
      const auto e = exponent(m);
      sum += a[m] * std::pow(x.x(), e[0]) * std::pow(x.y(), e[1]) * std::pow(x.z(), e[2]);
    }
    return sum;
  }
  Eigen::Matrix3d hessian(const Eigen::Vector3d& x) const {
    Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
    for (int m = 0; m < 20; ++m) {
      const auto e = exponent(m);
      for (int p = 0; p < 3; ++p)
        for (int q = 0; q < 3; ++q) {
          std::array<int, 3> d = e;
          double factor = d[p]--;
          factor *= d[q]--;
          if (factor == 0.0 || d[p] < 0 || d[q] < 0) continue;
          h(p, q) +=
              a[m] * factor * std::pow(x.x(), d[0]) * std::pow(x.y(), d[1]) * std::pow(x.z(), d[2]);
        }
    }
    return h;
  }
};

// BB coefficients of f restricted to the triangle: interpolate at the 10 domain points.
CubicNet<double> bezier_coefficients(const std::array<Eigen::Vector3d, 3>& t, const Cubic3& f) {
  Eigen::Matrix<double, 10, 10> basis;
  Eigen::Matrix<double, 10, 1> rhs;
  for (int r = 0; r < 10; ++r) {
    const int* e = kCubicExponents[r];
    const Eigen::Vector3d l(e[0] / 3.0, e[1] / 3.0, e[2] / 3.0);
    for (int m = 0; m < 10; ++m) {
      CubicNet<double> unit{};
      unit[m] = 1.0;
      basis(r, m) = evaluate_cubic(unit, l).value;
    }
    rhs[r] = f(l[0] * t[0] + l[1] * t[1] + l[2] * t[2]);
  }
  const Eigen::Matrix<double, 10, 1> c = basis.fullPivLu().solve(rhs);
  CubicNet<double> b;
  for (int m = 0; m < 10; ++m) b[m] = c[m];
  return b;
}

// integral over t of |P H P|_F^2 (P projects on t's plane) by a collapsed 5 x 5 Gauss rule.
double quadrature_energy(const std::array<Eigen::Vector3d, 3>& t, const Cubic3& f) {
  const double x[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                       0.9061798459386640};
  const double w[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                       0.4786286704993665, 0.2369268850561891};
  const Eigen::Vector3d n = (t[1] - t[0]).cross(t[2] - t[0]);
  const double area = 0.5 * n.norm();
  const Eigen::Matrix3d p =
      Eigen::Matrix3d::Identity() - n.normalized() * n.normalized().transpose();
  double sum = 0.0;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) {
      const double s = 0.5 * (x[i] + 1), r = 0.5 * (x[j] + 1);
      const Eigen::Vector3d l(1 - s, s * (1 - r), s * r);  // Jacobian of (s, r) -> l is s
      const Eigen::Matrix3d h = p * f.hessian(l[0] * t[0] + l[1] * t[1] + l[2] * t[2]) * p;
      sum += 0.25 * w[i] * w[j] * s * h.squaredNorm();
    }
  return 2.0 * area * sum;
}

TEST(ThinPlateEnergy, MatchesQuadratureOfTheHessian) {
  std::mt19937 rng(3);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int trial = 0; trial < 40; ++trial) {
    std::array<Eigen::Vector3d, 3> t;
    for (auto& p : t) p = Eigen::Vector3d(n(rng), n(rng), trial % 2 ? n(rng) : 0.0);
    Cubic3 f;
    for (double& a : f.a) a = n(rng);
    if (trial % 2 == 0)  // in the plane z = 0 only x, y matter
      for (int m = 0; m < 20; ++m)
        if (Cubic3::exponent(m)[2] > 0) f.a[m] = 0.0;
    const double exact = thin_plate_energy(t, bezier_coefficients(t, f));
    const double reference = quadrature_energy(t, f);
    EXPECT_NEAR(exact, reference, 1e-9 * reference) << "trial " << trial;
  }
}

TEST(ThinPlateEnergy, IsZeroForLinearFunctionsAndScalesWithSize) {
  const std::array<Eigen::Vector3d, 3> t = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(2, 0, 1),
                                            Eigen::Vector3d(0.5, 1.5, -1)};
  Cubic3 linear{};
  for (int m = 0; m < 20; ++m) {
    const auto e = Cubic3::exponent(m);
    if (e[0] + e[1] + e[2] <= 1) linear.a[m] = 1.0 + m;
  }
  EXPECT_NEAR(thin_plate_energy(t, bezier_coefficients(t, linear)), 0.0, 1e-12);
  // f = x^2 on the unit right triangle: f_xx = 2, energy = 4 * area = 2.
  const std::array<Eigen::Vector3d, 3> unit = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0),
                                               Eigen::Vector3d(0, 1, 0)};
  Cubic3 square{};
  for (int m = 0; m < 20; ++m)
    if (Cubic3::exponent(m) == std::array<int, 3>{2, 0, 0}) square.a[m] = 1.0;
  EXPECT_NEAR(thin_plate_energy(unit, bezier_coefficients(unit, square)), 2.0, 1e-12);
}

}  // namespace
}  // namespace meshspline::clough_tocher
