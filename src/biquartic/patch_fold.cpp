#include "biquartic/patch_fold.hpp"

#include <Eigen/Geometry>
#include <span>
#include <vector>

#include "spline/bezier_curve.hpp"

namespace meshspline::biquartic {
namespace {

Eigen::Vector3d unit_normal(const BoundaryCurve& side, double t) {
  return side.normal.value(t).normalized();
}

// The Coons interpolant of the side normals (sides run as in PatchBoundaryCurves), from the
// unit side normals at u (south, north) and v (west, east); on a side it is that side's normal.
Eigen::Vector3d expected_normal(const PatchBoundaryCurves& s, double u, double v,
                                const Eigen::Vector3d& south, const Eigen::Vector3d& north,
                                const Eigen::Vector3d& west, const Eigen::Vector3d& east) {
  const Eigen::Vector3d c00 = s.south.normal.n0, c10 = s.south.normal.n1;
  const Eigen::Vector3d c01 = s.north.normal.n0, c11 = s.north.normal.n1;
  const Eigen::Vector3d ruled = (1 - v) * south + v * north + (1 - u) * west + u * east;
  const Eigen::Vector3d bilinear =
      (1 - u) * (1 - v) * c00 + u * (1 - v) * c10 + (1 - u) * v * c01 + u * v * c11;
  return ruled - bilinear;
}

}  // namespace

std::optional<PatchFold> find_fold(const spline::BezierSurface& surface,
                                   const PatchBoundaryCurves& sides, int n) {
  const int p = surface.degree_u(), q = surface.degree_v();
  const double length_u = surface.u_end() - surface.u_start();
  const double length_v = surface.v_end() - surface.v_start();
  std::vector<double> grid(static_cast<std::size_t>(n) + 1);
  std::vector<Eigen::Vector3d> south(grid.size()), north(grid.size()), west(grid.size()),
      east(grid.size());
  for (int i = 0; i <= n; ++i) {
    grid[i] = static_cast<double>(i) / n;
    south[i] = unit_normal(sides.south, grid[i]);
    north[i] = unit_normal(sides.north, grid[i]);
    west[i] = unit_normal(sides.west, grid[i]);
    east[i] = unit_normal(sides.east, grid[i]);
  }
  std::vector<Eigen::Vector3d> work, differences, column(static_cast<std::size_t>(p) + 1);
  // Entries i * row + j: column j (control points (0..p, j)) at u_i, value and u-derivative.
  const std::size_t row = static_cast<std::size_t>(q) + 1;
  std::vector<Eigen::Vector3d> along(grid.size() * row), along_u(grid.size() * row);
  for (int i = 0; i <= n; ++i) {
    const double s = (grid[i] - surface.u_start()) / length_u;
    for (int j = 0; j <= q; ++j) {
      for (int a = 0; a <= p; ++a) column[a] = surface.control_point(a, j);
      along[i * row + j] = spline::de_casteljau<Eigen::Vector3d>(column, s, work);
      along_u[i * row + j] =
          spline::bernstein_first_derivative<Eigen::Vector3d>(column, s, differences, work);
    }
  }
  std::optional<PatchFold> worst;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) {
      const double u = grid[i], v = grid[j];
      const double t = (v - surface.v_start()) / length_v;
      const Eigen::Vector3d su =
          (1.0 / length_u) *
          spline::de_casteljau<Eigen::Vector3d>(std::span(along_u).subspan(i * row, row), t, work);
      const Eigen::Vector3d sv =
          (1.0 / length_v) * spline::bernstein_first_derivative<Eigen::Vector3d>(
                                 std::span(along).subspan(i * row, row), t, differences, work);
      const Eigen::Vector3d normal = su.cross(sv);
      const Eigen::Vector3d expected =
          expected_normal(sides, u, v, south[i], north[i], west[j], east[j]);
      const double length = normal.norm() * expected.norm();
      const double cosine = length > 0 ? normal.dot(expected) / length : 0.0;
      if (cosine <= 0 && (!worst || cosine < worst->cosine)) worst = PatchFold{u, v, cosine};
    }
  return worst;
}

}  // namespace meshspline::biquartic
