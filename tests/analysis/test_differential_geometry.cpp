// The fundamental-form formulas on analytic surfaces (sphere, torus) whose partials are
// written out by hand, and on polynomial patches with closed-form curvature.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <random>

#include "analysis/test_patches.hpp"
#include "meshspline/differential_geometry.hpp"

namespace meshspline {
namespace {

// S(theta, phi) = r (sin theta cos phi, sin theta sin phi, cos theta); S_u x S_v points out.
SurfaceJet sphere_jet(double r, double theta, double phi) {
  const double st = std::sin(theta), ct = std::cos(theta), sp = std::sin(phi), cp = std::cos(phi);
  SurfaceJet jet;
  jet.point = r * Eigen::Vector3d(st * cp, st * sp, ct);
  jet.su = r * Eigen::Vector3d(ct * cp, ct * sp, -st);
  jet.sv = r * Eigen::Vector3d(-st * sp, st * cp, 0);
  jet.suu = -jet.point;
  jet.suv = r * Eigen::Vector3d(-ct * sp, ct * cp, 0);
  jet.svv = r * Eigen::Vector3d(-st * cp, -st * sp, 0);
  return jet;
}

// S(u, v) = ((R + r cos v) cos u, (R + r cos v) sin u, r sin v); S_u x S_v points out.
SurfaceJet torus_jet(double big_r, double r, double u, double v) {
  const double su = std::sin(u), cu = std::cos(u), sv = std::sin(v), cv = std::cos(v);
  const double rho = big_r + r * cv;
  SurfaceJet jet;
  jet.point = Eigen::Vector3d(rho * cu, rho * su, r * sv);
  jet.su = Eigen::Vector3d(-rho * su, rho * cu, 0);
  jet.sv = Eigen::Vector3d(-r * sv * cu, -r * sv * su, r * cv);
  jet.suu = Eigen::Vector3d(-rho * cu, -rho * su, 0);
  jet.suv = Eigen::Vector3d(r * sv * su, -r * sv * cu, 0);
  jet.svv = Eigen::Vector3d(-r * cv * cu, -r * cv * su, -r * sv);
  return jet;
}

TEST(DifferentialGeometry, SphereHasCurvatureMinusOneOverRadiusWithOutwardNormal) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> theta(0.2, 2.9), phi(-3.0, 3.0);
  const double r = 2.5;
  for (int k = 0; k < 50; ++k) {
    const SurfaceJet jet = sphere_jet(r, theta(rng), phi(rng));
    const Eigen::Vector3d n = *unit_normal(jet);
    EXPECT_NEAR((n - jet.point / r).norm(), 0, 1e-14);
    const PrincipalCurvatures pc = *principal_curvatures(jet);
    EXPECT_NEAR(pc.k1, -1 / r, 1e-14);
    EXPECT_NEAR(pc.k2, -1 / r, 1e-14);
    const FundamentalForms forms = *fundamental_forms(jet);
    EXPECT_NEAR(gaussian_curvature(forms), 1 / (r * r), 1e-14);
    EXPECT_NEAR(mean_curvature(forms), -1 / r, 1e-14);
  }
}

TEST(DifferentialGeometry, TorusCurvaturesMatchClosedFormAtRandomPoints) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi);
  const double big_r = 3.0, r = 1.25;
  for (int k = 0; k < 200; ++k) {
    const double u = angle(rng), v = angle(rng);
    const SurfaceJet jet = torus_jet(big_r, r, u, v);
    const double rho = big_r + r * std::cos(v);
    const FundamentalForms forms = *fundamental_forms(jet);
    EXPECT_NEAR(gaussian_curvature(forms), std::cos(v) / (r * rho), 1e-14);
    EXPECT_NEAR(mean_curvature(forms), -(big_r + 2 * r * std::cos(v)) / (2 * r * rho), 1e-14);
    // Meridian curvature -1/r, parallel curvature -cos v / rho; parameter lines are lines of
    // curvature.
    const PrincipalCurvatures pc = *principal_curvatures(jet);
    const double meridian = -1 / r, parallel = -std::cos(v) / rho;
    EXPECT_NEAR(pc.k1, std::max(meridian, parallel), 1e-14);
    EXPECT_NEAR(pc.k2, std::min(meridian, parallel), 1e-14);
    const Eigen::Vector3d meridian_direction = jet.sv.normalized();
    const Eigen::Vector3d& d = meridian > parallel ? pc.d1 : pc.d2;
    EXPECT_NEAR(std::abs(d.dot(meridian_direction)), 1, 1e-12);
    EXPECT_NEAR(pc.d1.dot(pc.d2), 0, 1e-14);
  }
}

