#include "meshspline/bspline_curve.hpp"

#include <algorithm>
#include <string>

#include "meshspline/error.hpp"
#include "spline/basis.hpp"
#include "spline/knot_vector.hpp"

namespace meshspline {

template <int Dim>
BSplineCurve<Dim>::BSplineCurve(int degree, std::vector<double> knots,
                                std::vector<Point> control_points)
    : degree_(degree), knots_(std::move(knots)), control_points_(std::move(control_points)) {
  spline::validate_knot_vector(knots_, degree_, control_points_.size(), "B-spline curve");
  for (std::size_t i = 0; i < control_points_.size(); ++i) {
    if (!control_points_[i].allFinite()) {
      throw InputError("B-spline curve: control point " + std::to_string(i) + " is not finite");
    }
  }
}

template <int Dim>
double BSplineCurve<Dim>::domain_start() const {
  return knots_[static_cast<std::size_t>(degree_)];
}

template <int Dim>
double BSplineCurve<Dim>::domain_end() const {
  return knots_[control_points_.size()];
}

template <int Dim>
typename BSplineCurve<Dim>::Point BSplineCurve<Dim>::evaluate(double t, KnotSide side) const {
  const int span = spline::find_span(knots_, degree_, t, side);
  const spline::BasisValues basis = spline::basis_functions(knots_, degree_, span, t);
  Point point = Point::Zero();
  for (int j = 0; j <= degree_; ++j) {
    point += basis[j] * control_points_[static_cast<std::size_t>(span - degree_ + j)];
  }
  return point;
}

template <int Dim>
std::vector<typename BSplineCurve<Dim>::Point> BSplineCurve<Dim>::derivatives(double t, int order,
                                                                              KnotSide side) const {
  if (order < 0) {
    throw InputError("B-spline curve: derivative order " + std::to_string(order) + " is negative");
  }
  std::vector<Point> result(static_cast<std::size_t>(order) + 1, Point::Zero());
  const int span = spline::find_span(knots_, degree_, t, side);
  const int nonzero_order = std::min(order, degree_);
  const spline::BasisDerivatives ders =
      spline::basis_function_derivatives(knots_, degree_, span, t, nonzero_order);
  for (int k = 0; k <= nonzero_order; ++k) {
    for (int j = 0; j <= degree_; ++j) {
      result[static_cast<std::size_t>(k)] +=
          ders[k][j] * control_points_[static_cast<std::size_t>(span - degree_ + j)];
    }
  }
  return result;
}

template class BSplineCurve<1>;
template class BSplineCurve<2>;
template class BSplineCurve<3>;

}  // namespace meshspline
