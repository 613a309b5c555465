#include "spline/bezier_surface.hpp"

#include <cmath>
#include <sstream>
#include <string>

#include "meshspline/error.hpp"
#include "spline/bezier_curve.hpp"

namespace meshspline::spline {

namespace {

void check_interval(double start, double end, const char* name) {
  if (!(std::isfinite(start) && std::isfinite(end) && start < end)) {
    std::ostringstream message;
    message.precision(17);
    message << "Bezier surface: " << name << " interval [" << start << ", " << end
            << "] is not a finite, non-empty interval";
    throw InputError(message.str());
  }
}

}  // namespace

BezierSurface::BezierSurface(int degree_u, int degree_v,
                             std::vector<Eigen::Vector3d> control_points, double u_start,
                             double u_end, double v_start, double v_end)
    : degree_u_(degree_u),
      degree_v_(degree_v),
      control_points_(std::move(control_points)),
      u_start_(u_start),
      u_end_(u_end),
      v_start_(v_start),
      v_end_(v_end) {
  if (degree_u_ < 0 || degree_v_ < 0) {
    throw InputError("Bezier surface: degrees (" + std::to_string(degree_u_) + ", " +
                     std::to_string(degree_v_) + ") must be >= 0");
  }
  const auto expected =
      static_cast<std::size_t>(degree_u_ + 1) * static_cast<std::size_t>(degree_v_ + 1);
  if (control_points_.size() != expected) {
    throw InputError("Bezier surface: " + std::to_string(control_points_.size()) +
                     " control points given, degrees (" + std::to_string(degree_u_) + ", " +
                     std::to_string(degree_v_) + ") need " + std::to_string(expected));
  }
  for (int i = 0; i <= degree_u_; ++i) {
    for (int j = 0; j <= degree_v_; ++j) {
      if (!control_point(i, j).allFinite()) {
        throw InputError("Bezier surface: control point (" + std::to_string(i) + ", " +
                         std::to_string(j) + ") is not finite");
      }
    }
  }
  check_interval(u_start_, u_end_, "u");
  check_interval(v_start_, v_end_, "v");
}

Eigen::Vector3d BezierSurface::evaluate(double u, double v) const {
  return derivatives(u, v, 0, 0)(0, 0);
}

SurfacePartials BezierSurface::derivatives(double u, double v, int order_u, int order_v) const {
  constexpr int kMaxOrder = SurfacePartials::kMaxOrder;
  if (order_u < 0 || order_u > kMaxOrder || order_v < 0 || order_v > kMaxOrder) {
    throw InputError("Bezier surface: derivative orders (" + std::to_string(order_u) + ", " +
                     std::to_string(order_v) + ") must lie in 0..4");
  }
  const double length_u = u_end_ - u_start_;
  const double length_v = v_end_ - v_start_;
  const double s = (u - u_start_) / length_u;
  const double t = (v - v_start_) / length_v;
  // along_u[j][k] = d^k/ds^k of column j (control points (0..p, j)).
  std::vector<std::vector<Eigen::Vector3d>> along_u;
  std::vector<Eigen::Vector3d> column(static_cast<std::size_t>(degree_u_) + 1);
  for (int j = 0; j <= degree_v_; ++j) {
    for (int i = 0; i <= degree_u_; ++i) column[static_cast<std::size_t>(i)] = control_point(i, j);
    along_u.push_back(bernstein_derivatives<Eigen::Vector3d>(column, s, order_u));
  }
  SurfacePartials result;
  for (auto& row : result.partials) row.fill(Eigen::Vector3d::Zero());
  std::vector<Eigen::Vector3d> row(static_cast<std::size_t>(degree_v_) + 1);
  double scale_u = 1.0;
  for (int k = 0; k <= order_u; ++k) {
    for (int j = 0; j <= degree_v_; ++j) {
      row[static_cast<std::size_t>(j)] =
          along_u[static_cast<std::size_t>(j)][static_cast<std::size_t>(k)];
    }
    const std::vector<Eigen::Vector3d> partials =
        bernstein_derivatives<Eigen::Vector3d>(row, t, order_v);
    double scale = scale_u;
    for (int l = 0; l <= order_v; ++l) {
      result.partials[k][l] = scale * partials[static_cast<std::size_t>(l)];
      scale /= length_v;
    }
    scale_u /= length_u;
  }
  return result;
}

BSplineSurface to_bspline(const BezierSurface& surface) {
  const auto ends_u = static_cast<std::size_t>(surface.degree_u()) + 1;
  const auto ends_v = static_cast<std::size_t>(surface.degree_v()) + 1;
  std::vector<double> knots_u(ends_u, surface.u_start());
  knots_u.insert(knots_u.end(), ends_u, surface.u_end());
  std::vector<double> knots_v(ends_v, surface.v_start());
  knots_v.insert(knots_v.end(), ends_v, surface.v_end());
  return BSplineSurface(surface.degree_u(), surface.degree_v(), std::move(knots_u),
                        std::move(knots_v), surface.degree_u() + 1, surface.degree_v() + 1,
                        surface.control_points());
}

}  // namespace meshspline::spline
