#include "spline/degree_elevation.hpp"

#include <string>
#include <vector>

#include "meshspline/error.hpp"
#include "spline/basis.hpp"
#include "spline/greville_interpolation.hpp"
#include "spline/knot_insertion.hpp"

namespace meshspline::spline {

CoefficientSpline elevate_degree(const CoefficientSpline& spline, int times) {
  if (times < 0 || spline.degree + times > kMaxDegree) {
    throw InputError("degree elevation: degree " + std::to_string(spline.degree) + " + " +
                     std::to_string(times) + " must lie in " + std::to_string(spline.degree) +
                     ".." + std::to_string(kMaxDegree));
  }
  if (times == 0) return spline;
  const CoefficientSpline source = clamped(spline);
  std::vector<double> knots;
  for (std::size_t i = 0; i < source.knots.size(); ++i) {
    knots.push_back(source.knots[i]);
    const bool last_of_run = i + 1 == source.knots.size() || source.knots[i + 1] != source.knots[i];
    if (last_of_run) knots.insert(knots.end(), static_cast<std::size_t>(times), source.knots[i]);
  }
  return interpolate_at_greville(
      source.degree + times, std::move(knots), static_cast<int>(source.coefficients.cols()),
      [&](double t, KnotSide side) { return evaluate(source, t, side); });
}

template <int Dim>
BSplineCurve<Dim> elevate_degree(const BSplineCurve<Dim>& curve, int times) {
  return to_curve<Dim>(elevate_degree(to_coefficient_spline(curve), times));
}

template BSplineCurve<1> elevate_degree(const BSplineCurve<1>&, int);
template BSplineCurve<2> elevate_degree(const BSplineCurve<2>&, int);
template BSplineCurve<3> elevate_degree(const BSplineCurve<3>&, int);

}  // namespace meshspline::spline
