// The bending energy of a patch (bending_energy.hpp) against closed forms.
#include "spline/bending_energy.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace meshspline::spline {
namespace {

// S(u, v) = (u, v, c u^2) as a biquadratic Bezier patch.
BSplineSurface parabolic_cylinder(double c) {
  const std::vector<double> knots = {0, 0, 0, 1, 1, 1};
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) points.emplace_back(i / 2.0, j / 2.0, i == 2 ? c : 0.0);
  }
  return BSplineSurface(2, 2, knots, knots, 3, 3, points);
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
}

}  // namespace
}  // namespace meshspline::spline
