#include "spline/reversed_curve.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <utility>
#include <vector>

#include "spline/curve_comparison.hpp"

namespace meshspline::spline {
namespace {

using testing::derivative_rounding_scale;
using testing::random_curve;
using testing::random_knot_vector;

// R^(k)(t) = (-1)^k C^(k)(a + b - t), with the knot sides swapped.
TEST(ReversedCurve, TraversesTheCurveBackwards) {
  std::mt19937 rng(131);
  for (int degree : {0, 1, 3, 6, 9}) {
    for (bool clamped_ends : {true, false}) {
      const Curve3 curve = random_curve<3>(
          degree, random_knot_vector(degree, 0.1, 0.7, 3, degree + 1, clamped_ends, rng), rng);
      const Curve3 backwards = reversed(curve);
      EXPECT_EQ(backwards.domain_start(), curve.domain_start());
      EXPECT_EQ(backwards.domain_end(), curve.domain_end());
      const double a = curve.domain_start();
      const double b = curve.domain_end();
      // Pairs (t in the reversed curve, a + b - t in the curve). Knots pair by index, so
      // that a knot where the curve jumps is hit exactly on both sides.
      std::vector<std::pair<double, double>> parameters = {{a, b}, {b, a}};
      std::uniform_real_distribution<double> inside(a, b);
      for (int s = 0; s < 30; ++s) {
        const double t = inside(rng);
        parameters.emplace_back(t, (a + b) - t);
      }
      const std::size_t m = curve.knots().size();
      for (std::size_t i = 0; i < m; ++i) {
        const double knot = curve.knots()[i];
        if (knot > a && knot < b) parameters.emplace_back(backwards.knots()[m - 1 - i], knot);
      }
      for (const auto& [t, mirror] : parameters) {
        for (KnotSide side : {KnotSide::kRight, KnotSide::kLeft}) {
          const KnotSide mirrored = side == KnotSide::kRight ? KnotSide::kLeft : KnotSide::kRight;
          const auto dr = backwards.derivatives(t, 4, side);
          const auto dc = curve.derivatives(mirror, 4, mirrored);
          for (int k = 0; k <= 4; ++k) {
            const double sign = k % 2 == 0 ? 1.0 : -1.0;
            EXPECT_LT((dr[k] - sign * dc[k]).norm(),
                      1e-13 * (1.0 + dc[k].norm() + derivative_rounding_scale(curve, k)))
                << "degree " << degree << " order " << k << " t " << t;
          }
        }
      }
    }
  }
}

}  // namespace
}  // namespace meshspline::spline
