#include "spline/piecewise_bezier.hpp"

#include <gtest/gtest.h>

#include <iostream>
#include <random>
#include <vector>

#include "meshspline/error.hpp"
#include "spline/basis.hpp"
#include "spline/bezier_curve.hpp"
#include "spline/compatible_curves.hpp"
#include "spline/curve_comparison.hpp"
#include "spline/derivative_curve.hpp"
#include "spline/knot_insertion.hpp"

namespace meshspline::spline {
namespace {

using testing::comparison_parameters;
using testing::max_relative_difference;
using testing::random_curve;
using testing::random_knot_vector;

template <int Dim>
BSplineCurve<Dim> to_curve(const PiecewiseBezier& pieces) {
  return spline::to_curve<Dim>(to_coefficient_spline(pieces));
}

// Random curves of degrees 0..9 with up to 4 interior knots of any multiplicity up to degree + 1
// (discontinuous), clamped or not.
template <int Dim>
std::vector<BSplineCurve<Dim>> random_curves(std::mt19937& rng, double start = 0.0,
                                             double end = 1.0) {
  std::vector<BSplineCurve<Dim>> curves;
  for (int p = 0; p <= 9; ++p) {
    for (bool clamped_ends : {true, false}) {
      for (int interior = 0; interior <= 4; interior += 2) {
        curves.push_back(random_curve<Dim>(
            p, random_knot_vector(p, start, end, interior, p + 1, clamped_ends, rng), rng));
      }
    }
  }
  return curves;
}

TEST(PiecewiseBezier, PiecesAreThePolynomialsOfTheSpans) {
  std::mt19937 rng(7);
  double largest = 0.0;
  for (const Curve3& curve : random_curves<3>(rng)) {
    const PiecewiseBezier pieces = to_piecewise_bezier(curve);
    ASSERT_EQ(pieces.smoothness.size(), pieces.breaks.size() - 2);
    for (int j = 0; j < pieces.piece_count(); ++j) {
      const double a = pieces.breaks[j], b = pieces.breaks[j + 1];
      std::vector<Eigen::Vector3d> points;
      for (int k = 0; k <= pieces.degree; ++k) points.push_back(pieces.piece(j).row(k));
      const BezierCurve<3> bezier(points, a, b);
      for (double s : {0.0, 0.3, 0.5, 1.0}) {
        const double t = a + s * (b - a);
        // The span [a, b) of the B-spline, its left limit at b.
        const auto expected =
            curve.derivatives(t, 2, s == 1.0 ? KnotSide::kLeft : KnotSide::kRight);
        const auto actual = bezier.derivatives(t, 2);
        for (int k = 0; k <= 2; ++k) {
          largest = std::max(largest, (expected[k] - actual[k]).norm() /
                                          (1.0 + testing::derivative_rounding_scale(curve, k)));
        }
      }
    }
  }
  std::cout << "pieces vs B-spline: max relative difference (orders 0..2) " << largest << '\n';
  EXPECT_LT(largest, 1e-13);
}

TEST(PiecewiseBezier, BackToTheClampedBSpline) {
  std::mt19937 rng(11);
  double largest = 0.0;
  for (const Curve3& curve : random_curves<3>(rng)) {
    const Curve3 back = to_curve<3>(to_piecewise_bezier(curve));
    const Curve3 reference = clamped(curve);
    // The knots of the domain, with their multiplicities: the same space.
    ASSERT_EQ(back.knots(), reference.knots());
    for (std::size_t i = 0; i < back.control_points().size(); ++i) {
      largest =
          std::max(largest, (back.control_points()[i] - reference.control_points()[i]).norm());
    }
  }
  std::cout << "B-spline -> pieces -> B-spline: max control point difference " << largest << '\n';
  EXPECT_LT(largest, 1e-12);
}

TEST(PiecewiseBezier, ElevationAndRefinementAreExact) {
  std::mt19937 rng(13);
  double largest = 0.0;
  for (const Curve3& a : random_curves<3>(rng)) {
    const std::vector<double> parameters = comparison_parameters(a, a, 50, rng);
    // Elevated by 3, every piece split in half: the same curve.
    PiecewiseBezier pieces = elevated(to_piecewise_bezier(a), a.degree() + 3);
    std::vector<double> breaks = pieces.breaks;
    for (int j = 0; j < pieces.piece_count(); ++j) {
      breaks.push_back(0.5 * (pieces.breaks[j] + pieces.breaks[j + 1]));
    }
    std::sort(breaks.begin(), breaks.end());
    pieces = refined(pieces, breaks);
    EXPECT_EQ(pieces.breaks, breaks);
    largest = std::max(largest, max_relative_difference(to_curve<3>(pieces), a, parameters, 3));
  }
  std::cout << "elevation, refinement: max relative difference " << largest << '\n';
  EXPECT_LT(largest, 1e-12);
}

TEST(PiecewiseBezier, ProductIsPointwise) {
  std::mt19937 rng(17);
  const std::vector<ScalarCurve> f = random_curves<1>(rng);
  const std::vector<Curve3> g = random_curves<3>(rng);
  double largest = 0.0;
  for (std::size_t c = 0; c < f.size(); ++c) {
    const Curve3& gc = g[(c * 7) % g.size()];
    if (f[c].degree() + gc.degree() > kMaxDegree) continue;
    const Curve3 fg = to_curve<3>(product(to_piecewise_bezier(f[c]), to_piecewise_bezier(gc)));
    for (double t : comparison_parameters(gc, gc, 50, rng)) {
      for (KnotSide side : {KnotSide::kRight, KnotSide::kLeft}) {
        const double value = f[c].evaluate(t, side)[0];
        const Eigen::Vector3d expected = value * gc.evaluate(t, side);
        largest = std::max(largest, (fg.evaluate(t, side) - expected).norm() /
                                        (1.0 + std::abs(value) * gc.evaluate(t, side).norm()));
      }
    }
  }
  std::cout << "product: max relative difference from f(t) g(t) " << largest << '\n';
  EXPECT_LT(largest, 1e-13);
}

TEST(PiecewiseBezier, RejectsDifferentDomains) {
  std::mt19937 rng(19);
  const Curve3 a = random_curve<3>(3, random_knot_vector(3, 0.0, 1.0, 2, 1, true, rng), rng);
  const Curve3 b = random_curve<3>(3, random_knot_vector(3, 0.0, 2.0, 2, 1, true, rng), rng);
  EXPECT_THROW(product(to_piecewise_bezier(a), to_piecewise_bezier(b)), InputError);
}

}  // namespace
}  // namespace meshspline::spline
