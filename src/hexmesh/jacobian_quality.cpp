#include "hexmesh/jacobian_quality.hpp"

#include <Eigen/LU>

#include "spline/gauss_legendre.hpp"

namespace meshspline::hexmesh {

std::vector<double> gauss_legendre_points(int n) {
  std::vector<double> points = spline::gauss_legendre(n).nodes;
  for (double& t : points) t = (t + 1) / 2;
  return points;
}

namespace {

// The report over every element's samples, jacobian(e, reference) giving element e's Jacobian.
template <class Jacobian>
JacobianReport sample_jacobians(std::size_t elements, int order, Jacobian jacobian) {
  std::vector<double> node_points;
  for (int i = 0; i <= order; ++i) node_points.push_back(static_cast<double>(i) / order);
  const std::vector<double> gauss_points = gauss_legendre_points(order + 1);
  JacobianReport report;
  report.worst.scaled = 2;
  for (std::size_t e = 0; e < elements; ++e) {
    for (bool gauss : {false, true}) {
      const std::vector<double>& t = gauss ? gauss_points : node_points;
      for (double z : t) {
        for (double y : t) {
          for (double x : t) {
            const Eigen::Vector3d reference(x, y, z);
            const Eigen::Matrix3d j = jacobian(e, reference);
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

// Values and derivatives at t of the Lagrange polynomials of the nodes i / order.
std::pair<Eigen::VectorXd, Eigen::VectorXd> lagrange_basis(int order, double t) {
  Eigen::VectorXd value = Eigen::VectorXd::Ones(order + 1);
  Eigen::VectorXd derivative = Eigen::VectorXd::Zero(order + 1);
  for (int i = 0; i <= order; ++i) {
    const double ti = static_cast<double>(i) / order;
    for (int m = 0; m <= order; ++m) {
      if (m == i) continue;
      const double tm = static_cast<double>(m) / order;
      derivative(i) = derivative(i) * (t - tm) / (ti - tm) + value(i) / (ti - tm);
      value(i) *= (t - tm) / (ti - tm);
    }
  }
  return {value, derivative};
}

}  // namespace

JacobianReport check_jacobians(std::span<const TransfiniteHex> elements, int order) {
  return sample_jacobians(elements.size(), order, [&](std::size_t e, const Eigen::Vector3d& x) {
    return evaluate(elements[e], x).jacobian;
  });
}

JacobianReport check_jacobians(const LagrangeHexMesh& mesh) {
  const int p = mesh.order;
  return sample_jacobians(mesh.elements.size(), p, [&](std::size_t e, const Eigen::Vector3d& x) {
    const auto [bx, dx] = lagrange_basis(p, x.x());
    const auto [by, dy] = lagrange_basis(p, x.y());
    const auto [bz, dz] = lagrange_basis(p, x.z());
    Eigen::Matrix3d j = Eigen::Matrix3d::Zero();
    for (int k = 0; k <= p; ++k) {
      for (int jj = 0; jj <= p; ++jj) {
        for (int i = 0; i <= p; ++i) {
          const Eigen::Vector3d& node = mesh.nodes[mesh.elements[e][lattice_index(p, i, jj, k)]];
          j.col(0) += dx(i) * by(jj) * bz(k) * node;
          j.col(1) += bx(i) * dy(jj) * bz(k) * node;
          j.col(2) += bx(i) * by(jj) * dz(k) * node;
        }
      }
    }
    return j;
  });
}

}  // namespace meshspline::hexmesh
