#include "biquartic/cubic_normal.hpp"

#include <Eigen/Geometry>
#include <Eigen/QR>
#include <array>
#include <cmath>
#include <limits>

namespace meshspline::biquartic {
namespace {

// phi2, phi3 and their derivatives (3.33-3.34).
double phi2(double x, int order) {
  if (order == 0) return x * (x - 1);
  if (order == 1) return 2 * x - 1;
  return order == 2 ? 2.0 : 0.0;
}
double phi3(double x, int order) {
  if (order == 0) return x * (x - 1) * (2 * x - 1);
  if (order == 1) return 6 * x * x - 6 * x + 1;
  if (order == 2) return 12 * x - 6;
  return order == 3 ? 12.0 : 0.0;
}

// A slope change the conditions meet only to this (per unit change) cannot be made.
constexpr double kUnreachable = 1e-6;

// Interior collocation points of N . X' (the 4-point Gauss-Legendre nodes on [0, 1]).
constexpr std::array<double, 4> kInterior = {0.0694318442029737, 0.3300094782075719,
                                             0.6699905217924281, 0.9305681557970263};

using Rows = Eigen::Matrix<double, Eigen::Dynamic, 6>;

// The four rows of N . X' = 0 on a = (a2, a3), each divided by |X'| there.
void orthogonality_rows(const HermiteCurve& curve, const Eigen::Vector3d& n0,
                        const Eigen::Vector3d& n1, Rows& rows, Eigen::VectorXd& rhs) {
  for (int k = 0; k < 4; ++k) {
    const double x = kInterior[k];
    Eigen::Vector3d tangent = curve.derivative(x, 1);
    const double length = tangent.norm();
    if (length > 0) tangent /= length;
    rows.row(k) << phi2(x, 0) * tangent.transpose(), phi3(x, 0) * tangent.transpose();
    rhs(k) = -((1 - x) * n0 + x * n1).dot(tangent);
  }
}

// Minimum of |a2|^2/3 + |a3|^2/5 subject to rows a = rhs (least squares where inconsistent).
CubicNormalFit weighted_minimum_norm(const Eigen::Vector3d& n0, const Eigen::Vector3d& n1,
                                     const Rows& rows, const Eigen::VectorXd& rhs) {
  Eigen::Matrix<double, 6, 1> scale;  // a = scale .* y with |y|^2 the energy part
  scale << Eigen::Vector3d::Constant(std::sqrt(3.0)), Eigen::Vector3d::Constant(std::sqrt(5.0));
  const Eigen::MatrixXd scaled = rows * scale.asDiagonal();
  Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(scaled);
  const Eigen::Matrix<double, 6, 1> a = scale.cwiseProduct(cod.solve(rhs));
  CubicNormalFit fit;
  fit.normal = {n0, n1, a.head<3>(), a.tail<3>()};
  fit.rank = static_cast<int>(cod.rank());
  fit.residual = (rows * a - rhs).cwiseAbs().maxCoeff();
  return fit;
}

}  // namespace

Eigen::Vector3d CubicNormal::derivative(double x, int order) const {
  Eigen::Vector3d d = phi2(x, order) * a2 + phi3(x, order) * a3;
  if (order == 0) d += (1 - x) * n0 + x * n1;
  if (order == 1) d += n1 - n0;
  return d;
}

double CubicNormal::energy() const {
  return (n1 - n0).squaredNorm() + a2.squaredNorm() / 3 + a3.squaredNorm() / 5;
}

CubicNormal reversed(const CubicNormal& normal) {
  return {normal.n1, normal.n0, normal.a2, -normal.a3};
}

CubicNormalFit minimal_cubic_normal(const HermiteCurve& curve, const Eigen::Vector3d& n0,
                                    const Eigen::Vector3d& n1) {
  Rows rows(4, 6);
  Eigen::VectorXd rhs(4);
  orthogonality_rows(curve, n0, n1, rows, rhs);
  return weighted_minimum_norm(n0, n1, rows, rhs);
}

namespace {

// m = n x (unit tangent leaving the end); zero where the tangent vanishes.
Eigen::Vector3d cross_direction(const Eigen::Vector3d& n, const Eigen::Vector3d& leaving) {
  const double length = leaving.norm();
  return length > 0 ? Eigen::Vector3d(n.cross(leaving / length)) : Eigen::Vector3d::Zero();
}

}  // namespace

EndCrossSlopes end_cross_slopes(const HermiteCurve& curve, const CubicNormal& normal) {
  const Eigen::Vector3d m0 = cross_direction(normal.n0, curve.derivative(0, 1));
  const Eigen::Vector3d m1 = cross_direction(normal.n1, -curve.derivative(1, 1));
  return {normal.derivative(0, 1).dot(m0), -normal.derivative(1, 1).dot(m1)};
}

namespace {

// The four orthogonality rows and the two end cross-slope rows on (a2, a3), with the cross
// directions m0, m1 the slopes are measured along; rhs holds the orthogonality part only.
struct CrossSlopeSystem {
  Rows rows = Rows(6, 6);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(6);
  Eigen::Vector3d m0, m1;
};

CrossSlopeSystem cross_slope_system(const HermiteCurve& curve, const Eigen::Vector3d& n0,
                                    const Eigen::Vector3d& n1) {
  CrossSlopeSystem system;
  Rows orthogonal(4, 6);
  Eigen::VectorXd orthogonal_rhs(4);
  orthogonality_rows(curve, n0, n1, orthogonal, orthogonal_rhs);
  system.rows.topRows<4>() = orthogonal;
  system.rhs.head<4>() = orthogonal_rhs;
  // N'(0) = n1 - n0 - a2 + a3 and -N'(1) = -(n1 - n0 + a2 + a3).
  system.m0 = cross_direction(n0, curve.derivative(0, 1));
  system.m1 = cross_direction(n1, -curve.derivative(1, 1));
  system.rows.row(4) << -system.m0.transpose(), system.m0.transpose();
  system.rows.row(5) << -system.m1.transpose(), -system.m1.transpose();
  return system;
}

}  // namespace

CubicNormalFit cubic_normal_with_cross_slopes(const HermiteCurve& curve, const Eigen::Vector3d& n0,
                                              const Eigen::Vector3d& n1,
                                              const EndCrossSlopes& slopes) {
  CrossSlopeSystem system = cross_slope_system(curve, n0, n1);
  system.rhs(4) = slopes.start - (n1 - n0).dot(system.m0);
  system.rhs(5) = slopes.end + (n1 - n0).dot(system.m1);
  return weighted_minimum_norm(n0, n1, system.rows, system.rhs);
}

bool turns_over(const CubicNormal& normal) {
  constexpr int kSamples = 32;
  for (int i = 0; i <= kSamples; ++i) {
    const double x = static_cast<double>(i) / kSamples;
    if (!(normal.value(x).dot((1 - x) * normal.n0 + x * normal.n1) > 0)) return true;
  }
  return false;
}

EndCrossSlopes cross_slope_costs(const HermiteCurve& curve, const Eigen::Vector3d& n0,
                                 const Eigen::Vector3d& n1) {
  const Rows rows = cross_slope_system(curve, n0, n1).rows;
  Eigen::Matrix<double, 6, 1> scale;
  scale << Eigen::Vector3d::Constant(std::sqrt(3.0)), Eigen::Vector3d::Constant(std::sqrt(5.0));
  const Eigen::MatrixXd scaled = rows * scale.asDiagonal();
  Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(scaled);
  auto cost = [&](int row) {
    Eigen::VectorXd unit = Eigen::VectorXd::Zero(6);
    unit(row) = 1;
    const Eigen::VectorXd y = cod.solve(unit);
    if ((scaled * y - unit).norm() > kUnreachable) return std::numeric_limits<double>::infinity();
    return y.squaredNorm();
  };
  return {cost(4), cost(5)};
}

}  // namespace meshspline::biquartic
