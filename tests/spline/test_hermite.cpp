#include "spline/hermite.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>
#include <vector>

#include "meshspline/error.hpp"
#include "spline/appendix_e.hpp"

namespace meshspline::spline {
namespace {

// d^j H_k / dt^j at the ends: [k == j] at t = 0 and [k == j + 3] at t = 1, j = 0..2, exactly
// (36 conditions; all coefficients are dyadic or small integers, so no rounding occurs).
TEST(QuinticHermite, EndConditionsHoldExactly) {
  for (int k = 0; k < kQuinticHermiteCount; ++k) {
    for (int j = 0; j < 3; ++j) {
      EXPECT_EQ(quintic_hermite(k, j, 0.0), k == j ? 1.0 : 0.0) << "H" << k << " order " << j;
      EXPECT_EQ(quintic_hermite(k, j, 1.0), k == j + 3 ? 1.0 : 0.0) << "H" << k << " order " << j;
    }
  }
}

// The Bezier form (one table) and the monomial form (another table) are the same polynomials,
// with all derivatives; the Bezier curve is evaluated by the kernel's B-spline derivatives.
TEST(QuinticHermite, BezierFormMatchesMonomialForm) {
  double worst = 0.0;
  for (int k = 0; k < kQuinticHermiteCount; ++k) {
    const ScalarCurve bezier = quintic_hermite_bezier(k);
    ASSERT_EQ(bezier.degree(), 5);
    for (int i = 0; i <= 40; ++i) {
      const double t = i / 40.0;
      const auto ders = bezier.derivatives(t, 6);
      for (int order = 0; order <= 6; ++order) {
        const double error = std::abs(ders[order](0) - quintic_hermite(k, order, t));
        worst = std::max(worst, error);
        EXPECT_LT(error, 1e-12) << "H" << k << " order " << order << " t " << t;
      }
    }
  }
  std::cout << "[ measure ] quintic Hermite Bezier vs monomial, max |difference| (orders 0..6): "
            << worst << "\n";
}

// The six functions are a basis of the quintics: they sum to 1 (H0 + H3 = 1 reproduces
// constants) and H1 + H3 + H4 reproduces t (value t, slope 1 at both ends).
TEST(QuinticHermite, ReproducesConstantsAndLinearFunctions) {
  for (int i = 0; i <= 20; ++i) {
    const double t = -0.5 + 2.0 * i / 20.0;
    EXPECT_NEAR(quintic_hermite(0, 0, t) + quintic_hermite(3, 0, t), 1.0, 1e-13) << t;
    const double linear =
        quintic_hermite(1, 0, t) + quintic_hermite(3, 0, t) + quintic_hermite(4, 0, t);
    EXPECT_NEAR(linear, t, 1e-13) << t;
  }
}

// Derivatives by central differences of the next lower order.
TEST(QuinticHermite, DerivativesMatchFiniteDifferences) {
  const double h = 1e-5;
  for (int k = 0; k < kQuinticHermiteCount; ++k) {
    for (int order = 1; order <= 4; ++order) {
      for (int i = 0; i <= 10; ++i) {
        const double t = i / 10.0;
        const double difference =
            (quintic_hermite(k, order - 1, t + h) - quintic_hermite(k, order - 1, t - h)) /
            (2.0 * h);
        EXPECT_NEAR(quintic_hermite(k, order, t), difference, 1e-6)
            << "H" << k << " order " << order << " t " << t;
      }
    }
  }
}

TEST(QuinticHermite, HigherDerivativesVanishAndBadArgumentsThrow) {
  for (int k = 0; k < kQuinticHermiteCount; ++k) EXPECT_EQ(quintic_hermite(k, 6, 0.3), 0.0);
  EXPECT_THROW(quintic_hermite(6, 0, 0.5), InputError);
  EXPECT_THROW(quintic_hermite(-1, 0, 0.5), InputError);
  EXPECT_THROW(quintic_hermite(0, -1, 0.5), InputError);
  EXPECT_THROW(quintic_hermite_bezier(6), InputError);
}

// hermite_bezier meets its end jets of any lengths 1..4 (degrees 1..7): checked by the kernel's
// derivatives relative to the scale rounding has there, max |b_i| n!/(n-j)!.
TEST(HermiteBezier, MatchesEndJetsOfAnyLength) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> coordinate(-1.0, 1.0);
  auto random_jet = [&](int size) {
    std::vector<Eigen::Vector3d> jet(static_cast<std::size_t>(size));
    for (auto& p : jet) p = {coordinate(rng), coordinate(rng), coordinate(rng)};
    return jet;
  };
  double worst = 0.0;
  for (int s0 = 1; s0 <= 4; ++s0) {
    for (int s1 = 1; s1 <= 4; ++s1) {
      const auto jet0 = random_jet(s0);
      const auto jet1 = random_jet(s1);
      const Curve3 c = hermite_bezier<3>(jet0, jet1);
      ASSERT_EQ(c.degree(), s0 + s1 - 1);
      double size = 0.0;
      for (const auto& p : c.control_points()) size = std::max(size, p.norm());
      const auto at0 = c.derivatives(0.0, s0 - 1);
      const auto at1 = c.derivatives(1.0, s1 - 1);
      double scale = size;
      for (int j = 0; j < std::max(s0, s1); ++j) {
        if (j < s0) worst = std::max(worst, (at0[j] - jet0[j]).norm() / scale);
        if (j < s1) worst = std::max(worst, (at1[j] - jet1[j]).norm() / scale);
        EXPECT_LT(worst, 1e-14) << "jets " << s0 << ", " << s1 << " order " << j;
        scale *= c.degree() - j;
      }
    }
  }
  std::cout << "[ measure ] hermite_bezier, max relative end-jet error: " << worst << "\n";
}

// With two-term jets it is Appendix E's Bezier operator (whose far tangent is in-direction).
TEST(HermiteBezier, CubicCaseIsTheAppendixEBezier) {
  const Eigen::Vector3d v0(1.0, 2.0, 0.0), d0(0.5, -1.0, 2.0), v1(-1.0, 0.0, 3.0),
      d1(2.0, 0.25, -0.5);
  const Curve3 hermite = hermite_bezier<3>({v0, d0}, {v1, -d1});
  const Curve3 appendix = bezier_from_end_tangents<3>(v0, d0, v1, d1);
  ASSERT_EQ(hermite.control_points().size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_LT((hermite.control_points()[i] - appendix.control_points()[i]).norm(), 1e-15) << i;
  }
  EXPECT_THROW(hermite_bezier<3>({}, {v1}), InputError);
  EXPECT_THROW(
      hermite_bezier<3>(std::vector<Eigen::Vector3d>(9, v0), {v1, v0, v0, v0, v0, v0, v0, v0}),
      InputError);
}

}  // namespace
}  // namespace meshspline::spline
