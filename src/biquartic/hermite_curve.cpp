#include "biquartic/hermite_curve.hpp"

#include <algorithm>
#include <cmath>

#include "biquartic/shape_functions.hpp"

namespace meshspline::biquartic {

Eigen::Vector3d HermiteCurve::derivative(double x, int order) const {
  const Eigen::Matrix<double, 5, 1> f = shape_values(x, order);
  return f(kH0) * p0 + f(kH1) * p1 + f(kT0) * t0 + f(kT1) * t1;
}

HermiteCurve reversed(const HermiteCurve& curve) {
  return {curve.p1, -curve.t1, curve.p0, -curve.t0};
}

Eigen::Vector3d end_tangent(const Eigen::Vector3d& p, const Eigen::Vector3d& n,
                            const Eigen::Vector3d& q) {
  const Eigen::Vector3d chord = q - p;
  const Eigen::Vector3d in_plane = chord - chord.dot(n) * n;  // n x (chord x n), |n| = 1
  const double length = in_plane.norm();
  if (length == 0.0) return Eigen::Vector3d::Zero();
  return (chord.norm() / length) * in_plane;
}

double arc_tangent_factor(const Eigen::Vector3d& u0, const Eigen::Vector3d& u1) {
  const double cos_half = std::sqrt(std::clamp((1 + u0.dot(u1)) / 2, 0.0, 1.0));
  return 2 / (1 + cos_half);
}

HermiteCurve edge_curve(const Eigen::Vector3d& p0, const Eigen::Vector3d& n0,
                        const Eigen::Vector3d& p1, const Eigen::Vector3d& n1,
                        TangentLength length) {
  HermiteCurve curve{p0, end_tangent(p0, n0, p1), p1, -end_tangent(p1, n1, p0)};
  if (length == TangentLength::kChord || curve.t0.isZero() || curve.t1.isZero()) return curve;
  const double factor = arc_tangent_factor(curve.t0.normalized(), curve.t1.normalized());
  curve.t0 *= factor;
  curve.t1 *= factor;
  return curve;
}

}  // namespace meshspline::biquartic
