#pragma once
// Tensor-product Bezier surfaces in R^3 on [u_start, u_end] x [v_start, v_end], evaluated by
// de Casteljau in each direction (see bezier_curve.hpp).
#include <Eigen/Core>
#include <vector>

#include "meshspline/bspline_surface.hpp"

namespace meshspline::spline {

class BezierSurface {
 public:
  BezierSurface() = default;
  // Control point (i, j), i = 0..degree_u, j = 0..degree_v, is control_points[i * (degree_v + 1)
  // + j]. Throws InputError unless the degrees are >= 0, the count matches, the points are
  // finite and both intervals are finite and non-empty.
  BezierSurface(int degree_u, int degree_v, std::vector<Eigen::Vector3d> control_points,
                double u_start = 0.0, double u_end = 1.0, double v_start = 0.0, double v_end = 1.0);

  int degree_u() const { return degree_u_; }
  int degree_v() const { return degree_v_; }
  const std::vector<Eigen::Vector3d>& control_points() const { return control_points_; }
  const Eigen::Vector3d& control_point(int i, int j) const {
    return control_points_[static_cast<std::size_t>(i * (degree_v_ + 1) + j)];
  }
  double u_start() const { return u_start_; }
  double u_end() const { return u_end_; }
  double v_start() const { return v_start_; }
  double v_end() const { return v_end_; }

  Eigen::Vector3d evaluate(double u, double v) const;
  // All partials up to order_u in u and order_v in v (each at most SurfacePartials::kMaxOrder).
  SurfacePartials derivatives(double u, double v, int order_u, int order_v) const;

 private:
  int degree_u_ = 0;
  int degree_v_ = 0;
  std::vector<Eigen::Vector3d> control_points_;
  double u_start_ = 0.0;
  double u_end_ = 1.0;
  double v_start_ = 0.0;
  double v_end_ = 1.0;
};

// The same surface as a one-span B-spline surface (clamped knots on its intervals).
BSplineSurface to_bspline(const BezierSurface& surface);

}  // namespace meshspline::spline
