// Bicubic approximations of patches (surface_approximation.hpp): a bicubic of the same knots is
// reproduced, the distance from a degree-5 patch falls as the spans grow (fourth order), the
// corners' tangent planes are kept, and a side traversed backwards gets the same fit.
#include "spline/surface_approximation.hpp"

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <cmath>
#include <vector>

#include "expect_input_error.hpp"
#include "meshspline/bspline_surface.hpp"

namespace meshspline::spline {
namespace {

using Eigen::Vector3d;

// A curved degree-5 Bezier patch on [0, 2] x [0, 1].
BSplineSurface quintic() {
  std::vector<double> knots_u(6, 0.0), knots_v(6, 0.0);
  knots_u.insert(knots_u.end(), 6, 2.0);
  knots_v.insert(knots_v.end(), 6, 1.0);
  std::vector<Vector3d> points;
  for (int i = 0; i <= 5; ++i)
    for (int j = 0; j <= 5; ++j)
      points.emplace_back(0.4 * i, 0.2 * j, 0.3 * std::sin(1.3 * i + 0.7 * j) + 0.05 * i * j);
  return BSplineSurface(5, 5, knots_u, knots_v, 6, 6, points);
}

double largest_distance(const BSplineSurface& a, const BSplineSurface& b) {
  double largest = 0;
  for (int i = 0; i <= 40; ++i)
    for (int j = 0; j <= 40; ++j) {
      const double u = a.u_start() + (a.u_end() - a.u_start()) * i / 40;
      const double v = a.v_start() + (a.v_end() - a.v_start()) * j / 40;
      largest = std::max(largest, (a.evaluate(u, v) - b.evaluate(u, v)).norm());
    }
  return largest;
}

TEST(SurfaceApproximation, ReproducesABicubicOfItsKnots) {
  const BSplineSurface fit = approximate_surface(quintic(), 3);
  const BSplineSurface again = approximate_surface(fit, 3);
  ASSERT_EQ(again.control_points().size(), 36u);
  for (std::size_t k = 0; k < 36; ++k)
    EXPECT_LT((again.control_points()[k] - fit.control_points()[k]).norm(), 1e-13) << k;
}

TEST(SurfaceApproximation, DistanceFallsToFourthOrder) {
  const BSplineSurface s = quintic();
  double previous = largest_distance(approximate_surface(s, 1), s);
  for (const int spans : {2, 4, 8, 16}) {
    const double distance = largest_distance(approximate_surface(s, spans), s);
    EXPECT_LT(distance, previous / 8) << spans;  // h^4 would give 1/16
    previous = distance;
  }
}

TEST(SurfaceApproximation, CornersKeepTheirTangentPlanes) {
  const BSplineSurface s = quintic(), fit = approximate_surface(s, 2);
  for (const double u : {s.u_start(), s.u_end()}) {
    for (const double v : {s.v_start(), s.v_end()}) {
      const SurfacePartials a = s.derivatives(u, v, 1, 1), b = fit.derivatives(u, v, 1, 1);
      EXPECT_LT((a(0, 0) - b(0, 0)).norm(), 1e-14);
      EXPECT_LT((a(1, 0) - b(1, 0)).norm(), 1e-13);
      EXPECT_LT((a(0, 1) - b(0, 1)).norm(), 1e-13);
    }
  }
}

TEST(SurfaceApproximation, ASideBackwardsGetsTheSameFit) {
  const BSplineSurface s = quintic();
  std::vector<Vector3d> mirrored;
  for (int i = 5; i >= 0; --i)
    for (int j = 0; j <= 5; ++j) mirrored.push_back(s.control_point(i, j));
  const BSplineSurface backwards(5, 5, s.knots_u(), s.knots_v(), 6, 6, mirrored);
  const BSplineSurface a = approximate_surface(s, 4), b = approximate_surface(backwards, 4);
  const int n = a.count_u();
  for (int i = 0; i < n; ++i) {
    EXPECT_LT((a.control_point(i, 0) - b.control_point(n - 1 - i, 0)).norm(), 1e-14) << i;
    EXPECT_LT((a.control_point(i, n - 1) - b.control_point(n - 1 - i, n - 1)).norm(), 1e-14) << i;
  }
}

TEST(SurfaceApproximation, SpansOutOfRangeAreRefused) {
  testing::expect_input_error([] { approximate_surface(quintic(), 0); }, "1 to 16 spans");
  testing::expect_input_error([] { approximate_surface(quintic(), 17); }, "not 17");
}

}  // namespace
}  // namespace meshspline::spline
