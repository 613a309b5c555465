#include "spline/surface_refinement.hpp"

#include "spline/coefficient_spline.hpp"
#include "spline/degree_elevation.hpp"
#include "spline/knot_insertion.hpp"

namespace meshspline::spline {

namespace {

template <class Operation>
BSplineSurface along(const BSplineSurface& surface, Direction direction, Operation operation) {
  return to_surface(operation(to_coefficient_spline(surface, direction)), direction, surface);
}

}  // namespace

BSplineSurface refine_knots_u(const BSplineSurface& surface, std::span<const double> new_knots) {
  return along(surface, Direction::kU,
               [&](const CoefficientSpline& rows) { return refine_knots(rows, new_knots); });
}

BSplineSurface refine_knots_v(const BSplineSurface& surface, std::span<const double> new_knots) {
  return along(surface, Direction::kV,
               [&](const CoefficientSpline& columns) { return refine_knots(columns, new_knots); });
}

BSplineSurface elevate_degree_u(const BSplineSurface& surface, int times) {
  return along(surface, Direction::kU,
               [&](const CoefficientSpline& rows) { return elevate_degree(rows, times); });
}

BSplineSurface elevate_degree_v(const BSplineSurface& surface, int times) {
  return along(surface, Direction::kV,
               [&](const CoefficientSpline& columns) { return elevate_degree(columns, times); });
}

BSplineSurface clamped(const BSplineSurface& surface) {
  const auto clamp = [](const CoefficientSpline& spline) { return clamped(spline); };
  return along(along(surface, Direction::kU, clamp), Direction::kV, clamp);
}

}  // namespace meshspline::spline
