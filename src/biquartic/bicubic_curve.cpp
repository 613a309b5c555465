#include "biquartic/bicubic_curve.hpp"

#include "biquartic/constrained_minimum.hpp"
#include "biquartic/shape_functions.hpp"

namespace meshspline::biquartic {

BicubicCurveFit bicubic_edge_curve(const Eigen::Vector3d& p0, const Eigen::Vector3d& n0,
                                   const Eigen::Vector3d& p1, const Eigen::Vector3d& n1) {
  const double chord = (p1 - p0).norm();
  // Unknowns z = (t0, t1); X' = H0' p0 + H1' p1 + T0' t0 + T1' t1.
  Eigen::MatrixXd rows = Eigen::MatrixXd::Zero(4, 6);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(4);
  rows.block<1, 3>(0, 0) = n0.transpose();
  rows.block<1, 3>(1, 3) = n1.transpose();
  const double interior[2] = {1.0 / 3, 2.0 / 3};
  for (int k = 0; k < 2; ++k) {
    const double x = interior[k];
    const Eigen::Vector3d n = (1 - x) * n0 + x * n1;
    const Eigen::Matrix<double, 5, 1> d = shape_values(x, 1);
    rows.block<1, 3>(2 + k, 0) = d(kT0) * n.transpose();
    rows.block<1, 3>(2 + k, 3) = d(kT1) * n.transpose();
    rhs(2 + k) = -n.dot(d(kH0) * p0 + d(kH1) * p1) / chord;
  }
  // int |X''|^2 = z^T H z + 2 g^T z + const, from the Gram matrix of the second derivatives.
  const Eigen::Matrix<double, 5, 5> gram = shape_gram(2);
  Eigen::MatrixXd h(6, 6);
  Eigen::VectorXd g(6);
  const int slope[2] = {kT0, kT1};
  for (int a = 0; a < 2; ++a) {
    for (int b = 0; b < 2; ++b)
      h.block<3, 3>(3 * a, 3 * b) = gram(slope[a], slope[b]) * Eigen::Matrix3d::Identity();
    g.segment<3>(3 * a) = (gram(slope[a], kH0) * p0 + gram(slope[a], kH1) * p1) / chord;
  }
  // Solved for z / chord, so that the conditions are scale-free.
  const ConstrainedMinimum solution = constrained_minimum(h, g, rows, rhs);
  BicubicCurveFit fit;
  fit.curve = {p0, chord * solution.z.head<3>(), p1, chord * solution.z.tail<3>()};
  fit.residual = solution.residual;
  return fit;
}

}  // namespace meshspline::biquartic
