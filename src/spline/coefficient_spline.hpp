#pragma once
// A B-spline function with values in R^d, its coefficients stored as the rows of a matrix.
// The kernel's knot insertion, degree elevation and products work on this one type, so a
// curve of any dimension and a whole surface (each row of its control net flattened into one
// coefficient row) go through the same code.
#include <Eigen/Core>
#include <vector>

#include "meshspline/bspline_curve.hpp"
#include "meshspline/bspline_surface.hpp"
#include "meshspline/knot_side.hpp"

namespace meshspline::spline {

struct CoefficientSpline {
  int degree = 0;
  std::vector<double> knots;
  Eigen::MatrixXd coefficients;  // row i is the coefficient of N_{i, degree}

  int count() const { return static_cast<int>(coefficients.rows()); }
  double domain_start() const { return knots[static_cast<std::size_t>(degree)]; }
  double domain_end() const { return knots[static_cast<std::size_t>(count())]; }
};

Eigen::RowVectorXd evaluate(const CoefficientSpline& spline, double t,
                            KnotSide side = KnotSide::kRight);

template <int Dim>
CoefficientSpline to_coefficient_spline(const BSplineCurve<Dim>& curve);
template <int Dim>
BSplineCurve<Dim> to_curve(const CoefficientSpline& spline);

enum class Direction { kU, kV };

// The surface as a spline in one direction: for kU, row i holds control points (i, 0..count_v-1)
// flattened as x, y, z; for kV, row j holds points (0..count_u-1, j).
CoefficientSpline to_coefficient_spline(const BSplineSurface& surface, Direction direction);
// Inverse of the above; `other` supplies the degree and knots of the other direction.
BSplineSurface to_surface(const CoefficientSpline& spline, Direction direction,
                          const BSplineSurface& other);

}  // namespace meshspline::spline
