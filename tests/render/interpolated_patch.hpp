#pragma once
// A B-spline patch interpolating a function f(u, v) in R^3 at the Greville sites of
// (degree, uniform knots) in both directions: polynomials of the spline space are reproduced
// exactly, smooth functions to the order of the space.
#include <functional>

#include "meshspline/bspline_surface.hpp"
#include "spline/greville_interpolation.hpp"

namespace meshspline::render {

inline std::vector<double> uniform_knots(int degree, int spans, double start, double end) {
  std::vector<double> knots(static_cast<std::size_t>(degree), start);
  for (int i = 0; i <= spans; ++i) knots.push_back(start + (end - start) * i / spans);
  knots.insert(knots.end(), static_cast<std::size_t>(degree), end);
  knots[static_cast<std::size_t>(degree + spans)] = end;
  return knots;
}

// u in [u0, u1], v in [v0, v1], `spans` uniform spans each way.
inline BSplineSurface interpolated_patch(const std::function<Eigen::Vector3d(double, double)>& f,
                                         int degree, int spans, double u0, double u1, double v0,
                                         double v1) {
  const std::vector<double> ku = uniform_knots(degree, spans, u0, u1);
  const std::vector<double> kv = uniform_knots(degree, spans, v0, v1);
  const int count = degree + spans;
  // The columns first (interpolation along v at every u site), then the rows of the
  // u-interpolant: control rows (i, 0..count-1) flattened x, y, z. Not nested: the spline
  // kernel keeps per-thread factors of the spaces last used.
  std::vector<Eigen::RowVectorXd> columns;
  for (const spline::CollocationSite& site : spline::greville_sites(ku, degree)) {
    const spline::CoefficientSpline column = spline::interpolate_at_greville(
        degree, kv, 3,
        [&](double v, KnotSide) { return Eigen::RowVectorXd(f(site.t, v).transpose()); });
    Eigen::RowVectorXd flat(3 * count);
    for (int j = 0; j < count; ++j) flat.segment(3 * j, 3) = column.coefficients.row(j);
    columns.push_back(flat);
  }
  std::size_t next = 0;
  const spline::CoefficientSpline rows = spline::interpolate_at_greville(
      degree, ku, 3 * count, [&](double, KnotSide) { return columns[next++]; });
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < count; ++i) {
    for (int j = 0; j < count; ++j)
      points.push_back(rows.coefficients.row(i).segment(3 * j, 3).transpose());
  }
  return BSplineSurface(degree, degree, ku, kv, count, count, std::move(points));
}

}  // namespace meshspline::render
