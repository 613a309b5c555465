// The cubic B-spline fit of an IDW patch: boundaries equal to the edge cubics (so fitted
// neighbours stay watertight), the error it reports within the tolerance and equal to a
// direct measurement, and convergence as the tolerance tightens.
#include <gtest/gtest.h>

#include <algorithm>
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

}  // namespace
}  // namespace meshspline::biquartic
