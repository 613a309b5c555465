// The bending energy of a patch (bending_energy.hpp) against closed forms.
#include "spline/bending_energy.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace meshspline::spline {
namespace {

// S(u, v) = (u, v, c u^2) as a Bezier patch of degree 2 in u and degree_v (1 or 2) in v.
BSplineSurface parabolic_cylinder(double c, int degree_v = 2) {
  const std::vector<double> knots_u = {0, 0, 0, 1, 1, 1};
  std::vector<double> knots_v(degree_v + 1, 0.0);
  knots_v.insert(knots_v.end(), degree_v + 1, 1.0);
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j <= degree_v; ++j)
      points.emplace_back(i / 2.0, j / static_cast<double>(degree_v), i == 2 ? c : 0.0);
  }
  return BSplineSurface(2, degree_v, knots_u, knots_v, 3, degree_v + 1, points);
}

// k = 2 c / (1 + 4 c^2 u^2)^(3/2) across the rulings, dA = (1 + 4 c^2 u^2)^(1/2) du dv: the
// energy is the integral over [0, 1] of 4 c^2 (1 + a u^2)^(-5/2), a = 4 c^2, which is
// 4 c^2 (2 a + 3) / (3 (1 + a)^(3/2)).
TEST(BendingEnergy, ParabolicCylinderAndPlane) {
  const double c = 1, a = 4 * c * c;
  EXPECT_NEAR(parabolic_cylinder(c).evaluate(0.5, 0.3).z(), 0.25, 1e-15);
  const double exact = 4 * c * c * (2 * a + 3) / (3 * std::pow(1 + a, 1.5));
  EXPECT_NEAR(bending_energy(parabolic_cylinder(c), 20), exact, 1e-10 * exact);
  EXPECT_NEAR(bending_energy(parabolic_cylinder(c), 6), exact, 1e-3 * exact);
  EXPECT_EQ(bending_energy(parabolic_cylinder(0), 6), 0.0);
  // Other tables in v than in u (and more spaces than the per-thread cache keeps).
  for (int round = 0; round < 3; ++round) {
    for (int nodes = 16; nodes <= 20; ++nodes)
      EXPECT_NEAR(bending_energy(parabolic_cylinder(c, 1), nodes), exact, 1e-8 * exact) << nodes;
  }
}

}  // namespace
}  // namespace meshspline::spline
