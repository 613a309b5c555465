// hermite_spline: the end jets are met (checked by evaluating the B-spline), the curve is
// C^(2m-2) across its interior knots, and its knots survive reversal t -> 1 - t exactly.
#include "coons/hermite_spline.hpp"

#include <gtest/gtest.h>

#include <random>

namespace meshspline::coons {
namespace {

using Eigen::Vector3d;

std::vector<Vector3d> random_jet(int length, std::mt19937& rng) {
  std::uniform_real_distribution<double> value(-2.0, 2.0);
  std::vector<Vector3d> jet;
  for (int k = 0; k < length; ++k) jet.emplace_back(value(rng), value(rng), value(rng));
  return jet;
}

TEST(HermiteSpline, MeetsTheEndJetsAndIsSmoothAtTheInteriorKnots) {
  std::mt19937 rng(7);
  for (int m = 1; m <= 5; ++m) {
    const std::vector<Vector3d> jet0 = random_jet(m + 1, rng), jet1 = random_jet(m + 1, rng);
    const Curve3 curve = hermite_spline(jet0, jet1);
    EXPECT_EQ(curve.degree(), 2 * m - 1);
    const std::vector<Vector3d> at0 = curve.derivatives(0.0, m);
    const std::vector<Vector3d> at1 = curve.derivatives(1.0, m, KnotSide::kLeft);
    for (int k = 0; k <= m; ++k) {
      const double scale = std::pow(3.0 * (2 * m - 1), k);  // derivative growth per order
      EXPECT_LE((at0[k] - jet0[k]).norm(), 1e-12 * scale) << "m " << m << " order " << k;
      EXPECT_LE((at1[k] - jet1[k]).norm(), 1e-12 * scale) << "m " << m << " order " << k;
    }
    for (const double knot : {1.0 - 2.0 / 3.0, 2.0 / 3.0}) {
      const std::vector<Vector3d> left = curve.derivatives(knot, 2 * m - 1, KnotSide::kLeft);
      const std::vector<Vector3d> right = curve.derivatives(knot, 2 * m - 1, KnotSide::kRight);
      for (int k = 0; k <= 2 * m - 2; ++k) {
        EXPECT_LE((left[k] - right[k]).norm(), 1e-9 * (1.0 + right[k].norm())) << k;
      }
      if (m >= 2) {
        EXPECT_GT((left[2 * m - 1] - right[2 * m - 1]).norm(), 1e-6);
      }
    }
    for (const double knot : curve.knots()) {
      bool mirrored = false;
      for (const double other : curve.knots()) mirrored = mirrored || other == 1.0 - knot;
      EXPECT_TRUE(mirrored) << knot;
    }
  }
}

TEST(HermiteSpline, RefusesJetsOfDifferentLengths) {
  EXPECT_THROW(hermite_spline<3>({Vector3d::Zero(), Vector3d::Zero()}, {Vector3d::Zero()}),
               InputError);
  EXPECT_THROW(hermite_spline<3>({Vector3d::Zero()}, {Vector3d::Zero()}), InputError);
}

}  // namespace
}  // namespace meshspline::coons
