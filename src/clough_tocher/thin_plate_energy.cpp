#include "clough_tocher/thin_plate_energy.hpp"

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
// g_0 = -g_1 - g_2, H_a = 6 G D_a G^T with G = (g_1 g_2) and D_a the symmetric 2 x 2 second
// differences (D_a)_ij = b_{a+i+j} - b_{a+0+j} - b_{a+i+0} + b_{a+0+0}; G^T G = M = (E^T E)^-1
// for the edge vectors E = (P1 - P0, P2 - P0). With integral lambda_a lambda_b =
// area (1 + delta_ab) / 12,
//   energy = area / 12 (sum_a |H_a|^2 + |sum_a H_a|^2),  |H_a|^2 = 36 tr(D_a M D_a M),
// and tr(D M D M) is a quadratic form in (d00, d01, d11). M = A / det with A the adjugate of
// E^T E, so the form is taken with A and divided by det^2 once.
double energy_of(const std::array<Eigen::Vector3d, 3>& triangle, const CubicNet<double>& b) {
  const Eigen::Vector3d e1 = triangle[1] - triangle[0], e2 = triangle[2] - triangle[0];
  const double g00 = e1.squaredNorm(), g01 = e1.dot(e2), g11 = e2.squaredNorm();
  const double determinant = g00 * g11 - g01 * g01;
  const double a00 = g11, a01 = -g01, a11 = g00;  // the adjugate
  const double q00 = a00 * a00, q01 = 4.0 * a00 * a01, q02 = 2.0 * a01 * a01,
               q11 = 2.0 * (a01 * a01 + a00 * a11), q12 = 4.0 * a01 * a11, q22 = a11 * a11;
  const auto form = [&](double d00, double d01, double d11) {
    return d00 * (q00 * d00 + q01 * d01 + q02 * d11) + d01 * (q11 * d01 + q12 * d11) +
           q22 * d11 * d11;
  };
  double sum = 0.0, t00 = 0.0, t01 = 0.0, t11 = 0.0;
  for (int a = 0; a < 3; ++a) {
    const auto& k = kSecond[a];
    const double d00 = b[k[1][1]] - 2.0 * b[k[0][1]] + b[k[0][0]];
    const double d01 = b[k[1][2]] - b[k[0][2]] - b[k[1][0]] + b[k[0][0]];
    const double d11 = b[k[2][2]] - 2.0 * b[k[0][2]] + b[k[0][0]];
    sum += form(d00, d01, d11);
    t00 += d00, t01 += d01, t11 += d11;
  }
  // 3 area / det^2 with area = sqrt(det) / 2.
  return 1.5 * (sum + form(t00, t01, t11)) / (determinant * std::sqrt(determinant));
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
