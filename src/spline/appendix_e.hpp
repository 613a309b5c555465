#pragma once
// The curve constructors of seed 000, Appendix E, which build the edge curves I, T, E (operator
// BSpline) and the scalar functions p, q, r, s, a, b, c, d (operator Bezier) from end data.
// Derivatives at the far end are given in-direction, pointing back along the curve:
// d1 = -c'(1). Second derivatives need no sign change.
#include <Eigen/Core>
#include <utility>
#include <vector>

#include "meshspline/bspline_curve.hpp"

namespace meshspline::spline {

// Operator BSpline(v0, d0, e0, v1, d1, e1): the cubic B-spline with knots
// {0, 0, 0, 0, 1/3, 2/3, 1, 1, 1, 1} and
//   c(0) = v0, c'(0) = d0, c''(0) = e0,   c(1) = v1, c'(1) = -d1, c''(1) = e1.
// (The paper prints c''(1) = d1; its control points give e1, which is what is meant.)
template <int Dim>
BSplineCurve<Dim> bspline_from_end_jets(const Eigen::Matrix<double, Dim, 1>& v0,
                                        const Eigen::Matrix<double, Dim, 1>& d0,
                                        const Eigen::Matrix<double, Dim, 1>& e0,
                                        const Eigen::Matrix<double, Dim, 1>& v1,
                                        const Eigen::Matrix<double, Dim, 1>& d1,
                                        const Eigen::Matrix<double, Dim, 1>& e1) {
  std::vector<typename BSplineCurve<Dim>::Point> control_points = {
      v0, v0 + d0 / 9.0, v0 + d0 / 3.0 + e0 / 27.0, v1 + d1 / 3.0 + e1 / 27.0, v1 + d1 / 9.0, v1,
  };
  return BSplineCurve<Dim>(3, {0.0, 0.0, 0.0, 0.0, 1.0 / 3.0, 2.0 / 3.0, 1.0, 1.0, 1.0, 1.0},
                           std::move(control_points));
}

// Operator Bezier(v0, d0, v1, d1): the cubic Bezier curve with
//   b(0) = v0, b'(0) = d0,   b(1) = v1, b'(1) = -d1.
template <int Dim>
BSplineCurve<Dim> bezier_from_end_tangents(const Eigen::Matrix<double, Dim, 1>& v0,
                                           const Eigen::Matrix<double, Dim, 1>& d0,
                                           const Eigen::Matrix<double, Dim, 1>& v1,
                                           const Eigen::Matrix<double, Dim, 1>& d1) {
  std::vector<typename BSplineCurve<Dim>::Point> control_points = {v0, v0 + d0 / 3.0, v1 + d1 / 3.0,
                                                                   v1};
  return BSplineCurve<Dim>(3, {0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0}, std::move(control_points));
}

// The scalar functions p, q, r, s, a, b, c, d of seed 000 Sec. 6.7.
inline ScalarCurve bezier_from_end_tangents(double v0, double d0, double v1, double d1) {
  using Point = ScalarCurve::Point;
  return bezier_from_end_tangents<1>(Point(v0), Point(d0), Point(v1), Point(d1));
}

}  // namespace meshspline::spline
