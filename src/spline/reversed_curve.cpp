#include "spline/reversed_curve.hpp"

#include <algorithm>
#include <vector>

namespace meshspline::spline {

template <int Dim>
BSplineCurve<Dim> reversed(const BSplineCurve<Dim>& curve) {
  const double start = curve.domain_start();
  const double end = curve.domain_end();
  std::vector<double> knots(curve.knots().rbegin(), curve.knots().rend());
  for (double& knot : knots) {
    if (knot == start || knot == end) {
      knot = knot == start ? end : start;
    } else if (knot > start && knot < end) {
      // Clamped so that rounding cannot push an interior knot past a domain end.
      knot = std::clamp((start + end) - knot, start, end);
    } else {
      knot = (start + end) - knot;
    }
  }
  return BSplineCurve<Dim>(curve.degree(), std::move(knots),
                           {curve.control_points().rbegin(), curve.control_points().rend()});
}

template BSplineCurve<1> reversed(const BSplineCurve<1>&);
template BSplineCurve<2> reversed(const BSplineCurve<2>&);
template BSplineCurve<3> reversed(const BSplineCurve<3>&);

}  // namespace meshspline::spline
