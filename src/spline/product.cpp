#include "spline/product.hpp"

#include <algorithm>
#include <limits>
#include <set>
#include <sstream>
#include <vector>

#include "meshspline/error.hpp"
#include "spline/basis.hpp"
#include "spline/coefficient_spline.hpp"
#include "spline/knot_insertion.hpp"
#include "spline/piecewise_bezier.hpp"

namespace meshspline::spline {

namespace {

// Order of continuity at an interior knot value: p - multiplicity, or "infinite" if absent.
int continuity(const std::vector<double>& knots, int degree, double knot) {
  const int m = multiplicity(knots, knot);
  return m == 0 ? std::numeric_limits<int>::max() : degree - m;
}

}  // namespace

template <int Dim>
BSplineCurve<Dim> multiply(const ScalarCurve& f, const BSplineCurve<Dim>& g) {
  const double start = f.domain_start();
  const double end = f.domain_end();
  if (g.domain_start() != start || g.domain_end() != end) {
    std::ostringstream message;
    message.precision(17);
    message << "B-spline product: domains differ, [" << start << ", " << end << "] and ["
            << g.domain_start() << ", " << g.domain_end() << "]";
    throw InputError(message.str());
  }
  const int degree = f.degree() + g.degree();
  if (degree > kMaxDegree) {
    throw InputError("B-spline product: degree " + std::to_string(f.degree()) + " + " +
                     std::to_string(g.degree()) + " exceeds " + std::to_string(kMaxDegree));
  }
  std::set<double> interior;
  for (const std::vector<double>* knots : {&f.knots(), &g.knots()}) {
    for (double knot : *knots) {
      if (knot > start && knot < end) interior.insert(knot);
    }
  }
  std::vector<double> knots(static_cast<std::size_t>(degree) + 1, start);
  for (double knot : interior) {
    const int smoothness =
        std::min(continuity(f.knots(), f.degree(), knot), continuity(g.knots(), g.degree(), knot));
    knots.insert(knots.end(), static_cast<std::size_t>(degree - smoothness), knot);
  }
  knots.insert(knots.end(), static_cast<std::size_t>(degree) + 1, end);
  const PiecewiseBezier pieces = product(to_piecewise_bezier(f), to_piecewise_bezier(g));
  CoefficientSpline result{degree, knots, coefficients_in_space(pieces, degree, knots)};
  return to_curve<Dim>(result);
}

template BSplineCurve<1> multiply(const ScalarCurve&, const BSplineCurve<1>&);
template BSplineCurve<2> multiply(const ScalarCurve&, const BSplineCurve<2>&);
template BSplineCurve<3> multiply(const ScalarCurve&, const BSplineCurve<3>&);

}  // namespace meshspline::spline