TEST(DifferentialGeometry, ShapeOperatorInBasisGivesNormalCurvatures) {
  // On the torus, c.S c for a unit tangent c = II(a) / I(a) with E a = c (the normal
  // curvature of do Carmo 3-2), in any orthonormal basis of the tangent plane.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi);
  for (int k = 0; k < 50; ++k) {
    const SurfaceJet jet = torus_jet(2.0, 0.7, angle(rng), angle(rng));
    const Eigen::Vector3d n = *unit_normal(jet);
    const double turn = angle(rng);
    const Eigen::Vector3d e1 =
        std::cos(turn) * jet.su.normalized() + std::sin(turn) * n.cross(jet.su.normalized());
    const Eigen::Vector3d e2 = n.cross(e1);
    const Eigen::Matrix2d s = *shape_operator_in_basis(jet, e1, e2);
    const FundamentalForms forms = *fundamental_forms(jet);
    for (int m = 0; m < 5; ++m) {
      const double phi = angle(rng);
      const Eigen::Vector2d c(std::cos(phi), std::sin(phi));
      const Eigen::Vector3d x = c.x() * e1 + c.y() * e2;
      Eigen::Matrix<double, 3, 2> jacobian;
      jacobian << jet.su, jet.sv;
      const Eigen::Vector2d a = forms.first.inverse() * (jacobian.transpose() * x);
      const double normal_curvature = a.dot(forms.second * a) / a.dot(forms.first * a);
      EXPECT_NEAR(c.dot(s * c), normal_curvature, 1e-13);
    }
    EXPECT_NEAR((*shape_operator_in_basis(jet, e1, e2, -1.0) + s).norm(), 0, 1e-15);
  }
}

TEST(DifferentialGeometry, SingularPointHasNoNormal) {
  SurfaceJet jet;
  jet.su = Eigen::Vector3d(0, 0, 0);
  jet.sv = Eigen::Vector3d(0, 1, 0);
  EXPECT_FALSE(is_regular(jet));
  EXPECT_FALSE(unit_normal(jet).has_value());
  EXPECT_FALSE(principal_curvatures(jet).has_value());
  jet.su = Eigen::Vector3d(0, 2, 0);  // parallel partials
  EXPECT_FALSE(unit_normal(jet).has_value());
}

// z = (x^2 + y^2) / (2 r) over [-1, 1]^2 as a biquadratic Bezier patch: the Bernstein
// coefficients of x^2 on [-1, 1] are (1, -1, 1).
BSplineSurface osculating_paraboloid(double r) {
  const double a[3] = {1, -1, 1};
  testing::Net net(3, std::vector<Eigen::Vector3d>(3));
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j)
      net[i][j] = Eigen::Vector3d(i - 1.0, j - 1.0, (a[i] + a[j]) / (2 * r));
  }
  return testing::bezier_patch(net);
}

TEST(DifferentialGeometry, ParaboloidApexHasSphereCurvature) {
  const double r = 0.8;
  const BSplineSurface patch = osculating_paraboloid(r);
  const SurfaceJet apex = surface_jet(patch, 0.5, 0.5);
  EXPECT_NEAR(apex.point.norm(), 0, 1e-15);
  const PrincipalCurvatures pc = *principal_curvatures(apex);
  EXPECT_NEAR(pc.k1, 1 / r, 1e-10);
  EXPECT_NEAR(pc.k2, 1 / r, 1e-10);
  EXPECT_NEAR(gaussian_curvature(*fundamental_forms(apex)), 1 / (r * r), 1e-10);
}

TEST(DifferentialGeometry, ParaboloidGaussianCurvatureMatchesGraphFormula) {
  // K of a graph z = f(x, y): (f_xx f_yy - f_xy^2) / (1 + f_x^2 + f_y^2)^2.
  const double r = 0.8;
  const BSplineSurface patch = osculating_paraboloid(r);
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int k = 0; k < 50; ++k) {
    const double u = unit(rng), v = unit(rng);
    const double x = 2 * u - 1, y = 2 * v - 1;
    const double grad2 = (x * x + y * y) / (r * r);
    const FundamentalForms forms = *fundamental_forms(surface_jet(patch, u, v));
    EXPECT_NEAR(gaussian_curvature(forms), 1 / (r * r) / ((1 + grad2) * (1 + grad2)), 1e-12);
    // H of a graph: ((1 + f_y^2) f_xx - 2 f_x f_y f_xy + (1 + f_x^2) f_yy) / (2 (1 + |grad|^2)^1.5)
    const double fx = x / r, fy = y / r;
    const double h = ((1 + fy * fy) / r + (1 + fx * fx) / r) / (2 * std::pow(1 + grad2, 1.5));
    EXPECT_NEAR(mean_curvature(forms), h, 1e-12);
  }
}

}  // namespace
}  // namespace meshspline
