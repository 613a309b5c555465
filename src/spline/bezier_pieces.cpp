#include "spline/bezier_pieces.hpp"

#include "spline/basis.hpp"
#include "spline/knot_insertion.hpp"

namespace meshspline::spline {

template <int Dim>
std::vector<BezierCurve<Dim>> to_bezier_pieces(const BSplineCurve<Dim>& curve) {
  const BSplineCurve<Dim> source = clamped(curve);
  const int p = source.degree();
  std::vector<double> new_knots;
  const std::vector<double>& knots = source.knots();
  for (std::size_t i = 0; i < knots.size(); ++i) {
    const bool first_of_run = i == 0 || knots[i] != knots[i - 1];
    const bool interior = knots[i] > source.domain_start() && knots[i] < source.domain_end();
    if (first_of_run && interior) {
      const int missing = p - multiplicity(knots, knots[i]);
      if (missing > 0)
        new_knots.insert(new_knots.end(), static_cast<std::size_t>(missing), knots[i]);
    }
  }
  const BSplineCurve<Dim> refined = refine_knots(source, new_knots);
  const std::vector<double>& refined_knots = refined.knots();
  const auto& points = refined.control_points();
  std::vector<BezierCurve<Dim>> pieces;
  for (int span = p; span < static_cast<int>(points.size()); ++span) {
    const double start = refined_knots[static_cast<std::size_t>(span)];
    const double end = refined_knots[static_cast<std::size_t>(span) + 1];
    if (!(start < end)) continue;
    pieces.emplace_back(std::vector(points.begin() + span - p, points.begin() + span + 1), start,
                        end);
  }
  return pieces;
}

template std::vector<BezierCurve<1>> to_bezier_pieces(const BSplineCurve<1>&);
template std::vector<BezierCurve<2>> to_bezier_pieces(const BSplineCurve<2>&);
template std::vector<BezierCurve<3>> to_bezier_pieces(const BSplineCurve<3>&);

}  // namespace meshspline::spline
