#include "hexmesh/jacobian_quality.hpp"

#include <Eigen/Dense>

namespace meshspline::hexmesh {

std::vector<double> gauss_legendre_points(int n) {
  // Eigenvalues of the Jacobi matrix of the Legendre recurrence, b_k = k / sqrt(4 k^2 - 1).
  Eigen::MatrixXd jacobi = Eigen::MatrixXd::Zero(n, n);
  for (int k = 1; k < n; ++k) {
    jacobi(k, k - 1) = jacobi(k - 1, k) = k / std::sqrt(4.0 * k * k - 1);
  }
  const Eigen::VectorXd roots =
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(jacobi).eigenvalues();
  std::vector<double> points;
  for (int k = 0; k < n; ++k) points.push_back((roots(k) + 1) / 2);
  return points;
}

JacobianReport check_jacobians(std::span<const TransfiniteHex> elements, int order) {
  std::vector<double> node_points;
  for (int i = 0; i <= order; ++i) node_points.push_back(static_cast<double>(i) / order);
  const std::vector<double> gauss_points = gauss_legendre_points(order + 1);
  JacobianReport report;
  report.worst.scaled = 2;
  for (std::size_t e = 0; e < elements.size(); ++e) {
    for (bool gauss : {false, true}) {
      const std::vector<double>& t = gauss ? gauss_points : node_points;
      for (double z : t) {
        for (double y : t) {
          for (double x : t) {
            const Eigen::Vector3d reference(x, y, z);
            const Eigen::Matrix3d j = evaluate(elements[e], reference).jacobian;
            const double det = j.determinant();
            const double scale = j.col(0).norm() * j.col(1).norm() * j.col(2).norm();
            const JacobianSample sample{e, reference, gauss, det, scale > 0 ? det / scale : 0};
            ++report.samples;
            if (sample.scaled < report.worst.scaled) report.worst = sample;
            if (!(det > 0)) report.nonpositive.push_back(sample);
          }
        }
      }
    }
  }
  return report;
}

}  // namespace meshspline::hexmesh
