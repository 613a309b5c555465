// The inner control points of a patch chosen for fairness (interior_fairing.hpp): a cubic
// surface is reproduced (its fourth derivatives vanish, so it minimizes the energy for its own
// outer bands), and a bump pushed into it is taken out again, in the G2 patches' space (band 3)
// and in the g1 patches' (degree 6, knots 1/3 and 2/3 of multiplicity 5, band 2).
#include "spline/interior_fairing.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <tuple>
#include <vector>

#include "meshspline/bspline_surface.hpp"

namespace meshspline::spline {
namespace {

// The blossom of t^k at the knots of control point i (degree p): the elementary symmetric
// polynomial of degree k of t[i + 1], ..., t[i + p], over C(p, k).
double power_blossom(const std::vector<double>& t, int p, int i, int k) {
  std::vector<double> e(k + 1, 0.0);
  e[0] = 1;
  for (int j = 1; j <= p; ++j) {
    for (int m = k; m >= 1; --m) e[m] += t[i + j] * e[m - 1];
  }
  double binomial = 1;
  for (int m = 1; m <= k; ++m) binomial = binomial * (p - m + 1) / m;
  return e[k] / binomial;
}

// Degree p on [0, 1] with the knots 1/3 and 2/3 of multiplicity m.
std::vector<double> knots(int p, int m) {
  std::vector<double> t(p + 1, 0.0);
  t.insert(t.end(), m, 1.0 / 3);
  t.insert(t.end(), m, 2.0 / 3);
  t.insert(t.end(), p + 1, 1.0);
  return t;
}

// S(u, v) = (2 u, v, u^3 - 2 u v^2 + v^3 / 2 + u v) in the space of degree p, multiplicity m:
// |S_u| = 2 |S_v| on the sides, so the fairing for the aspect ratio 2 is used.
BSplineSurface cubic_patch(int p, int m) {
  const std::vector<double> t = knots(p, m);
  const int count = static_cast<int>(t.size()) - p - 1;
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < count; ++i) {
    for (int j = 0; j < count; ++j) {
      const auto u = [&](int k) { return power_blossom(t, p, i, k); };
      const auto v = [&](int k) { return power_blossom(t, p, j, k); };
      points.emplace_back(2 * u(1), v(1), u(3) - 2 * u(1) * v(2) + v(3) / 2 + u(1) * v(1));
    }
  }
  return BSplineSurface(p, p, t, t, count, count, points);
}

BSplineSurface with_bump(const BSplineSurface& s) {
  std::vector<Eigen::Vector3d> points = s.control_points();
  const int n = s.count_u();
  for (int i = n / 3; i < n - n / 3; ++i) {
    for (int j = n / 2 - 2; j < n / 2 + 2; ++j) points[i * n + j].z() += 0.3;
  }
  return BSplineSurface(s.degree_u(), s.degree_v(), s.knots_u(), s.knots_v(), s.count_u(),
                        s.count_v(), points);
}

double largest_difference(const BSplineSurface& a, const BSplineSurface& b) {
  double largest = 0;
  for (std::size_t k = 0; k < a.control_points().size(); ++k)
    largest = std::max(largest, (a.control_points()[k] - b.control_points()[k]).norm());
  return largest;
}

TEST(InteriorFairing, ACubicSurfaceIsReproducedAndABumpTakenOut) {
  // The energy's Gram matrix over the inner points of the degree-11 space is ill-conditioned
  // (long double solves gain a factor 10 at most, so the rounding of its entries decides): the
  // inner points come out within 2e-9 of the cubic's there (2e-8 for aspect ratios up to 8), and
  // within 1e-13 for degree 6.
  for (const auto& [degree, multiplicity, band, tolerance] :
       {std::tuple(11, 9, 3, 1e-8), std::tuple(6, 5, 2, 1e-12)}) {
    const BSplineSurface cubic = cubic_patch(degree, multiplicity);
    EXPECT_NEAR(cubic.evaluate(0.4, 0.7).z(), 0.064 - 0.392 + 0.1715 + 0.28, 1e-13);
    const BSplineSurface bumped = with_bump(cubic);
    EXPECT_GT(largest_difference(bumped, cubic), 0.1);
    EXPECT_LT(largest_difference(faired_interior(bumped, band), cubic), tolerance) << degree;
    EXPECT_LT(largest_difference(faired_interior(cubic, band), cubic), tolerance) << degree;
    // With every row in a band nothing is free.
    EXPECT_EQ(faired_interior(bumped, (cubic.count_u() + 1) / 2).control_points(),
              bumped.control_points());
  }
}

}  // namespace
}  // namespace meshspline::spline
