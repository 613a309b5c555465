#include "biquartic/constrained_minimum.hpp"

#include <Eigen/Cholesky>
#include <Eigen/SVD>

namespace meshspline::biquartic {

ConstrainedMinimum constrained_minimum(const Eigen::MatrixXd& h, const Eigen::VectorXd& g,
                                       const Eigen::MatrixXd& c, const Eigen::VectorXd& r,
                                       double threshold) {
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(c, Eigen::ComputeFullU | Eigen::ComputeFullV);
  svd.setThreshold(threshold);
  ConstrainedMinimum result;
  result.rank = static_cast<int>(svd.rank());
  const Eigen::VectorXd particular = svd.solve(r);
  const Eigen::MatrixXd null_space = svd.matrixV().rightCols(c.cols() - result.rank);
  const Eigen::MatrixXd reduced = null_space.transpose() * h * null_space;
  const Eigen::VectorXd y = reduced.llt().solve(-null_space.transpose() * (h * particular + g));
  result.z = particular + null_space * y;
  result.residual = c.rows() > 0 ? (c * result.z - r).cwiseAbs().maxCoeff() : 0.0;
  return result;
}

}  // namespace meshspline::biquartic
