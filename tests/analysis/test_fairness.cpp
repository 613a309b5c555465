// Thin-plate energy and area against closed forms.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "analysis/test_patches.hpp"
#include "meshspline/error.hpp"
#include "meshspline/fairness.hpp"

namespace meshspline {
namespace {

PatchSet set_of(const BSplineSurface& surface) {
  PatchSet set;
  set.patches.push_back(testing::patch_of(surface));
  return set;
}

TEST(Fairness, ParallelogramHasItsAreaAndNoEnergy) {
  const Eigen::Vector3d du(2, 0.5, 0.1), dv(-0.3, 1.5, 0.2);
  const BSplineSurface flat = testing::bezier_patch({{Eigen::Vector3d::Zero(), dv}, {du, du + dv}});
  const FairnessReport report = measure_fairness(set_of(flat));
  EXPECT_NEAR(report.area, du.cross(dv).norm(), 1e-14);
  EXPECT_NEAR(report.thin_plate_energy, 0, 1e-14);
  EXPECT_NEAR(report.max_abs_curvature, 0, 1e-14);
  EXPECT_EQ(report.singular_nodes, 0);
}

// z = x^2 / (2 r), x in [0, 1], y in [0, 1], as a quadratic B-spline in x with an interior
// knot at 0.5 (x = u; z coefficients are the blossom values of u^2 / (2 r)), so the
// quadrature runs on two spans.
BSplineSurface parabolic_cylinder(double r) {
  const double x[4] = {0, 0.25, 0.75, 1};
  const double z[4] = {0, 0, 0.5 / (2 * r), 1 / (2 * r)};
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 4; ++i) {
    points.emplace_back(x[i], 0, z[i]);
    points.emplace_back(x[i], 1, z[i]);
  }
  return BSplineSurface(2, 1, {0, 0, 0, 0.5, 1, 1, 1}, {0, 0, 1, 1}, 4, 2, points);
}

TEST(Fairness, ParabolicCylinderMatchesClosedForms) {
  // Area: int_0^1 sqrt(1 + x^2 / r^2) dx = (r / 2) (s sqrt(1 + s^2) + asinh s), s = 1 / r.
  // Energy: k = (1 / r) (1 + x^2 / r^2)^(-3/2), so int k^2 dA = int (1 / r^2)
  // (1 + x^2 / r^2)^(-5/2) dx = (1 / r) (S - S^3 / 3) with S = 1 / sqrt(1 + r^2) (x = r tan t).
  const double r = 2;
  const double s = 1 / r;
  const double area = 0.5 * r * (s * std::sqrt(1 + s * s) + std::asinh(s));
  const double big_s = 1 / std::sqrt(1 + r * r);
  const double energy = (big_s - big_s * big_s * big_s / 3) / r;
  const FairnessReport report = measure_fairness(set_of(parabolic_cylinder(r)));
  EXPECT_NEAR(report.area, area, 1e-13);
  EXPECT_NEAR(report.thin_plate_energy, energy, 1e-13);
  // |k| is largest at x = 0; the nearest node is the first Gauss node of the first span.
  EXPECT_LT(report.max_abs_curvature, 1 / r);
  EXPECT_GT(report.max_abs_curvature, 0.999 / r);
  EXPECT_EQ(report.max_curvature_patch.value, 0);
  EXPECT_NEAR(report.patches[0].max_u, 0, 0.02);
  // A low order is visibly less accurate: the figure depends on the quadrature, not a constant.
  FairnessOptions coarse;
  coarse.quadrature_order = 1;
  const FairnessReport rough = measure_fairness(set_of(parabolic_cylinder(r)), coarse);
  EXPECT_GT(std::abs(rough.thin_plate_energy - energy), 1e-6);
}

TEST(Fairness, SumsPatchesInOrder) {
  PatchSet set = set_of(parabolic_cylinder(2));
  set.patches.push_back(testing::patch_of(parabolic_cylinder(0.5)));
  const FairnessReport report = measure_fairness(set);
  ASSERT_EQ(report.patches.size(), 2u);
  EXPECT_EQ(report.area, report.patches[0].area + report.patches[1].area);
  EXPECT_EQ(report.thin_plate_energy,
            report.patches[0].thin_plate_energy + report.patches[1].thin_plate_energy);
  EXPECT_EQ(report.max_curvature_patch.value, 1);  // the tighter cylinder
}

TEST(Fairness, RejectsBadOrderAndEmptyPatch) {
  FairnessOptions options;
  options.quadrature_order = 0;
  EXPECT_THROW(measure_fairness(set_of(parabolic_cylinder(2)), options), InputError);
  PatchSet empty;
  empty.patches.emplace_back();
  EXPECT_THROW(measure_fairness(empty), InputError);
}

}  // namespace
}  // namespace meshspline
