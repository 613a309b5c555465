#include "spline/degree_elevation.hpp"

#include <string>
#include <vector>

#include "meshspline/error.hpp"
#include "spline/basis.hpp"
#include "spline/greville_interpolation.hpp"
#include "spline/knot_insertion.hpp"
#include "spline/recent_spaces_cache.hpp"

namespace meshspline::spline {

namespace {

// The elevated knot vector of a clamped space and the matrix taking its coefficients to those
// of the elevated space: the Greville interpolant of the basis functions themselves (the
// spline with identity coefficients), so that elevating any spline of the space is one product.
struct Elevation {
  std::vector<double> knots;
  Eigen::MatrixXd matrix;
};

Elevation elevation_of_space(int degree, const std::vector<double>& knots, int times) {
  std::vector<double> elevated;
  for (std::size_t i = 0; i < knots.size(); ++i) {
    elevated.push_back(knots[i]);
    const bool last_of_run = i + 1 == knots.size() || knots[i + 1] != knots[i];
    if (last_of_run) elevated.insert(elevated.end(), static_cast<std::size_t>(times), knots[i]);
  }
  const int count = static_cast<int>(knots.size()) - degree - 1;
  const CoefficientSpline basis{degree, knots, Eigen::MatrixXd::Identity(count, count)};
  CoefficientSpline image =
      interpolate_at_greville(degree + times, std::move(elevated), count,
                              [&](double t, KnotSide side) { return evaluate(basis, t, side); });
  return {std::move(image.knots), std::move(image.coefficients)};
}

}  // namespace

CoefficientSpline elevate_degree(const CoefficientSpline& spline, int times) {
  if (times < 0 || spline.degree + times > kMaxDegree) {
    throw InputError("degree elevation: degree " + std::to_string(spline.degree) + " + " +
                     std::to_string(times) + " must lie in " + std::to_string(spline.degree) +
                     ".." + std::to_string(kMaxDegree));
  }
  if (times == 0) return spline;
  const CoefficientSpline source = clamped(spline);
  const Elevation& elevation = recent_spaces_lookup<Elevation>(
      source.degree, source.knots, times,
      [&] { return elevation_of_space(source.degree, source.knots, times); });
  return CoefficientSpline{source.degree + times, elevation.knots,
                           elevation.matrix * source.coefficients};
}

template <int Dim>
BSplineCurve<Dim> elevate_degree(const BSplineCurve<Dim>& curve, int times) {
  return to_curve<Dim>(elevate_degree(to_coefficient_spline(curve), times));
}

template BSplineCurve<1> elevate_degree(const BSplineCurve<1>&, int);
template BSplineCurve<2> elevate_degree(const BSplineCurve<2>&, int);
template BSplineCurve<3> elevate_degree(const BSplineCurve<3>&, int);

}  // namespace meshspline::spline
