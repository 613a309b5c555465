#include "spline/surface_refinement.hpp"

#include <gtest/gtest.h>

#include <iostream>
#include <random>
#include <vector>

#include "meshspline/error.hpp"
#include "spline/knot_insertion.hpp"
#include "spline/polynomial_blossom.hpp"
#include "spline/surface_arithmetic.hpp"
#include "spline/surface_comparison.hpp"

namespace meshspline::spline {
namespace {

using testing::comparison_parameters;
using testing::max_relative_difference;
using testing::random_knot_vector;
using testing::random_surface;

struct SurfaceCase {
  int degree_u;
  int degree_v;
  bool clamped;
};

const std::vector<SurfaceCase> kCases = {{1, 2, true}, {3, 3, true}, {3, 5, false},
                                         {6, 6, true}, {9, 9, true}, {5, 2, false}};

BSplineSurface make_surface(const SurfaceCase& c, std::mt19937& rng) {
  return random_surface(c.degree_u, c.degree_v,
                        random_knot_vector(c.degree_u, 0.0, 1.0, 2, c.degree_u, c.clamped, rng),
                        random_knot_vector(c.degree_v, -1.0, 1.0, 3, c.degree_v, c.clamped, rng),
                        rng);
}

TEST(SurfaceRefinement, RefinementAndElevationKeepTheSurface) {
  std::mt19937 rng(111);
  double max_error = 0.0;
  for (const SurfaceCase& c : kCases) {
    const BSplineSurface surface = make_surface(c, rng);
    const auto parameters = comparison_parameters(surface, 30, rng);
    const std::vector<double> new_u = {0.1, 0.5, 0.5, 0.9};
    const std::vector<double> new_v = {-0.3, 0.2, 0.2, 0.2};
    const BSplineSurface refined_u = refine_knots_u(surface, new_u);
    const BSplineSurface refined_v = refine_knots_v(surface, new_v);
    EXPECT_EQ(refined_u.count_u(), surface.count_u() + 4);
    EXPECT_EQ(refined_u.count_v(), surface.count_v());
    EXPECT_EQ(refined_v.count_v(), surface.count_v() + 4);
    EXPECT_EQ(multiplicity(refined_u.knots_u(), 0.5), 2);
    const BSplineSurface elevated_u = elevate_degree_u(surface, 2);
    const BSplineSurface elevated_v = elevate_degree_v(surface, 1);
    EXPECT_EQ(elevated_u.degree_u(), c.degree_u + 2);
    EXPECT_EQ(elevated_u.degree_v(), c.degree_v);
    EXPECT_EQ(elevated_v.degree_v(), c.degree_v + 1);
    const BSplineSurface clamped_surface = clamped(surface);
    EXPECT_EQ(multiplicity(clamped_surface.knots_v(), -1.0), c.degree_v + 1);
    for (const BSplineSurface* result :
         {&refined_u, &refined_v, &elevated_u, &elevated_v, &clamped_surface}) {
      const double error = max_relative_difference(surface, *result, parameters, 3);
      max_error = std::max(max_error, error);
      EXPECT_LT(error, 1e-12) << "degrees " << c.degree_u << "," << c.degree_v;
    }
  }
  std::cout << "surface refinement/elevation: max relative difference (partials to (3,3)) "
            << max_error << "\n";
}

TEST(SurfaceArithmetic, SumOfIncompatibleSurfacesIsPointwise) {
  std::mt19937 rng(112);
  double max_error = 0.0;
  for (std::size_t i = 0; i + 1 < kCases.size(); ++i) {
    const BSplineSurface a = make_surface(kCases[i], rng);
    const BSplineSurface b = make_surface(kCases[i + 1], rng);
    const auto [a_c, b_c] = make_compatible(a, b);
    EXPECT_EQ(a_c.knots_u(), b_c.knots_u());
    EXPECT_EQ(a_c.knots_v(), b_c.knots_v());
    EXPECT_EQ(a_c.degree_u(), std::max(a.degree_u(), b.degree_u()));
    EXPECT_EQ(a_c.degree_v(), std::max(a.degree_v(), b.degree_v()));
    const auto parameters = comparison_parameters(a, 30, rng);
    max_error = std::max({max_error, max_relative_difference(a, a_c, parameters, 3),
                          max_relative_difference(b, b_c, parameters, 3)});
    const BSplineSurface sum = add(a, b);
    const BSplineSurface half = scaled(a, 0.5);
    for (const auto& [u, v] : parameters) {
      const SurfacePartials ps = sum.derivatives(u, v, 2, 2);
      const SurfacePartials pa = a.derivatives(u, v, 2, 2);
      const SurfacePartials pb = b.derivatives(u, v, 2, 2);
      const SurfacePartials ph = half.derivatives(u, v, 2, 2);
      for (int k = 0; k <= 2; ++k) {
        for (int l = 0; l <= 2; ++l) {
          const double scale = 1.0 + testing::partial_rounding_scale(sum, k, l) +
                               testing::partial_rounding_scale(a, k, l) +
                               testing::partial_rounding_scale(b, k, l);
          EXPECT_LT((ps(k, l) - pa(k, l) - pb(k, l)).norm() / scale, 1e-12);
          EXPECT_LT((ph(k, l) - 0.5 * pa(k, l)).norm() / scale, 1e-15);
        }
      }
    }
  }
  EXPECT_LT(max_error, 1e-12);
  std::cout << "surface make_compatible: max relative difference " << max_error << "\n";
}

TEST(SurfaceArithmetic, RejectsDifferentDomains) {
  std::mt19937 rng(113);
  const BSplineSurface a = random_surface(1, 1, {0, 0, 1, 1}, {0, 0, 1, 1}, rng);
  const BSplineSurface b = random_surface(1, 1, {0, 0, 1, 1}, {0, 0, 2, 2}, rng);
  EXPECT_THROW(add(a, b), InputError);
  EXPECT_THROW(refine_knots_u(a, std::vector<double>{1.5}), InputError);
  EXPECT_THROW(elevate_degree_v(a, -1), InputError);
}

}  // namespace
}  // namespace meshspline::spline
