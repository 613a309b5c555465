#include "spline/bezier_pieces.hpp"

#include <gtest/gtest.h>

#include <iostream>
#include <random>
#include <set>
#include <vector>

#include "spline/curve_comparison.hpp"

namespace meshspline::spline {
namespace {

using testing::derivative_rounding_scale;
using testing::random_curve;
using testing::random_knot_vector;

// One piece per distinct span, covering the domain in order; each piece's Bernstein form
// equals the curve on its interval (including the one-sided values at its ends).
TEST(BezierPieces, PiecesReproduceTheCurveSpanBySpan) {
  std::mt19937 rng(91);
  double max_error = 0.0;
  for (int degree : {0, 1, 2, 3, 6, 9}) {
    for (bool clamped_ends : {true, false}) {
      const Curve3 curve = random_curve<3>(
          degree, random_knot_vector(degree, -1.0, 1.0, 4, degree + 1, clamped_ends, rng), rng);
      const auto pieces = to_bezier_pieces(curve);
      std::set<double> breaks;
      for (double knot : curve.knots()) {
        if (knot >= -1.0 && knot <= 1.0) breaks.insert(knot);
      }
      ASSERT_EQ(pieces.size(), breaks.size() - 1);
      auto it = breaks.begin();
      for (const auto& piece : pieces) {
        EXPECT_EQ(piece.degree(), degree);
        EXPECT_EQ(piece.start(), *it);
        EXPECT_EQ(piece.end(), *std::next(it));
        ++it;
        std::uniform_real_distribution<double> inside(piece.start(), piece.end());
        std::vector<std::pair<double, KnotSide>> parameters = {{piece.start(), KnotSide::kRight},
                                                               {piece.end(), KnotSide::kLeft}};
        for (int s = 0; s < 10; ++s) parameters.emplace_back(inside(rng), KnotSide::kRight);
        for (const auto& [t, side] : parameters) {
          const auto dc = curve.derivatives(t, 3, side);
          const auto dp = piece.derivatives(t, 3);
          for (int k = 0; k <= 3; ++k) {
            const double error =
                (dc[k] - dp[k]).norm() / (1.0 + dc[k].norm() + derivative_rounding_scale(curve, k));
            max_error = std::max(max_error, error);
            EXPECT_LT(error, 1e-13) << "degree " << degree << " order " << k << " t " << t;
          }
        }
      }
    }
  }
  std::cout << "Bezier pieces: max relative error " << max_error << "\n";
}

}  // namespace
}  // namespace meshspline::spline
