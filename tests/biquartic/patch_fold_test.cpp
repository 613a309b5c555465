// find_fold on patches with a known Jacobian: X = (u, y(v), 0) has S_u x S_v = (0, 0, y'(v)).
#include <gtest/gtest.h>

#include <cmath>

#include "biquartic/patch_fold.hpp"

namespace meshspline::biquartic {
namespace {

// Sides whose normals are the constant (0, 0, 1) (the curves do not enter the check).
PatchBoundaryCurves flat_sides() {
  const Eigen::Vector3d z(0, 0, 1), zero = Eigen::Vector3d::Zero();
  const BoundaryCurve side{{zero, zero, zero, zero}, {z, z, zero, zero}};
  return {side, side, side, side};
}

// Degree (1, 3): x = u and y = the cubic with Bezier ordinates b in v.
spline::BezierSurface plane_patch(const std::array<double, 4>& b) {
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i <= 1; ++i)
    for (int j = 0; j <= 3; ++j) points.emplace_back(i, b[j], 0);
  return spline::BezierSurface(1, 3, points);
}

TEST(PatchFold, AParametrizationThatRunsBackFolds) {
  // y = v - 3 v^2 + 2 v^3: y' = 1 - 6 v + 6 v^2 < 0 on (0.211, 0.789), where the normal is
  // (0, 0, -1) against the sides' (0, 0, 1).
  const std::optional<PatchFold> fold =
      find_fold(plane_patch({0, 1.0 / 3, -1.0 / 3, 0}), flat_sides());
  ASSERT_TRUE(fold.has_value());
  EXPECT_GT(fold->v, 0.5 - std::sqrt(3.0) / 6);
  EXPECT_LT(fold->v, 0.5 + std::sqrt(3.0) / 6);
  EXPECT_NEAR(fold->cosine, -1, 1e-12);
}

TEST(PatchFold, AMonotoneParametrizationDoesNot) {
  // y = v (equally spaced ordinates)
  EXPECT_FALSE(find_fold(plane_patch({0, 1.0 / 3, 2.0 / 3, 1}), flat_sides()).has_value());
}

TEST(PatchFold, NormalsAgainstTheSurfaceFold) {
  PatchBoundaryCurves sides = flat_sides();
  for (BoundaryCurve* side : {&sides.south, &sides.east, &sides.north, &sides.west}) {
    side->normal.n0 = -side->normal.n0;
    side->normal.n1 = -side->normal.n1;
  }
  EXPECT_TRUE(find_fold(plane_patch({0, 1.0 / 3, 2.0 / 3, 1}), sides).has_value());
}

}  // namespace
}  // namespace meshspline::biquartic
