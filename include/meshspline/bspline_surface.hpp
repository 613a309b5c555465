#pragma once
// A non-rational tensor-product B-spline surface in R^3.
#include <Eigen/Core>
#include <array>
#include <vector>

#include "meshspline/knot_side.hpp"

namespace meshspline {

// partials[k][l] = d^(k+l) S / du^k dv^l; entries beyond the requested orders are zero.
struct SurfacePartials {
  static constexpr int kMaxOrder = 4;
  std::array<std::array<Eigen::Vector3d, kMaxOrder + 1>, kMaxOrder + 1> partials;

  const Eigen::Vector3d& operator()(int k, int l) const { return partials[k][l]; }
};

class BSplineSurface {
 public:
  BSplineSurface() = default;
  // Control point (i, j), i along u and j along v, is control_points[i * count_v + j].
  // Throws InputError unless both knot vectors are valid for their degree and count
  // (see BSplineCurve) and control_points.size() == count_u * count_v.
  BSplineSurface(int degree_u, int degree_v, std::vector<double> knots_u,
                 std::vector<double> knots_v, int count_u, int count_v,
                 std::vector<Eigen::Vector3d> control_points);

  int degree_u() const { return degree_u_; }
  int degree_v() const { return degree_v_; }
  const std::vector<double>& knots_u() const { return knots_u_; }
  const std::vector<double>& knots_v() const { return knots_v_; }
  int count_u() const { return count_u_; }
  int count_v() const { return count_v_; }
  const std::vector<Eigen::Vector3d>& control_points() const { return control_points_; }
  const Eigen::Vector3d& control_point(int i, int j) const {
    return control_points_[static_cast<std::size_t>(i * count_v_ + j)];
  }
  // Domains [knots_u[p], knots_u[count_u]] and likewise in v.
  double u_start() const;
  double u_end() const;
  double v_start() const;
  double v_end() const;

  Eigen::Vector3d evaluate(double u, double v) const;
  // All partials up to order_u in u and order_v in v (each at most SurfacePartials::kMaxOrder).
  SurfacePartials derivatives(double u, double v, int order_u, int order_v,
                              KnotSide side_u = KnotSide::kRight,
                              KnotSide side_v = KnotSide::kRight) const;

 private:
  int degree_u_ = 0;
  int degree_v_ = 0;
  std::vector<double> knots_u_;
  std::vector<double> knots_v_;
  int count_u_ = 0;
  int count_v_ = 0;
  std::vector<Eigen::Vector3d> control_points_;
};

}  // namespace meshspline
