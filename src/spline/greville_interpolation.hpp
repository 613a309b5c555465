#pragma once
// Interpolation at the Greville abscissae xi_j = (t_{j+1} + ... + t_{j+p}) / p. The sites meet
// the Schoenberg-Whitney condition N_j(xi_j) > 0 (evaluated on the side where N_j lives when
// xi_j sits on a knot of full multiplicity), so the collocation matrix is invertible, and any
// function already in the spline space is reproduced exactly up to rounding. Degree elevation
// and exact products use this.
#include <Eigen/Core>
#include <functional>
#include <span>
#include <vector>

#include "meshspline/knot_side.hpp"
#include "spline/coefficient_spline.hpp"

namespace meshspline::spline {

struct CollocationSite {
  double t;
  KnotSide side;
};

// One site per basis function of (knots, degree); for degree 0 the span midpoints.
std::vector<CollocationSite> greville_sites(std::span<const double> knots, int degree);

// The spline of (degree, knots) with value f(xi_j, side_j) at every site; f returns a row of
// `dimension` values. Precondition: (knots, degree) is a valid knot vector.
CoefficientSpline interpolate_at_greville(
    int degree, std::vector<double> knots, int dimension,
    const std::function<Eigen::RowVectorXd(double, KnotSide)>& f);

}  // namespace meshspline::spline
