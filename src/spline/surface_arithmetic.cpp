#include "spline/surface_arithmetic.hpp"

#include <sstream>
#include <vector>

#include "meshspline/error.hpp"
#include "spline/coefficient_spline.hpp"
#include "spline/compatible_curves.hpp"

namespace meshspline::spline {

namespace {

std::pair<BSplineSurface, BSplineSurface> compatible_along(const BSplineSurface& a,
                                                           const BSplineSurface& b,
                                                           Direction direction) {
  const std::vector<CoefficientSpline> both = make_compatible(
      std::vector{to_coefficient_spline(a, direction), to_coefficient_spline(b, direction)});
  return {to_surface(both[0], direction, a), to_surface(both[1], direction, b)};
}

}  // namespace

std::pair<BSplineSurface, BSplineSurface> make_compatible(const BSplineSurface& a,
                                                          const BSplineSurface& b) {
  if (a.u_start() != b.u_start() || a.u_end() != b.u_end() || a.v_start() != b.v_start() ||
      a.v_end() != b.v_end()) {
    std::ostringstream message;
    message.precision(17);
    message << "compatible surfaces: domains differ, [" << a.u_start() << ", " << a.u_end()
            << "] x [" << a.v_start() << ", " << a.v_end() << "] and [" << b.u_start() << ", "
            << b.u_end() << "] x [" << b.v_start() << ", " << b.v_end() << "]";
    throw InputError(message.str());
  }
  const auto [a_u, b_u] = compatible_along(a, b, Direction::kU);
  return compatible_along(a_u, b_u, Direction::kV);
}

BSplineSurface add(const BSplineSurface& a, const BSplineSurface& b) {
  const auto [a_c, b_c] = make_compatible(a, b);
  std::vector<Eigen::Vector3d> points = a_c.control_points();
  for (std::size_t k = 0; k < points.size(); ++k) points[k] += b_c.control_points()[k];
  return BSplineSurface(a_c.degree_u(), a_c.degree_v(), a_c.knots_u(), a_c.knots_v(), a_c.count_u(),
                        a_c.count_v(), std::move(points));
}

BSplineSurface scaled(const BSplineSurface& surface, double factor) {
  std::vector<Eigen::Vector3d> points = surface.control_points();
  for (auto& point : points) point *= factor;
  return BSplineSurface(surface.degree_u(), surface.degree_v(), surface.knots_u(),
                        surface.knots_v(), surface.count_u(), surface.count_v(), std::move(points));
}

BSplineSurface moved(const BSplineSurface& surface, const Eigen::Vector3d& offset) {
  std::vector<Eigen::Vector3d> points = surface.control_points();
  for (auto& point : points) point += offset;
  return BSplineSurface(surface.degree_u(), surface.degree_v(), surface.knots_u(),
                        surface.knots_v(), surface.count_u(), surface.count_v(), std::move(points));
}

}  // namespace meshspline::spline
