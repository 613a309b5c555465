#include "spline/appendix_e.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>
#include <vector>

namespace meshspline::spline {
namespace {

template <int Dim>
Eigen::Matrix<double, Dim, 1> random_point(std::mt19937& rng) {
  std::uniform_real_distribution<double> coordinate(-2.0, 2.0);
  Eigen::Matrix<double, Dim, 1> point;
  for (int i = 0; i < Dim; ++i) point(i) = coordinate(rng);
  return point;
}

// One-sided second-order finite differences at the domain ends, from curve values only:
// f'(0) ~ (-3 f(0) + 4 f(h) - f(2h)) / 2h with h = 1e-5 (truncation h^2/3 |f'''| < 1e-7 for
// these cubics, rounding ~ 1e-11), f''(0) ~ (2 f(0) - 5 f(h) + 4 f(2h) - f(3h)) / h^2 with
// h = 1e-3 (exact for cubics up to rounding ~ 12e-16 |f| / h^2 < 1e-8); mirrored at t = 1.
template <int Dim>
struct EndDifferences {
  Eigen::Matrix<double, Dim, 1> first0, second0, first1, second1;
};

template <int Dim>
EndDifferences<Dim> end_differences(const BSplineCurve<Dim>& c) {
  auto f = [&](double t) { return c.evaluate(t); };
  EndDifferences<Dim> d;
  double h = 1e-5;
  d.first0 = (-3.0 * f(0.0) + 4.0 * f(h) - f(2.0 * h)) / (2.0 * h);
  d.first1 = (3.0 * f(1.0) - 4.0 * f(1.0 - h) + f(1.0 - 2.0 * h)) / (2.0 * h);
  h = 1e-3;
  d.second0 = (2.0 * f(0.0) - 5.0 * f(h) + 4.0 * f(2.0 * h) - f(3.0 * h)) / (h * h);
  d.second1 =
      (2.0 * f(1.0) - 5.0 * f(1.0 - h) + 4.0 * f(1.0 - 2.0 * h) - f(1.0 - 3.0 * h)) / (h * h);
  return d;
}
// Checks c's derivatives of order k = 0..expected0.size() - 1 at t = 0 and t = 1 and returns
// the largest error relative to the size of the k-th derivative a cubic with these control
// points can have on spans of length `span`: max |c_i| 3!/(3-k)! / span^k (what rounding scales
// with).
template <int Dim>
double relative_end_error(const BSplineCurve<Dim>& c,
                          const std::vector<Eigen::Matrix<double, Dim, 1>>& expected0,
                          const std::vector<Eigen::Matrix<double, Dim, 1>>& expected1,
                          double span) {
  double size = 0.0;
  for (const auto& point : c.control_points()) size = std::max(size, point.norm());
  const int order = static_cast<int>(expected0.size()) - 1;
  const auto at0 = c.derivatives(0.0, order);
  const auto at1 = c.derivatives(1.0, order);
  double worst = 0.0;
  double scale = size;
  for (int k = 0; k <= order; ++k) {
    const double error0 = (at0[k] - expected0[k]).norm() / scale;
    const double error1 = (at1[k] - expected1[k]).norm() / scale;
    EXPECT_LT(error0, 1e-14) << "order " << k << " at t = 0";
    EXPECT_LT(error1, 1e-14) << "order " << k << " at t = 1";
    worst = std::max({worst, error0, error1});
    scale *= (3 - k) / span;
  }
  return worst;
}

template <int Dim>
void check_bspline_end_jets(std::mt19937& rng, double& worst_kernel) {
  const auto v0 = random_point<Dim>(rng), d0 = random_point<Dim>(rng), e0 = random_point<Dim>(rng),
             v1 = random_point<Dim>(rng), d1 = random_point<Dim>(rng), e1 = random_point<Dim>(rng);
  const BSplineCurve<Dim> c = bspline_from_end_jets<Dim>(v0, d0, e0, v1, d1, e1);
  ASSERT_EQ(c.degree(), 3);
  ASSERT_EQ(c.control_points().size(), 6u);
  EXPECT_EQ(c.knots(),
            (std::vector<double>{0.0, 0.0, 0.0, 0.0, 1.0 / 3.0, 2.0 / 3.0, 1.0, 1.0, 1.0, 1.0}));

  worst_kernel =
      std::max(worst_kernel, relative_end_error<Dim>(c, {v0, d0, e0}, {v1, -d1, e1}, 1.0 / 3.0));

  const EndDifferences<Dim> fd = end_differences(c);
  EXPECT_LT((fd.first0 - d0).norm(), 1e-6);
  EXPECT_LT((fd.second0 - e0).norm(), 1e-6);
  EXPECT_LT((fd.first1 + d1).norm(), 1e-6);
  EXPECT_LT((fd.second1 - e1).norm(), 1e-6);
}

// Appendix E operator BSpline: c(0) = v0, c'(0) = d0, c''(0) = e0, c(1) = v1, c'(1) = -d1,
// c''(1) = e1 (not d1 as printed), by the kernel's derivatives and by finite differences.
TEST(AppendixE, BSplineMatchesEndJets) {
  std::mt19937 rng(7);
  double worst = 0.0;
  for (int trial = 0; trial < 20; ++trial) {
    check_bspline_end_jets<1>(rng, worst);
    check_bspline_end_jets<2>(rng, worst);
    check_bspline_end_jets<3>(rng, worst);
  }
  std::cout << "[ measure ] Appendix E BSpline, max relative end-jet error by kernel derivatives: "
            << worst << "\n";
}

// The printed "c''(1) = d1" is a typo: with e1 != d1 the curve's second derivative is e1.
TEST(AppendixE, BSplineSecondDerivativeAtEndIsE1NotD1) {
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  const Eigen::Vector3d d1(1.0, 0.0, 0.0), e1(0.0, 5.0, 0.0);
  const Curve3 c = bspline_from_end_jets<3>(zero, zero, zero, zero, d1, e1);
  const Eigen::Vector3d second = c.derivatives(1.0, 2)[2];
  EXPECT_LT((second - e1).norm(), 1e-13);
  EXPECT_GT((second - d1).norm(), 1.0);
}

template <int Dim>
void check_bezier_end_tangents(std::mt19937& rng, double& worst_kernel) {
  const auto v0 = random_point<Dim>(rng), d0 = random_point<Dim>(rng), v1 = random_point<Dim>(rng),
             d1 = random_point<Dim>(rng);
  const BSplineCurve<Dim> b = bezier_from_end_tangents<Dim>(v0, d0, v1, d1);
  ASSERT_EQ(b.degree(), 3);
  EXPECT_EQ(b.knots(), (std::vector<double>{0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0}));
  worst_kernel = std::max(worst_kernel, relative_end_error<Dim>(b, {v0, d0}, {v1, -d1}, 1.0));
  const EndDifferences<Dim> fd = end_differences(b);
  EXPECT_LT((fd.first0 - d0).norm(), 1e-6);
  EXPECT_LT((fd.first1 + d1).norm(), 1e-6);
}

// Appendix E operator Bezier: b(0) = v0, b'(0) = d0, b(1) = v1, b'(1) = -d1.
TEST(AppendixE, BezierMatchesEndTangents) {
  std::mt19937 rng(11);
  double worst = 0.0;
  for (int trial = 0; trial < 20; ++trial) {
    check_bezier_end_tangents<1>(rng, worst);
    check_bezier_end_tangents<2>(rng, worst);
    check_bezier_end_tangents<3>(rng, worst);
  }
  std::cout
      << "[ measure ] Appendix E Bezier, max relative end-tangent error by kernel derivatives: "
      << worst << "\n";
}

TEST(AppendixE, ScalarBezierOverloadEqualsDimOne) {
  const ScalarCurve p = bezier_from_end_tangents(0.5, -1.25, 2.0, 0.75);
  const auto at0 = p.derivatives(0.0, 1);
  const auto at1 = p.derivatives(1.0, 1);
  EXPECT_NEAR(at0[0](0), 0.5, 1e-15);
  EXPECT_NEAR(at0[1](0), -1.25, 1e-14);
  EXPECT_NEAR(at1[0](0), 2.0, 1e-15);
  EXPECT_NEAR(at1[1](0), -0.75, 1e-14);
}

}  // namespace
}  // namespace meshspline::spline
