#include "clough_tocher/thin_plate_energy.hpp"

#include <Eigen/Geometry>

#include "clough_tocher/cubic_triangle.hpp"

namespace meshspline::clough_tocher {
namespace {

// kSecond[a][i][j]: index in CubicNet of the coefficient with exponents e_a + e_i + e_j.
constexpr std::array<std::array<std::array<int, 3>, 3>, 3> second_indices() {
  std::array<std::array<std::array<int, 3>, 3>, 3> index{};
  for (int a = 0; a < 3; ++a)
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        int e[3] = {0, 0, 0};
        ++e[a], ++e[i], ++e[j];
        index[a][i][j] = cubic_index(e[0], e[1], e[2]);
      }
  return index;
}
constexpr auto kSecond = second_indices();

// The Hessian of a cubic is linear: H = sum_a lambda_a H_a with H_a = 6 G B_a G^T, where
// G's columns are the barycentric gradients and (B_a)_ij = b_{e_a + e_i + e_j}. With
// integral lambda_a lambda_b = area (1 + delta_ab) / 12 and M = G^T G,
//   energy = area / 12 (sum_a |H_a|^2 + |sum_a H_a|^2),  <H_a, H_b> = 36 tr(B_a M B_b M).
double energy_of(const std::array<Eigen::Vector3d, 3>& triangle, const CubicNet<double>& b) {
  const std::array<Eigen::Vector3d, 3> g = barycentric_gradients(triangle);
  Eigen::Matrix3d gram;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) gram(i, j) = g[i].dot(g[j]);
  const double area = 0.5 * (triangle[1] - triangle[0]).cross(triangle[2] - triangle[0]).norm();
  auto squared = [&](const Eigen::Matrix3d& coefficients) {
    const Eigen::Matrix3d p = coefficients * gram;
    return p.cwiseProduct(p.transpose()).sum();  // tr(p p)
  };
  Eigen::Matrix3d total = Eigen::Matrix3d::Zero();
  double sum = 0.0;
  for (int a = 0; a < 3; ++a) {
    Eigen::Matrix3d coefficients;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) coefficients(i, j) = b[kSecond[a][i][j]];
    sum += squared(coefficients);
    total += coefficients;
  }
  return 3.0 * area * (sum + squared(total));
}

}  // namespace

double thin_plate_energy(const std::array<Eigen::Vector3d, 3>& triangle,
                         const CubicNet<double>& b) {
  return energy_of(triangle, b);
}

double thin_plate_energy(const std::array<Eigen::Vector3d, 3>& triangle,
                         const CubicNet<Eigen::Vector3d>& b) {
  double sum = 0.0;
  for (int d = 0; d < 3; ++d) {
    CubicNet<double> c;
    for (int m = 0; m < 10; ++m) c[m] = b[m][d];
    sum += energy_of(triangle, c);
  }
  return sum;
}

}  // namespace meshspline::clough_tocher
