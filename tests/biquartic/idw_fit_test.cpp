// The cubic B-spline fit of an IDW patch: boundaries equal to the edge cubics (so fitted
// neighbours stay watertight), the error it reports within the tolerance and equal to a
// direct measurement, convergence as the tolerance tightens, and normals along the sides
// that follow the exact surface's (so fitted neighbours meet with G1 to the fit's accuracy).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <iostream>

#include "biquartic/idw_fit.hpp"
#include "biquartic/idw_test_quads.hpp"

namespace meshspline::biquartic {
namespace {

TEST(IdwFit, KeepsTheEdgeCubicsAndMeetsTheTolerance) {
  for (const IdwSides& s : {test::spherical_quad(), test::skew_quad()}) {
    const IdwPatch patch(s);
    double previous = 1e300;
    for (const double tolerance : {1e-3, 1e-4}) {
      const IdwFit fit = fit_idw_patch(patch, {tolerance, 64});
      EXPECT_LE(fit.error, tolerance);
      EXPECT_EQ(fit.error, idw_fit_error(patch, fit.surface, fit.spans));
      EXPECT_EQ(fit.surface.degree_u(), 3);
      EXPECT_LE(fit.error, previous);
      previous = fit.error;
      double boundary = 0;
      for (int i = 0; i <= 100; ++i) {
        const double t = i / 100.0;
        boundary =
            std::max({boundary, (fit.surface.evaluate(t, 0) - s.south.curve.position(t)).norm(),
                      (fit.surface.evaluate(1, t) - s.east.curve.position(t)).norm(),
                      (fit.surface.evaluate(t, 1) - s.north.curve.position(t)).norm(),
                      (fit.surface.evaluate(0, t) - s.west.curve.position(t)).norm()});
      }
      EXPECT_LE(boundary, 1e-14);
      std::cout << "tolerance " << tolerance << ": " << fit.spans << " spans, error " << fit.error
                << ", boundary deviation " << boundary << '\n';
    }
  }
}

double angle(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

// The largest angle between the fit's normal and the exact normal (from the analytic partials)
// on the four sides, 101 points each, corners left out (the exact partials there are one-sided).
double side_normal_deviation(const IdwPatch& patch, const BSplineSurface& fit) {
  double worst = 0;
  for (int i = 1; i < 100; ++i) {
    const double t = i / 100.0;
    for (const auto [u, v] : {std::array<double, 2>{t, 0}, std::array<double, 2>{1, t},
                              std::array<double, 2>{t, 1}, std::array<double, 2>{0, t}}) {
      const IdwJet exact = patch.jet(u, v);
      const SurfacePartials d = fit.derivatives(u, v, 1, 1);
      worst = std::max(worst, angle(d(1, 0).cross(d(0, 1)), exact.su.cross(exact.sv)));
    }
  }
  return worst;
}

TEST(IdwFit, NormalsAlongTheSidesFollowTheExactSurface) {
  // Measured: spherical quad 5.8e-4 / 7.1e-5 rad, skew quad 8.8e-4 / 9.8e-5 rad at 1e-3 / 1e-4
  // (not rounding level: a cubic B-spline cross derivative only approximates the exact one).
  const std::array<std::array<double, 2>, 2> bounds = {std::array<double, 2>{7e-4, 9e-5},
                                                       std::array<double, 2>{1e-3, 1.2e-4}};
  const std::array<IdwSides, 2> quads = {test::spherical_quad(), test::skew_quad()};
  for (std::size_t q = 0; q < quads.size(); ++q) {
    const IdwPatch patch(quads[q]);
    for (std::size_t t = 0; t < 2; ++t) {
      const double tolerance = t == 0 ? 1e-3 : 1e-4;
      const IdwFit fit = fit_idw_patch(patch, {tolerance, 64});
      const double deviation = side_normal_deviation(patch, fit.surface);
      std::cout << "quad " << q << ", tolerance " << tolerance << ": " << fit.spans
                << " spans, largest side normal deviation " << deviation << " rad\n";
      EXPECT_LE(deviation, bounds[q][t]);
    }
  }
}

}  // namespace
}  // namespace meshspline::biquartic
