#include "spline/derivative_curve.hpp"

#include <sstream>
#include <vector>

#include "meshspline/error.hpp"
#include "spline/knot_insertion.hpp"

namespace meshspline::spline {

template <int Dim>
BSplineCurve<Dim> derivative_curve(const BSplineCurve<Dim>& curve) {
  const BSplineCurve<Dim> source = clamped(curve);
  const int p = source.degree();
  const std::vector<double>& knots = source.knots();
  for (double knot : knots) {
    if (knot > source.domain_start() && knot < source.domain_end() &&
        multiplicity(knots, knot) == p + 1) {
      std::ostringstream message;
      message.precision(17);
      message << "derivative curve: the curve is discontinuous at knot " << knot
              << " (multiplicity " << p + 1 << " = degree + 1)";
      throw InputError(message.str());
    }
  }
  using Point = typename BSplineCurve<Dim>::Point;
  if (p == 0) {
    return BSplineCurve<Dim>(0, {source.domain_start(), source.domain_end()}, {Point::Zero()});
  }
  const std::vector<Point>& points = source.control_points();
  std::vector<Point> hodograph;
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    hodograph.push_back(p * (points[i + 1] - points[i]) / (knots[i + p + 1] - knots[i + 1]));
  }
  return BSplineCurve<Dim>(p - 1, std::vector<double>(knots.begin() + 1, knots.end() - 1),
                           std::move(hodograph));
}

template BSplineCurve<1> derivative_curve(const BSplineCurve<1>&);
template BSplineCurve<2> derivative_curve(const BSplineCurve<2>&);
template BSplineCurve<3> derivative_curve(const BSplineCurve<3>&);

}  // namespace meshspline::spline
