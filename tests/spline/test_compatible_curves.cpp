#include "spline/compatible_curves.hpp"

#include <gtest/gtest.h>

#include <iostream>
#include <random>
#include <vector>

#include "meshspline/error.hpp"
#include "spline/curve_comparison.hpp"

namespace meshspline::spline {
namespace {

using testing::comparison_parameters;
using testing::max_relative_difference;
using testing::random_curve;
using testing::random_knot_vector;

TEST(CompatibleCurves, CommonDegreeAndKnotsSameCurves) {
  std::mt19937 rng(51);
  const std::vector<Curve3> curves = {
      random_curve<3>(2, random_knot_vector(2, 0.0, 1.0, 2, 2, true, rng), rng),
      random_curve<3>(5, random_knot_vector(5, 0.0, 1.0, 3, 3, false, rng), rng),
      random_curve<3>(3, random_knot_vector(3, 0.0, 1.0, 1, 1, true, rng), rng)};
  const std::vector<Curve3> compatible = make_compatible<3>(curves, 6);
  ASSERT_EQ(compatible.size(), curves.size());
  double max_error = 0.0;
  for (std::size_t c = 0; c < curves.size(); ++c) {
    EXPECT_EQ(compatible[c].degree(), 6);
    EXPECT_EQ(compatible[c].knots(), compatible[0].knots());
    const double error = max_relative_difference(
        curves[c], compatible[c], comparison_parameters(curves[c], compatible[c], 50, rng), 4);
    max_error = std::max(max_error, error);
    EXPECT_LT(error, 1e-12) << "curve " << c;
  }
  std::cout << "make_compatible: max relative difference " << max_error << "\n";
}

TEST(CompatibleCurves, AddAndScaleArePointwise) {
  std::mt19937 rng(52);
  const Curve2 a = random_curve<2>(3, random_knot_vector(3, -1.0, 1.0, 3, 2, true, rng), rng);
  const Curve2 b = random_curve<2>(4, random_knot_vector(4, -1.0, 1.0, 2, 1, false, rng), rng);
  const Curve2 sum = add(a, b);
  const Curve2 triple = scaled(a, 3.0);
  std::uniform_real_distribution<double> inside(-1.0, 1.0);
  for (int s = 0; s < 100; ++s) {
    const double t = inside(rng);
    const auto ds = sum.derivatives(t, 3);
    const auto da = a.derivatives(t, 3);
    const auto db = b.derivatives(t, 3);
    const auto dt = triple.derivatives(t, 3);
    for (int k = 0; k <= 3; ++k) {
      EXPECT_LT((ds[k] - da[k] - db[k]).norm(), 1e-11 * (1 + da[k].norm() + db[k].norm()));
      EXPECT_LT((dt[k] - 3.0 * da[k]).norm(), 1e-13 * (1 + da[k].norm()));
    }
  }
}

TEST(CompatibleCurves, RejectsDifferentDomains) {
  const ScalarCurve a(1, {0, 0, 1, 1}, std::vector<ScalarCurve::Point>(2, ScalarCurve::Point(1.0)));
  const ScalarCurve b(1, {0, 0, 2, 2}, std::vector<ScalarCurve::Point>(2, ScalarCurve::Point(1.0)));
  try {
    add(a, b);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("spline 1 has domain [0, 2]"), std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace meshspline::spline
