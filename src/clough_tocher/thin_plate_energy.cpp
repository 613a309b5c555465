#include "clough_tocher/thin_plate_energy.hpp"

#include <Eigen/Geometry>

#include "clough_tocher/cubic_triangle.hpp"

namespace meshspline::clough_tocher {

// The Hessian of a cubic is linear: H = sum_a B^1_a H_a with
// H_a = 6 sum_{i,j} b_{a + e_i + e_j} g_i g_j^T (g_i the barycentric gradients), and
// integral B^1_a B^1_b = area (1 + delta_ab) / 12. Energy = sum_ab M_ab <H_a, H_b>_F.
EnergyMatrix thin_plate_energy_matrix(const std::array<Eigen::Vector3d, 3>& triangle) {
  const std::array<Eigen::Vector3d, 3> g = barycentric_gradients(triangle);
  const double area = 0.5 * (triangle[1] - triangle[0]).cross(triangle[2] - triangle[0]).norm();
  // hessian[m][a]: H_a for the unit coefficient vector e_m.
  std::array<std::array<Eigen::Matrix3d, 3>, 10> hessian;
  for (int m = 0; m < 10; ++m) {
    for (int a = 0; a < 3; ++a) {
      Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) {
          int e[3] = {0, 0, 0};
          ++e[a], ++e[i], ++e[j];
          if (cubic_index(e[0], e[1], e[2]) == m) h += 6.0 * g[i] * g[j].transpose();
        }
      }
      hessian[m][a] = h;
    }
  }
  EnergyMatrix energy;
  for (int m = 0; m < 10; ++m) {
    for (int n = 0; n < 10; ++n) {
      double sum = 0.0;
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b)
          sum += (a == b ? 2.0 : 1.0) * hessian[m][a].cwiseProduct(hessian[n][b]).sum();
      energy(m, n) = sum * area / 12.0;
    }
  }
  return energy;
}

double thin_plate_energy(const std::array<Eigen::Vector3d, 3>& triangle,
                         const CubicNet<double>& b) {
  const Eigen::Map<const Eigen::Matrix<double, 10, 1>> c(b.data());
  return c.dot(thin_plate_energy_matrix(triangle) * c);
}

double thin_plate_energy(const std::array<Eigen::Vector3d, 3>& triangle,
                         const CubicNet<Eigen::Vector3d>& b) {
  const EnergyMatrix e = thin_plate_energy_matrix(triangle);
  double sum = 0.0;
  for (int d = 0; d < 3; ++d) {
    Eigen::Matrix<double, 10, 1> c;
    for (int m = 0; m < 10; ++m) c[m] = b[m][d];
    sum += c.dot(e * c);
  }
  return sum;
}

}  // namespace meshspline::clough_tocher
