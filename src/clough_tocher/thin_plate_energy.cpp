#include "clough_tocher/thin_plate_energy.hpp"

#include <Eigen/LU>
#include <cmath>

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

// The Hessian of a cubic is linear: H = sum_a lambda_a H_a with
// H_a = 6 sum_ij b_{e_a + e_i + e_j} g_i g_j^T (g_i the barycentric gradients). As
// g_0 = -g_1 - g_2, H_a = 6 G D_a G^T with G = (g_1 g_2) and D_a the 2 x 2 second differences
// (D_a)_ij = b_{a+i+j} - b_{a+0+j} - b_{a+i+0} + b_{a+0+0}; G^T G = (E^T E)^-1 for the edge
// vectors E = (P1 - P0, P2 - P0). With integral lambda_a lambda_b = area (1 + delta_ab) / 12,
//   energy = area / 12 (sum_a |H_a|^2 + |sum_a H_a|^2),  <H_a, H_b> = 36 tr(D_a M D_b M).
double energy_of(const std::array<Eigen::Vector3d, 3>& triangle, const CubicNet<double>& b) {
  const Eigen::Vector3d e1 = triangle[1] - triangle[0], e2 = triangle[2] - triangle[0];
  Eigen::Matrix2d edges;
  edges << e1.squaredNorm(), e1.dot(e2), e1.dot(e2), e2.squaredNorm();
  const double determinant = edges.determinant();
  const Eigen::Matrix2d gram = edges.inverse();
  const double area = 0.5 * std::sqrt(determinant);
  auto squared = [&](const Eigen::Matrix2d& difference) {
    const Eigen::Matrix2d p = difference * gram;
    return p.cwiseProduct(p.transpose()).sum();  // tr(p p)
  };
  Eigen::Matrix2d total = Eigen::Matrix2d::Zero();
  double sum = 0.0;
  for (int a = 0; a < 3; ++a) {
    const auto& k = kSecond[a];
    Eigen::Matrix2d difference;
    for (int i = 1; i < 3; ++i)
      for (int j = 1; j < 3; ++j)
        difference(i - 1, j - 1) = b[k[i][j]] - b[k[0][j]] - b[k[i][0]] + b[k[0][0]];
    sum += squared(difference);
    total += difference;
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
