// Closed-form distances to analytic surfaces, and the sampled accuracy of patches.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/test_patches.hpp"
#include "meshspline/distance.hpp"
#include "meshspline/error.hpp"

namespace meshspline {
namespace {

using Vec = Eigen::Vector3d;

TEST(AnalyticSurface, DistancesAtKnownOffsets) {
  const Vec c(1, -2, 0.5);
  const Vec dir = Vec(1, 2, -2) / 3.0;
  EXPECT_NEAR(distance_to(Sphere{c, 2}, c + 2.25 * dir), 0.25, 1e-15);
  EXPECT_NEAR(distance_to(Sphere{c, 2}, c + 1.5 * dir), 0.5, 1e-15);
  // Torus about z through c, R = 3, r = 1: outer equator, top circle, centre and an axis point.
  const Torus torus{c, Vec(0, 0, 2), 3, 1};
  EXPECT_NEAR(distance_to(torus, c + Vec(4.5, 0, 0)), 0.5, 1e-15);
  EXPECT_NEAR(distance_to(torus, c + Vec(0, 3, 1.25)), 0.25, 1e-15);
  EXPECT_NEAR(distance_to(torus, c), 2, 1e-15);
  EXPECT_NEAR(distance_to(torus, c + Vec(0, 0, 4)), 5 - 1, 1e-15);
  const Cylinder cylinder{c, Vec(0, 3, 0), 0.5};
  EXPECT_NEAR(distance_to(cylinder, c + Vec(0.6, 10, 0.8)), 0.5, 1e-15);
  const Plane plane{c, Vec(0, 0, 5)};
  EXPECT_NEAR(distance_to(plane, c + Vec(7, 8, -0.125)), 0.125, 1e-15);
}

TEST(AnalyticSurface, RejectsInvalidShapes) {
  EXPECT_THROW(validate(Sphere{Vec::Zero(), 0}), InputError);
  EXPECT_THROW(validate(Torus{Vec::Zero(), Vec::UnitZ(), 1, 2}), InputError);
  EXPECT_THROW(validate(Cylinder{Vec::Zero(), Vec::Zero(), 1}), InputError);
  EXPECT_THROW(validate(Plane{Vec(NAN, 0, 0), Vec::UnitZ()}), InputError);
}

PatchSet set_of(const BSplineSurface& surface) {
  PatchSet set;
  set.patches.push_back(testing::patch_of(surface));
  return set;
}

TEST(Distance, TiltedPlaneAgainstPlaneHasClosedFormMaxAndRms) {
  // z = c x over [0, 1]^2 against z = 0: d = c x, so max = c and rms = c / sqrt(3).
  const double c = 0.2;
  const BSplineSurface tilted =
      testing::bezier_patch({{Vec(0, 0, 0), Vec(0, 1, 0)}, {Vec(1, 0, c), Vec(1, 1, c)}});
  const DistanceReport report = measure_distance(set_of(tilted), Plane{});
  EXPECT_NEAR(report.max_abs, c, 1e-15);
  EXPECT_NEAR(report.rms_abs, c / std::sqrt(3.0), 1e-15);
  EXPECT_NEAR(report.size, std::sqrt(2 + c * c), 1e-15);
  EXPECT_EQ(report.worst_u, 1.0);
  EXPECT_EQ(report.samples, 9 * 9);
}

TEST(Distance, TangentPlaneAgainstSphereMatchesIndependentIntegration) {
  // The plane z = r over [-a, a]^2 against the sphere of radius r about 0:
  // d = sqrt(r^2 + x^2 + y^2) - r, largest at the corners.
  const double r = 1, a = 0.5;
  const BSplineSurface plane =
      testing::bezier_patch({{Vec(-a, -a, r), Vec(-a, a, r)}, {Vec(a, -a, r), Vec(a, a, r)}});
  const DistanceReport report = measure_distance(set_of(plane), Sphere{Vec::Zero(), r});
  EXPECT_NEAR(report.max_abs, std::sqrt(r * r + 2 * a * a) - r, 1e-15);
  EXPECT_EQ(report.size, r);
  EXPECT_EQ(report.max_rel, report.max_abs / r);
  // Composite Simpson rule on a 400 x 400 grid, independent of the Gauss nodes.
  const int n = 400;
  double sum = 0;
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j <= n; ++j) {
      const double x = -a + 2 * a * i / n, y = -a + 2 * a * j / n;
      const double wi = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
      const double wj = (j == 0 || j == n) ? 1 : (j % 2 ? 4 : 2);
      const double d = std::sqrt(r * r + x * x + y * y) - r;
      sum += wi * wj * d * d;
    }
  }
  const double h = 2 * a / n;
  const double mean_square = sum * h * h / 9 / (4 * a * a);
  EXPECT_NEAR(report.rms_abs, std::sqrt(mean_square), 1e-10);
}

TEST(Distance, RejectsBadSampling) {
  DistanceOptions options;
  options.samples_per_span = 0;
  const BSplineSurface plane =
      testing::bezier_patch({{Vec(0, 0, 0), Vec(0, 1, 0)}, {Vec(1, 0, 0), Vec(1, 1, 0)}});
  EXPECT_THROW(measure_distance(set_of(plane), Plane{}, options), InputError);
  EXPECT_THROW(measure_distance(set_of(plane), Sphere{Vec::Zero(), -1}), InputError);
}

}  // namespace
}  // namespace meshspline
