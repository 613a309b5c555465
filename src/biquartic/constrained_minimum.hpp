#pragma once
// min z^T H z + 2 g^T z subject to C z = r, by the null-space method: z = z_p + Z y with z_p
// the least-norm (least-squares where inconsistent) solution of C z = r from an SVD that drops
// singular values below threshold * the largest, Z an orthonormal basis of the rest, and
// Z^T H Z y = -Z^T (H z_p + g). H must be positive definite on the null space of C.
#include <Eigen/Core>

namespace meshspline::biquartic {

struct ConstrainedMinimum {
  Eigen::VectorXd z;
  int rank = 0;         // numerical rank of C
  double residual = 0;  // largest |C z - r|
};

ConstrainedMinimum constrained_minimum(const Eigen::MatrixXd& h, const Eigen::VectorXd& g,
                                       const Eigen::MatrixXd& c, const Eigen::VectorXd& r,
                                       double threshold = 1e-10);

}  // namespace meshspline::biquartic
