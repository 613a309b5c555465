#include "spline/greville_interpolation.hpp"

#include <gtest/gtest.h>

#include <iostream>
#include <random>
#include <vector>

#include "spline/basis.hpp"
#include "spline/polynomial_blossom.hpp"

namespace meshspline::spline {
namespace {

using testing::random_knot_vector;

// Schoenberg-Whitney: N_j is non-zero at its own site, also on knots of full multiplicity.
TEST(GrevilleInterpolation, SitesSatisfySchoenbergWhitney) {
  std::mt19937 rng(121);
  for (int degree = 0; degree <= 11; ++degree) {
    const auto knots = random_knot_vector(degree, 0.0, 1.0, 4, degree + 1, true, rng);
    const auto sites = greville_sites(knots, degree);
    ASSERT_EQ(sites.size(), knots.size() - static_cast<std::size_t>(degree) - 1);
    for (int j = 0; j < static_cast<int>(sites.size()); ++j) {
      const auto [t, side] = sites[static_cast<std::size_t>(j)];
      const int span = find_span(knots, degree, t, side);
      ASSERT_GE(j, span - degree) << "degree " << degree << " site " << j;
      ASSERT_LE(j, span) << "degree " << degree << " site " << j;
      EXPECT_GT(basis_functions(knots, degree, span, t)[j - span + degree], 1e-3)
          << "degree " << degree << " site " << j;
    }
  }
}

// A spline of the space itself comes back with its own coefficients.
TEST(GrevilleInterpolation, ReproducesSplinesOfTheSpace) {
  std::mt19937 rng(122);
  std::uniform_real_distribution<double> coefficient(-1.0, 1.0);
  double max_error = 0.0;
  for (int degree = 0; degree <= 11; ++degree) {
    const auto knots = random_knot_vector(degree, -1.0, 1.0, 4, degree + 1, true, rng);
    CoefficientSpline spline{
        degree, knots, Eigen::MatrixXd(static_cast<Eigen::Index>(knots.size()) - degree - 1, 2)};
    for (Eigen::Index i = 0; i < spline.coefficients.size(); ++i) {
      spline.coefficients.data()[i] = coefficient(rng);
    }
    const CoefficientSpline copy = interpolate_at_greville(
        degree, knots, 2, [&](double t, KnotSide side) { return evaluate(spline, t, side); });
    const double error = (copy.coefficients - spline.coefficients).cwiseAbs().maxCoeff();
    max_error = std::max(max_error, error);
    EXPECT_LT(error, 1e-12) << "degree " << degree;
  }
  std::cout << "Greville interpolation: max coefficient error " << max_error << "\n";
}

}  // namespace
}  // namespace meshspline::spline
