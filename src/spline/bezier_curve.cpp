#include "spline/bezier_curve.hpp"

#include <cmath>
#include <sstream>
#include <string>

#include "meshspline/error.hpp"

namespace meshspline::spline {

template <int Dim>
BezierCurve<Dim>::BezierCurve(std::vector<Point> control_points, double start, double end)
    : control_points_(std::move(control_points)), start_(start), end_(end) {
  if (control_points_.empty()) throw InputError("Bezier curve: no control points");
  for (std::size_t i = 0; i < control_points_.size(); ++i) {
    if (!control_points_[i].allFinite()) {
      throw InputError("Bezier curve: control point " + std::to_string(i) + " is not finite");
    }
  }
  if (!(std::isfinite(start_) && std::isfinite(end_) && start_ < end_)) {
    std::ostringstream message;
    message.precision(17);
    message << "Bezier curve: parameter interval [" << start_ << ", " << end_
            << "] is not a finite, non-empty interval";
    throw InputError(message.str());
  }
}

template <int Dim>
typename BezierCurve<Dim>::Point BezierCurve<Dim>::evaluate(double t) const {
  return derivatives(t, 0)[0];
}

template <int Dim>
std::vector<typename BezierCurve<Dim>::Point> BezierCurve<Dim>::derivatives(double t,
                                                                            int order) const {
  if (order < 0) {
    throw InputError("Bezier curve: derivative order " + std::to_string(order) + " is negative");
  }
  const double length = end_ - start_;
  std::vector<Point> result =
      bernstein_derivatives<Point>(control_points_, (t - start_) / length, order);
  double scale = 1.0;
  for (Point& derivative : result) {
    derivative *= scale;
    scale /= length;
  }
  return result;
}

template <int Dim>
BSplineCurve<Dim> to_bspline(const BezierCurve<Dim>& curve) {
  const auto ends = static_cast<std::size_t>(curve.degree()) + 1;
  std::vector<double> knots(ends, curve.start());
  knots.insert(knots.end(), ends, curve.end());
  return BSplineCurve<Dim>(curve.degree(), std::move(knots), curve.control_points());
}

template class BezierCurve<1>;
template class BezierCurve<2>;
template class BezierCurve<3>;
template BSplineCurve<1> to_bspline(const BezierCurve<1>&);
template BSplineCurve<2> to_bspline(const BezierCurve<2>&);
template BSplineCurve<3> to_bspline(const BezierCurve<3>&);

}  // namespace meshspline::spline
