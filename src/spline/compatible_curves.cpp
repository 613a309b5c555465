#include "spline/compatible_curves.hpp"

#include <algorithm>
#include <map>
#include <sstream>

#include "meshspline/error.hpp"
#include "spline/degree_elevation.hpp"
#include "spline/knot_insertion.hpp"

namespace meshspline::spline {

std::vector<CoefficientSpline> make_compatible(std::span<const CoefficientSpline> splines,
                                               int min_degree) {
  if (splines.empty()) return {};
  int degree = min_degree;
  for (std::size_t c = 0; c < splines.size(); ++c) {
    const CoefficientSpline& spline = splines[c];
    if (spline.domain_start() != splines[0].domain_start() ||
        spline.domain_end() != splines[0].domain_end()) {
      std::ostringstream message;
      message.precision(17);
      message << "compatible splines: spline " << c << " has domain [" << spline.domain_start()
              << ", " << spline.domain_end() << "], spline 0 has [" << splines[0].domain_start()
              << ", " << splines[0].domain_end() << "]";
      throw InputError(message.str());
    }
    degree = std::max(degree, spline.degree);
  }
  std::vector<CoefficientSpline> result;
  std::map<double, int> merged_multiplicity;
  for (const CoefficientSpline& spline : splines) {
    result.push_back(elevate_degree(clamped(spline), degree - spline.degree));
    const std::vector<double>& knots = result.back().knots;
    for (std::size_t i = 0; i < knots.size();) {
      std::size_t run_end = i + 1;
      while (run_end < knots.size() && knots[run_end] == knots[i]) ++run_end;
      int& merged = merged_multiplicity[knots[i]];
      merged = std::max(merged, static_cast<int>(run_end - i));
      i = run_end;
    }
  }
  for (CoefficientSpline& spline : result) {
    std::vector<double> missing;
    for (const auto& [knot, count] : merged_multiplicity) {
      missing.insert(missing.end(),
                     static_cast<std::size_t>(count - multiplicity(spline.knots, knot)), knot);
    }
    spline = refine_knots(spline, missing);
  }
  return result;
}

template <int Dim>
std::vector<BSplineCurve<Dim>> make_compatible(std::span<const BSplineCurve<Dim>> curves,
                                               int min_degree) {
  std::vector<CoefficientSpline> splines;
  for (const auto& curve : curves) splines.push_back(to_coefficient_spline(curve));
  std::vector<BSplineCurve<Dim>> result;
  for (const auto& spline : make_compatible(splines, min_degree)) {
    result.push_back(to_curve<Dim>(spline));
  }
  return result;
}

template <int Dim>
BSplineCurve<Dim> add(const BSplineCurve<Dim>& a, const BSplineCurve<Dim>& b) {
  const std::vector<CoefficientSpline> compatible =
      make_compatible(std::vector{to_coefficient_spline(a), to_coefficient_spline(b)});
  CoefficientSpline sum = compatible[0];
  sum.coefficients += compatible[1].coefficients;
  return to_curve<Dim>(sum);
}

template <int Dim>
BSplineCurve<Dim> scaled(const BSplineCurve<Dim>& curve, double factor) {
  std::vector<typename BSplineCurve<Dim>::Point> points = curve.control_points();
  for (auto& point : points) point *= factor;
  return BSplineCurve<Dim>(curve.degree(), curve.knots(), std::move(points));
}

#define MESHSPLINE_INSTANTIATE(Dim)                                                           \
  template std::vector<BSplineCurve<Dim>> make_compatible(std::span<const BSplineCurve<Dim>>, \
                                                          int);                               \
  template BSplineCurve<Dim> add(const BSplineCurve<Dim>&, const BSplineCurve<Dim>&);         \
  template BSplineCurve<Dim> scaled(const BSplineCurve<Dim>&, double);
MESHSPLINE_INSTANTIATE(1)
MESHSPLINE_INSTANTIATE(2)
MESHSPLINE_INSTANTIATE(3)
#undef MESHSPLINE_INSTANTIATE

}  // namespace meshspline::spline
