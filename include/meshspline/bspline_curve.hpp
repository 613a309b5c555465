#pragma once
// A clamped or unclamped non-rational B-spline curve of any dimension (Dim = 1 for the
// scalar functions p, q, r, s, ... of seed 000; Dim = 3 for space curves).
#include <Eigen/Core>
#include <vector>

#include "meshspline/knot_side.hpp"

namespace meshspline {

template <int Dim>
class BSplineCurve {
 public:
  using Point = Eigen::Matrix<double, Dim, 1>;

  BSplineCurve() = default;
  // Throws InputError unless degree >= 0, knots are non-decreasing and finite,
  // knots.size() == control_points.size() + degree + 1, and the domain is non-empty.
  BSplineCurve(int degree, std::vector<double> knots, std::vector<Point> control_points);

  int degree() const { return degree_; }
  const std::vector<double>& knots() const { return knots_; }
  const std::vector<Point>& control_points() const { return control_points_; }
  // Parameter domain [knots[p], knots[n]] with n = number of control points.
  double domain_start() const;
  double domain_end() const;

  Point evaluate(double t, KnotSide side = KnotSide::kRight) const;
  // derivatives(t, k)[j] = d^j C / dt^j for j = 0..k (zero beyond the degree).
  std::vector<Point> derivatives(double t, int order, KnotSide side = KnotSide::kRight) const;

 private:
  int degree_ = 0;
  std::vector<double> knots_;
  std::vector<Point> control_points_;
};

using ScalarCurve = BSplineCurve<1>;
using Curve2 = BSplineCurve<2>;
using Curve3 = BSplineCurve<3>;

extern template class BSplineCurve<1>;
extern template class BSplineCurve<2>;
extern template class BSplineCurve<3>;

}  // namespace meshspline
